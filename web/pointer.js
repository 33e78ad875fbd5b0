// JSON pointers (RFC 6901): the API names every field by one, and the page
// gives each field the id "f:" + its pointer.

export const escape = (key) => String(key).replace(/~/g, "~0").replace(/\//g, "~1");
export const join = (base, key) => base + "/" + escape(key);
export const fieldId = (pointer) => "f:" + pointer;
export const errorId = (pointer) => "e:" + pointer;

export function parts(pointer) {
  if (pointer === "") return [];
  return pointer.slice(1).split("/").map((p) => p.replace(/~1/g, "/").replace(/~0/g, "~"));
}

export function parent(pointer) {
  return pointer.slice(0, pointer.lastIndexOf("/"));
}

export function get(doc, pointer) {
  let v = doc;
  for (const p of parts(pointer)) v = v == null ? undefined : v[p];
  return v;
}

// Sets the value at pointer; undefined removes it (a key, or an array item).
export function set(doc, pointer, value) {
  const keys = parts(pointer);
  const last = keys.pop();
  const holder = get(doc, keys.length ? "/" + keys.map(escape).join("/") : "");
  if (Array.isArray(holder) && value === undefined) holder.splice(Number(last), 1);
  else if (value === undefined) delete holder[last];
  else holder[last] = value;
}

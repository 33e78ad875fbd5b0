// What the editor reads from the request's JSON Schema (served by the
// daemon at /v1/schemas/NAME): a field's description and enum, which keys
// an object may hold and which it must. The schema stays the one source.
import { parts } from "./pointer.js";

const ROOT = "request.json";

export async function loadSchemas() {
  const names = [ROOT, "vehicle.json"];
  const docs = await Promise.all(names.map((n) => fetch("/v1/schemas/" + n.replace(".json", "")).then((r) => r.json())));
  return new Schemas(Object.fromEntries(names.map((n, i) => [n, docs[i]])));
}

export class Schemas {
  constructor(docs) {
    this.docs = docs;
  }

  // Follows $ref (to a file, a fragment, or both); keeps the first description.
  deref(node) {
    let { s, doc, description } = node;
    for (let hops = 0; s && s.$ref && hops < 16; hops++) {
      description = description || s.description;
      const [file, frag] = s.$ref.split("#");
      if (file) doc = file;
      s = this.docs[doc];
      for (const p of parts(frag || "")) s = s && s[p];
    }
    return { s: s || {}, doc, description: description || (s && s.description) };
  }

  // The branch of a oneOf/anyOf that value fits: by JSON type, then by the
  // constants its properties demand (a body component's "type").
  branch(node, value) {
    node = this.deref(node);
    const options = node.s.oneOf || node.s.anyOf;
    if (!options) return node;
    const kind = Array.isArray(value) ? "array" : value === null ? "null" : typeof value;
    const fits = options.map((s) => this.deref({ s, doc: node.doc })).filter((b) => {
      const t = b.s.type === "integer" ? "number" : b.s.type;
      if (t && t !== kind) return false;
      const props = b.s.properties || {};
      return kind !== "object" || Object.keys(props).every((k) => !("const" in props[k]) || value[k] === undefined || value[k] === props[k].const);
    });
    const b = fits[0] || this.deref({ s: options[0], doc: node.doc });
    return { ...b, description: node.description || b.description, options };
  }

  // The schema of the field at pointer within request (values pick branches).
  at(request, pointer) {
    let node = { s: this.docs[ROOT], doc: ROOT };
    let value = request;
    for (const key of parts(pointer)) {
      node = this.branch(node, value);
      const s = node.s;
      const next = Array.isArray(value) ? s.items : s.properties && s.properties[key];
      if (!next) return null;
      node = { s: next, doc: node.doc, description: next.description };
      value = value == null ? undefined : value[key];
    }
    return this.branch(node, value);
  }

  // For a field: {description, enum, required, keys (allowed), variants}.
  info(request, pointer) {
    const node = this.at(request, pointer);
    if (!node) return {};
    const s = node.s;
    const variants = (node.options || []).map((o) => this.deref({ s: o, doc: node.doc }).s).filter((v) => v.properties && v.properties.type && "const" in v.properties.type);
    return {
      description: node.description,
      enum: s.enum || ("const" in s ? [s.const] : null),
      required: s.required || [],
      keys: s.properties ? Object.keys(s.properties) : [],
      type: s.type,
      items: s.items ? this.deref({ s: s.items, doc: node.doc }) : null,
      variants,
    };
  }
}

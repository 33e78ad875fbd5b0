// The vehicle editor: a form drawn from the request itself, one labelled
// control per value, each with the id "f:" + its JSON pointer so the API's
// errors and warnings can point at it. The schema gives descriptions,
// choices and the fields an object may add.
import { errorId, fieldId, get, join, parent } from "./pointer.js";

const el = (tag, attrs = {}, ...children) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) e.setAttribute(k, v);
  e.append(...children);
  return e;
};

const words = (key) => String(key).replace(/_deg$/, " (deg)").replace(/_/g, " ");
const singular = (key) => ({ body: "body component", fin_sets: "fin set", rail_buttons: "rail button" })[key] || words(key);
const isNumberList = (v) => Array.isArray(v) && v.length > 0 && v.every((x) => typeof x === "number");

// A number the user typed, or the text itself so the API names the field.
function readNumber(text) {
  const t = text.trim();
  return /^-?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t) ? Number(t) : t;
}

function readList(text) {
  return text.split(/[\s,;]+/).filter((t) => t !== "").map(readNumber);
}

// A placeholder for a field the user adds: the type's simplest value.
function blank(info) {
  if (info.enum) return info.enum[0];
  if (info.type === "object") return {};
  if (info.type === "array") return [];
  if (info.type === "boolean") return false;
  if (info.type === "string") return "";
  return 0;
}

export class VehicleForm {
  // edit(pointer, value, structural): a value changed (undefined: removed);
  // structural when the form must be drawn again.
  constructor(form, schemas, edit) {
    this.form = form;
    this.schemas = schemas;
    this.edit = edit;
  }

  draw(request) {
    this.request = request;
    const keys = Object.keys(request).filter((k) => k !== "import");
    this.form.replaceChildren(...keys.map((k) => this.node(request[k], join("", k), words(k), true)), this.adder("", request));
  }

  node(value, pointer, label, required) {
    if (Array.isArray(value) && !isNumberList(value) && value.some((v) => v && typeof v === "object")) return this.list(value, pointer, label, required);
    if (value && typeof value === "object" && !Array.isArray(value)) return this.group(value, pointer, label, required);
    return this.field(value, pointer, label, required);
  }

  info(pointer) {
    return this.schemas.info(this.request, pointer);
  }

  group(value, pointer, label, required) {
    const info = this.info(pointer);
    const legend = el("legend", { title: info.description }, label);
    const fields = el("div", { class: "fields" });
    for (const [k, v] of Object.entries(value)) {
      const child = join(pointer, k);
      if (k === "type" && info.variants && info.variants.length) fields.append(this.variantField(v, child, info.variants));
      else fields.append(this.node(v, child, words(k), (info.required || []).includes(k)));
    }
    const box = el("fieldset", { id: fieldId(pointer), tabindex: "-1", "aria-describedby": errorId(pointer) }, legend, fields,
      el("p", { id: errorId(pointer), class: "field-error", role: "alert" }));
    const row = this.adder(pointer, value);
    if (!required) row.append(this.remover(pointer, label));
    if (row.childNodes.length) box.append(row);
    return box;
  }

  list(items, pointer, label, required) {
    const key = pointer.slice(pointer.lastIndexOf("/") + 1);
    const box = el("fieldset", { id: fieldId(pointer), class: "items", tabindex: "-1", "aria-describedby": errorId(pointer) }, el("legend", {}, label));
    items.forEach((item, i) => box.append(this.node(item, join(pointer, i), `${singular(key)} ${i + 1}`, false)));
    box.append(el("p", { id: errorId(pointer), class: "field-error", role: "alert" }));
    const row = el("div", { class: "add-row" });
    const info = this.info(join(pointer, items.length - 1));
    const kinds = info.variants && info.variants.length ? info.variants.map((v) => v.properties.type.const) : [null];
    for (const kind of kinds) {
      const name = kind ? words(kind) : singular(key);
      const b = el("button", { type: "button", class: "small" }, `Add ${name}`);
      b.addEventListener("click", () => {
        const like = [...items].reverse().find((it) => !kind || it.type === kind);
        const fresh = like ? structuredClone(like) : this.template(info.variants.find((v) => v.properties.type.const === kind));
        this.edit(join(pointer, items.length), fresh, true);
      });
      row.append(b);
    }
    if (!required) row.append(this.remover(pointer, label));
    box.append(row);
    return box;
  }

  // A new object of a variant: its required fields, each the simplest value.
  template(variant) {
    const out = {};
    for (const k of variant.required || []) {
      const p = variant.properties[k];
      out[k] = "const" in p ? p.const : blank({ type: p.type || "number", enum: p.enum });
    }
    return out;
  }

  // A body component's "type": choosing another keeps the fields both share.
  variantField(value, pointer, variants) {
    const choices = variants.map((v) => v.properties.type.const);
    return this.control(value, pointer, "type", true, choices, (next) => {
      const target = variants.find((v) => v.properties.type.const === next);
      const old = get(this.request, parent(pointer));
      const fresh = this.template(target);
      for (const k of Object.keys(old)) if (k !== "type" && k in target.properties) fresh[k] = old[k];
      this.edit(parent(pointer), fresh, true);
    });
  }

  field(value, pointer, label, required) {
    const info = this.info(pointer);
    const enumValues = info.enum && info.enum.length > 1 ? info.enum : null;
    return this.control(value, pointer, label, required, enumValues, null, info.description);
  }

  control(value, pointer, label, required, choices, onChoice, description) {
    const id = fieldId(pointer);
    let input;
    if (choices) {
      input = el("select", { id });
      const all = choices.includes(value) ? choices : [value, ...choices];
      for (const c of all) input.append(el("option", { value: c }, String(c)));
      input.value = value;
      input.addEventListener("change", () => (onChoice ? onChoice(input.value) : this.edit(pointer, input.value, false)));
    } else if (typeof value === "boolean") {
      input = el("input", { id, type: "checkbox" });
      input.checked = value;
      input.addEventListener("change", () => this.edit(pointer, input.checked, false));
    } else {
      const list = Array.isArray(value);
      const numeric = list || typeof value === "number";
      input = el("input", { id, type: "text", inputmode: numeric && !list ? "decimal" : null, autocomplete: "off", spellcheck: "false" });
      input.value = list ? value.join(", ") : String(value);
      input.addEventListener("input", () => {
        const v = list ? readList(input.value) : numeric ? readNumber(input.value) : input.value;
        this.edit(pointer, v, false);
      });
    }
    input.setAttribute("aria-describedby", errorId(pointer));
    if (description) input.title = description;
    const head = el("label", { for: id }, label);
    if (!required) head.append(this.remover(pointer, label));
    return el("div", { class: "field" }, head, input, el("p", { id: errorId(pointer), class: "field-error", role: "alert" }));
  }

  remover(pointer, label) {
    const b = el("button", { type: "button", class: "remove", "aria-label": `Remove ${label} (${pointer})` }, "remove");
    b.addEventListener("click", (e) => {
      e.preventDefault();
      this.edit(pointer, undefined, true);
    });
    return b;
  }

  // "Add a field…": the keys the schema allows that the object lacks.
  adder(pointer, value) {
    const row = el("div", { class: "add-row" });
    const info = this.info(pointer);
    const missing = (info.keys || []).filter((k) => !(k in value) && k !== "import");
    if (!missing.length) return row;
    const id = "add:" + pointer;
    const select = el("select", { id }, el("option", { value: "" }, "Add a field…"));
    for (const k of missing) select.append(el("option", { value: k }, words(k)));
    select.addEventListener("change", () => {
      const key = select.value;
      if (!key) return;
      const child = join(pointer, key);
      this.edit(child, blank(this.info(child)), true);
    });
    row.append(el("label", { for: id, class: "visually-hidden" }, `Add a field to ${pointer || "the request"}`), select);
    return row;
  }

  // Errors of a 400 at their fields; a field the form lacks (a missing
  // one) reports at the nearest enclosing part. Returns the shown ids.
  showErrors(errors) {
    for (const e of this.form.querySelectorAll("[aria-invalid]")) e.removeAttribute("aria-invalid");
    for (const e of this.form.querySelectorAll(".field-error")) e.textContent = "";
    for (const err of errors) {
      const { target, pointer } = this.nearest(err.pointer || "");
      if (!target) continue;
      target.setAttribute("aria-invalid", "true");
      const slot = document.getElementById(errorId(pointer));
      const where = pointer === err.pointer ? "" : `${err.pointer.slice(pointer.length + 1)}: `;
      if (slot) slot.textContent = (slot.textContent ? slot.textContent + " " : "") + where + err.message;
    }
  }

  nearest(pointer) {
    for (let p = pointer; ; p = parent(p)) {
      const target = document.getElementById(fieldId(p));
      if (target || p === "") return { target, pointer: p };
    }
  }

  // Scrolls to the field a warning or error names and flashes it.
  highlight(pointer) {
    const { target } = this.nearest(pointer);
    if (!target) return;
    const box = target.closest(".field") || target;
    box.scrollIntoView({ block: "center", behavior: "smooth" });
    target.focus({ preventScroll: true });
    box.classList.remove("highlight");
    void box.offsetWidth; // restart the animation
    box.classList.add("highlight");
  }
}

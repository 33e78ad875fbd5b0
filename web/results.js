// The analysis on the page: the verdict and the figures to quote, every
// warning (or a 400's errors) linking to its field, and the pictures
// POST /v1/render drew (the same SVG `aerod render` writes).
const el = (tag, attrs = {}, ...children) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) e.setAttribute(k, v);
  e.append(...children);
  return e;
};

const fixed = (x, digits = 2) => (typeof x === "number" ? x.toFixed(digits) : "–");
const SEVERITY = { error: 0, fail: 0, warning: 1, info: 2 };
const VERDICT = { pass: "Pass", warn: "Pass, with warnings", fail: "Fail" };
const BAND_SOURCE = {
  paper_section_8: "the paper's section 8 tolerances", validation: "the method's measured error (validation/)",
  none: "none (the design's tolerances alone)",
};
const PLOT_TITLES = {
  cn_alpha: "Normal-force slope CN_alpha vs Mach", cp: "Centre of pressure vs Mach", margin: "Static margin vs Mach",
  cd: "Drag coefficient vs Mach", alpha_cn: "CN vs angle of attack", alpha_cp: "CP vs angle of attack",
};

export class Results {
  // link(pointer): the user asked to see the field a note names.
  constructor(root, link) {
    this.verdict = root.querySelector("#verdict");
    this.figures = root.querySelector("#figures");
    this.notes = root.querySelector("#notes");
    this.notesTitle = root.querySelector("#notes-title");
    this.side = root.querySelector("#side-view .svg");
    this.plots = root.querySelector("#plots");
    this.band = root.querySelector("#band-note");
    this.link = link;
  }

  show(reply) {
    const st = reply.stability || {};
    const u = reply.units;
    const ex = reply.extended;
    const m0 = ex.mach[0];
    const margin = st.min_static_margin_calibers;
    const worst = st.worst_case_margin_calibers;
    const banded = typeof margin === "number" && typeof worst === "number";
    const onWorst = banded && st.verdict_margin !== "nominal";
    const cg = st.at_cg === "cg_burnout" ? "the burnout CG" : "the launch CG";
    const from = !st.method ? "" : st.method === "barrowman" ? ` (Barrowman, at ${cg})` : ` (${st.method} method, at ${cg}, Mach ${st.at_mach})`;
    let text = typeof margin === "number" ? `: static margin ${fixed(margin)} cal${from}` : ": no CG given, no static margin";
    if (banded) {
      const at = st.worst_case_method === "barrowman" ? "Barrowman" : `extended method, Mach ${st.worst_case_at_mach}`;
      const both = `worst-case static margin ${fixed(worst)} cal (${at}), nominal ${fixed(margin)} cal${from}`;
      text = `: ${both}. The verdict used the ${onWorst ? "worst-case" : "nominal"} margin.`;
    }
    this.verdict.replaceChildren(el("p", { class: `verdict ${st.verdict || ""}`, id: "verdict-text" }, (VERDICT[st.verdict] || "Analysed") + text));
    const used = (which) => (!banded || which === onWorst ? " (the verdict's)" : "");
    const rows = [
      ["margin", banded ? "Static margin, nominal" + used(false) : "Static margin (the verdict's)", margin, "cal"],
      ["margin-worst", "Static margin, worst case" + used(true), banded ? worst : undefined, "cal"],
      ["margin-band", "Band at the worst case", banded ? st.band_calibers : undefined, "cal"],
      ["margin-barrowman", "Static margin, Barrowman", reply.barrowman.static_margin_calibers, "cal"],
      ["margin-extended", `Static margin, extended, Mach ${m0}`, ex.static_margin_calibers && ex.static_margin_calibers[0], "cal"],
      ["cp-barrowman", "CP, Barrowman", reply.barrowman.cp, u],
      ["cp-extended", `CP, extended, Mach ${m0}`, ex.cp[0], u],
      ["cn-alpha-barrowman", "CN_alpha, Barrowman", reply.barrowman.cn_alpha, "/rad"],
      ["cn-alpha-extended", `CN_alpha, extended, Mach ${m0}`, ex.cn_alpha[0], "/rad"],
      ["cd", reply.drag ? `CD, Mach ${reply.drag.mach[0]}` : "CD", reply.drag && reply.drag.cd[0], ""],
    ];
    this.figures.replaceChildren(...rows.filter((r) => typeof r[2] === "number").map(([id, label, value, unit]) =>
      el("div", {}, el("dt", {}, label), el("dd", { id: "value-" + id, "data-value": value }, `${id === "margin-band" ? "±" : ""}${fixed(value, id.startsWith("cd") ? 3 : 2)} ${unit}`.trim()))));
    this.bandNote(st, onWorst);
    this.list(reply.warnings || []);
  }

  // What the band is and where it came from, beside the figures; nothing
  // for a reply without one (no CG, or a daemon before the band).
  bandNote(st, onWorst) {
    const points = st.uncertainty && st.uncertainty.points;
    this.band.hidden = !points || typeof st.band_calibers !== "number";
    if (this.band.hidden) return this.band.replaceChildren();
    const i = points.method.findIndex((m, k) => m === st.worst_case_method && points.mach[k] === st.worst_case_at_mach);
    const source = i >= 0 && BAND_SOURCE[points.method_band_source[i]];
    const how = st.uncertainty.propagation === "linear" ? ", propagated linearly" : "";
    this.band.replaceChildren(`Band (shaded in the drawing and the margin plot): the method's error and the design's tolerances, ` +
      `root-sum-square${how}; ±${fixed(st.band_calibers)} cal at the worst case${source ? `, the method's part from ${source}` : ""}. ` +
      `The verdict used the ${onWorst ? "worst-case" : "nominal"} margin (flight.verdict_margin).`);
  }

  // A 400: the verdict says so, the errors are listed (and the form shows them).
  showErrors(doc) {
    const errors = doc.errors || [doc.error];
    this.verdict.replaceChildren(el("p", { class: "verdict error", id: "verdict-text" },
      `The request has ${errors.length} error${errors.length === 1 ? "" : "s"}: fix ${errors.length === 1 ? "it" : "them"} to see the analysis.`));
    this.figures.replaceChildren();
    this.bandNote({}, false);
    this.list(errors.map((e) => ({ ...e, severity: "error" })));
    this.side.closest("figure").classList.add("stale");
  }

  list(notes) {
    const sorted = [...notes].sort((a, b) => (SEVERITY[a.severity] ?? 3) - (SEVERITY[b.severity] ?? 3));
    this.notesTitle.hidden = sorted.length === 0;
    this.notes.replaceChildren(...sorted.map((n) => {
      const li = el("li", { class: n.severity }, el("span", { class: "code" }, n.code), n.message);
      if (n.pointer) {
        const a = el("a", { href: "#" + n.pointer, "data-pointer": n.pointer }, ` (${n.pointer})`);
        a.addEventListener("click", (e) => {
          e.preventDefault();
          this.link(n.pointer);
        });
        li.append(a);
      }
      return li;
    }));
  }

  // The SVG documents, parsed (never as HTML) and placed in the page; a
  // plot's ids get its name in front, as every plot uses the same ones.
  pictures(render) {
    this.side.closest("figure").classList.remove("stale");
    this.side.replaceChildren(svg(render.side_view, null));
    const figures = Object.entries(render.plots).map(([name, text]) =>
      el("figure", { class: "picture", id: "plot-" + name }, el("figcaption", {}, PLOT_TITLES[name] || name), el("div", { class: "svg" }, svg(text, name))));
    this.plots.replaceChildren(...figures);
  }
}

function svg(text, prefix) {
  const doc = new DOMParser().parseFromString(text, "image/svg+xml");
  const root = document.importNode(doc.documentElement, true);
  if (prefix) {
    for (const e of root.querySelectorAll("[id]")) if (!e.id.startsWith(prefix + "-")) e.id = `${prefix}-${e.id}`;
  }
  return root;
}

// aerod's calculator: the editor, the JSON view and the results, kept in
// step. Every number on the page comes from the daemon's API.
import { VehicleForm } from "./form.js";
import { set } from "./pointer.js";
import { Results } from "./results.js";
import { loadSchemas } from "./schema.js";

const $ = (id) => document.getElementById(id);
const DELAY_MS = 250; // after the last keystroke

let request = null;
let form = null;
let pending = null; // the analysis in flight: its AbortController
let timer = 0;
const results = new Results($("results"), (pointer) => form.highlight(pointer));

async function post(path, body, type = "application/json", signal) {
  const r = await fetch(path, { method: "POST", headers: { "Content-Type": type }, body, signal });
  return { status: r.status, doc: await r.json() };
}

function showJson() {
  if (document.activeElement !== $("json")) $("json").value = JSON.stringify(request, null, 2);
  $("json-error").textContent = "";
}

function setRequest(next) {
  request = next;
  form.draw(request);
  showJson();
  analyze();
}

function edit(pointer, value, structural) {
  set(request, pointer, value);
  if (structural) form.draw(request);
  showJson();
  clearTimeout(timer);
  timer = setTimeout(analyze, DELAY_MS);
}

async function analyze() {
  clearTimeout(timer);
  if (pending) pending.abort();
  const mine = (pending = new AbortController());
  const body = JSON.stringify(request);
  const started = performance.now();
  $("status").textContent = "Analysing…";
  try {
    const [a, r] = await Promise.all([post("/v1/analyze?min_severity=info", body, undefined, mine.signal), post("/v1/render", body, undefined, mine.signal)]);
    if (a.status !== 200) {
      form.showErrors(a.doc.errors || [a.doc.error]);
      results.showErrors(a.doc);
      $("status").textContent = `The daemon answered ${a.status}: ${a.doc.error.message}`;
      return;
    }
    form.showErrors([]);
    results.show(a.doc);
    if (r.status === 200) results.pictures(r.doc);
    const ms = Math.round(performance.now() - started);
    $("status").textContent = `Analysed in ${ms} ms: ${a.doc.extended.mach.length} Mach numbers, ${a.doc.warnings.length} notes.`;
  } catch (e) {
    if (e.name !== "AbortError") $("status").textContent = `The daemon could not be reached: ${e.message}`;
  } finally {
    if (pending === mine) pending = null;
  }
}

// The JSON view: a valid document replaces the request; a broken one says
// where, by line and column.
function onJsonInput() {
  const text = $("json").value;
  try {
    request = JSON.parse(text);
  } catch (e) {
    const at = /position (\d+)/.exec(e.message);
    let where = "";
    if (at) {
      const before = text.slice(0, Number(at[1])).split("\n");
      where = ` (line ${before.length}, column ${before[before.length - 1].length + 1})`;
    }
    $("json-error").textContent = `Not valid JSON${where}: ${e.message}`;
    return;
  }
  $("json-error").textContent = "";
  form.draw(request);
  clearTimeout(timer);
  timer = setTimeout(analyze, DELAY_MS);
}

// A request .json is read here; a design file goes to POST /v1/import.
async function openFile(file) {
  const note = $("import-note");
  const bytes = new Uint8Array(await file.arrayBuffer());
  const first = new TextDecoder().decode(bytes.slice(0, 64)).trimStart();
  note.hidden = false;
  if (first.startsWith("{")) {
    try {
      setRequest(JSON.parse(new TextDecoder().decode(bytes)));
      note.textContent = `Opened ${file.name}.`;
    } catch (e) {
      note.textContent = `${file.name} is not valid JSON: ${e.message}`;
    }
    return;
  }
  const type = bytes[0] === 0x50 && bytes[1] === 0x4b ? "application/zip" : bytes[0] === 0x1f && bytes[1] === 0x8b ? "application/gzip" : "application/xml";
  note.textContent = `Importing ${file.name}…`;
  const r = await post("/v1/import", bytes, type);
  if (r.status !== 200) {
    note.textContent = `${file.name} could not be imported: ${r.doc.error.message}`;
    return;
  }
  const warnings = (r.doc.import && r.doc.import.warnings) || [];
  note.textContent = `Imported ${file.name} (${r.doc.import ? r.doc.import.format : "design"})` +
    (warnings.length ? `, with ${warnings.length} note${warnings.length === 1 ? "" : "s"}: ` + warnings.map((w) => w.message).join("; ") : ".");
  setRequest(r.doc);
}

function download(name, blob) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

async function downloadCsv(table, name) {
  const r = await fetch(`/v1/analyze?table=${table}`, { method: "POST", headers: { "Content-Type": "application/json", Accept: "text/csv" }, body: JSON.stringify(request) });
  if (r.ok) download(name, await r.blob());
  else $("status").textContent = `No ${table} table: ${(await r.json()).error.message}`;
}

function fileName() {
  const name = (request.vehicle && request.vehicle.name) || "vehicle";
  return name.replace(/[^\w.-]+/g, "_") + ".json";
}

async function loadExample() {
  const r = await fetch("/example.json");
  $("import-note").hidden = true;
  setRequest(await r.json());
}

function wire() {
  $("json").addEventListener("input", onJsonInput);
  $("json").addEventListener("blur", showJson);
  $("save").addEventListener("click", () => download(fileName(), new Blob([JSON.stringify(request, null, 2) + "\n"], { type: "application/json" })));
  $("reset").addEventListener("click", loadExample);
  $("load").addEventListener("change", () => $("load").files[0] && openFile($("load").files[0]));
  for (const [id, table] of [["csv-mach", "mach"], ["csv-alpha", "alpha"], ["csv-drag", "drag"]]) {
    $(id).addEventListener("click", (e) => {
      e.preventDefault();
      downloadCsv(table, $(id).getAttribute("download"));
    });
  }
  const zone = $("editor");
  zone.addEventListener("dragover", (e) => {
    e.preventDefault();
    $("drop").classList.add("over");
  });
  zone.addEventListener("dragleave", () => $("drop").classList.remove("over"));
  zone.addEventListener("drop", (e) => {
    e.preventDefault();
    $("drop").classList.remove("over");
    if (e.dataTransfer.files[0]) openFile(e.dataTransfer.files[0]);
  });
  $("form").addEventListener("submit", (e) => e.preventDefault());
}

async function start() {
  wire();
  const schemas = await loadSchemas();
  form = new VehicleForm($("form"), schemas, edit);
  await loadExample();
}

start().catch((e) => {
  $("status").textContent = `The page could not start: ${e.message}`;
});

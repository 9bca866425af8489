// ---- the case as a form (FORM_SCHEMA: each analysis's request from openapi.yaml, read at build
// time: {parts, requests: {path: [SI, US]}}) ------------------------------------------------------
// Every scalar field is an input with its unit (from the field name's suffix), default and
// bounds. Tables are grids: the columns of an object of Series (aero against Mach, mass and
// thrust against time, the trajectory table) and the rows of an array of objects (blocks,
// segments, joints, stages, criteria), paged, with rows and optional columns added and
// removed; alternatives (the trajectory's table or generate) by a choice. 2-D tables and
// free-form members stay in the JSON view. The fields are those of the chosen analysis's
// request (its own options too), in the case's unit system ("units": "us" shows the US
// customary names). The JSON text is the one truth: the form writes into it on every edit and
// is redrawn from it when shown.
const UNITS = [["_n_m_per_rad", "N·m/rad"], ["_in_lbf_per_rad", "in·lbf/rad"], ["_n_m_rad", "N·m/rad"],
               ["_in_lbf_rad", "in·lbf/rad"], ["_n_per_m", "N/m"], ["_lbf_per_in", "lbf/in"], ["_n_m2", "N·m²"],
               ["_lbf_in2", "lbf·in²"], ["_kg_m2", "kg·m²"], ["_slug_ft2", "slug·ft²"], ["_kg_m", "kg/m"],
               ["_lbm_in", "lbm/in"], ["_deg_s", "deg/s"], ["_kg_s", "kg/s"], ["_lbm_s", "lbm/s"], ["_m_s", "m/s"],
               ["_ft_s", "ft/s"], ["_n_s", "N·s"], ["_lbf_s", "lbf·s"], ["_in_lbf", "in·lbf"], ["_per_rad", "1/rad"],
               ["_m2", "m²"], ["_in2", "in²"], ["_deg", "deg"], ["_rad", "rad"], ["_kg", "kg"], ["_lbm", "lbm"],
               ["_pa", "Pa"], ["_psf", "psf"], ["_hz", "Hz"], ["_nm", "N·m"], ["_lbf", "lbf"], ["_n", "N"],
               ["_s", "s"], ["_ft", "ft"], ["_in", "in"], ["_m", "m"], ["_percent", "%"]];
// The form description of a request: the analysis's SI or US request, its parts resolved.
function requestSchema(path, us) {
  const alternatives = FORM_SCHEMA.requests[path] || Object.values(FORM_SCHEMA.requests)[0];
  const props = alternatives[us && alternatives.length > 1 ? 1 : 0];
  const properties = {};
  for (const [name, i] of Object.entries(props)) properties[name] = FORM_SCHEMA.parts[i];
  return { type: "object", properties };
}
function unitOf(name) {
  if (/^c_[a-z]{1,3}$/.test(name)) return { label: name, unit: "" };  // a coefficient (c_n, c_m): no unit
  for (const [suffix, unit] of UNITS) if (name.endsWith(suffix)) return { label: name.slice(0, -suffix.length), unit };
  return { label: name, unit: "" };
}
// A number to 4 significant digits (no 16-digit tails), with its unit from the key's suffix.
function formatNumber(v) {
  if (typeof v !== "number" || !isFinite(v)) return String(v);
  if (v !== 0 && (Math.abs(v) >= 1e6 || Math.abs(v) < 1e-3)) return v.toExponential(3).replace(/\.?0+e/, "e");
  return String(Number(v.toPrecision(4)));
}
function formatValue(key, v) {
  const u = unitOf(key).unit;
  return typeof v === "number" ? formatNumber(v) + (u ? " " + u : "") : String(v);
}
const pointerOf = (path) => "/" + path.map((p) => String(p).replace(/~/g, "~0").replace(/\//g, "~1")).join("/");
function getAt(obj, path) { return path.reduce((o, k) => (o && typeof o === "object" ? o[k] : undefined), obj); }
function setAt(obj, path, value) {
  let o = obj;
  for (const k of path.slice(0, -1)) { if (typeof o[k] !== "object" || o[k] === null) o[k] = {}; o = o[k]; }
  if (value === undefined) delete o[path[path.length - 1]]; else o[path[path.length - 1]] = value;
}
function readCase() { try { return JSON.parse($("case").value || "{}"); } catch (e) { return null; } }

function boundsText(s) {
  const parts = [];
  if (s.default !== undefined) parts.push("default " + (typeof s.default === "number" ? formatNumber(s.default) : JSON.stringify(s.default)));
  const f = formatNumber;  // a US bound is a converted SI one (39.37007874 in): 4 digits
  const lo = s.minimum !== undefined ? "≥ " + f(s.minimum) : s.exclusiveMinimum !== undefined ? "> " + f(s.exclusiveMinimum) : "";
  const hi = s.maximum !== undefined ? "≤ " + f(s.maximum) : s.exclusiveMaximum !== undefined ? "< " + f(s.exclusiveMaximum) : "";
  if (lo || hi) parts.push([lo, hi].filter(Boolean).join(", "));
  return parts.join(" · ");
}
function inputFor(s, value, path) {
  let el;
  if (Array.isArray(s.enum) || s.type === "boolean") {
    el = document.createElement("select");
    const choices = s.type === "boolean" ? [true, false] : s.enum;
    el.appendChild(new Option(s.default !== undefined ? "(default " + s.default + ")" : "(not set)", ""));
    for (const c of choices) el.appendChild(new Option(String(c), JSON.stringify(c)));
    el.value = value === undefined ? "" : JSON.stringify(value);
    el.addEventListener("change", () => editField(path, el.value === "" ? undefined : JSON.parse(el.value)));
  } else {
    el = document.createElement("input");
    el.type = s.type === "number" || s.type === "integer" ? "number" : "text";
    if (el.type === "number") {
      el.step = s.type === "integer" ? "1" : "any";
      if (s.minimum !== undefined) el.min = s.minimum;
      if (s.maximum !== undefined) el.max = s.maximum;
    }
    if (s.default !== undefined) el.placeholder = String(s.default);
    el.value = value === undefined || value === null ? "" : String(value);
    el.addEventListener("change", () => {
      const t = el.value.trim();
      editField(path, t === "" ? undefined : el.type === "number" ? Number(t) : t);
    });
  }
  return el;
}
function fieldFor(name, s, value, path) {
  const div = document.createElement("div");
  div.className = "field";
  div.dataset.pointer = pointerOf(path);
  const { label, unit } = unitOf(name);
  const lab = document.createElement("label");
  lab.textContent = label.replace(/_/g, " ") + " ";
  if (unit) { const u = document.createElement("span"); u.className = "unit"; u.textContent = "(" + unit + ")"; lab.appendChild(u); }
  const id = "f" + div.dataset.pointer.replace(/[^a-zA-Z0-9]/g, "_");
  lab.htmlFor = id;
  div.appendChild(lab);
  if (s.type === "json") {
    const note = document.createElement("div");
    note.className = "table-note";
    note.textContent = value === undefined ? "not set (edit it in the JSON view)"
      : Array.isArray(value) ? value.length + " values (edit them in the JSON view)"
      : typeof value === "object" ? Object.keys(value).join(", ") + " (edit in the JSON view)" : String(value);
    div.appendChild(note);
  } else {
    const input = inputFor(s, value, path);
    input.id = id;
    input.title = (s.description || "") + (boundsText(s) ? " [" + boundsText(s) + "]" : "");
    div.appendChild(input);
    const hint = document.createElement("div");
    hint.className = "hint";
    hint.textContent = boundsText(s);
    div.appendChild(hint);
  }
  const err = document.createElement("div");
  err.className = "field-error";
  div.appendChild(err);
  return div;
}
const isColumn = (s) => s.type === "array" && s.items && s.items.type !== "object";
const isRows = (s) => s.type === "array" && s.items && s.items.type === "object";
function fieldset(name, path) {
  const fs = document.createElement("fieldset");
  fs.dataset.pointer = pointerOf(path);
  const legend = document.createElement("legend");
  legend.textContent = name.replace(/_/g, " ");
  fs.appendChild(legend);
  const err = document.createElement("div");
  err.className = "field-error";
  fs.appendChild(err);
  const fields = document.createElement("div");
  fields.className = "fields";
  fs.appendChild(fields);
  return { fs, fields };
}
function detailsFor(k, sub, v, path) {
  const d = document.createElement("details");
  d.open = path.length < 2 || v !== undefined;
  const sum = document.createElement("summary");
  sum.textContent = k.replace(/_/g, " ") + (v === undefined ? " (not set)" : isRows(sub) ? " (" + v.length + " rows)" : "");
  d.appendChild(sum);
  d.appendChild(groupFor(k, sub, v, path));
  return d;
}
function groupFor(name, s, value, path) {
  const { fs, fields } = fieldset(name, path);
  if (s.type === "oneOf") { fs.appendChild(alternativesFor(name, s, value, path)); return fs; }
  if (isRows(s)) { fs.appendChild(rowTable(s, value, path)); return fs; }
  if (s.type !== "object") { fields.appendChild(fieldFor(name, s, value, path)); return fs; }
  const columns = [];
  for (const [k, sub] of Object.entries(s.properties || {})) {
    const v = value && typeof value === "object" ? value[k] : undefined;
    if (isColumn(sub)) columns.push(k);
    else if (sub.type === "object" || sub.type === "oneOf" || isRows(sub)) fs.appendChild(detailsFor(k, sub, v, path.concat(k)));
    else fields.appendChild(fieldFor(k, sub, v, path.concat(k)));
  }
  if (columns.length) fs.insertBefore(columnTable(s, columns, value, path), fields.nextSibling);
  return fs;
}

// ---- tables ---------------------------------------------------------------------------------
const PAGE_ROWS = 25;
// The case changed by fn(case) (a row or column added or removed), then the form redrawn in place.
function mutateCase(fn) {
  const c = readCase();
  if (c === null) return;
  fn(c);
  $("case").value = JSON.stringify(c, null, 2);
  const y = window.scrollY;
  renderForm();
  window.scrollTo(0, y);
}
function headerCell(label, s, pointer) {
  const th = document.createElement("th");
  const { label: l, unit } = unitOf(label);
  th.textContent = l.replace(/_/g, " ").replace(/\./g, " ");
  if (unit) { const u = document.createElement("span"); u.className = "unit"; u.textContent = " (" + unit + ")"; th.appendChild(u); }
  th.title = (s.description || "") + (boundsText(s) ? " [" + boundsText(s) + "]" : "");
  if (pointer) th.dataset.pointer = pointer;
  return th;
}
function smallButton(text, title, onClick) {
  const b = document.createElement("button");
  b.type = "button"; b.className = "small"; b.textContent = text; b.title = title;
  b.addEventListener("click", onClick);
  return b;
}
// A paged grid: columns [{label, schema, pointer, path(row), header extra}], rows n, with a
// delete button per row and an add button (spec.add; none when the table is at its maxItems).
function grid(spec) {
  const box = document.createElement("div");
  box.className = "table";
  box.dataset.pointer = spec.pointer + "#table";
  box.dataset.rows = String(spec.rows);
  const pages = Math.max(1, Math.ceil(spec.rows / PAGE_ROWS));
  const page = Math.min(ui.tablePages[spec.pointer] || 0, pages - 1);
  const table = document.createElement("table");
  const head = table.createTHead().insertRow();
  head.appendChild(document.createElement("th")).textContent = "#";
  for (const c of spec.columns) head.appendChild(c.header || headerCell(c.label, c.schema, c.pointer));
  const body = table.createTBody();
  for (let i = page * PAGE_ROWS; i < Math.min(spec.rows, (page + 1) * PAGE_ROWS); i++) {
    const tr = body.insertRow();
    tr.insertCell().textContent = String(i + 1);
    for (const c of spec.columns) {
      const td = tr.insertCell();
      td.dataset.pointer = pointerOf(c.path(i));
      const input = inputFor(c.schema, getAt(readCaseCached(), c.path(i)), c.path(i));
      input.setAttribute("aria-label", c.label + " " + (i + 1));
      td.appendChild(input);
    }
    tr.insertCell().appendChild(smallButton("×", "delete row " + (i + 1), () => mutateCase((k) => spec.remove(k, i))));
  }
  const scroll = document.createElement("div");
  scroll.className = "table-scroll";
  scroll.appendChild(table);
  box.appendChild(scroll);
  box.appendChild(tableControls(spec, page, pages));
  const err = document.createElement("div");
  err.className = "field-error";
  box.appendChild(err);
  return box;
}
function tableControls(spec, page, pages) {
  const row = document.createElement("div");
  row.className = "table-controls";
  const turn = (to) => () => { ui.tablePages[spec.pointer] = to; mutateCase(() => {}); };
  if (pages > 1) {
    row.appendChild(smallButton("◀", "previous rows", turn(page - 1))).disabled = page === 0;
    const at = document.createElement("span");
    at.className = "pager";
    at.textContent = "rows " + (page * PAGE_ROWS + 1) + "–" + Math.min(spec.rows, (page + 1) * PAGE_ROWS) + " of " + spec.rows;
    row.appendChild(at);
    row.appendChild(smallButton("▶", "next rows", turn(page + 1))).disabled = page === pages - 1;
  }
  if (spec.rows < (spec.maxRows || Infinity))
    row.appendChild(smallButton("+ row", "add a row (a copy of the last)", () => {
      ui.tablePages[spec.pointer] = Math.floor(spec.rows / PAGE_ROWS);
      mutateCase((k) => spec.add(k));
    }));
  for (const extra of spec.extras || []) row.appendChild(extra);
  if (spec.note) { const n = document.createElement("span"); n.className = "table-note"; n.textContent = spec.note; row.appendChild(n); }
  return row;
}
let caseCache = null;  // the case parsed once per drawing of the form
function readCaseCached() { return caseCache || readCase(); }

// The Series members of an object as the columns of one table (row i = element i of each).
function columnTable(s, names, value, path) {
  const present = names.filter((k) => value && Array.isArray(value[k]));
  const absent = names.filter((k) => !present.includes(k));
  const rows = Math.max(0, ...present.map((k) => value[k].length));
  const required = new Set(s.required || []);
  const columns = present.map((k) => {
    const th = headerCell(k, s.properties[k], pointerOf(path.concat(k)));
    if (!required.has(k))
      th.appendChild(smallButton("×", "remove the column " + k, () => mutateCase((c) => setAt(c, path.concat(k), undefined))));
    return { label: k, schema: s.properties[k].items, pointer: pointerOf(path.concat(k)), header: th,
             path: (i) => path.concat(k, i) };
  });
  const extras = absent.map((k) => smallButton("+ " + k.replace(/_/g, " "), "add the column " + k + " (filled with 0)",
    () => mutateCase((c) => setAt(c, path.concat(k), new Array(Math.max(rows, 1)).fill(0)))));
  return grid({ pointer: pointerOf(path), rows, columns, extras, maxRows: s.properties[names[0]].maxItems,
    add: (c) => { for (const k of present) { const a = getAt(c, path.concat(k)); a.push(a.length ? a[a.length - 1] : 0); } },
    remove: (c, i) => { for (const k of present) getAt(c, path.concat(k)).splice(i, 1); } });
}
// An array of objects as rows: a column per scalar member (and per scalar member of an object
// member, "loaded.mass_kg"); the other members are named as left to the JSON view.
function rowTable(s, value, path) {
  const columns = [], elsewhere = [];
  const scalar = (x) => ["number", "integer", "string", "boolean"].includes(x.type);
  for (const [k, sub] of Object.entries(s.items.properties)) {
    const leaves = sub.type === "object" ? Object.entries(sub.properties || {}) : [];
    if (scalar(sub)) columns.push({ label: k, schema: sub, path: (i) => path.concat(i, k) });
    else if (!leaves.some(([, leaf]) => scalar(leaf))) elsewhere.push(k);
    for (const [q, leaf] of leaves)
      if (scalar(leaf)) columns.push({ label: k + "." + q, schema: leaf, path: (i) => path.concat(i, k, q) });
      else elsewhere.push(k + "." + q);
  }
  const rows = Array.isArray(value) ? value.length : 0;
  return grid({ pointer: pointerOf(path), rows, columns, maxRows: s.maxItems,
    note: elsewhere.length ? "per row in the JSON view: " + elsewhere.join(", ") : "",
    add: (c) => { const a = getAt(c, path) || (setAt(c, path, []), getAt(c, path));
                  a.push(a.length ? JSON.parse(JSON.stringify(a[a.length - 1])) : {}); },
    remove: (c, i) => getAt(c, path).splice(i, 1) });
}

// ---- alternatives (oneOf) -------------------------------------------------------------------
// The alternative a value is: rows for an array; else the one whose required members it has
// and whose members it knows; without a value, the one last chosen (ui.alternatives).
function alternativeOf(s, value, pointer) {
  const fits = (a) => isRows(a) ? Array.isArray(value)
    : value && typeof value === "object" && !Array.isArray(value) && (a.required || []).every((k) => k in value) &&
      Object.keys(value).every((k) => k in (a.properties || {}));
  const i = s.alternatives.findIndex(fits);
  return i >= 0 ? i : ui.alternatives[pointer] !== undefined ? ui.alternatives[pointer] : -1;
}
function alternativesFor(name, s, value, path) {
  const pointer = pointerOf(path);
  const chosen = alternativeOf(s, value, pointer);
  const box = document.createElement("div");
  box.className = "alternatives";
  const sel = document.createElement("select");
  sel.setAttribute("aria-label", name + ": which form");
  sel.appendChild(new Option("(choose how to give " + name.replace(/_/g, " ") + ")", "-1"));
  s.alternatives.forEach((a, i) => sel.appendChild(new Option(a.name || "form " + (i + 1), String(i))));
  sel.value = String(chosen);
  // Switching keeps what each alternative held (ui.alternativeValues), so switching back restores it.
  sel.addEventListener("change", () => mutateCase((c) => {
    const kept = ui.alternativeValues[pointer] || (ui.alternativeValues[pointer] = {});
    if (chosen >= 0) kept[chosen] = getAt(c, path);
    const to = Number(sel.value);
    ui.alternatives[pointer] = to;
    setAt(c, path, to >= 0 ? kept[to] || (isRows(s.alternatives[to]) ? [] : {}) : undefined);
  }));
  box.appendChild(sel);
  if (chosen >= 0) {
    const a = s.alternatives[chosen];
    if (a.description) { const d = document.createElement("div"); d.className = "table-note"; d.textContent = a.description; box.appendChild(d); }
    box.appendChild(groupFor(a.name || name, a, value, path));
  }
  return box;
}
function renderForm() {
  const box = $("form");
  box.innerHTML = "";
  const c = readCase();
  if (c === null) { box.textContent = "The JSON view holds no valid JSON: fix it there first."; return; }
  const schema = requestSchema(currentAnalysis().path, c.units === "us");
  ui.formSystem = c.units === "us" ? "us" : "si";
  caseCache = c;
  try {
    for (const [name, s] of Object.entries(schema.properties)) box.appendChild(groupFor(name, s, c[name], [name]));
  } finally {
    caseCache = null;
  }
  ui.formFields = box.querySelectorAll(".field").length;
}
function editField(path, value) {
  const c = readCase();
  if (c === null) return;
  setAt(c, path, value);
  $("case").value = JSON.stringify(c, null, 2);
  if (path.length === 1 && path[0] === "units") { renderForm(); return; }  // the other system's fields
  const f = document.querySelector('[data-pointer="' + pointerOf(path) + '"]');
  if (f) { f.classList.remove("invalid"); const e = f.querySelector(".field-error"); if (e) e.textContent = ""; }
}
function showTab(which) {
  if (which === "form") renderForm();
  $("form").hidden = which !== "form";
  $("case").hidden = which !== "json";
  $("tab-form").setAttribute("aria-selected", String(which === "form"));
  $("tab-json").setAttribute("aria-selected", String(which === "json"));
}
// Each error of a 422 at its field: the deepest element of the form on the pointer's path.
function showFieldErrors(errors) {
  for (const el of document.querySelectorAll("#form .invalid")) el.classList.remove("invalid");
  for (const el of document.querySelectorAll("#form .field-error")) el.textContent = "";
  let shown = 0;
  for (const e of errors || []) {
    let p = e.pointer || "";
    let el = null;
    while (p && !(el = document.querySelector('#form [data-pointer="' + p + '"]'))) p = p.slice(0, p.lastIndexOf("/"));
    if (!el) continue;
    el.classList.add("invalid");
    // A cell or a column's head has no error line of its own: its table's line names the pointer.
    const own = el.querySelector(".field-error");
    const box = own || el.closest(".table").querySelector(":scope > .field-error");
    box.textContent += (box.textContent ? "\n" : "") + (own && p === e.pointer ? "" : e.pointer + ": ") + e.detail;
    if (el.closest("details")) el.closest("details").open = true;
    shown++;
  }
  ui.fieldErrors = shown;
}

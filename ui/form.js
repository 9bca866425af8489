// ---- the case as a form (FORM_SCHEMA: each analysis's request from openapi.yaml, read at build
// time: {parts, requests: {path: [SI, US]}}) ------------------------------------------------------
// Every scalar field is an input with its unit (from the field name's suffix), default and
// bounds; tables and alternatives stay in the JSON view. The fields are those of the chosen
// analysis's request (its own options too), in the case's unit system ("units": "us" shows
// the US customary names). The JSON text is the one truth: the form writes into it on every
// edit and is redrawn from it when shown.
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
function groupFor(name, s, value, path) {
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
  if (s.type !== "object") fields.appendChild(fieldFor(name, s, value, path));
  for (const [k, sub] of Object.entries(s.properties || {})) {
    const v = value && typeof value === "object" ? value[k] : undefined;
    if (sub.type === "object") {
      const d = document.createElement("details");
      d.open = path.length < 1 || v !== undefined;
      const sum = document.createElement("summary");
      sum.textContent = k.replace(/_/g, " ") + (v === undefined ? " (not set)" : "");
      d.appendChild(sum);
      d.appendChild(groupFor(k, sub, v, path.concat(k)));
      fs.appendChild(d);
    } else {
      fields.appendChild(fieldFor(k, sub, v, path.concat(k)));
    }
  }
  return fs;
}
function renderForm() {
  const box = $("form");
  box.innerHTML = "";
  const c = readCase();
  if (c === null) { box.textContent = "The JSON view holds no valid JSON: fix it there first."; return; }
  const schema = requestSchema(currentAnalysis().path, c.units === "us");
  ui.formSystem = c.units === "us" ? "us" : "si";
  for (const [name, s] of Object.entries(schema.properties)) box.appendChild(groupFor(name, s, c[name], [name]));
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
    const box = el.querySelector(".field-error");
    box.textContent += (box.textContent ? "\n" : "") + (p === e.pointer ? "" : e.pointer + ": ") + e.detail;
    if (el.closest("details")) el.closest("details").open = true;
    shown++;
  }
  ui.fieldErrors = shown;
}

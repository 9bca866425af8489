
const $ = (id) => document.getElementById(id);
// State visible to tests and to the console: window.rollresUi.
const ui = { state: "idle", analysis: null, body: null, jobUrl: null, resultUrl: null, resultText: null, result: null,
             svgText: null, plotCount: 0, error: null, cancelled: false,
             tablePages: {}, alternatives: {}, alternativeValues: {} };  // the form's tables and oneOf choices
window.rollresUi = ui;

function setState(state, message, isError) {
  ui.state = state;
  document.body.dataset.state = state;
  const s = $("status");
  if (message !== undefined) s.textContent = message;
  s.className = isError ? "error" : "";
}
function stopProgress(done) {
  // A determinate bar: an indeterminate one would keep animating after the run ended.
  $("progress").max = 1;
  $("progress").value = done ? 1 : 0;
}
function fail(message, errors) {
  ui.error = message;
  stopProgress(false);
  if (errors && errors.length) { showTab("form"); showFieldErrors(errors); }
  setState("error", message, true);
  $("run").disabled = false;
  $("cancel").disabled = true;
}
async function problemText(resp) {
  const text = await resp.text();
  try {
    const p = JSON.parse(text);
    ui.problem = p;
    let s = resp.status + " " + (p.title || "") + (p.detail ? ": " + p.detail : "");
    if (Array.isArray(p.errors)) s += "\n" + p.errors.map((e) => (e.pointer || "/") + ": " + e.detail).join("\n");
    return s + tokenHint(resp.status);
  } catch (e) {
    return resp.status + " " + text.slice(0, 400) + tokenHint(resp.status);
  }
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// Every request to the API goes through here: with the server's --auth-token-file, /v1/*
// needs `Authorization: Bearer <token>`, taken from the token field (kept for this tab only,
// in sessionStorage). A 401 points at the field.
function apiFetch(url, init) {
  const opts = Object.assign({}, init || {});
  opts.headers = Object.assign({}, opts.headers || {});
  const token = $("token").value.trim();
  if (token) opts.headers.Authorization = "Bearer " + token;
  return fetch(url, opts).then((r) => {
    ui.unauthorized = r.status === 401;
    $("token-row").classList.toggle("needed", r.status === 401);
    return r;
  });
}
function tokenHint(status) {
  return status === 401 ? "\nThis server needs an API token: enter it in the token field at the top and try again." : "";
}

// ---- examples and analyses ---------------------------------------------------------------
async function loadExamples() {
  const r = await apiFetch("/v1/examples", { headers: { Accept: "application/json" } });
  if (!r.ok) throw new Error("GET /v1/examples: " + (await problemText(r)));
  const j = await r.json();
  const list = Array.isArray(j) ? j : (j.examples || j.items || []);
  const names = list.map((e) => (typeof e === "string" ? e : e && e.name)).filter(Boolean);
  ui.exampleAnalyses = {};
  for (const e of list) if (e && e.name && Array.isArray(e.analyses)) ui.exampleAnalyses[e.name] = e.analyses;
  const sel = $("example");
  sel.innerHTML = "";
  for (const n of names) {
    const o = document.createElement("option");
    o.value = n; o.textContent = n;
    sel.appendChild(o);
  }
  if (!names.length) sel.innerHTML = '<option value="">(no examples)</option>';
  return names;
}
async function loadExample(name) {
  const r = await apiFetch("/v1/examples/" + encodeURIComponent(name), { headers: { Accept: "application/json" } });
  if (!r.ok) throw new Error("GET /v1/examples/" + name + ": " + (await problemText(r)));
  const text = await r.text();
  try { $("case").value = JSON.stringify(JSON.parse(text), null, 2); } catch (e) { $("case").value = text; }
  ui.exampleName = name;
  if (!$("form").hidden) renderForm();
  const fits = (ui.exampleAnalyses || {})[name];
  setState("idle", "loaded example " + name + (fits ? " (valid for: " + fits.join(", ") + ")" : ""));
}
function fillAnalyses() {
  const sel = $("analysis");
  for (const a of ANALYSES) {
    const o = document.createElement("option");
    o.value = a.name; o.textContent = a.name + "  (" + a.path + ")";
    sel.appendChild(o);
  }
  sel.addEventListener("change", describeAnalysis);
  describeAnalysis();
}
function currentAnalysis() { return ANALYSES.find((a) => a.name === $("analysis").value) || ANALYSES[0]; }
function describeAnalysis() {
  const a = currentAnalysis();
  $("analysis-summary").textContent = a.summary + (a.always_job ? " (always runs as a job)" : "");
  $("async").disabled = a.always_job;
  if (a.always_job) $("async").checked = true;
  if (!$("form").hidden) renderForm();  // this analysis's own options
}

// ---- running ---------------------------------------------------------------------------------
function clearResult() {
  Object.assign(ui, { jobUrl: null, resultUrl: null, resultText: null, result: null, svgText: null, plotCount: 0, error: null,
                      cancelled: false, problem: null });
  showFieldErrors([]);
  $("summary").textContent = ""; $("warnings").innerHTML = ""; $("plots").innerHTML = "";
  $("raw").textContent = ""; $("dl-status").textContent = "";
  for (const b of DOWNLOADS) $(b).disabled = true;
  $("progress").removeAttribute("value");
}
async function run() {
  const a = currentAnalysis();
  const body = $("case").value;
  try { JSON.parse(body); } catch (e) { fail("The case is not valid JSON: " + e.message); return; }
  clearResult();
  ui.analysis = a; ui.body = body;
  $("run").disabled = true;
  setState("running", "submitting to " + a.path + " ...");
  const asJob = a.always_job || $("async").checked;
  const headers = { "Content-Type": "application/json", Accept: "application/json" };
  if (asJob) headers.Prefer = "respond-async";
  let r;
  try { r = await apiFetch(a.path, { method: "POST", headers, body }); } catch (e) { fail("POST " + a.path + ": " + e.message); return; }
  if (r.status === 202) {
    let loc = r.headers.get("Location");
    const text = await r.text();
    if (!loc) { try { loc = "/v1/jobs/" + JSON.parse(text).id; } catch (e) { /* no id */ } }
    if (!loc) { fail("202 without a Location"); return; }
    ui.jobUrl = loc;
    $("cancel").disabled = false;
    await poll(loc);
  } else if (r.ok) {
    $("progress").max = 1; $("progress").value = 1;
    await showResult(await r.text());
  } else {
    const text = await problemText(r);
    fail(text, ui.problem && ui.problem.errors);
  }
}
async function poll(loc) {
  let delay = 200;
  for (;;) {
    let r;
    try { r = await apiFetch(loc, { headers: { Accept: "application/json" } }); } catch (e) { fail("GET " + loc + ": " + e.message); return; }
    if (!r.ok) { fail(await problemText(r)); return; }
    const job = await r.json();
    const state = job.state || state;
    const resultUrl = (job.links && job.links.result) || loc + "/result";
    ui.resultUrl = resultUrl;
    const pr = job.progress || {};
    if (pr.total) { $("progress").max = pr.total; $("progress").value = pr.done || 0; }
    ui.progress = pr;
    const w = pr.work;  // work units besides shards (runs, samples): total null when not known in advance
    const frac = (pr.total ? " " + (pr.done || 0) + "/" + pr.total : "") +
      (w && w.unit ? ", " + (w.done || 0) + (w.total ? "/" + w.total : "") + " " + w.unit : "");
    setState("running", "job " + (state || "?") + frac);
    if (state === "succeeded" || state === "cancelled") {
      $("cancel").disabled = true;
      const rr = await apiFetch(resultUrl, { headers: { Accept: "application/json" } });
      if (!rr.ok) {
        if (state !== "cancelled") { fail(await problemText(rr)); return; }
        ui.cancelled = true;
        stopProgress(false);
        $("run").disabled = false;
        setState("cancelled", "job cancelled before any part of it finished (" + (pr.done || 0) + "/" + (pr.total || "?") + ")");
        return;
      }
      ui.cancelled = state === "cancelled";
      await showResult(await rr.text());
      return;
    }
    if (state === "failed") {
      const e = job.error || {};
      fail("job failed: " + (e.title || "") + (e.detail ? ": " + e.detail : ""));
      return;
    }
    await sleep(delay);
    delay = Math.min(1000, delay * 1.5);
  }
}
async function cancelJob() {
  if (!ui.jobUrl) return;
  $("cancel").disabled = true;
  const r = await apiFetch(ui.jobUrl, { method: "DELETE" });
  if (!r.ok && r.status !== 202 && r.status !== 204) $("dl-status").textContent = "cancel: " + (await problemText(r));
}

// Another representation of the result: the job's result with an Accept header, or the same
// request again for a synchronous run. Returns {text} or {error}.
async function fetchRendering(accept, asBlob) {
  let r;
  if (ui.jobUrl) {
    r = await apiFetch(ui.resultUrl || ui.jobUrl + "/result", { headers: { Accept: accept } });
  } else {
    r = await apiFetch(ui.analysis.path, { method: "POST", headers: { "Content-Type": "application/json", Accept: accept }, body: ui.body });
  }
  const type = r.headers.get("Content-Type") || "";
  if (r.ok && type.indexOf(accept.split(";")[0]) === 0) return asBlob ? { blob: await r.blob() } : { text: await r.text() };
  if (r.ok) return { error: "the server answered " + type + " instead of " + accept };
  return { error: await problemText(r) };
}
ui.fetchRendering = fetchRendering;

// ---- showing ----------------------------------------------------------------------------------
function scalarRows(obj, prefix, rows) {
  for (const [k, v] of Object.entries(obj)) {
    if (k === "provenance" || k === "plots" || k === "warnings") continue;
    if (v === null || typeof v !== "object") rows.push([prefix + k, v]);
    else if (!Array.isArray(v) && prefix === "" && Object.keys(v).length <= 24) scalarRows(v, k + ".", rows);
    else if (Array.isArray(v) && v.length && v.length <= 6 && v.every((x) => typeof x === "number")) rows.push([prefix + k, v]);
  }
  return rows;
}
function showSummary(res) {
  const box = $("summary");
  box.innerHTML = "";
  box.className = "";
  const head = document.createElement("div");
  const status = res.status || res.verdict || (res.passed === true ? "passed" : res.passed === false ? "failed" : "");
  head.innerHTML = "<b></b> <span></span>";
  head.firstChild.textContent = (ui.analysis ? ui.analysis.name : "") + (status ? ": " + status : "") + (ui.cancelled ? " (partial: cancelled)" : "");
  if (res.passed === true) head.firstChild.className = "pass";
  if (res.passed === false) head.firstChild.className = "fail";
  head.lastChild.textContent = res.message || "";
  box.appendChild(head);
  if (Array.isArray(res.criteria)) {
    const t = document.createElement("table"); t.className = "figures";
    for (const c of res.criteria) {
      const tr = t.insertRow();
      tr.insertCell().textContent = c.name || c.kind || "criterion";
      const s = tr.insertCell(); s.textContent = c.status; s.className = c.status === "pass" ? "pass" : "fail";
      tr.insertCell().textContent = c.message || "";
    }
    box.appendChild(t);
  }
  const rows = scalarRows(res, "", []).slice(0, 40);
  if (rows.length) {
    const t = document.createElement("table"); t.className = "figures";
    for (const [k, v] of rows) {
      const tr = t.insertRow();
      tr.insertCell().textContent = k;
      const key = k.split(".").pop();
      const cell = tr.insertCell();
      cell.className = "value";
      cell.textContent = Array.isArray(v) ? v.map((x) => formatValue(key, x)).join(", ") : formatValue(key, v);
    }
    box.appendChild(t);
  }
  const warnings = (res.provenance && res.provenance.warnings) || res.warnings || [];
  for (const w of warnings) { const li = document.createElement("li"); li.textContent = typeof w === "string" ? w : JSON.stringify(w); $("warnings").appendChild(li); }
}
function addSvg(text) {
  const doc = new DOMParser().parseFromString(text, "image/svg+xml");
  if (doc.getElementsByTagName("parsererror").length || doc.documentElement.localName !== "svg") throw new Error("the plot is not valid SVG");
  const div = document.createElement("div"); div.className = "plot";
  div.appendChild(document.importNode(doc.documentElement, true));
  $("plots").appendChild(div);
  ui.plotCount = $("plots").querySelectorAll("g.plot").length || $("plots").querySelectorAll("svg").length;
}
async function showResult(text) {
  ui.resultText = text;
  try { ui.result = JSON.parse(text); } catch (e) { fail("the result is not JSON: " + e.message); return; }
  $("raw").textContent = JSON.stringify(ui.result, null, 2);
  showSummary(ui.result);
  $("dl-json").disabled = false; $("dl-csv").disabled = false;
  keepRun(ui.result);
  setState("running", "fetching plots ...");
  const embedded = ui.result.plots;
  try {
    if (typeof embedded === "string") addSvg(embedded);
    else if (embedded && typeof embedded === "object") for (const v of Object.values(embedded)) addSvg(v);
    else {
      const svg = await fetchRendering("image/svg+xml");
      if (svg.text) {
        ui.svgText = svg.text; addSvg(svg.text);
        for (const b of ["dl-svg", "dl-png", "dl-pdf"]) $(b).disabled = false;
      }
      else {
        const p = document.createElement("p"); p.className = "muted";
        p.textContent = "No plots: " + svg.error;
        $("plots").appendChild(p);
      }
    }
  } catch (e) { fail(e.message); return; }
  $("run").disabled = false;
  stopProgress(!ui.cancelled);
  const what = (ui.plotCount ? ", " + ui.plotCount + " plot(s)" : "") + (ui.charts.length ? ", " + ui.charts.length + " chart(s)" : "");
  if (ui.cancelled) setState("cancelled", "job cancelled: the finished part" + what);
  else setState("done", "done" + what);
}

// ---- downloads --------------------------------------------------------------------------------
const DOWNLOADS = ["dl-json", "dl-csv", "dl-svg", "dl-png", "dl-pdf"];
function download(text, type, ext) {
  const sha = (ui.result && ui.result.provenance && ui.result.provenance.request_sha256) || "result";
  const a = document.createElement("a");
  a.href = URL.createObjectURL(text instanceof Blob ? text : new Blob([text], { type }));
  a.download = (ui.analysis ? ui.analysis.name.replace(/\//g, "-") : "rollres") + "-" + sha.slice(0, 12) + "." + ext;
  document.body.appendChild(a); a.click(); a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 5000);
}
async function downloadCsv() {
  $("dl-status").textContent = "fetching CSV ...";
  const c = await fetchRendering("text/csv");
  if (c.text !== undefined) { download(c.text, "text/csv", "csv"); $("dl-status").textContent = ""; }
  else $("dl-status").textContent = "No CSV: " + c.error;
}
async function downloadBinary(accept, ext) {
  $("dl-status").textContent = "rendering " + ext.toUpperCase() + " ...";
  const c = await fetchRendering(accept, true);
  if (c.blob) { download(c.blob, accept, ext); $("dl-status").textContent = ""; }
  else $("dl-status").textContent = "No " + ext.toUpperCase() + ": " + c.error;
}
ui.downloadBinary = downloadBinary;

// ---- start-up ----------------------------------------------------------------------------------
async function start() {
  fillAnalyses();
  $("run").addEventListener("click", run);
  $("cancel").addEventListener("click", cancelJob);
  $("load").addEventListener("click", () => loadExample($("example").value).catch((e) => fail(e.message)));
  $("file").addEventListener("change", async (ev) => { const f = ev.target.files[0]; if (f) $("case").value = await f.text(); });
  $("dl-json").addEventListener("click", () => download(JSON.stringify(ui.result, null, 2), "application/json", "json"));
  $("dl-csv").addEventListener("click", downloadCsv);
  $("dl-svg").addEventListener("click", () => download(ui.svgText, "image/svg+xml", "svg"));
  $("dl-png").addEventListener("click", () => downloadBinary("image/png", "png"));
  $("dl-pdf").addEventListener("click", () => downloadBinary("application/pdf", "pdf"));
  $("tab-form").addEventListener("click", () => showTab("form"));
  $("tab-json").addEventListener("click", () => showTab("json"));
  $("overlay").addEventListener("change", drawCharts);
  $("clear-runs").addEventListener("click", () => { ui.runs = []; drawCharts(); });
  window.addEventListener("resize", () => { if (ui.runs && ui.runs.length) drawCharts(); });
  ui.charts = [];
  $("token").value = sessionStorage.getItem("rollres-token") || "";
  $("token").addEventListener("change", () => {
    sessionStorage.setItem("rollres-token", $("token").value.trim());
    if (ui.state === "error" && ui.unauthorized && !ui.examplesListed) location.reload();  // start again, with it
  });
  fetch("/livez").then((r) => r.json()).then((j) => { if (j && j.version) $("version").textContent = "v" + j.version; }).catch(() => {});
  let names = [];
  try { names = await loadExamples(); } catch (e) { fail(e.message); return; }
  ui.examplesListed = true;
  const params = new URLSearchParams(location.hash.slice(1));
  const wanted = params.get("example");
  if (wanted && wanted !== "none" && names.indexOf(wanted) < 0) { fail("no example named " + wanted); return; }
  if (wanted === "none") {
    showTab("form");
  } else if (wanted || names.length) {
    $("example").value = wanted || names[0];
    try { await loadExample($("example").value); } catch (e) { fail(e.message); return; }
  }
  if (params.get("analysis")) {
    if (!ANALYSES.some((a) => a.name === params.get("analysis"))) { fail("no analysis named " + params.get("analysis")); return; }
    $("analysis").value = params.get("analysis");
    describeAnalysis();
  }
  if (params.get("async") === "0" && !currentAnalysis().always_job) $("async").checked = false;
  if (params.get("view") === "json") showTab("json"); else showTab("form");
  setState("ready", "ready");
  if (params.get("run") === "1") await run();
}
start();

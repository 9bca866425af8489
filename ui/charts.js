// ---- interactive charts (uPlot): hover values, drag to zoom, double-click to reset, and the
// same quantity of earlier runs of the analysis overlaid -----------------------------------------
// Each spec: a title, the x label and column, and the y columns with their labels.
const col = (r, path) => { const v = getAt(r, path.split(".")); return Array.isArray(v) ? v : null; };
const rows = (r, list, key) => (Array.isArray(getAt(r, list.split("."))) ? getAt(r, list.split(".")).map((p) => p[key]) : null);
const CHARTS = {
  motion: (r) => [
    { title: "α_T against time", x: ["time (s)", col(r, "series.time_s")], ys: [["α_T (deg)", col(r, "series.alpha_t_deg")]] },
    { title: "roll rate p and p_res", x: ["time (s)", col(r, "series.time_s")],
      ys: [["p (deg/s)", col(r, "series.p_deg_s")], ["p_res (deg/s)", col(r, "series.p_res_deg_s")]] },
  ],
  resonance: (r) => [
    { title: "steady trim α_ss against time", x: ["time (s)", rows(r, "points", "time_s")],
      ys: [["α_ss (deg)", rows(r, "points", "alpha_ss_deg")], ["|p_ss|/p_res", rows(r, "points", "p_over_p_res")]] },
  ],
  "cg-tolerance": (r) => [
    { title: "required c.g. offset Δcg_req per Γ", x: ["time (s)", col(r, "history.time_s")],
      ys: (getAt(r, ["history", "family"]) || []).map((f) => ["Γ = " + f.gamma_deg + "° (m)", f.dcg_req_m]) },
  ],
  trajectory: (r) => [
    { title: "altitude against time", x: ["time (s)", col(r, "series.time_s")], ys: [["altitude (m)", col(r, "series.altitude_m")]] },
    { title: "Mach and q̄ against time", x: ["time (s)", col(r, "series.time_s")],
      ys: [["Mach", col(r, "series.mach")], ["q̄ (Pa)", col(r, "series.qbar_pa")]] },
  ],
  "fins/stiffness": (r) => [
    { title: "margins against time", x: ["time (s)", col(r, "series.time_s")],
      ys: [["divergence margin", col(r, "series.divergence_margin")], ["flutter margin", col(r, "series.flutter_margin")]] },
  ],
  "aero/estimate": (r) => [
    { title: "C_Nα and x_cp against Mach", x: ["Mach", col(r, "aero.mach")],
      ys: [["C_Nα (1/rad)", col(r, "aero.c_n_alpha_per_rad")], ["x_cp (m)", col(r, "aero.x_cp_m")]] },
  ],
  flex: (r) => [
    { title: "pitch mode shapes", x: ["station (m)", col(r, "modes.station_m")],
      ys: (getAt(r, ["modes", "pitch"]) || []).slice(0, 3).map((m, i) => ["mode " + (i + 1) + " (" + formatNumber(m.frequency_hz) + " Hz)", m.deflection]) },
  ],
  "lock-in-threshold": (r) => [
    { title: "dynamic lock-in threshold against the offset orientation", x: ["orientation from the trim direction (deg)", rows(r, "orientations", "orientation_deg")],
      ys: [["threshold (m)", rows(r, "orientations", "threshold_m")], ["largest passing offset (m)", rows(r, "orientations", "below_m")],
           ["steady tolerance (m)", (rows(r, "orientations", "orientation_deg") || []).map(() => getAt(r, ["steady", "tolerance_m"]))]] },
  ],
  contours: (r) => Object.entries(r.contours || {}).slice(0, 1).length ? [
    { title: "allowable Δcg against magnitude", x: ["magnitude", Object.values(r.contours)[0].map((p) => p.magnitude)],
      // verify.mode threshold: each variant's dynamic contour beside its steady one.
      ys: Object.entries(r.contours).flatMap(([v, pts]) => [[v + " (m)", pts.map((p) => p.dcg_allow_m)]].concat(
        pts.some((p) => p.threshold) ? [[v + " dynamic threshold (m)", pts.map((p) => (p.threshold ? p.threshold.threshold_m : null))]] : [])) },
  ] : [],
  // 1-D: the criterion's margin (or +1 holds, -1 fails) at every evaluation, by value.
  envelope: (r) => r.dimensions === 1 && Array.isArray(r.curve) ? [
    { title: "criterion margin along the design variable", x: [(r.design && r.design[0] && r.design[0].variable) || "value", r.curve.map((p) => p.value)],
      ys: [[typeof (r.curve.find((p) => typeof p.margin === "number") || {}).margin === "number" ? "margin" : "+1 holds, −1 fails",
            r.curve.map((p) => typeof p.margin === "number" ? p.margin : p.outcome === "pass" ? 1 : p.outcome === "fail" ? -1 : null)]] },
  ] : [],
  "monte-carlo": (r) => [
    { title: "lock-in probability against the sample count", x: ["samples", rows(r, "convergence", "samples")],
      ys: [["estimate", rows(r, "convergence", "estimate")], ["interval, lower", rows(r, "convergence", "lower")],
           ["interval, upper", rows(r, "convergence", "upper")]] },
  ],
};
const PALETTE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#222222", "#8C564B"];

function chartSpecs(analysis, result) {
  const f = CHARTS[analysis];
  return f ? f(result).filter((s) => s.x[1] && s.ys.some((y) => Array.isArray(y[1]))) : [];
}
// One chart of spec index `k` over the runs (the newest last): the x columns joined by uPlot.
function drawChart(box, runs, k) {
  const tables = [], series = [{ label: runs[runs.length - 1].specs[k].x[0] }];
  runs.forEach((run, i) => {
    const spec = run.specs[k];
    if (!spec) return;
    for (const [label, ys] of spec.ys) {
      if (!Array.isArray(ys)) continue;
      tables.push([spec.x[1], ys.map((v) => (typeof v === "number" ? v : null))]);
      series.push({ label: (runs.length > 1 ? run.label + ": " : "") + label, stroke: PALETTE[(series.length - 1) % PALETTE.length],
                    width: i === runs.length - 1 ? 2 : 1.2, dash: i === runs.length - 1 ? undefined : [5, 3], spanGaps: false,
                    value: (u, v) => (v === null || v === undefined ? "–" : formatNumber(v)) });
    }
  });
  if (!tables.length) return null;
  const data = uPlot.join(tables);
  const div = document.createElement("div");
  div.className = "chart";
  const h = document.createElement("h3");
  h.textContent = runs[runs.length - 1].specs[k].title;
  div.appendChild(h);
  box.appendChild(div);
  const width = Math.max(280, Math.min(1060, box.clientWidth || 800));
  const opts = { width, height: 260, series, scales: { x: { time: false } },
                 axes: [{ label: series[0].label }, { values: (u, vals) => vals.map(formatNumber) }],
                 cursor: { drag: { x: true, y: true, uni: 30 } } };
  const chart = new uPlot(opts, data, div);
  div.dataset.series = String(series.length - 1);
  return chart;
}
function drawCharts() {
  const box = $("charts");
  for (const c of ui.charts || []) c.destroy();
  box.innerHTML = "";
  ui.charts = [];
  const runs = (ui.runs || []).filter((r) => r.analysis === (ui.analysis && ui.analysis.name));
  const shown = $("overlay").checked ? runs.slice(-6) : runs.slice(-1);
  if (!shown.length) return;
  const n = shown[shown.length - 1].specs.length;
  for (let k = 0; k < n; ++k) { const c = drawChart(box, shown, k); if (c) ui.charts.push(c); }
  $("runs").textContent = runs.length > 1 ? runs.length + " runs of " + ui.analysis.name + " kept for overlays" : "";
}
function keepRun(result) {
  ui.runs = ui.runs || [];
  const sha = (result.provenance && result.provenance.request_sha256) || "";
  const name = (result.provenance && result.provenance.case_name) || "run";
  ui.runs.push({ analysis: ui.analysis.name, label: "#" + (ui.runs.length + 1) + " " + name + " " + sha.slice(0, 6),
                 specs: chartSpecs(ui.analysis.name, result) });
  drawCharts();
}

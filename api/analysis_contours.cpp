// POST /v1/contours: tolerance contours (docs/physics.md §5) — the allowable c.g.
// offset against an asymmetry magnitude (C_m0 at fixed eps, or eps at fixed C_m0), per model
// variant, with the intercepts at dcg = 0 and their change between variants, and optional
// dynamic verification runs just inside and outside the contour, or (verify.mode threshold)
// the dynamic lock-in threshold at each point (core/lock_in_threshold.hpp): the dynamic contour
// beside the steady one. Always a job: one shard per magnitude, so a resumed job redoes only
// unfinished magnitudes.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"
#include "api/json_case.hpp"
#include "api/plots.hpp"
#include "api/json_cg_tolerance.hpp"
#include "api/json_flex_options.hpp"
#include "api/json_lock_in_threshold.hpp"
#include "api/json_structure.hpp"
#include "core/cg_tolerance.hpp"
#include "core/contour.hpp"
#include "core/flex/iteration.hpp"
#include "core/lock_in_threshold.hpp"
#include "core/motion.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

using units::deg_to_rad;
using units::rad_to_deg;

constexpr long kMaxMagnitudes = 500;

enum class Variant { rigid_linear, rigid_nonlinear, elastic };
const char* name(Variant v) {
  switch (v) {
    case Variant::rigid_linear: return "rigid_linear";
    case Variant::rigid_nonlinear: return "rigid_nonlinear";
    default: return "elastic";
  }
}

struct Verify {
  bool enabled = false;
  bool threshold = false;       // mode threshold: the dynamic threshold instead of the two runs
  double inside_factor = 0.8;   // dcg = factor * allowable: expected to pass through
  double outside_factor = 1.2;  // expected to lock in or be captured for a while
  double output_interval_s = 0.5;
  ThresholdRequest search;      // mode threshold: verify.threshold, the search's options
};

struct ContourRequest {
  core::Case c;
  core::CgToleranceOptions cg;
  core::SweepParameter parameter = core::SweepParameter::c_m0;
  std::vector<double> magnitudes;  // C_m0, or eps in rad
  std::vector<Variant> variants;
  core::AeroModel nonlinear_if_tables = core::AeroModel::linear;  // the elastic variant's aero
  std::optional<core::flex::Structure> structure;                // for the elastic variant
  core::flex::FlexOptions flex;            // the elastic variant's FLEXCOR model (options.flexcor)
  core::flex::IterationOptions passes;     // and its RPM-FLEXCOR passes
  Verify verify;

  core::AeroModel model(Variant v) const {
    if (v == Variant::rigid_linear) return core::AeroModel::linear;
    if (v == Variant::rigid_nonlinear) return core::AeroModel::nonlinear;
    return nonlinear_if_tables;
  }
};

// options.sweep: the swept parameter and its magnitudes (eps in rad inside).
void read_sweep(Reader& o, ContourRequest& out, json& echo) {
  Errors& errors = o.errors();
  Reader s = o.object("sweep", true);
  const std::string p = s.string("parameter", "c_m0", {"c_m0", "thrust_misalignment_deg"});
  out.parameter = p == "c_m0" ? core::SweepParameter::c_m0 : core::SweepParameter::thrust_misalignment;
  const Range bounds = out.parameter == core::SweepParameter::c_m0 ? Range::closed(0.0, 1.0) : Range::closed(0.0, 10.0);
  json s_echo = {{"parameter", p}};
  if (s.has("values")) {
    out.magnitudes = s.numbers("values", 2, bounds, kMaxMagnitudes);
    for (std::size_t i = 1; i < out.magnitudes.size(); ++i)
      if (!(out.magnitudes[i] > out.magnitudes[i - 1])) {
        errors.add(s.child("values") + "/" + std::to_string(i), "must be strictly increasing");
        break;
      }
  } else {
    s.raw("values");
    const double from = s.number("from", bounds);
    const double to = s.number("to", bounds);
    const long count = s.integer("count", 21, 2, kMaxMagnitudes);
    if (s.has("to") && !(to > from)) errors.add(s.child("to"), "must be greater than from");
    if (errors.empty()) out.magnitudes = core::magnitude_grid(from, to, static_cast<int>(count));
  }
  s_echo["values"] = out.magnitudes;
  echo["sweep"] = std::move(s_echo);
  if (out.parameter == core::SweepParameter::thrust_misalignment)
    for (double& m : out.magnitudes) m = deg_to_rad(m);
}

// options.variants (default rigid_linear, and rigid_nonlinear with aero_model nonlinear); the
// elastic variant reads the request's structure and fin structure.
void read_variants(const json& request, Reader& o, const CommonOptions& common, ContourRequest& out, json& echo) {
  Errors& errors = o.errors();
  const bool tables = out.c.vehicle.nonlinear.any_present();
  out.nonlinear_if_tables = tables ? core::AeroModel::nonlinear : core::AeroModel::linear;
  if (const json* v = o.array("variants", false, 3)) {
    for (std::size_t i = 0; i < v->size(); ++i) {
      const std::string p = o.child("variants") + "/" + std::to_string(i);
      const json& x = (*v)[i];
      if (x == "rigid_linear") out.variants.push_back(Variant::rigid_linear);
      else if (x == "rigid_nonlinear") {
        if (!tables) errors.add(p, "rigid_nonlinear needs nonlinear or induced tables in the vehicle");
        out.variants.push_back(Variant::rigid_nonlinear);
      } else if (x == "elastic") {
        // FLEXCOR corrections (RPM-FLEXCOR iteration) applied at every magnitude.
        out.structure = read_structure(request, errors, true);
        if (auto f = read_fin_structure(request, errors, false, out.c.vehicle.reference_diameter_m))
          out.flex.fins = fin_coupling(*f);
        out.variants.push_back(Variant::elastic);
      } else {
        errors.add(p, "must be one of rigid_linear, rigid_nonlinear, elastic");
      }
    }
    if (v->empty()) errors.add(o.child("variants"), "is empty; name at least one variant");
  } else {
    out.variants.push_back(Variant::rigid_linear);
    if (common.aero_model == core::AeroModel::nonlinear) out.variants.push_back(Variant::rigid_nonlinear);
  }
  json v_echo = json::array();
  for (Variant v : out.variants) v_echo.push_back(name(v));
  echo["variants"] = v_echo;
}

// options.flexcor: the elastic variant's FLEXCOR model and passes (an error without it).
void read_flexcor(Reader& o, bool case_ok, ContourRequest& out, json& echo) {
  Errors& errors = o.errors();
  if (std::find(out.variants.begin(), out.variants.end(), Variant::elastic) != out.variants.end()) {
    Reader fx = o.object("flexcor");
    json fx_echo = json::object();
    read_flex_model_options(fx, out.flex, fx_echo);
    read_flex_pass_options(fx, out.passes, fx_echo);
    if (case_ok && out.structure && !out.structure->segments.empty())
      check_flex_mesh(*out.structure, out.flex, out.c.vehicle.reference_diameter_m, out.c.vehicle.propulsion.nozzle_x_m,
                      errors, fx.child("min_elements"));
    echo["flexcor"] = std::move(fx_echo);
  } else if (o.raw("flexcor")) {
    errors.add(o.child("flexcor"), "applies to the elastic variant only; add \"elastic\" to options.variants");
  }
}

// options.verify: the dynamic verification runs (mode runs), or the dynamic threshold at each
// point (mode threshold, its search options under verify.threshold as /v1/lock-in-threshold's).
void read_verify(Reader& o, bool case_ok, const CommonOptions& common, ContourRequest& out, json& echo) {
  Reader v = o.object("verify");
  out.verify.enabled = v.boolean("enabled", false);
  out.verify.threshold = v.string("mode", "runs", {"runs", "threshold"}) == "threshold";
  out.verify.inside_factor = v.number("inside_factor", 0.8, {0.0, 1.0, true});
  out.verify.outside_factor = v.number("outside_factor", 1.2, Range::closed(1.0, 100.0));
  out.verify.output_interval_s = v.number("output_interval_s", 0.5, {0.0, 100.0, true});
  echo["verify"] = {{"enabled", out.verify.enabled},
                    {"mode", out.verify.threshold ? "threshold" : "runs"},
                    {"inside_factor", out.verify.inside_factor},
                    {"outside_factor", out.verify.outside_factor},
                    {"output_interval_s", out.verify.output_interval_s}};
  if (out.verify.threshold) {
    Reader t = v.object("threshold");
    json t_echo = json::object();
    read_threshold_search(t, out.c, case_ok, common, out.verify.search, t_echo);
    echo["verify"]["threshold"] = std::move(t_echo);
  } else if (v.raw("threshold")) {
    v.errors().add(v.child("threshold"), "applies to mode threshold only");
  }
}

ContourRequest read_request(const json& request, json* echo_out) {
  ContourRequest out;
  json echo = json::object();
  read_case_request(request, echo, out.c, [&](Reader& o, bool case_ok, const CommonOptions& common) {
    {
      Reader cg = o.object("cg_tolerance");
      json cg_echo = json::object();
      out.cg = read_cg_tolerance_options(cg, out.c, case_ok, common, cg_echo);
      echo["cg_tolerance"] = std::move(cg_echo);
    }
    read_sweep(o, out, echo);
    read_variants(request, o, common, out, echo);
    read_flexcor(o, case_ok, out, echo);
    read_verify(o, case_ok, common, out, echo);
  });
  if (echo_out) *echo_out = std::move(echo);
  return out;
}

json finite(double v) { return std::isfinite(v) ? json(v) : json(); }

// The case at one magnitude: the swept asymmetry set, the c.g. offset removed (it is what
// the tolerance solves for).
core::Case at_magnitude(const ContourRequest& r, double magnitude) {
  core::Case c = r.c;
  if (r.parameter == core::SweepParameter::c_m0) c.asymmetries.c_m0 = magnitude;
  else c.asymmetries.thrust_misalignment_rad = magnitude;
  c.asymmetries.cg_offset_m = 0.0;
  return c;
}

// The family member that set the tolerance: every asymmetry rotated by its gamma.
core::Case member_case(const ContourRequest& r, const core::Case& base, const core::CgToleranceResult& t) {
  core::Case c = base;
  const double gamma = r.cg.gamma_family_rad.empty() ? 0.0 : r.cg.gamma_family_rad[t.tolerance_gamma_index];
  auto& a = c.asymmetries;
  a.c_m0_angle_rad += gamma;
  a.thrust_misalignment_angle_rad += gamma;
  a.nozzle_offset_angle_rad += gamma;
  return c;
}

// A motion run along the trajectory with the offset `dcg` at the orientation that set the
// tolerance, on the member that set it.
json verification_run(const ContourRequest& r, const core::Case& base, core::AeroModel m, const core::CgToleranceResult& t,
                      double factor, const RunContext& ctx) {
  core::Case c = member_case(r, base, t);
  auto& a = c.asymmetries;
  a.cg_offset_m = factor * t.tolerance_m;
  a.cg_offset_angle_rad = t.tolerance_cg_angle_rad;
  core::MotionOptions mo;
  mo.output_interval_s = r.verify.output_interval_s;
  mo.seed_p_res = r.cg.seed_p_res;
  mo.cancel = ctx.cancel;
  const core::MotionResult res = core::simulate_motion(c, m, mo);
  ctx.add_integrator_steps(res.steps);
  ctx.add_motion_runs(1);
  return {{"factor", factor},
          {"dcg_m", a.cg_offset_m},
          {"status", core::to_string(res.status)},
          {"verdict", core::to_string(res.lock_in.verdict)},
          {"peak_alpha_t_deg", rad_to_deg(res.peak_alpha_t)},
          {"time_near_resonance_s", res.lock_in.time_near_resonance_s}};
}

// The dynamic threshold at the point (mode threshold): the search of /v1/lock-in-threshold on
// the member that set the tolerance, at the orientation that set it, from the tolerance.
json threshold_point(const ContourRequest& r, const core::Case& base, core::AeroModel m, const core::CgToleranceResult& t,
                     const RunContext& ctx) {
  core::ThresholdOptions o = r.verify.search.search;
  o.motion.seed_p_res = r.cg.seed_p_res;
  o.motion.cancel = ctx.cancel;
  o.after_run = [&ctx] { ctx.add_motion_runs(1); };
  o.start_offset_m = r.verify.search.start_offset_m.value_or(t.tolerance_m);
  const core::ThresholdResult th = core::lock_in_threshold(member_case(r, base, t), m, t.tolerance_cg_angle_rad, o);
  ctx.add_integrator_steps(th.steps);
  const bool has = th.status == core::ThresholdStatus::found || th.status == core::ThresholdStatus::locked_at_minimum;
  return {{"status", core::to_string(th.status)},
          {"message", th.message},
          {"threshold_m", has ? finite(th.threshold_m) : json()},
          {"below_m", finite(th.below_m)},
          {"ratio_to_steady", has ? finite(th.threshold_m / t.tolerance_m) : json()},
          {"runs", th.runs.size()},
          {"max_runs", core::max_runs(o)}};
}

class ContoursAnalysis final : public Analysis {
 public:
  AnalysisInfo info() const override {
    return {"contours", "/v1/contours", "tolerance contours: allowable c.g. offset against asymmetry magnitude", true};
  }

  json normalize(const json& request) const override {
    json echo;
    read_request(request, &echo);
    return canonical_request(request, std::move(echo));
  }

  std::size_t shard_count(const json& normalized) const override {
    return normalized.at("options").at("sweep").at("values").size();
  }

  // One magnitude: the tolerance of every variant (and the verification runs).
  json run_shard(const json& normalized, std::size_t index, const RunContext& ctx) const override {
    ContourRequest r = read_request(normalized, nullptr);
    r.cg.cancel = ctx.cancel;  // a cancelled job stops within a history point
    const double magnitude = r.magnitudes.at(index);
    const core::Case c = at_magnitude(r, magnitude);
    json per_variant = json::object();
    json warnings = json::array();
    if (r.cg.dcg_form == core::DcgForm::seed_linear)
      warnings.push_back(std::string("dcg_form seed_linear: ") + core::describe(r.cg.dcg_form));
    for (Variant v : r.variants) {
      const core::AeroModel m = r.model(v);
      core::Case vc = c;
      json elastic = nullptr;
      if (v == Variant::elastic) {
        core::flex::IterationOptions io = r.passes;
        io.seed_p_res = r.cg.seed_p_res;
        io.dcg_form = r.cg.dcg_form;
        io.gamma_family_rad = r.cg.gamma_family_rad;  // the rigid variant's family
        io.tolerance = core::flex::ToleranceKind::delcg;
        io.cancel = ctx.cancel;
        core::flex::FlexOptions fo = r.flex;
        fo.cancel = ctx.cancel;
        const core::flex::ElasticCase e = core::flex::elastic_case(c, m, *r.structure, fo, io);
        vc = e.corrected;
        vc.asymmetries.cg_offset_m = 0.0;
        elastic = {{"iteration_status", e.iteration.status},
                   {"passes", e.iteration.passes.size()},
                   {"message", e.iteration.message}};
        for (const auto& w : e.iteration.warnings) warnings.push_back(w);
      }
      const core::CgToleranceResult t = core::cg_tolerance(vc, m, r.cg);
      json p = {{"status", core::to_string(t.status)}, {"message", t.message}};
      if (!elastic.is_null()) p["flexcor"] = std::move(elastic);
      if (t.status == core::CgStatus::ok) {
        const double gamma = r.cg.gamma_family_rad.empty() ? 0.0 : r.cg.gamma_family_rad[t.tolerance_gamma_index];
        p["dcg_allow_m"] = finite(t.tolerance_m);
        p["time_s"] = t.tolerance_time_s;
        p["gamma_deg"] = rad_to_deg(gamma);
        p["cg_orientation_deg"] = rad_to_deg(t.tolerance_cg_angle_rad);
        p["point_status"] = core::to_string(t.tolerance_point_status);
        if (r.verify.enabled && r.verify.threshold && t.tolerance_m > 0) {
          p["threshold"] = threshold_point(r, vc, m, t, ctx);
        } else if (r.verify.enabled && t.tolerance_m > 0) {
          p["verification"] = {verification_run(r, vc, m, t, r.verify.inside_factor, ctx),
                               verification_run(r, vc, m, t, r.verify.outside_factor, ctx)};
        }
      } else {
        p["dcg_allow_m"] = nullptr;
      }
      for (const auto& w : core::describe_clamps(t.clamps)) warnings.push_back(w);
      per_variant[name(v)] = std::move(p);
    }
    const bool eps = r.parameter == core::SweepParameter::thrust_misalignment;
    return {{"index", index},
            {"magnitude", eps ? rad_to_deg(magnitude) : magnitude},
            {"variants", std::move(per_variant)},
            {"warnings", std::move(warnings)}};
  }

  json combine(const json& normalized, std::vector<json> shards, bool partial) const override {
    const json& opts = normalized.at("options");
    const std::string parameter = opts.at("sweep").at("parameter");
    json contours = json::object();
    json intercepts = json::object();
    std::vector<std::pair<std::string, std::optional<double>>> found;
    json warnings = json::array();
    std::size_t done = 0;
    for (const json& s : shards)
      if (!s.is_null()) {
        ++done;
        for (const auto& w : s.at("warnings"))
          if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
      }
    for (const json& vname : opts.at("variants")) {
      const std::string v = vname;
      core::Contour curve;
      curve.variant = v;
      json points = json::array();
      for (const json& s : shards) {
        if (s.is_null()) continue;
        const json& p = s.at("variants").at(v);
        core::ContourPoint cp;
        cp.magnitude = s.at("magnitude");
        if (p.at("dcg_allow_m").is_number()) cp.dcg_allow_m = p.at("dcg_allow_m").get<double>();
        cp.status = p.at("status");
        curve.points.push_back(cp);
        json row = p;
        row["magnitude"] = s.at("magnitude");
        points.push_back(std::move(row));
      }
      const std::optional<double> x = core::intercept(curve);
      found.emplace_back(v, x);
      intercepts[v] = x ? json(*x) : json();
      contours[v] = std::move(points);
    }
    json changes = json::array();
    for (std::size_t i = 1; i < found.size(); ++i) {
      const auto pc = core::percent_change(found[i].second, found[0].second);
      changes.push_back({{"variant", found[i].first},
                         {"reference", found[0].first},
                         {"intercept_change_percent", pc ? json(*pc) : json()}});
    }
    return {{"status", partial ? "partial" : "completed"},
            {"message", partial ? "the job was cancelled; " + std::to_string(done) + " of " +
                                      std::to_string(shards.size()) + " magnitudes are in the result"
                                : "every magnitude was computed"},
            {"parameter", parameter == "c_m0" ? "c_m0" : "thrust_misalignment_deg"},
            {"magnitudes_done", done},
            {"contours", std::move(contours)},
            {"intercepts", std::move(intercepts)},
            {"intercept_changes", std::move(changes)},
            {"warnings", std::move(warnings)}};
  }

  std::string svg(const json& result) const override { return plots::contours_svg(result); }

  // One row per magnitude, columns per variant: the steady allowable offset, its time and
  // status; with verify.mode threshold also the dynamic contour (the point's dynamic threshold,
  // its search status and its ratio to the steady offset).
  std::string csv(const json& result) const override {
    const json& contours = result.at("contours");
    const bool dynamic = result.value("/provenance/options/verify/enabled"_json_pointer, false) &&
                         result.value("/provenance/options/verify/mode"_json_pointer, std::string()) == "threshold";
    std::string out = result.at("parameter").get<std::string>();
    for (const auto& [v, pts] : contours.items()) {
      out += ",dcg_allow_m[" + v + "],time_s[" + v + "],status[" + v + "]";
      if (dynamic) out += ",dynamic_threshold_m[" + v + "],dynamic_status[" + v + "],dynamic_ratio_to_steady[" + v + "]";
    }
    out += '\n';
    if (contours.empty()) return out;
    const std::size_t n = contours.begin()->size();
    char buf[64];
    auto put = [&](const json& v) {
      out += ',';
      if (v.is_number()) {
        std::snprintf(buf, sizeof buf, "%.10g", v.get<double>());
        out += buf;
      } else if (v.is_string()) {
        out += v.get<std::string>();
      }
    };
    const json none;
    for (std::size_t i = 0; i < n; ++i) {
      std::snprintf(buf, sizeof buf, "%.10g", (*contours.begin())[i].at("magnitude").get<double>());
      out += buf;
      for (const auto& [v, pts] : contours.items()) {
        const json& p = pts[i];
        put(p.at("dcg_allow_m"));
        put(p.value("time_s", none));
        put(p.at("status"));
        if (!dynamic) continue;
        const json& t = p.contains("threshold") ? p.at("threshold") : none;
        put(t.is_object() ? t.at("threshold_m") : none);
        put(t.is_object() ? t.at("status") : none);
        put(t.is_object() ? t.at("ratio_to_steady") : none);
      }
      out += '\n';
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<Analysis> make_contours_analysis() { return std::make_unique<ContoursAnalysis>(); }

}  // namespace rollres::api

// POST /v1/resonance and `rollres run resonance`: equilibrium resonance along a trajectory
// (core/resonance.hpp). Degrees and deg/s on the wire, converted here with units.hpp.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"
#include "api/json_case.hpp"
#include "api/plots.hpp"
#include "api/trajectory_span.hpp"
#include "core/resonance.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

using units::rad_s_to_deg_s;
using units::rad_to_deg;

struct CurveRequest {
  double time_s = 0;
  double p_end_ratio = 2.0;
};

struct ResonanceRequest {
  core::Case c;
  core::AeroModel model = core::AeroModel::linear;
  core::ResonanceOptions options;
  std::vector<double> times_s;  // empty: the trajectory's points
  std::optional<CurveRequest> curve;
};

// Times inside the trajectory's span, each checked with its pointer.
std::vector<double> read_times(Reader& o, const core::Case& c, bool case_ok, json& echo) {
  std::vector<double> t = o.numbers("times_s", 0);
  if (case_ok) check_within_trajectory(o.errors(), o.child("times_s"), t, c);
  echo["times_s"] = t.empty() ? json() : json(t);
  return t;
}

ResonanceRequest read_request(const json& request, json* echo_out) {
  ResonanceRequest out;
  json echo = json::object();
  read_case_request(request, echo, out.c,
                    [&](Reader& o, [[maybe_unused]] bool case_ok, [[maybe_unused]] const CommonOptions& common) {
    [[maybe_unused]] Errors& errors = o.errors();
    out.model = common.aero_model;
    core::ResonanceOptions& r = out.options;
    r.seed_p_res = common.seed_p_res;
    out.times_s = read_times(o, out.c, case_ok, echo);
    const std::string spin = o.string("spin", "resonance", {"resonance", "steady_roll"});
    r.spin = spin == "steady_roll" ? core::SpinSchedule::steady_roll : core::SpinSchedule::resonance;
    echo["spin"] = spin;
    const std::string method = o.string("nonlinear_method", "both", {"both", "newton", "seed"});
    r.exact = method != "seed";
    r.seed_method = method != "newton";
    echo["nonlinear_method"] = method;
    r.derivative_step_s = o.number("derivative_step_s", r.derivative_step_s, {0.0, 100.0, true});
    echo["derivative_step_s"] = r.derivative_step_s;
    r.sweep_end_ratio = o.number("sweep_end_ratio", r.sweep_end_ratio, {1.0, 10.0, true});
    echo["sweep_end_ratio"] = r.sweep_end_ratio;
    {
      Reader n = o.object("newton");
      r.newton.tolerance = n.number("tolerance", r.newton.tolerance, {0.0, 1e-3, true});
      r.newton.max_iterations = static_cast<int>(n.integer("max_iterations", r.newton.max_iterations, 1, 1000));
      echo["newton"] = {{"tolerance", r.newton.tolerance}, {"max_iterations", r.newton.max_iterations}};
    }
    {
      Reader k = o.object("continuation");
      r.continuation.step_max = k.number("step_max", r.continuation.step_max, {0.0, 1.0, true});
      r.continuation.max_steps = static_cast<int>(k.integer("max_steps", r.continuation.max_steps, 10, 200000));
      const double amax = k.number("alpha_max_deg", rad_to_deg(r.continuation.alpha_max_rad), {0.0, 90.0, true});
      r.continuation.alpha_max_rad = units::deg_to_rad(amax);
      echo["continuation"] = {{"step_max", r.continuation.step_max},
                              {"max_steps", r.continuation.max_steps},
                              {"alpha_max_deg", amax}};
    }
    if (o.has("response_curve")) {
      Reader rc = o.object("response_curve");
      CurveRequest cr;
      cr.time_s = rc.number("time_s");
      cr.p_end_ratio = rc.number("p_end_ratio", cr.p_end_ratio, {0.0, 10.0, true});
      if (case_ok && rc.has("time_s")) check_within_trajectory(errors, rc.child("time_s"), cr.time_s, out.c);
      out.curve = cr;
      echo["response_curve"] = {{"time_s", cr.time_s}, {"p_end_ratio", cr.p_end_ratio}};
    } else {
      o.raw("response_curve");
      echo["response_curve"] = nullptr;
    }
  });
  if (echo_out) *echo_out = std::move(echo);
  return out;
}

json finite(double v) { return std::isfinite(v) ? json(v) : json(); }
json deg(double rad) { return finite(rad_to_deg(rad)); }
json deg_s(double rad_s) { return finite(rad_s_to_deg_s(rad_s)); }

json peak_json(bool has, double p, core::cplx xi, double omega, core::cplx xi_st) {
  if (!has) return nullptr;
  return {{"p_deg_s", deg_s(p)},
          {"p_over_omega", finite(omega > 0 ? p / omega : NAN)},
          {"alpha_t_deg", deg(std::abs(xi))},
          {"phase_deg", std::abs(xi_st) > 0 ? deg(std::arg(xi / xi_st)) : json()},
          {"amplification", std::abs(xi_st) > 0 ? finite(std::abs(xi) / std::abs(xi_st)) : json()}};
}

json folds_json(const std::vector<core::Fold>& folds) {
  json f = json::array();
  for (const auto& x : folds) f.push_back({{"p_deg_s", deg_s(x.p)}, {"alpha_t_deg", deg(x.alpha_t)}});
  return f;
}

json point_json(const core::ResonancePoint& r) {
  json j = {
      {"time_s", r.time_s},
      {"status", core::to_string(r.status)},
      {"message", r.message},
      {"omega_deg_s", deg_s(r.omega)},
      {"p_res_deg_s", deg_s(r.p_res)},
      {"p_ss_deg_s", deg_s(r.p_ss)},
      {"p_over_p_res", finite(r.p_ratio)},
  };
  if (r.status == core::PointStatus::no_aerodynamics || r.status == core::PointStatus::statically_unstable) return j;
  j["p_deg_s"] = deg_s(r.p);
  j["pdot_deg_s2"] = deg_s(r.pdot);
  j["alpha_st_deg"] = deg(r.alpha_st);
  const bool have = r.status == core::PointStatus::ok;
  j["alpha_ss_deg"] = have ? deg(std::abs(r.xi_ss)) : json();
  j["phase_deg"] = have ? deg(r.phase) : json();
  j["amplification"] = have ? finite(r.amplification) : json();
  if (!r.nonlinear) return j;
  json roots = json::array();
  for (const auto& x : r.roots) {
    roots.push_back({{"alpha_t_deg", deg(std::abs(x.state.xi))},
                     {"phase_deg", r.alpha_st > 0 ? deg(std::arg(x.state.xi / r.xi_st)) : json()},
                     {"amplification", r.alpha_st > 0 ? finite(std::abs(x.state.xi) / r.alpha_st) : json()},
                     {"branch", x.branch}});
  }
  j["roots"] = std::move(roots);
  j["folds"] = folds_json(r.folds);
  j["peak"] = peak_json(r.has_peak, r.peak_p, r.peak_xi, r.omega, r.xi_st);
  j["continuation_status"] = core::to_string(r.curve_status);
  if (r.has_seed) {
    const core::SeedResonance& s = r.seed;
    const bool ok = s.status == core::SeedStatus::ok;
    j["seed"] = {{"status", core::to_string(s.status)},
                 {"message", s.message},
                 {"alpha_p_deg", ok ? deg(s.alpha_p) : json()},
                 {"p_deg_s", ok ? deg_s(s.p) : json()},
                 {"p_over_omega", ok && r.omega > 0 ? finite(s.p / r.omega) : json()},
                 {"omega_secant_deg_s", ok ? deg_s(s.omega_secant) : json()},
                 {"damping_b_per_s", ok ? finite(s.damping_b) : json()},
                 {"amplification", ok && r.alpha_st > 0 ? finite(s.alpha_p / r.alpha_st) : json()}};
  } else {
    j["seed"] = nullptr;
  }
  return j;
}

json curve_json(const core::ResponseCurveAt& c) {
  json p = json::array(), a = json::array(), ph = json::array(), br = json::array();
  for (const auto& x : c.curve.points) {
    p.push_back(deg_s(x.p));
    a.push_back(deg(std::abs(x.state.xi)));
    ph.push_back(std::abs(c.xi_st) > 0 ? deg(std::arg(x.state.xi / c.xi_st)) : json());
    br.push_back(x.branch);
  }
  return {{"time_s", c.time_s},
          {"status", core::to_string(c.status)},
          {"continuation_status", core::to_string(c.curve.status)},
          {"message", c.message.empty() ? c.curve.message : c.message},
          {"omega_deg_s", deg_s(c.omega)},
          {"p_res_deg_s", deg_s(c.p_res)},
          {"folds", folds_json(c.curve.folds)},
          {"peak", peak_json(c.curve.has_peak, c.curve.peak_p, c.curve.peak_state.xi, c.omega, c.xi_st)},
          {"points", {{"p_deg_s", p}, {"alpha_t_deg", a}, {"phase_deg", ph}, {"branch", br}}}};
}

class ResonanceAnalysis final : public Analysis {
 public:
  AnalysisInfo info() const override {
    return {"resonance", "/v1/resonance", "equilibrium resonance along a trajectory or at given points", false};
  }

  json normalize(const json& request) const override {
    json echo;
    read_request(request, &echo);
    return canonical_request(request, std::move(echo));
  }

  json run_shard(const json& normalized, std::size_t, const RunContext& ctx) const override {
    const ResonanceRequest req = read_request(normalized, nullptr);
    const core::ResonanceModel model(req.c, req.model);
    const std::vector<double>& times = req.times_s.empty() ? model.flight().trajectory_times() : req.times_s;
    json points = json::array();
    std::uint32_t clamps = 0;
    std::size_t failed = 0;
    for (double t : times) {
      if (ctx.cancel && ctx.cancel->load()) break;
      const core::ResonancePoint r = core::resonance_at(model, t, req.options);
      clamps |= r.clamps;
      if (r.status != core::PointStatus::ok) ++failed;
      points.push_back(point_json(r));
    }
    json result = {
        {"status", failed == 0 ? "ok" : "incomplete"},
        {"message", failed == 0 ? "a steady trim at every time point"
                                : std::to_string(failed) + " of " + std::to_string(points.size()) +
                                      " time points have no steady trim; see each point's status"},
        {"model", req.model == core::AeroModel::nonlinear ? "nonlinear" : "linear"},
        {"points", std::move(points)},
    };
    if (req.curve) {
      const core::ResponseCurveAt c = core::response_curve_at(model, req.curve->time_s, req.curve->p_end_ratio, req.options);
      clamps |= c.curve.clamps;
      result["response_curve"] = curve_json(c);
    } else {
      result["response_curve"] = nullptr;
    }
    json warnings = json::array();
    for (const auto& w : core::describe_clamps(clamps)) warnings.push_back(w);
    result["warnings"] = std::move(warnings);
    return result;
  }

  // One row per time point: the scalar figures (the first root for nonlinear).
  std::string svg(const json& result) const override { return plots::resonance_svg(result); }

  std::string csv(const json& result) const override {
    static const char* kCols[] = {"time_s",       "omega_deg_s",  "p_res_deg_s", "p_ss_deg_s",   "p_over_p_res",
                                  "p_deg_s",      "pdot_deg_s2",  "alpha_st_deg", "alpha_ss_deg", "phase_deg",
                                  "amplification"};
    std::string out;
    for (const char* c : kCols) out += std::string(c) + ",";
    out += "roots,peak_p_deg_s,peak_alpha_t_deg,seed_p_deg_s,seed_alpha_p_deg,status\n";
    char buf[40];
    auto num = [&](const json& v) {
      if (v.is_number()) {
        std::snprintf(buf, sizeof buf, "%.10g", v.get<double>());
        out += buf;
      }
      out += ',';
    };
    for (const json& p : result.at("points")) {
      for (const char* c : kCols) num(p.value(c, json()));
      if (p.contains("roots")) out += std::to_string(p["roots"].size());
      out += ',';
      const json peak = p.value("peak", json());
      num(peak.is_object() ? peak.value("p_deg_s", json()) : json());
      num(peak.is_object() ? peak.value("alpha_t_deg", json()) : json());
      const json seed = p.value("seed", json());
      num(seed.is_object() ? seed.value("p_deg_s", json()) : json());
      num(seed.is_object() ? seed.value("alpha_p_deg", json()) : json());
      out += p.at("status").get<std::string>();
      out += '\n';
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<Analysis> make_resonance_analysis() { return std::make_unique<ResonanceAnalysis>(); }

}  // namespace rollres::api

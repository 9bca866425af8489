// POST /v1/trajectory: the point-mass trajectory of core/trajectory.hpp for a case whose
// trajectory is {"generate": {...}}. The same case, posted to any other analysis, flies
// this trajectory (api/json_trajectory.hpp).
#include <cmath>
#include <sstream>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"
#include "api/json_case.hpp"
#include "api/json_trajectory.hpp"
#include "api/plots.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

struct Parsed {
  core::Vehicle vehicle;
  core::TrajectorySpec spec;
  bool include_case_tables = false;
  json options_echo;
};

Parsed parse(const json& request) {
  Errors errors;
  Parsed p;
  {
    Reader root(request, "", errors);
    std::optional<core::TrajectorySpec> generate;
    {
      Reader t = root.object("trajectory", true);
      read_trajectory(t, &generate);
      if (t.ok() && !generate) errors.add("/trajectory/generate", "is required: this analysis generates the trajectory");
    }
    {
      Reader v = root.object("vehicle", true);
      p.vehicle = read_vehicle(v, true);
    }
    {
      Reader a = root.object("asymmetries");  // accepted (the same case serves every analysis), not used
      read_asymmetries(a);
    }
    {
      Reader o = root.object("options");
      p.include_case_tables = o.boolean("include_case_tables", false);
      o.raw("aero_model");  // common options: accepted, not used by a point mass
      o.raw("p_res_form");
    }
    p.options_echo = {{"include_case_tables", p.include_case_tables}};
    if (errors.empty() && generate) {
      p.spec = *generate;
      for (const auto& i : core::validate(p.spec, "/trajectory/generate")) errors.add(i.pointer, i.detail);
      for (const auto& i : core::validate(p.vehicle))
        if (i.pointer.rfind("/vehicle/mass", 0) != 0 && i.pointer.rfind("/vehicle/propulsion", 0) != 0)
          errors.add(i.pointer, i.detail);
    }
  }
  errors.throw_if_any();
  return p;
}

json series_of(const core::TrajectoryResult& r) {
  json s;
  auto col = [&](const char* key, auto get) {
    json a = json::array();
    for (const auto& x : r.samples) a.push_back(get(x));
    s[key] = std::move(a);
  };
  using S = core::TrajectorySample;
  col("time_s", [](const S& x) { return x.time_s; });
  col("altitude_m", [](const S& x) { return x.altitude_m; });
  col("downrange_m", [](const S& x) { return x.downrange_m; });
  col("velocity_m_s", [](const S& x) { return x.velocity_m_s; });
  col("flight_path_deg", [](const S& x) { return units::rad_to_deg(x.flight_path_rad); });
  col("mach", [](const S& x) { return x.mach; });
  col("qbar_pa", [](const S& x) { return x.qbar_pa; });
  col("drag_n", [](const S& x) { return x.drag_n; });
  col("thrust_n", [](const S& x) { return x.stack.thrust_n; });
  col("mass_flow_kg_s", [](const S& x) { return x.stack.mass_flow_kg_s; });
  col("mass_kg", [](const S& x) { return x.stack.mass_kg; });
  col("pitch_inertia_kg_m2", [](const S& x) { return x.stack.pitch_inertia_kg_m2; });
  col("roll_inertia_kg_m2", [](const S& x) { return x.stack.roll_inertia_kg_m2; });
  col("x_cg_m", [](const S& x) { return x.stack.x_cg_m; });
  return s;
}

json sample_json(const core::TrajectorySample& x) {
  return {{"time_s", x.time_s},
          {"altitude_m", x.altitude_m},
          {"altitude_ft", units::m_to_ft(x.altitude_m)},
          {"downrange_m", x.downrange_m},
          {"velocity_m_s", x.velocity_m_s},
          {"flight_path_deg", units::rad_to_deg(x.flight_path_rad)},
          {"mach", x.mach},
          {"qbar_pa", x.qbar_pa},
          {"thrust_n", x.stack.thrust_n},
          {"mass_kg", x.stack.mass_kg},
          {"pitch_inertia_kg_m2", x.stack.pitch_inertia_kg_m2},
          {"roll_inertia_kg_m2", x.stack.roll_inertia_kg_m2},
          {"x_cg_m", x.stack.x_cg_m}};
}

// The peak of qbar between output samples: the vertex of the parabola through the sample
// maximum and its two neighbours, when it lies between them and above the sample.
void refine_peak(const std::vector<core::TrajectorySample>& s, std::size_t i, double& peak, double& t_peak) {
  if (i == 0 || i + 1 >= s.size()) return;
  const double t0 = s[i - 1].time_s, t1 = s[i].time_s, t2 = s[i + 1].time_s;
  const double y0 = s[i - 1].qbar_pa, y1 = s[i].qbar_pa, y2 = s[i + 1].qbar_pa;
  const double d01 = (y1 - y0) / (t1 - t0), d12 = (y2 - y1) / (t2 - t1), a = (d12 - d01) / (t2 - t0);
  if (!(a < 0)) return;
  const double tv = 0.5 * (t0 + t1) - d01 / (2.0 * a);  // where the parabola's slope is zero
  if (!(tv > t0 && tv < t2)) return;
  const double yv = y1 + d01 * (tv - t1) + a * (tv - t0) * (tv - t1);
  if (yv > peak) {
    peak = yv;
    t_peak = tv;
  }
}

class TrajectoryAnalysis final : public Analysis {
 public:
  AnalysisInfo info() const override {
    return {"trajectory", "/v1/trajectory", "trajectory generated from a vehicle description", false};
  }

  json normalize(const json& request) const override {
    Parsed p = parse(request);
    return canonical_request(request, p.options_echo);
  }

  json run_shard(const json& normalized, std::size_t, const RunContext& ctx) const override {
    Parsed p = parse(normalized);
    p.spec.cancel = ctx.cancel;  // a cancelled job or an abandoned request stops within a step
    const core::TrajectoryResult r = core::generate_trajectory(p.spec, p.vehicle);
    ctx.add_integrator_steps(r.steps);
    json out;
    out["status"] = core::to_string(r.status);
    out["message"] = r.message;
    out["generate"] = trajectory_spec_json(p.spec);
    json events = json::array();
    double max_mach = 0, max_qbar = 0, t_max_qbar = 0;
    std::size_t i_max = 0;
    for (std::size_t i = 0; i < r.samples.size(); ++i) {
      const auto& s = r.samples[i];
      max_mach = std::max(max_mach, s.mach);
      if (s.qbar_pa > max_qbar) {
        max_qbar = s.qbar_pa;
        t_max_qbar = s.time_s;
        i_max = i;
      }
    }
    refine_peak(r.samples, i_max, max_qbar, t_max_qbar);  // between the output samples (issue 13)
    json summary = {{"max_mach", max_mach}, {"max_qbar_pa", max_qbar}, {"max_qbar_time_s", t_max_qbar}};
    for (const auto& e : r.events) {
      json j = sample_json(e.at);
      j["kind"] = core::to_string(e.kind);
      if (!e.stage.empty()) j["stage"] = e.stage;
      if (e.kind == core::TrajectoryEvent::Kind::apogee) {
        summary["apogee_altitude_m"] = e.at.altitude_m;
        summary["apogee_time_s"] = e.at.time_s;
      }
      events.push_back(std::move(j));
    }
    out["events"] = std::move(events);
    out["summary"] = std::move(summary);
    out["series"] = series_of(r);
    out["integrator_steps"] = r.steps;
    json warnings = json::array();
    if (r.mach_clamped) warnings.push_back("Mach left the vehicle's C_A table; the edge value was held");
    if (r.above_us76) warnings.push_back("the flight went above 86 km: US76 was continued as an isothermal layer");
    out["warnings"] = std::move(warnings);
    if (p.include_case_tables) {
      const core::Trajectory t = core::case_trajectory(r);
      const core::MassProperties m = core::case_mass(p.spec, r);
      const core::Propulsion pr = core::case_propulsion(p.spec, r);
      out["case_tables"] = {
          {"trajectory", {{"time_s", t.time_s}, {"altitude_m", t.altitude_m}, {"velocity_m_s", t.velocity_m_s}}},
          {"mass",
           {{"time_s", m.time_s}, {"mass_kg", m.mass_kg}, {"pitch_inertia_kg_m2", m.pitch_inertia_kg_m2},
            {"roll_inertia_kg_m2", m.roll_inertia_kg_m2}, {"x_cg_m", m.x_cg_m}}},
          {"propulsion",
           {{"time_s", pr.time_s}, {"thrust_n", pr.thrust_n}, {"mass_flow_kg_s", pr.mass_flow_kg_s},
            {"nozzle_x_m", pr.nozzle_x_m}}}};
    }
    return out;
  }

  std::string svg(const json& result) const override { return plots::trajectory_svg(result); }

  std::string csv(const json& result) const override {
    const json& s = result.at("series");
    static const char* kCols[] = {"time_s",  "altitude_m", "downrange_m", "velocity_m_s", "flight_path_deg",
                                  "mach",    "qbar_pa",    "drag_n",      "thrust_n",     "mass_flow_kg_s",
                                  "mass_kg", "pitch_inertia_kg_m2", "roll_inertia_kg_m2", "x_cg_m"};
    std::ostringstream out;
    out.precision(10);
    for (std::size_t c = 0; c < std::size(kCols); ++c) out << (c ? "," : "") << kCols[c];
    out << "\n";
    const std::size_t n = s.at("time_s").size();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t c = 0; c < std::size(kCols); ++c) out << (c ? "," : "") << s.at(kCols[c])[i].get<double>();
      out << "\n";
    }
    return out.str();
  }
};

}  // namespace

std::unique_ptr<Analysis> make_trajectory_analysis() { return std::make_unique<TrajectoryAnalysis>(); }

}  // namespace rollres::api

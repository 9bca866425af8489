// The OpenRocket design as a rollres case (api/import_openrocket.hpp). import/ reads the
// file into core types; this file chooses the flight phase, builds the case's tables and
// writes them on the wire, with the estimate of core/barrowman.hpp for the aerodynamics.
#include "api/import_openrocket.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "api/errors.hpp"
#include "api/import_openrocket_parts.hpp"
#include "api/json_aero_geometry.hpp"
#include "api/sha256.hpp"
#include "api/utf8.hpp"
#include "core/barrowman.hpp"
#include "core/format.hpp"
#include "core/units.hpp"
#include "import/openrocket.hpp"

namespace rollres::api {
namespace {

using namespace import_parts;
using importer::Design;
using importer::FlightBranch;
using importer::Simulation;

constexpr double kMinDragSpeed_m_s = 10.0;   // OpenRocket's coefficients at lower speeds are not steady-flight values
constexpr double kMaxCompareAlpha_rad = 5.0 * units::kPi / 180.0;  // the range the body-lift model was checked over

// The flight-data columns the case needs, by OpenRocket's names.
constexpr const char* kTime = "Time";
constexpr const char* kAltitude = "Altitude";
constexpr const char* kVelocity = "Total velocity";
constexpr const char* kMass = "Mass";
constexpr const char* kMotorMass = "Motor mass";
constexpr const char* kPitchInertia = "Longitudinal moment of inertia";
constexpr const char* kRollInertia = "Rotational moment of inertia";
constexpr const char* kCg = "CG location";
constexpr const char* kThrust = "Thrust";
constexpr const char* kMach = "Mach number";
constexpr const char* kRequired[] = {kTime, kAltitude, kVelocity, kMass, kPitchInertia, kRollInertia, kCg, kThrust, kMach};

// ---- choosing the simulation and the flight phase ------------------------------------------

bool usable(const Simulation& s) {
  if (s.branches.empty()) return false;
  for (const char* c : kRequired) {
    const auto* v = s.branches.front().column(c);
    if (!v || v->size() < 2) return false;
  }
  return true;
}

const Simulation* choose_simulation(const Design& d, const ImportOptions& o) {
  if (!o.simulation.empty()) {
    std::string names;
    for (const auto& s : d.simulations) {
      if (s.name == o.simulation) {
        if (!usable(s))
          reject(ErrorCode::invalid_case, "/options/simulation",
                 "simulation '" + s.name + "' holds no flight data with time, altitude, velocity, mass, inertias, c.g. and thrust; run it in OpenRocket and save the design again");
        return &s;
      }
      names += (names.empty() ? "'" : ", '") + s.name + "'";
    }
    reject(ErrorCode::invalid_case, "/options/simulation",
           "the design has no simulation named '" + o.simulation + "' (it has " + (names.empty() ? "none" : names) + ")");
  }
  for (const auto& s : d.simulations)
    if (s.motor_config_id == d.default_config_id && usable(s)) return &s;
  for (const auto& s : d.simulations)
    if (usable(s)) return &s;
  return nullptr;
}

// The part of the main branch (the sustainer's, which holds the whole stack until the first
// separation) flown with the fore `attached` stages: between the separations that bound it,
// from the launch rod's end for the full stack, to apogee or the first recovery deployment.
struct Phase {
  const Simulation* sim = nullptr;
  const FlightBranch* branch = nullptr;
  std::size_t attached = 0;
  double t_start = 0, t_end = 0;
  std::string start_event, end_event;
  std::vector<std::size_t> rows;
};

double first_event(const FlightBranch& b, const char* type, double after, double fallback) {
  auto it = b.events.find(type);
  if (it == b.events.end()) return fallback;
  for (double t : it->second)
    if (t > after) return t;
  return fallback;
}

Phase choose_phase(const Design& d, const Simulation& sim, std::size_t attached) {
  Phase p;
  p.sim = &sim;
  p.branch = &sim.branches.front();
  p.attached = attached;
  const FlightBranch& b = *p.branch;
  const std::vector<double>& t = *b.column(kTime);
  std::vector<double> separations;
  if (auto it = b.events.find("stageseparation"); it != b.events.end()) separations = it->second;
  std::sort(separations.begin(), separations.end());
  const std::size_t drop = d.stages.size() - attached;  // separations before this phase
  const double inf = std::numeric_limits<double>::infinity();
  if (drop == 0) {
    p.t_start = first_event(b, "launchrod", -inf, first_event(b, "liftoff", -inf, t.front()));
    p.start_event = b.events.count("launchrod") ? "launchrod" : "liftoff";
  } else {
    if (separations.size() < drop)
      reject(ErrorCode::invalid_case, "/options/stages_attached",
             "simulation '" + sim.name + "' has " + std::to_string(separations.size()) + " stage separations; " +
                 std::to_string(attached) + " stages attached needs " + std::to_string(drop));
    p.t_start = separations[drop - 1];
    p.start_event = "stageseparation";
  }
  p.t_end = first_event(b, "apogee", p.t_start, t.back());
  p.end_event = "apogee";
  const double deploy = first_event(b, "recoverydevicedeployment", p.t_start, inf);
  if (deploy < p.t_end) p.t_end = deploy, p.end_event = "recoverydevicedeployment";
  if (drop < separations.size() && separations[drop] < p.t_end) p.t_end = separations[drop], p.end_event = "stageseparation";
  const std::vector<double>& v = *b.column(kVelocity);
  double last = -inf;
  for (std::size_t i = 0; i < t.size(); ++i) {
    // Open at a separation (OpenRocket repeats its time on both sides), closed otherwise.
    const bool after_start = drop == 0 ? t[i] >= p.t_start : t[i] > p.t_start;
    const bool before_end = p.end_event == "stageseparation" ? t[i] < p.t_end : t[i] <= p.t_end;
    if (!after_start || !before_end || !(t[i] > last) || !(v[i] > 0)) continue;
    bool finite = true;
    for (const char* c : kRequired) finite = finite && std::isfinite((*b.column(c))[i]);
    if (!finite) continue;
    p.rows.push_back(i);
    last = t[i];
  }
  if (p.rows.size() < 2)
    reject(ErrorCode::invalid_upload, "/design",
           "simulation '" + sim.name + "' has fewer than 2 flight-data points between " + p.start_event + " and " + p.end_event);
  return p;
}

std::vector<double> take(const FlightBranch& b, const char* column, const std::vector<std::size_t>& rows) {
  std::vector<double> out;
  const std::vector<double>* c = b.column(column);
  out.reserve(rows.size());
  for (std::size_t i : rows) out.push_back(c ? (*c)[i] : std::nan(""));
  return out;
}

// OpenRocket writes 3 decimals above 1e-3: say so where that leaves a column under 3
// significant figures.
void precision_warnings(const Phase& p, Warnings& w) {
  const char* columns[] = {kMass, kPitchInertia, kRollInertia};
  for (const char* c : columns) {
    double smallest = std::numeric_limits<double>::infinity();  // the coarsest value: the smallest at or above 1e-3
    for (double v : take(*p.branch, c, p.rows))
      if (v >= 1e-3) smallest = std::min(smallest, v);
    if (!(smallest >= 1e-3 && smallest < 0.1)) continue;
    const int figures = 3 + static_cast<int>(std::floor(std::log10(smallest))) + 1;
    w.add("flight_data_precision", std::string("OpenRocket stores '") + c + "' to 3 decimals: its smallest value here, " +
                                       core::format_number(smallest, 6) + ", has " + std::to_string(figures) +
                                       " significant figure(s), and the case's table inherits that resolution");
  }
}

// ---- the case's tables -------------------------------------------------------------------------

// C_A on the grid: OpenRocket's axial drag coefficient of the phase, averaged with hat
// weights around each node; nodes the flight never came near take their nearest neighbour's.
std::vector<double> axial_force_on_grid(const Phase& p, const std::vector<double>& grid, Warnings& w) {
  const std::vector<double> mach = take(*p.branch, kMach, p.rows), speed = take(*p.branch, kVelocity, p.rows);
  const std::vector<double> ca = take(*p.branch, "Axial drag coefficient", p.rows);
  std::vector<double> sum(grid.size(), 0.0), weight(grid.size(), 0.0);
  for (std::size_t i = 0; i < mach.size(); ++i) {
    if (!std::isfinite(ca[i]) || !std::isfinite(mach[i]) || speed[i] < kMinDragSpeed_m_s) continue;
    const double u = mach[i] / kMachStep;
    const std::size_t j = std::min(static_cast<std::size_t>(u), grid.size() - 2);
    const double f = std::clamp(u - static_cast<double>(j), 0.0, 1.0);
    sum[j] += (1 - f) * ca[i], weight[j] += 1 - f;
    sum[j + 1] += f * ca[i], weight[j + 1] += f;
  }
  std::vector<double> out(grid.size(), std::nan(""));
  for (std::size_t j = 0; j < grid.size(); ++j)
    if (weight[j] > 1e-3) out[j] = sum[j] / weight[j];
  int last = -1;
  const int n = static_cast<int>(grid.size());
  for (int j = 0; j < n; ++j) {
    if (std::isfinite(out[j])) {
      for (int k = last + 1; k < j; ++k) out[k] = last < 0 || j - k < k - last ? out[j] : out[last];
      last = j;
    }
  }
  if (last < 0) {
    w.add("no_drag_data", "the flight data has no axial drag coefficient above " + core::format_number(kMinDragSpeed_m_s) +
                              " m/s: aero.c_a is 0 (no drag in the axial force)");
    std::fill(out.begin(), out.end(), 0.0);
    return out;
  }
  for (int k = last + 1; k < n; ++k) out[k] = out[last];
  return out;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// Propulsion from the flight data: the thrust column, and the propellant flow following
// the thrust, mdot = T m_p / I_total over the phase (the Motor mass column is stored to
// 3 decimals, too coarse to differentiate).
json propulsion_json(const Design& d, const Phase& p) {
  const std::vector<double> t = take(*p.branch, kTime, p.rows), thrust = take(*p.branch, kThrust, p.rows);
  const std::vector<double> motor = take(*p.branch, kMotorMass, p.rows);
  double impulse = 0;
  for (std::size_t i = 1; i < t.size(); ++i) impulse += 0.5 * (thrust[i] + thrust[i - 1]) * (t[i] - t[i - 1]);
  if (!(impulse > 0)) return nullptr;
  const double propellant = std::isfinite(motor.front()) && std::isfinite(motor.back()) ? std::max(0.0, motor.front() - motor.back()) : 0.0;
  json mdot = json::array();
  for (double f : thrust) mdot.push_back(f * propellant / impulse);
  // The nozzle of the aft-most attached stage's motor (the one that burns in this phase).
  double nozzle = d.stages[p.attached - 1].x_aft_m;
  for (const auto& m : d.motors)
    if (m.stage == p.attached - 1) nozzle = m.mount_aft_x_m;
  return {{"time_s", t}, {"thrust_n", thrust}, {"mass_flow_kg_s", std::move(mdot)}, {"nozzle_x_m", nozzle}};
}

json mass_json(const Phase& p) {
  return {{"time_s", take(*p.branch, kTime, p.rows)},
          {"mass_kg", take(*p.branch, kMass, p.rows)},
          {"pitch_inertia_kg_m2", take(*p.branch, kPitchInertia, p.rows)},
          {"roll_inertia_kg_m2", take(*p.branch, kRollInertia, p.rows)},
          {"x_cg_m", take(*p.branch, kCg, p.rows)}};
}

json trajectory_json(const Phase& p) {
  std::vector<double> h = take(*p.branch, kAltitude, p.rows);
  for (double& x : h) x += p.sim->launch_altitude_m;
  return {{"source", "OpenRocket simulation '" + p.sim->name + "', branch '" + p.branch->name + "', from " + p.start_event + " (" +
                         core::format_number(p.t_start) + " s) to " + p.end_event + " (" + core::format_number(p.t_end) +
                         " s): time, total velocity, altitude above sea level (launch altitude " + core::format_number(p.sim->launch_altitude_m) +
                         " m); Mach and qbar from US76 here"},
          {"time_s", take(*p.branch, kTime, p.rows)},
          {"velocity_m_s", take(*p.branch, kVelocity, p.rows)},
          {"altitude_m", std::move(h)}};
}

json openrocket_figures(const Phase& p) {
  const FlightBranch& b = *p.branch;
  json out = {{"simulation", p.sim->name}, {"branch", b.name}};
  const std::pair<const char*, const char*> columns[] = {
      {"time_s", kTime},
      {"mach", kMach},
      {"angle_of_attack_rad", "Angle of attack"},
      {"normal_force_coefficient", "Normal force coefficient"},
      {"cp_x_m", "CP location"},
      {"cg_x_m", kCg},
      {"stability_margin_calibers", "Stability margin calibers"},
      {"axial_drag_coefficient", "Axial drag coefficient"},
      {"roll_rate_rad_s", "Roll rate"}};
  for (const auto& [key, column] : columns) {
    json a = json::array();
    for (double v : take(b, column, p.rows)) a.push_back(std::isfinite(v) ? json(v) : json(nullptr));
    out[key] = std::move(a);
  }
  return out;
}

// The estimate's static margin, (x_cp - x_cg) / d at OpenRocket's angle of attack (body lift
// included, core::normal_force) with OpenRocket's c.g., beside OpenRocket's, up to 5 deg.
json margin_comparison(const Phase& p, const core::AeroGeometry& g) {
  const std::vector<double> mach = take(*p.branch, kMach, p.rows), cg = take(*p.branch, kCg, p.rows);
  const std::vector<double> alpha = take(*p.branch, "Angle of attack", p.rows);
  const std::vector<double> margin = take(*p.branch, "Stability margin calibers", p.rows);
  const core::BodyPlanform body = core::body_planform(g);
  const double area = units::kPi * g.reference_diameter_m * g.reference_diameter_m / 4;
  double worst = 0, sum_or = 0, sum_est = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < mach.size(); ++i) {
    if (!std::isfinite(margin[i]) || !std::isfinite(mach[i]) || !(alpha[i] >= 0 && alpha[i] <= kMaxCompareAlpha_rad)) continue;
    const core::AeroEstimate e = core::estimate_aero(g, mach[i]);
    const double x_cp = alpha[i] > 0 ? core::normal_force(e, body, area, alpha[i]).x_cp_m : e.x_cp_m;
    const double ours = (x_cp - cg[i]) / g.reference_diameter_m;
    worst = std::max(worst, std::fabs(ours - margin[i]));
    sum_or += margin[i], sum_est += ours, ++n;
  }
  if (n == 0) return nullptr;
  return {{"points", n},
          {"openrocket_mean_calibers", sum_or / static_cast<double>(n)},
          {"estimate_mean_calibers", sum_est / static_cast<double>(n)},
          {"max_abs_difference_calibers", worst},
          {"note", "both at OpenRocket's angle of attack and c.g.; the estimate's centre of pressure with its body lift"}};
}

// ---- the design summary and the whole result --------------------------------------------------

json design_json(const Design& d, const Simulation* used) {
  json stages = json::array(), motors = json::array(), masses = json::array(), sims = json::array();
  for (const auto& s : d.stages) stages.push_back({{"name", s.name}, {"x_fore_m", s.x_fore_m}, {"x_aft_m", s.x_aft_m}});
  for (const auto& m : d.motors)
    motors.push_back({{"manufacturer", m.manufacturer}, {"designation", m.designation}, {"diameter_m", m.diameter_m},
                      {"length_m", m.length_m}, {"aft_x_m", m.mount_aft_x_m}});
  for (const auto& m : d.masses) masses.push_back({{"name", m.name}, {"kind", m.kind}, {"mass_kg", m.mass_kg}, {"x_m", m.x_m}});
  for (const auto& s : d.simulations)
    sims.push_back({{"name", s.name}, {"flight_data", usable(s)}, {"used", &s == used},
                    {"default_configuration", s.motor_config_id == d.default_config_id}});
  return {{"name", d.name}, {"stages", stages}, {"motors", motors}, {"masses", masses}, {"simulations", sims}};
}

void check_options(const ImportOptions& o, const Design& d) {
  if (o.trajectory != "auto" && o.trajectory != "flight_data" && o.trajectory != "generate")
    reject(ErrorCode::invalid_case, "/options/trajectory",
           "must be \"auto\", \"flight_data\" or \"generate\", is \"" + o.trajectory + "\"");
  if (o.roll_model != "strip_theory" && o.roll_model != "openrocket_like")
    reject(ErrorCode::invalid_case, "/options/roll_model", "must be \"strip_theory\" or \"openrocket_like\", is \"" + o.roll_model + "\"");
  if (o.stages_attached < 0 || static_cast<std::size_t>(o.stages_attached) > d.stages.size())
    reject(ErrorCode::invalid_case, "/options/stages_attached",
           "must be from 1 to the design's " + std::to_string(d.stages.size()) + " stages (0: all), is " + std::to_string(o.stages_attached));
}

json vehicle_json(const Design& d, const Phase& p, const importer::StackGeometry& stack, const ImportOptions& o, Warnings& w) {
  const std::vector<double> mach = take(*p.branch, kMach, p.rows);
  const std::vector<double> grid = mach_grid(*std::max_element(mach.begin(), mach.end()));
  const double x_cg = mean(take(*p.branch, kCg, p.rows));
  json v = vehicle_common(d, stack, grid, axial_force_on_grid(p, grid, w), x_cg, o);
  v["mass"] = mass_json(p);
  if (json prop = propulsion_json(d, p); !prop.is_null()) v["propulsion"] = std::move(prop);
  v["source"] = {
      {"geometry", "OpenRocket design '" + d.name + "': nose, body tubes, transitions and fin sets of the " +
                       std::to_string(p.attached) + " fore stage(s) (warnings name what is approximated or left out)"},
      {"mass", "OpenRocket's flight data (mass, longitudinal and rotational moments of inertia, c.g.) of the phase"},
      {"propulsion", "OpenRocket's thrust; the propellant flow follows the thrust and consumes the motor mass lost over the phase"},
      {"aero", "rollres aero/estimate (core/barrowman.hpp, roll model " + o.roll_model + ") of `geometry` every " +
                   core::format_number(kMachStep) + " in Mach; c_mq about the phase's mean c.g. " + core::format_number(x_cg) +
                   " m; c_a: OpenRocket's axial drag coefficient of the flight, averaged per Mach node"},
      {"nonlinear", "rollres aero/estimate body-lift tables (C_N, C_m about the nose tip) of `geometry`"}};
  return v;
}

// The design's XML and the motor file are checked with the service's one UTF-8 rule
// (api/utf8.hpp) before they are parsed: names in the result come from them, and the JSON
// writer refuses invalid text.
void require_utf8(std::string_view text, const char* pointer, const char* what, const char* writer) {
  if (const auto at = first_invalid_utf8(text))
    reject(ErrorCode::invalid_upload, pointer,
           "byte " + std::to_string(*at) + " of " + what + " is not valid UTF-8; " + writer + " in UTF-8 (or ASCII)");
}

Design read_design(const ImportInput& in) {
  const std::string xml = importer::ork_xml(in.design);
  require_utf8(xml, "/design", "the design's XML", "OpenRocket writes its designs");
  return importer::parse_design(xml);
}

// The case from the simulation's flight data.
json flight_data_result(const ImportInput& in, const Design& d, const Simulation& sim, std::size_t attached,
                        const ImportOptions& o, Warnings& w) {
  if (!in.motor.empty())
    w.add("motor_not_used", "the motor file is not used: the trajectory is simulation '" + sim.name +
                                "''s flight data (options.trajectory=generate flies the motor instead)");
  const Phase p = choose_phase(d, sim, attached);
  const importer::StackGeometry stack = importer::stack_geometry(d, attached);
  precision_warnings(p, w);
  json vehicle = vehicle_json(d, p, stack, o, w);
  if (d.stages.size() > 1)
    w.add("flight_phase", "the case covers " + std::to_string(attached) + " of " + std::to_string(d.stages.size()) +
                              " stages attached, " + p.start_event + " to " + p.end_event +
                              " (options.stages_attached chooses another phase)");
  json result;
  result["message"] = "OpenRocket design '" + d.name + "' imported with simulation '" + sim.name + "''s flight from " +
                      core::format_number(p.t_start) + " s to " + core::format_number(p.t_end) + " s";
  result["case"] = {{"vehicle", std::move(vehicle)}, {"asymmetries", asymmetries_json()}, {"trajectory", trajectory_json(p)}};
  result["flight"] = {{"trajectory", "flight_data"}, {"simulation", sim.name}, {"stages_attached", attached},
                      {"t_start_s", p.t_start}, {"start_event", p.start_event}, {"t_end_s", p.t_end}, {"end_event", p.end_event}};
  result["openrocket"] = openrocket_figures(p);
  result["comparison"] = {{"stability_margin", margin_comparison(p, stack.geometry)}};
  const json& m = result["comparison"]["stability_margin"];
  if (m.is_object() && m["estimate_mean_calibers"].get<double>() < 0 && m["openrocket_mean_calibers"].get<double>() > 0)
    w.add("statically_unstable",
          "the imported case is statically unstable (mean margin " + core::format_number(m["estimate_mean_calibers"].get<double>(), 3) +
              " calibers against OpenRocket's " + core::format_number(m["openrocket_mean_calibers"].get<double>(), 3) +
              "): the parts left out above carry the stability, so this case's analyses do not describe the flight");
  return result;
}

// The case flown with the motor file: the simulation (when there is one) gives the launch
// conditions and OpenRocket's own flight figures to compare with.
json generated_result(const ImportInput& in, const Design& d, const Simulation* sim, std::size_t attached,
                      const ImportOptions& o, Warnings& w) {
  if (in.motor.empty())
    reject(ErrorCode::invalid_upload, "/motor", "options.trajectory=generate needs a RASP motor file (the part `motor`)");
  require_utf8(in.motor, "/motor", "the motor file", "RASP motor files are written");
  const importer::RaspMotor motor = importer::read_rasp(in.motor);
  if (motor.more_motors > 0)
    w.add("motor_file_has_more", "the motor file holds " + std::to_string(motor.more_motors + 1) + " motors: the first, " +
                                     motor.designation + ", is used");
  const GeneratedCase g = generated_case(d, motor, sim, attached, o, w);
  w.add("generated_trajectory", "the trajectory is generated: a point mass in a zero-lift gravity turn without wind "
                                "(docs/physics.md §8); OpenRocket's 6-DOF flights weathercock into their wind");
  json result;
  result["message"] = "OpenRocket design '" + d.name + "' imported with motor " + motor.designation + ": apogee " +
                      core::format_number(g.flight.at("apogee_m").get<double>(), 4) + " m";
  result["case"] = {{"vehicle", g.vehicle}, {"asymmetries", asymmetries_json()}, {"trajectory", g.trajectory}};
  result["flight"] = g.flight;
  result["flight"]["stages_attached"] = attached;
  return result;
}

// The simulation whose launch conditions a generated flight takes: the one named, else the
// default configuration's, else the first; none without simulations.
const Simulation* conditions_of(const Design& d, const ImportOptions& o) {
  for (const auto& s : d.simulations)
    if (s.name == o.simulation) return &s;
  if (!o.simulation.empty())
    reject(ErrorCode::invalid_case, "/options/simulation", "the design has no simulation named '" + o.simulation + "'");
  for (const auto& s : d.simulations)
    if (s.motor_config_id == d.default_config_id) return &s;
  return d.simulations.empty() ? nullptr : &d.simulations.front();
}

// The imported geometry passes the rules a request's vehicle.geometry passes: its reader's
// physical bounds (api/physical_limits.hpp, on the wire form the case will carry) and
// core::validate. A design's 3e77 m nose is a 422 here, not a non-finite table later.
void check_geometry(const core::AeroGeometry& g) {
  const json wire = to_json(g);
  Errors errors;
  {
    Reader r(wire, "/geometry", errors);
    read_aero_geometry(r);
  }
  for (const auto& i : core::validate(g, "/geometry")) errors.add(i.pointer, i.detail);
  if (errors.empty()) return;
  std::string why;  // the first four rules broken, each with its pointer into the wire form
  for (std::size_t i = 0; i < std::min<std::size_t>(errors.list().size(), 4); ++i)
    why += (i ? "; " : "") + errors.list()[i].pointer + " " + errors.list()[i].detail;
  reject(ErrorCode::invalid_upload, "/design", "the design's geometry cannot be estimated: " + why);
}

json build_result(const ImportInput& in, const ImportOptions& o) {
  Design d = read_design(in);
  check_options(o, d);
  Warnings w;
  for (const auto& x : d.warnings) w.add(x.code, x.message);
  const std::size_t attached = o.stages_attached == 0 ? d.stages.size() : static_cast<std::size_t>(o.stages_attached);
  check_geometry(importer::stack_geometry(d, attached).geometry);
  const bool any_data = std::any_of(d.simulations.begin(), d.simulations.end(), usable);
  const bool generate = o.trajectory == "generate" || (o.trajectory == "auto" && !any_data && !in.motor.empty());
  const Simulation* sim = generate ? conditions_of(d, o) : choose_simulation(d, o);
  if (!generate && !sim)
    reject(ErrorCode::invalid_upload, "/design",
           "the design holds no simulation with flight data; run a simulation in OpenRocket and save the design again, or "
           "send a RASP motor file to generate the trajectory");
  json result = generate ? generated_result(in, d, sim, attached, o, w) : flight_data_result(in, d, *sim, attached, o, w);
  if (generate && sim && !usable(*sim)) result["flight"].erase("openrocket");
  result["status"] = "imported";
  const importer::StackGeometry stack = importer::stack_geometry(d, attached);
  result["to_complete"] = to_complete(stack.fins);
  result["warnings"] = w.list;
  result["design"] = design_json(d, sim);
  return result;
}

json provenance(const ImportInput& in, const ImportOptions& o, const json& warnings) {
  json opts = {{"simulation", o.simulation}, {"trajectory", o.trajectory}, {"stages_attached", o.stages_attached},
               {"roll_model", o.roll_model}};
  std::string identity = sha256_hex(in.design) + sha256_hex(in.motor) + opts.dump();
  json w = json::array();
  for (const auto& x : warnings) w.push_back(x.at("code").get<std::string>() + ": " + x.at("message").get<std::string>());
  return {{"service", "rollres"},
          {"service_version", version()},
          {"analysis", "import/openrocket"},
          {"request_sha256", sha256_hex(identity)},
          {"design_sha256", sha256_hex(in.design)},
          {"design_file", printable(in.design_name, 255)},
          {"options", opts},
          {"warnings", w},
          {"partial", false}};
}

Reply internal_error(const std::exception& e) {
  return {500, "application/problem+json", problem_json(ErrorCode::internal, std::string("the import failed: ") + e.what())};
}

}  // namespace

Reply import_openrocket(const ImportInput& input, const ImportOptions& options) {
  try {
    json result = build_result(input, options);
    result["provenance"] = provenance(input, options, result["warnings"]);
    return {200, "application/json", result.dump()};
  } catch (const importer::ImportError& e) {
    const ApiError a(e.status() == 413 ? ErrorCode::payload_too_large : ErrorCode::invalid_upload, e.what(), {{e.pointer(), e.what()}});
    return {a.status(), "application/problem+json", problem_json(a)};
  } catch (const ApiError& e) {
    return {e.status(), "application/problem+json", problem_json(e)};
  } catch (const json::type_error& e) {
    // 316: a character reference in valid UTF-8 XML that names no character (&#xD800;).
    if (e.id != 316) return internal_error(e);
    const ApiError a(ErrorCode::invalid_upload, "the design's XML names a character that is not valid Unicode (a character reference such as &#xD800;)",
                     {{"/design", "the design's XML names a character that is not valid Unicode"}});
    return {a.status(), "application/problem+json", problem_json(a)};
  } catch (const std::exception& e) {
    return internal_error(e);
  }
}

}  // namespace rollres::api

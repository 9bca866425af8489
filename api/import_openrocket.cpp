// The OpenRocket design as a rollres case (api/import_openrocket.hpp). import/ reads the
// file into core types; this file chooses the flight phase, builds the case's tables and
// writes them on the wire, with the estimate of core/barrowman.hpp for the aerodynamics.
#include "api/import_openrocket.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "api/errors.hpp"
#include "api/json_aero_geometry.hpp"
#include "api/sha256.hpp"
#include "api/utf8.hpp"
#include "core/barrowman.hpp"
#include "core/format.hpp"
#include "core/units.hpp"
#include "import/openrocket.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;
using importer::Design;
using importer::FlightBranch;
using importer::Simulation;

constexpr double kMachStep = 0.05;           // of the case's aero tables
constexpr std::size_t kMaxMachPoints = 200;  // M 10 at that step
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

[[noreturn]] void reject(ErrorCode code, const std::string& pointer, const std::string& sentence) {
  throw ApiError(code, sentence, {{pointer, sentence}});
}

struct Warnings {
  json list = json::array();
  void add(const std::string& code, const std::string& message) { list.push_back({{"code", code}, {"message", message}}); }
};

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

std::vector<double> mach_grid(double max_mach) {
  std::vector<double> out;
  const double top = std::max(0.3, (std::ceil(max_mach / kMachStep) + 1) * kMachStep);
  for (int i = 0; i * kMachStep <= top + 1e-9 && out.size() < kMaxMachPoints; ++i)
    out.push_back(std::round(i * kMachStep * 1e6) / 1e6);
  return out;
}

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

core::RollModel roll_model(const ImportOptions& o) {
  return o.roll_model == "openrocket_like" ? core::RollModel::openrocket_like : core::RollModel::strip_theory;
}

json aero_json(const core::AeroGeometry& g, const std::vector<double>& grid, const std::vector<double>& c_a, double x_cg,
               const ImportOptions& o) {
  json aero = {{"mach", grid}, {"c_n_alpha_per_rad", json::array()}, {"x_cp_m", json::array()}, {"c_a", c_a},
               {"c_mq", json::array()}, {"c_lp", json::array()}, {"c_l_delta_per_rad", json::array()}};
  core::EstimateOptions eo;
  eo.roll_model = roll_model(o);
  eo.x_cg_m = x_cg;
  for (double m : grid) {
    const core::AeroEstimate e = core::estimate_aero(g, m, eo);
    aero["c_n_alpha_per_rad"].push_back(e.c_n_alpha);
    aero["x_cp_m"].push_back(e.x_cp_m);
    aero["c_mq"].push_back(e.c_mq);
    aero["c_lp"].push_back(e.c_lp);
    aero["c_l_delta_per_rad"].push_back(e.c_l_delta);
  }
  return aero;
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

json fins_json(const core::Fins& f) {
  return {{"count", f.count}, {"cant_deg", units::rad_to_deg(f.cant_rad)}, {"fin1_roll_deg", units::rad_to_deg(f.fin1_roll_rad)}};
}

json asymmetries_json() {
  return {{"source", "not in an OpenRocket design (it models a symmetric vehicle): every asymmetry is 0; see to_complete"},
          {"cg_offset_m", 0.0},
          {"cg_offset_angle_deg", 0.0},
          {"c_m0", 0.0},
          {"c_m0_angle_deg", 0.0},
          {"thrust_misalignment_deg", 0.0},
          {"thrust_misalignment_angle_deg", 0.0},
          {"nozzle_offset_m", 0.0},
          {"nozzle_offset_angle_deg", 0.0}};
}

// ---- what the user must still add, and OpenRocket's figures beside ours ----------------------

json to_complete(const core::Fins& fins) {
  json out = json::array();
  auto add = [&out](const char* pointer, const std::string& why) { out.push_back({{"pointer", pointer}, {"why", why}}); };
  add("/asymmetries",
      "OpenRocket models a symmetric vehicle, so every asymmetry is 0 and no analysis finds a resonant amplification or "
      "lock-in. Give the vehicle's c.g. offset, trim moment C_m0 and thrust misalignment from its build tolerances "
      "(docs/physics.md §1); /v1/cg-tolerance gives the c.g. offset the flight allows.");
  add("/vehicle/structure",
      "OpenRocket has no structural model: /v1/flex (bending and joint slop, FLEXCOR) needs the airframe's blocks, "
      "segment stiffnesses EI and joints.");
  add("/vehicle/fin_structure", "/v1/fins/stiffness needs the fins' torsional and bending stiffness, which OpenRocket does not model.");
  if (fins.count > 0 && fins.cant_rad == 0.0)
    add("/vehicle/fins/cant_deg",
        "the design's fins have no cant, so the vehicle does not spin up and its roll rate never meets the pitch frequency; "
        "give the cant (or the roll trim) the built vehicle has.");
  add("/vehicle/aero/c_npa", "the Magnus moment is not estimated from geometry: 0.");
  add("/vehicle/nonlinear/c_li",
      "the induced aerodynamics of docs/physics.md §2 (induced roll C_lI and the induced side force and moments) are not "
      "estimated from geometry: absent.");
  return out;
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
  if (o.trajectory != "auto" && o.trajectory != "flight_data")
    reject(ErrorCode::invalid_case, "/options/trajectory", "must be \"auto\" or \"flight_data\", is \"" + o.trajectory + "\"");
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
  json v = {{"name", d.name.empty() ? "OpenRocket design" : d.name},
            {"reference_diameter_m", stack.geometry.reference_diameter_m},
            {"fins", fins_json(stack.fins)},
            {"mass", mass_json(p)},
            {"aero", aero_json(stack.geometry, grid, axial_force_on_grid(p, grid, w), x_cg, o)},
            {"nonlinear", nonlinear_to_json(core::estimate_nonlinear(stack.geometry, grid, core::default_nonlinear_angles_rad()))},
            {"geometry", to_json(stack.geometry)}};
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

// The design's XML is checked with the service's one UTF-8 rule (api/utf8.hpp) before it is
// parsed: every name in the result comes from it, and the JSON writer refuses invalid text.
Design read_design(const ImportInput& in) {
  const std::string xml = importer::ork_xml(in.design);
  if (const auto at = first_invalid_utf8(xml))
    reject(ErrorCode::invalid_upload, "/design",
           "byte " + std::to_string(*at) + " of the design's XML is not valid UTF-8; OpenRocket writes its designs in UTF-8");
  return importer::parse_design(xml);
}

json build_result(const ImportInput& in, const ImportOptions& o) {
  Design d = read_design(in);
  check_options(o, d);
  Warnings w;
  for (const auto& x : d.warnings) w.add(x.code, x.message);
  const Simulation* sim = choose_simulation(d, o);
  if (!sim)
    reject(ErrorCode::invalid_upload, "/design",
           "the design holds no simulation with flight data; run a simulation in OpenRocket and save the design again");
  if (!in.motor.empty())
    w.add("motor_not_used", "the motor file is not used: the trajectory is simulation '" + sim->name + "''s flight data");
  const std::size_t attached = o.stages_attached == 0 ? d.stages.size() : static_cast<std::size_t>(o.stages_attached);
  const Phase p = choose_phase(d, *sim, attached);
  const importer::StackGeometry stack = importer::stack_geometry(d, attached);
  precision_warnings(p, w);
  json vehicle = vehicle_json(d, p, stack, o, w);
  if (d.stages.size() > 1)
    w.add("flight_phase", "the case covers " + std::to_string(attached) + " of " + std::to_string(d.stages.size()) +
                              " stages attached, " + p.start_event + " to " + p.end_event +
                              " (options.stages_attached chooses another phase)");
  json result;
  result["status"] = "imported";
  result["message"] = "OpenRocket design '" + d.name + "' imported with simulation '" + sim->name + "''s flight from " +
                      core::format_number(p.t_start) + " s to " + core::format_number(p.t_end) + " s";
  result["case"] = {{"vehicle", std::move(vehicle)}, {"asymmetries", asymmetries_json()}, {"trajectory", trajectory_json(p)}};
  result["to_complete"] = to_complete(stack.fins);
  result["warnings"] = w.list;
  result["flight"] = {{"simulation", sim->name}, {"stages_attached", attached}, {"t_start_s", p.t_start},
                      {"start_event", p.start_event}, {"t_end_s", p.t_end}, {"end_event", p.end_event}};
  result["openrocket"] = openrocket_figures(p);
  result["comparison"] = {{"stability_margin", margin_comparison(p, stack.geometry)}};
  const json& m = result["comparison"]["stability_margin"];
  if (m.is_object() && m["estimate_mean_calibers"].get<double>() < 0 && m["openrocket_mean_calibers"].get<double>() > 0)
    w.add("statically_unstable",
          "the imported case is statically unstable (mean margin " + core::format_number(m["estimate_mean_calibers"].get<double>(), 3) +
              " calibers against OpenRocket's " + core::format_number(m["openrocket_mean_calibers"].get<double>(), 3) + "): the parts left out above carry the stability, so this case's analyses do not describe the flight");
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
          {"design_file", in.design_name},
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

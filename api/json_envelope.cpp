// Reading the design variables of an envelope request (api/json_envelope.hpp).
#include "api/json_envelope.hpp"

#include <array>
#include <cmath>
#include <functional>

#include "api/json_case.hpp"
#include "api/units_us.hpp"

namespace rollres::api::envelope {
namespace {

constexpr const char* kChanges = "payload_mass_kg, payload_length_m or joint_count";
// Fields of the case that take integer values: an axis over one of them is an integer axis.
constexpr const char* kIntegerFields[] = {"/vehicle/fins/count"};

const json* at_pointer(const json& request, const std::string& pointer) {
  try {
    const json::json_pointer p(pointer);
    return request.contains(p) ? &request.at(p) : nullptr;
  } catch (const json::exception&) {
    return nullptr;
  }
}

// The case's value at a pointer variable (its nominal), or an error.
std::optional<double> pointer_target(const std::string& pointer, const json& request, const std::string& p, Errors& errors) {
  const std::string where = p + "/variable";
  const bool in_case = pointer.rfind("/vehicle/", 0) == 0 || pointer.rfind("/asymmetries/", 0) == 0 ||
                       pointer.rfind("/trajectory/", 0) == 0;
  if (!in_case) {
    errors.add(where, "must point into the case (/vehicle/..., /asymmetries/..., /trajectory/...), is \"" + pointer.substr(0, 200) + "\"");
    return std::nullopt;
  }
  if (pointer.find("/source") != std::string::npos) {
    errors.add(where, "points into a `source` member, which is free-form provenance, not a design number");
    return std::nullopt;
  }
  const json* v = at_pointer(request, pointer);
  if (!v) {
    errors.add(where, "names no field of this case: " + pointer.substr(0, 200) + " does not exist (give the field in the case, with its nominal value)");
    return std::nullopt;
  }
  if (!v->is_number()) {
    errors.add(where, "must name a number of the case; " + pointer.substr(0, 200) + " is not a number");
    return std::nullopt;
  }
  return v->get<double>();
}

double sum_blocks_forward(const json& request, double cut, double* x_cg) {
  double m = 0.0, mx = 0.0;
  if (const json* blocks = at_pointer(request, "/vehicle/structure/blocks"); blocks && blocks->is_array())
    for (const json& b : *blocks)
      if (b.is_object() && b.value("x_m", 1e300) <= cut && b.value("mass_kg", 0.0) > 0) {
        m += b["mass_kg"].get<double>();
        mx += b["mass_kg"].get<double>() * b["x_m"].get<double>();
      }
  *x_cg = m > 0 ? mx / m : 0.0;
  return m;
}

// The stage that carries the payload: `stage`, or the last stage that is never dropped.
void read_stage(Reader& r, const json& request, json& v) {
  const json* stages = at_pointer(request, "/trajectory/generate/stages");
  const long n = stages && stages->is_array() ? static_cast<long>(stages->size()) : 0;
  if (r.has("stage") && n == 0) r.errors().add(r.child("stage"), "applies to a generated trajectory (trajectory.generate.stages)");
  long carrier = -1;
  for (long i = 0; i < n; ++i)
    if (!(*stages)[static_cast<std::size_t>(i)].contains("separation_s")) carrier = i;
  if (carrier < 0) carrier = n - 1;
  const long stage = r.integer("stage", carrier, 0, std::max(0L, n - 1));
  v["stage"] = n > 0 ? json(stage) : json();
}

void read_payload_mass(Reader& r, const json& request, json& v) {
  v["station_m"] = r.number("station_m", Range::non_negative());
  v["included_kg"] = r.number("included_kg", 0.0, Range::non_negative());
  v["pitch_gyration_radius_m"] = r.number("pitch_gyration_radius_m", 0.0, Range::non_negative());
  v["roll_gyration_radius_m"] = r.number("roll_gyration_radius_m", 0.0, Range::non_negative());
  read_stage(r, request, v);
  v["nominal"] = v["included_kg"];
}

void read_payload_length(Reader& r, const json& request, json& v) {
  const double cut = r.number("station_m", Range::positive());
  v["station_m"] = cut;
  v["included_m"] = r.number("included_m", 0.0, Range::non_negative());
  v["mass_per_length_kg_m"] = r.number("mass_per_length_kg_m", Range::non_negative());
  const double d = request.value("/vehicle/reference_diameter_m"_json_pointer, 0.0);
  v["section_radius_m"] = r.number("section_radius_m", 0.5 * d, Range::non_negative());
  double x_blocks = 0.0;
  const double m_blocks = sum_blocks_forward(request, cut, &x_blocks);
  const bool from_blocks = m_blocks > 0;
  if (!from_blocks && !r.has("forward_mass_kg"))
    r.errors().add(r.child("forward_mass_kg"), "is required: the mass forward of the cut, which stays where it is (the case has no vehicle.structure blocks to sum it from)");
  if (!from_blocks && !r.has("forward_x_cg_m")) r.errors().add(r.child("forward_x_cg_m"), "is required: the c.g. of the mass forward of the cut");
  v["forward_mass_kg"] = r.number("forward_mass_kg", m_blocks, Range::non_negative());
  v["forward_x_cg_m"] = r.number("forward_x_cg_m", x_blocks, Range::non_negative());
  // The slender-body normal force of a nose whose base is the reference diameter: 2 per rad.
  v["forward_c_n_alpha_per_rad"] = r.number("forward_c_n_alpha_per_rad", 2.0, Range::non_negative());
  read_stage(r, request, v);
  v["nominal"] = v["included_m"];
  if (at_pointer(request, "/vehicle/nonlinear"))
    r.errors().add(r.child("variable"), "payload_length_m does not move the nonlinear tables (vehicle.nonlinear): give the case without them, or vary their stations by pointer");
  core::envelope::Lengthening l;
  l.cut_x_m = cut;
  l.forward_mass_kg = v["forward_mass_kg"];
  l.forward_x_cg_m = v["forward_x_cg_m"];
  l.section_mass_per_m_kg = v["mass_per_length_kg_m"];
  l.section_radius_m = v["section_radius_m"];
  l.forward_c_n_alpha = v["forward_c_n_alpha_per_rad"];
  add_issues(r.errors(), core::envelope::validate(l, r.pointer()));
}

void read_joint_count(Reader& r, const json& request, json& v) {
  const json* joints = at_pointer(request, "/vehicle/structure/joints");
  if (!at_pointer(request, "/vehicle/structure")) {
    r.errors().add(r.child("variable"), "joint_count changes vehicle.structure, which this case does not give");
    return;
  }
  v["nominal"] = joints && joints->is_array() ? joints->size() : 0;
}

// The kind-specific members; false when the variable is not one we know.
bool read_kind(Reader& r, const std::string& name, const json& request, json& v, core::envelope::Axis& axis) {
  if (!name.empty() && name[0] == '/') {
    if (auto nominal = pointer_target(name, request, r.pointer(), r.errors())) v["nominal"] = *nominal;
    for (const char* f : kIntegerFields) axis.integer = axis.integer || name == f;
  } else if (name == "payload_mass_kg") {
    read_payload_mass(r, request, v);
  } else if (name == "payload_length_m") {
    read_payload_length(r, request, v);
  } else if (name == "joint_count") {
    axis.integer = true;
    read_joint_count(r, request, v);
  } else {
    return false;
  }
  return true;
}

json read_variable(const json& entry, const std::string& p, const json& request, Errors& errors) {
  Reader r(entry, p, errors);
  json v = json::object();
  const std::string name = r.optional_string("variable", 500).value_or("");
  v["variable"] = name;
  if (name.empty()) errors.add(p + "/variable", std::string("is required: a JSON Pointer to a number of the case, or ") + kChanges);
  core::envelope::Axis axis;
  axis.from = r.number("from");
  axis.to = r.number("to");
  axis.points = static_cast<int>(r.integer("points", 9, 2, core::envelope::kMaxPoints));
  if (!name.empty() && !read_kind(r, name, request, v, axis))
    errors.add(p + "/variable", "must be a JSON Pointer to a number of the case (starting with /), or one of " + std::string(kChanges) + "; is \"" + name.substr(0, 80) + "\"");
  if (axis.integer) {
    if (r.has("tolerance")) errors.add(p + "/tolerance", "does not apply: the variable takes integer values, so brackets close on adjacent integers");
    r.raw("tolerance");
  } else {
    axis.tolerance = r.number("tolerance", 0.01 * std::fabs(axis.to - axis.from), Range::positive());
  }
  r.raw("nominal");  // the canonical form's own members (read-only: derived from the case)
  r.raw("integer");
  const double nominal = v.value("nominal", std::nan(""));
  if (std::isfinite(nominal)) axis.nominal = nominal;
  if ((name == "payload_mass_kg" || name == "payload_length_m") && std::isfinite(nominal) && axis.from < nominal)
    errors.add(p + "/from", "must be at least what the case already includes (" + v.value("variable", "") + " " + std::to_string(nominal) + "): the change adds to the case");
  add_issues(errors, core::envelope::validate(axis, p));
  v["from"] = axis.from, v["to"] = axis.to, v["points"] = axis.points, v["integer"] = axis.integer;
  v["tolerance"] = axis.integer ? json() : json(axis.tolerance);
  if (!v.contains("nominal")) v["nominal"] = nullptr;
  return v;
}

}  // namespace

json read_design(const json& request, Errors& errors) {
  json out = json::array();
  const json* d = request.is_object() && request.contains("design") ? &request["design"] : nullptr;
  if (!d || d->is_null()) {
    errors.add("/design", "is required: a design variable (an object), or an array of two for a 2-D envelope");
    return out;
  }
  if (d->is_object()) {
    out.push_back(read_variable(*d, "/design", request, errors));
    return out;
  }
  if (!d->is_array() || d->empty() || d->size() > 2) {
    errors.add("/design", "must be an object, or an array of one or two objects");
    return out;
  }
  for (std::size_t k = 0; k < d->size(); ++k) out.push_back(read_variable((*d)[k], "/design/" + std::to_string(k), request, errors));
  if (out.size() == 2 && out[0]["variable"] == out[1]["variable"])
    errors.add("/design/1/variable", "must differ from the first variable");
  return out;
}

Variable variable(const json& e) {
  Variable v;
  v.name = e.at("variable").get<std::string>();
  v.kind = v.name == "payload_mass_kg"    ? Kind::payload_mass
           : v.name == "payload_length_m" ? Kind::payload_length
           : v.name == "joint_count"      ? Kind::joint_count
                                          : Kind::pointer;
  v.axis.from = e.at("from"), v.axis.to = e.at("to"), v.axis.points = e.at("points");
  v.axis.integer = e.at("integer");
  v.axis.tolerance = e.at("tolerance").is_number() ? e.at("tolerance").get<double>() : 0.0;
  if (e.at("nominal").is_number()) v.axis.nominal = e.at("nominal").get<double>();
  v.included = e.value("included_kg", e.value("included_m", 0.0));
  v.station_m = e.value("station_m", 0.0);
  v.pitch_gyration_radius_m = e.value("pitch_gyration_radius_m", 0.0);
  v.roll_gyration_radius_m = e.value("roll_gyration_radius_m", 0.0);
  if (e.contains("stage") && e["stage"].is_number()) v.stage = e["stage"].get<std::size_t>();
  if (v.kind == Kind::payload_length) {
    core::envelope::Lengthening& l = v.lengthening;
    l.cut_x_m = v.station_m;
    l.forward_mass_kg = e.at("forward_mass_kg");
    l.forward_x_cg_m = e.at("forward_x_cg_m");
    l.section_mass_per_m_kg = e.at("mass_per_length_kg_m");
    l.section_radius_m = e.at("section_radius_m");
    l.forward_c_n_alpha = e.at("forward_c_n_alpha_per_rad");
  }
  return v;
}

namespace {

// The size in SI of one US unit of a variable's value: 1 for a variable without a unit.
double us_unit_of(const json& variable_name) {
  const units::Rule* r = variable_name.is_string() ? units::named_si_rule(variable_name.get<std::string>()) : nullptr;
  return r ? r->factor : 1.0;
}

// f(value, k) on a number of a result that is a value of design variable k (null and absent
// members are left out).
using ValueFn = std::function<void(json& value, std::size_t variable)>;

void member_of(json& object, const char* key, std::size_t k, const ValueFn& f) {
  if (object.is_object() && object.contains(key) && object[key].is_number()) f(object[key], k);
}

void each_of(json& array, std::size_t k, const ValueFn& f) {
  if (array.is_array())
    for (json& v : array)
      if (v.is_number()) f(v, k);
}

// A crossing (a 1-D crossing, a 2-D edge's bracket along its axis) of variable k.
void crossing_of(json& c, std::size_t k, const ValueFn& f) {
  member_of(c, "limit", k, f);
  member_of(c, "unavailable_at", k, f);
  if (c.contains("bracket")) each_of(c["bracket"], k, f);
}

// An [a, b] pair: a of variable 0, b of variable 1.
void pair_of(json& p, const ValueFn& f) {
  if (!p.is_array() || p.size() != 2) return;
  for (std::size_t k = 0; k < 2; ++k)
    if (p[k].is_number()) f(p[k], k);
}

void result_2d_values(json& r, const ValueFn& f) {
  if (json* g = r.contains("grid") ? &r["grid"] : nullptr) {
    if (g->contains("a")) each_of((*g)["a"], 0, f);
    if (g->contains("b")) each_of((*g)["b"], 1, f);
  }
  const json& design = r["design"];
  if (r.contains("edges") && r["edges"].is_array())
    for (json& e : r["edges"]) {
      if (!e.is_object()) continue;
      const std::size_t along = e.value("along", json()) == design[1].value("variable", json()) ? 1 : 0;
      crossing_of(e, along, f);
      member_of(e, "at", 1 - along, f);
    }
  if (r.contains("boundary") && r["boundary"].is_array())
    for (json& line : r["boundary"])
      if (line.is_array())
        for (json& v : line) pair_of(v, f);
  if (r.contains("curve") && r["curve"].is_array())
    for (json& p : r["curve"])
      if (p.is_object() && p.contains("values")) pair_of(p["values"], f);
}

// Every value of a design variable in an envelope result (1-D: crossings, holds, nominal,
// curve; 2-D: grid, edges, boundary, curve). False when the result has no design.
bool each_variable_value(json& r, const ValueFn& f) {
  if (!r.is_object() || !r.contains("design") || !r["design"].is_array() || r["design"].empty()) return false;
  if (r["design"].size() == 2) {
    result_2d_values(r, f);
    return true;
  }
  if (r.contains("crossings") && r["crossings"].is_array())
    for (json& c : r["crossings"]) crossing_of(c, 0, f);
  if (r.contains("holds") && r["holds"].is_array())
    for (json& h : r["holds"]) each_of(h, 0, f);
  if (r.contains("nominal"))
    for (const char* k : {"value", "lower_limit", "upper_limit"}) member_of(r["nominal"], k, 0, f);
  if (r.contains("curve") && r["curve"].is_array())
    for (json& p : r["curve"]) member_of(p, "value", 0, f);
  return true;
}

// v / f for a number (f = 1 leaves integers as they are).
void in_us(json& v, double f) {
  if (v.is_number() && f != 1.0) v = v.get<double>() / f;
}

}  // namespace

void result_values_to_us(json& r) {
  if (!r.is_object() || !r.contains("design") || !r["design"].is_array() || r["design"].empty()) return;
  const json& design = r["design"];
  const std::array<double, 2> f{us_unit_of(design[0].value("variable", json())),
                                design.size() > 1 ? us_unit_of(design[1].value("variable", json())) : 1.0};
  each_variable_value(r, [&](json& v, std::size_t k) { in_us(v, f[k]); });
  if (design.size() == 2 && r.contains("edges") && r["edges"].is_array())
    for (json& e : r["edges"])
      if (e.is_object() && e.contains("along") && e["along"].is_string()) e["along"] = units::named_us_spelling(e["along"].get<std::string>());
}

void integer_values(json& r) {
  if (!r.is_object() || !r.contains("design") || !r["design"].is_array()) return;
  std::array<bool, 2> integer{false, false};
  for (std::size_t k = 0; k < r["design"].size() && k < 2; ++k) {
    json& d = r["design"][k];
    integer[k] = d.value("integer", false);
    if (integer[k])
      for (const char* m : {"from", "to", "nominal"})
        if (d.contains(m) && d[m].is_number()) d[m] = std::llround(d[m].get<double>());
  }
  if (integer[0] || integer[1])
    each_variable_value(r, [&](json& v, std::size_t k) {
      if (integer[k] && std::isfinite(v.get<double>())) v = std::llround(v.get<double>());
    });
}

void margin_figures_to_us(json& figures) {
  if (!figures.is_object()) return;
  const double f = us_unit_of(figures.value("variable", json()));
  for (const char* k : {"flown_value", "lower_limit", "upper_limit", "open_range_end"})
    if (figures.contains(k)) in_us(figures[k], f);
}

}  // namespace rollres::api::envelope

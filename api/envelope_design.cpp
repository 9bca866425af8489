// Applying a design variable to a wire case (api/json_envelope.hpp): the parts of the case
// each change touches are found here and written back; the arithmetic is
// core/envelope_changes.hpp. A value is written only where it changed, so that at the
// nominal value the case stays as it was, bit for bit (and integers stay integers).
#include <cmath>

#include "api/json_envelope.hpp"
#include "api/json_trajectory.hpp"
#include "core/stages.hpp"

namespace rollres::api::envelope {
namespace {

namespace ce = core::envelope;

void set(json& slot, double v) {
  if (!(slot.is_number() && slot.get<double>() == v)) slot = v;
}

json* find(json& request, const char* pointer) {
  const json::json_pointer p(pointer);
  return request.contains(p) ? &request.at(p) : nullptr;
}

core::StageMass read_mass(const json& j) {
  return {j.value("mass_kg", std::nan("")), j.value("pitch_inertia_kg_m2", 0.0), j.value("roll_inertia_kg_m2", 0.0),
          j.value("x_cg_m", 0.0)};
}

// Writes a body's mass properties back; a mass the case leaves derived (a burnt-out mass
// that follows from the specific impulse) stays derived.
void write_mass(json& j, const core::StageMass& m) {
  if (j.contains("mass_kg")) set(j["mass_kg"], m.mass_kg);
  set(j["pitch_inertia_kg_m2"], m.pitch_inertia_kg_m2);
  set(j["roll_inertia_kg_m2"], m.roll_inertia_kg_m2);
  set(j["x_cg_m"], m.x_cg_m);
}

// Every row of vehicle.mass through `change`.
template <class F>
void each_mass_row(json& request, F&& change) {
  json* m = find(request, "/vehicle/mass");
  if (!m) return;
  json &mass = (*m)["mass_kg"], &pitch = (*m)["pitch_inertia_kg_m2"], &roll = (*m)["roll_inertia_kg_m2"], &x = (*m)["x_cg_m"];
  for (std::size_t i = 0; i < mass.size(); ++i) {
    core::StageMass row{mass[i].get<double>(), pitch[i].get<double>(), roll[i].get<double>(), x[i].get<double>()};
    row = change(row);
    set(mass[i], row.mass_kg), set(pitch[i], row.pitch_inertia_kg_m2), set(roll[i], row.roll_inertia_kg_m2), set(x[i], row.x_cg_m);
  }
}

// Each stage's loaded and burnt-out properties through change(stage index, body). A burnt-out
// mass left to the specific impulse is taken from the stage model (loaded less propellant).
template <class F>
void each_stage_mass(json& request, F&& change) {
  json* g = find(request, "/trajectory/generate");
  if (!g || !g->contains("stages")) return;
  Errors errors;
  std::vector<double> propellant;
  {
    Reader r(*g, "/trajectory/generate", errors);
    const core::TrajectorySpec spec = read_trajectory_spec(r);
    r.finish();
    if (errors.empty()) {
      const core::StageModel model(spec.stages);
      for (std::size_t i = 0; i < spec.stages.size(); ++i) propellant.push_back(model.propellant_kg(i));
    }
  }
  errors.throw_if_any("the stages cannot take the change");
  json& stages = (*g)["stages"];
  for (std::size_t i = 0; i < stages.size(); ++i) {
    json &loaded = stages[i]["loaded"], &burnt = stages[i]["burnt_out"];
    const core::StageMass before = read_mass(loaded);
    write_mass(loaded, change(i, before));
    core::StageMass b = read_mass(burnt);
    if (!burnt.contains("mass_kg")) b.mass_kg = before.mass_kg - propellant[i];
    write_mass(burnt, change(i, b));
  }
}

void add_payload(json& request, const Variable& v, double value) {
  const double dm = value - v.included;
  const ce::PointMass p{dm, v.station_m, dm * v.pitch_gyration_radius_m * v.pitch_gyration_radius_m,
                        dm * v.roll_gyration_radius_m * v.roll_gyration_radius_m};
  each_mass_row(request, [&](const core::StageMass& m) { return ce::with_point_mass(m, p); });
  each_stage_mass(request, [&](std::size_t i, const core::StageMass& m) { return v.stage && i == *v.stage ? ce::with_point_mass(m, p) : m; });
  json* blocks = find(request, "/vehicle/structure/blocks");
  if (!blocks) return;
  // The block whose extent holds the station takes the payload; otherwise a new point block.
  for (json& b : *blocks) {
    const double half = 0.5 * b.value("length_m", 0.0), x = b.value("x_m", 0.0);
    if (std::fabs(v.station_m - x) <= half + 1e-9 * std::max(1.0, std::fabs(x))) {
      const ce::PointMass merged = p;
      core::flex::MassBlock mb;
      mb.mass_kg = b.value("mass_kg", 0.0), mb.x_m = x;
      mb.pitch_inertia_kg_m2 = b.value("pitch_inertia_kg_m2", 0.0), mb.roll_inertia_kg_m2 = b.value("roll_inertia_kg_m2", 0.0);
      mb = ce::with_point_mass(mb, merged);
      set(b["mass_kg"], mb.mass_kg), set(b["x_m"], mb.x_m);
      set(b["pitch_inertia_kg_m2"], mb.pitch_inertia_kg_m2), set(b["roll_inertia_kg_m2"], mb.roll_inertia_kg_m2);
      return;
    }
  }
  if (dm > 0)
    blocks->push_back({{"mass_kg", dm}, {"x_m", v.station_m}, {"pitch_inertia_kg_m2", p.pitch_inertia_kg_m2},
                       {"roll_inertia_kg_m2", p.roll_inertia_kg_m2}});
}

void shift_all(json* array, const char* key, const ce::Lengthening& l) {
  if (!array || !array->is_array()) return;
  for (json& e : *array)
    if (e.contains(key)) set(e[key], ce::shifted(e[key].get<double>(), l));
}

void shift(json* slot, const ce::Lengthening& l) {
  if (slot && slot->is_number()) set(*slot, ce::shifted(slot->get<double>(), l));
}

void lengthen_structure(json& request, const ce::Lengthening& l) {
  json* s = find(request, "/vehicle/structure");
  if (!s) return;
  shift_all(find(request, "/vehicle/structure/segments"), "x_start_m", l);
  shift_all(find(request, "/vehicle/structure/segments"), "x_end_m", l);
  shift_all(find(request, "/vehicle/structure/blocks"), "x_m", l);
  shift_all(find(request, "/vehicle/structure/joints"), "x_m", l);
  if (json* nf = find(request, "/vehicle/structure/normal_force_distribution/x_m"))
    for (json& x : *nf) set(x, ce::shifted(x.get<double>(), l));
  shift(find(request, "/vehicle/structure/trim_station_m"), l);
  const ce::PointMass sec = ce::section(l);
  if (sec.mass_kg > 0 && s->contains("blocks"))
    (*s)["blocks"].push_back({{"mass_kg", sec.mass_kg}, {"x_m", sec.x_m}, {"length_m", l.added_m},
                              {"pitch_inertia_kg_m2", sec.pitch_inertia_kg_m2}, {"roll_inertia_kg_m2", sec.roll_inertia_kg_m2}});
}

void lengthen(json& request, const Variable& v, double value) {
  ce::Lengthening l = v.lengthening;
  l.added_m = value - v.included;
  auto carrier = [&](const core::StageMass& m) {
    try {
      return ce::lengthened_carrier(m, l);
    } catch (const std::invalid_argument& e) {
      throw ApiError(ErrorCode::invalid_case, std::string("payload_length_m: ") + e.what(), {{"/design", e.what()}});
    }
  };
  each_mass_row(request, carrier);
  each_stage_mass(request, [&](std::size_t i, const core::StageMass& m) { return v.stage && i == *v.stage ? carrier(m) : ce::shifted(m, l); });
  shift_all(find(request, "/trajectory/generate/stages"), "nozzle_x_m", l);
  shift(find(request, "/vehicle/propulsion/nozzle_x_m"), l);
  if (json* aero = find(request, "/vehicle/aero"))
    for (std::size_t i = 0; i < (*aero)["x_cp_m"].size(); ++i)
      set((*aero)["x_cp_m"][i], ce::lengthened_x_cp((*aero)["x_cp_m"][i].get<double>(), (*aero)["c_n_alpha_per_rad"][i].get<double>(), l));
  if (json* g = find(request, "/vehicle/geometry")) {
    if (g->contains("length_m") && l.added_m != 0) set((*g)["length_m"], (*g)["length_m"].get<double>() + l.added_m);
    shift_all(find(request, "/vehicle/geometry/transitions"), "x_m", l);
    shift_all(find(request, "/vehicle/geometry/fins"), "root_le_x_m", l);
  }
  lengthen_structure(request, l);
}

// The structure's joints as core::envelope::place_joints leaves them, each written from the
// wire joint it keeps or copies (kept joints stay bit for bit; a copy takes a new station
// and name).
void set_joints(json& request, double value) {
  json& s = request.at("/vehicle/structure"_json_pointer);
  if (!s.contains("joints") || !s["joints"].is_array()) s["joints"] = json::array();
  json& joints = s["joints"];
  const long count = std::lround(value);
  if (count == static_cast<long>(joints.size())) return;
  core::flex::Structure st;
  for (const json& seg : s.value("segments", json::array()))
    st.segments.push_back({seg.value("x_start_m", 0.0), seg.value("x_end_m", 0.0)});
  for (const json& j : joints) st.joints.push_back({j.value("name", std::string()), j.value("x_m", 0.0)});
  std::vector<ce::PlacedJoint> placed;
  try {
    placed = ce::place_joints(st, static_cast<int>(count));
  } catch (const std::invalid_argument& e) {
    throw ApiError(ErrorCode::invalid_case, std::string("joint_count: ") + e.what(), {{"/design", e.what()}});
  }
  json next = json::array();
  for (const ce::PlacedJoint& p : placed) {
    json w = joints[p.source];
    if (p.added) {
      w["name"] = p.joint.name;
      w["x_m"] = p.joint.x_m;
    }
    next.push_back(std::move(w));
  }
  joints = std::move(next);
}

}  // namespace

void apply(json& request, const Variable& v, double value) {
  switch (v.kind) {
    case Kind::pointer: {
      json& slot = request.at(json::json_pointer(v.name));
      if (v.axis.integer) {
        if (!(slot.is_number() && slot.get<double>() == value)) slot = static_cast<long>(std::lround(value));
      } else {
        set(slot, value);
      }
      return;
    }
    case Kind::payload_mass: add_payload(request, v, value); return;
    case Kind::payload_length: lengthen(request, v, value); return;
    case Kind::joint_count: set_joints(request, value); return;
  }
}

}  // namespace rollres::api::envelope

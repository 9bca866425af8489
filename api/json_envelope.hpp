// The design variables of POST /v1/envelope on the wire (openapi.yaml EnvelopeVariable), and
// their application to a wire case (docs/physics.md §13). Internal to api/.
//
// A variable is one of:
// - a JSON Pointer to a number of the case ("/vehicle/fins/cant_deg"); the case's own value is
//   the nominal; the ends of the range must give a case the readers accept (the schema's
//   bounds for that field, and every rule across fields);
// - "payload_mass_kg": the total mass of a payload at `station_m`, of which `included_kg` is
//   already in the case; the difference joins every mass description of the case by the
//   parallel-axis theorem (core/envelope_changes.hpp): the mass table's rows, the stage that
//   carries the payload (both its loaded and burnt-out properties), and the structure's
//   blocks;
// - "payload_length_m": the length of the forward body at a cut (`station_m`), of which
//   `included_m` is in the case; the difference lengthens the body there: every station aft
//   of the cut moves aft (stages, mass table, nozzle, c.p., geometry, structure), the aft
//   body's mass moves with it, and the added section's mass joins the body;
// - "joint_count": the structure's joints, added in the longest bays or removed where they
//   are closest (core::envelope::with_joint_count).
// At its nominal value a variable leaves the case unchanged bit for bit.
#pragma once

#include <optional>
#include <string>

#include "api/json_reader.hpp"
#include "core/envelope.hpp"
#include "core/envelope_changes.hpp"

namespace rollres::api::envelope {

enum class Kind { pointer, payload_mass, payload_length, joint_count };

struct Variable {
  Kind kind = Kind::pointer;
  std::string name;  // the wire `variable`: the pointer, or the change's name
  core::envelope::Axis axis;
  double included = 0.0;  // payload_mass_kg: included_kg; payload_length_m: included_m
  double station_m = 0.0;
  // payload_mass_kg: the payload's own inertias are m k^2 with these radii of gyration.
  double pitch_gyration_radius_m = 0.0, roll_gyration_radius_m = 0.0;
  std::optional<std::size_t> stage;  // the stage that carries it (generated trajectories)
  core::envelope::Lengthening lengthening;  // payload_length_m; added_m is set per value
};

// Reads request["design"] (an object, or an array of one or two objects) against the case of
// `request`, recording every error with its pointer; returns the canonical array (every
// default filled in).
json read_design(const json& request, Errors& errors);
// A canonical entry (from read_design) as a Variable.
Variable variable(const json& canonical_entry);
// Sets the variable to `value` in the wire case of `request` (its vehicle, asymmetries and
// trajectory members). Throws ApiError(invalid_case) when the change cannot be made there.
void apply(json& request, const Variable& v, double value);

// US customary results (docs/service.md "Units"): the values of the design variables in an
// envelope result (crossings, holds, nominal, curve; 2-D: grid, edges, boundary), and the
// flown value and limits of an envelope_margin criterion's figures, divided by the unit of
// the variable they are values of (units::named_si_rule of its name); called before
// units::result_to_us, which renames the design members themselves.
void result_values_to_us(json& envelope_result);
// The values of an integer variable (joint_count, /vehicle/fins/count) as JSON integers, in
// the design echo and everywhere result_values_to_us converts (so the CSV prints 12, not 12.0).
void integer_values(json& envelope_result);
void margin_figures_to_us(json& envelope_margin_figures);

}  // namespace rollres::api::envelope

// The FLEXCOR structure (vehicle.structure) and the fin structure (vehicle.fin_structure)
// on the wire, to core types. Angles in degrees on the wire (slop_deg), radians in the core.
#pragma once

#include <optional>

#include "api/json_reader.hpp"
#include "core/fins/fin_aeroelastic.hpp"
#include "core/fins/multicell_torsion.hpp"
#include "core/fins/torque_box.hpp"
#include "core/flex/fin_coupling.hpp"
#include "core/flex/structure.hpp"

namespace rollres::api {

// Reads request["vehicle"]["structure"] (required when `required`); records every error,
// then core::flex::validate's rules once the shapes are right.
std::optional<core::flex::Structure> read_structure(const json& request, Errors& errors, bool required);

struct FinStructure {
  core::fins::FinPlanform planform;
  core::fins::TorqueBox box;
  std::optional<core::fins::CellSection> cells;
  double shear_modulus_pa = 0.0;  // 0: no flutter estimate
  double torsion_constant_m4 = 0.0;  // from the cells when given
};
// Reads request["vehicle"]["fin_structure"]; `reference_diameter_m` gives the default
// body radius at the fin root.
std::optional<FinStructure> read_fin_structure(const json& request, Errors& errors, bool required,
                                               double reference_diameter_m);
// The fins as FLEXCOR couples them to the body (planform and torque-box stiffness).
core::flex::FinCoupling fin_coupling(const FinStructure& f);

}  // namespace rollres::api

#include "api/json_flex_options.hpp"

namespace rollres::api {

void read_flex_model_options(Reader& o, core::flex::FlexOptions& f, json& echo) {
  f.beam.min_elements = static_cast<int>(o.integer("min_elements", f.beam.min_elements, 4, kMaxFlexMeshElements));
  const long modes = o.integer("elastic_modes", 40, 0, kMaxFlexElasticModes);
  f.elastic_modes = modes == 0 ? kMaxFlexElasticModes : static_cast<int>(modes);
  f.slop = o.boolean("slop", true);
  f.centrifugal = o.boolean("centrifugal", true);
  f.aero_stiffness = o.boolean("aero_stiffness", true);
  f.follower_thrust = o.boolean("follower_thrust", true);
  f.geometric_stiffness = o.boolean("geometric_stiffness", false);
  f.max_slop_iterations = static_cast<int>(o.integer("max_slop_iterations", f.max_slop_iterations, 1, 10000));
  echo["min_elements"] = f.beam.min_elements;
  echo["elastic_modes"] = modes;
  echo["slop"] = f.slop;
  echo["centrifugal"] = f.centrifugal;
  echo["aero_stiffness"] = f.aero_stiffness;
  echo["follower_thrust"] = f.follower_thrust;
  echo["geometric_stiffness"] = f.geometric_stiffness;
  echo["max_slop_iterations"] = f.max_slop_iterations;
}

void check_flex_mesh(const core::flex::Structure& s, const core::flex::FlexOptions& f, double diameter_m,
                     double nozzle_x_m, Errors& errors, const std::string& pointer) {
  if (s.segments.empty() || !(s.length_m() > 0)) return;  // the structure's own errors say why
  const int n = core::flex::FlexModel::mesh_elements(s, f, diameter_m, nozzle_x_m);
  if (n > kMaxFlexMeshElements)
    errors.add(pointer, "gives a mesh of " + std::to_string(n) + " elements with the structure's " +
                            std::to_string(s.joints.size()) + " joints, " + std::to_string(s.blocks.size()) +
                            " blocks and " + std::to_string(s.segments.size()) + " segments; the limit is " +
                            std::to_string(kMaxFlexMeshElements) + ": lower min_elements or merge blocks");
}

void read_flex_pass_options(Reader& o, core::flex::IterationOptions& it, json& echo) {
  it.max_passes = static_cast<int>(o.integer("max_passes", it.max_passes, 1, kMaxFlexPasses));
  it.convergence_fraction = o.number("convergence_fraction", it.convergence_fraction, Range::closed(1e-9, 1.0));
  it.relaxation = o.number("relaxation", it.relaxation, Range::above_to(0.0, 1.0));
  echo["max_passes"] = it.max_passes;
  echo["convergence_fraction"] = it.convergence_fraction;
  echo["relaxation"] = it.relaxation;
}

}  // namespace rollres::api

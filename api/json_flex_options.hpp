// FLEXCOR's model and pass options on the wire: the options of /v1/flex, and
// options.flexcor of /v1/contours' elastic variant. Each read value is echoed.
#pragma once

#include "api/json_reader.hpp"
#include "core/flex/aeroelastic.hpp"
#include "core/flex/iteration.hpp"

namespace rollres::api {

// Bounds on FLEXCOR's work. The modes' eigensolution and the critical-value eigenproblems
// are dense, n^3 in the mesh's DOFs and in the modes kept, and cannot be interrupted by a
// cancellation: these caps keep each of them to about a second (400 elements: 3 s for the
// modes of a distributed-mass beam with ~800 DOFs on a loaded 2-core machine; 200 modes:
// 0.05 s per critical value), and the cancel flag is read between them.
inline constexpr int kMaxFlexMeshElements = 400;
inline constexpr int kMaxFlexElasticModes = 200;

// min_elements, elastic_modes, slop, centrifugal, aero_stiffness, follower_thrust,
// geometric_stiffness, max_slop_iterations.
void read_flex_model_options(Reader& o, core::flex::FlexOptions& f, json& echo);
// The mesh the options give for the structure must have at most kMaxFlexMeshElements
// elements (its breaks at joints, blocks and load points add to min_elements): otherwise an
// error at `pointer` (the options' min_elements).
void check_flex_mesh(const core::flex::Structure& s, const core::flex::FlexOptions& f, double diameter_m,
                     double nozzle_x_m, Errors& errors, const std::string& pointer);
// The most FLEXCOR passes of an RPM-FLEXCOR iteration (options.max_passes; a check's
// flex_cg_tolerance_margin pass).
constexpr long kMaxFlexPasses = 20;
// max_passes, convergence_fraction, relaxation.
void read_flex_pass_options(Reader& o, core::flex::IterationOptions& it, json& echo);

}  // namespace rollres::api

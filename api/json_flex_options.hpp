// FLEXCOR's model and pass options on the wire: the options of /v1/flex, and
// options.flexcor of /v1/contours' elastic variant. Each read value is echoed.
#pragma once

#include "api/json_reader.hpp"
#include "core/flex/aeroelastic.hpp"
#include "core/flex/iteration.hpp"

namespace rollres::api {

// min_elements, elastic_modes, slop, centrifugal, aero_stiffness, follower_thrust,
// geometric_stiffness, max_slop_iterations.
void read_flex_model_options(Reader& o, core::flex::FlexOptions& f, json& echo);
// max_passes, convergence_fraction, relaxation.
void read_flex_pass_options(Reader& o, core::flex::IterationOptions& it, json& echo);

}  // namespace rollres::api

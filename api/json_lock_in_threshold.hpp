// The /v1/lock-in-threshold request on the wire: the case, the family of c.g.-offset
// orientations (relative to the static trim direction), the search's options, the options of
// every motion run (options.motion, the /v1/motion reader) and of the steady tolerance it is
// compared with (options.cg_tolerance, the /v1/cg-tolerance reader).
#pragma once

#include <optional>
#include <vector>

#include "api/json_case.hpp"
#include "api/json_reader.hpp"
#include "core/cg_tolerance.hpp"
#include "core/lock_in_threshold.hpp"

namespace rollres::api {

struct ThresholdRequest {
  core::Case c;  // its c.g. offset set to 0: the search sets each run's
  core::AeroModel model = core::AeroModel::linear;
  std::vector<double> orientations_rad;     // relative to the trim direction
  core::ThresholdOptions search;            // start_offset_m: set per shard (the steady tolerance)
  std::optional<double> start_offset_m;     // given; else the steady tolerance, else max / 64
  std::optional<double> alpha_t_limit_rad;  // given: a run over it fails (and stops there)
  core::CgToleranceOptions steady;
};

// Reads and validates the request; `echo` receives the options used (every default filled
// in). Throws ApiError(invalid_case) naming every offending field.
ThresholdRequest read_threshold_request(const json& request, json* echo_out);

// The search options of a threshold (relative_tolerance, offsets, growth, alpha_t_limit_deg,
// motion) from an options object, for the threshold and the contours' verify.mode threshold.
void read_threshold_search(Reader& o, const core::Case& c, bool case_ok, const CommonOptions& common,
                           ThresholdRequest& out, json& echo);

}  // namespace rollres::api

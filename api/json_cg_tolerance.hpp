// The c.g.-tolerance options on the wire (read by /v1/cg-tolerance and /v1/contours).
#pragma once

#include "api/json_case.hpp"
#include "api/json_reader.hpp"
#include "core/cg_tolerance.hpp"

namespace rollres::api {

struct CgRequest {
  core::Case c;
  core::AeroModel model = core::AeroModel::linear;
  core::CgToleranceOptions options;
};

// Reads the c.g.-tolerance members of an options object (gamma_family_deg, criterion,
// window, times_s, ...) and writes the values used into `echo`. `case_ok`: the case read
// without errors, so its trajectory span can bound the times.
core::CgToleranceOptions read_cg_tolerance_options(Reader& options, const core::Case& c, bool case_ok,
                                                   const CommonOptions& common, json& echo);

// options.gamma_family_deg (default: five orientations over one fin period 360/N, {0} without
// fins), echoed in degrees; returned in radians. Read by /v1/cg-tolerance, /v1/contours and
// /v1/flex (its iteration's delcg tolerance), so that the three give one rigid tolerance.
std::vector<double> read_gamma_family(Reader& options, const core::Case& c, json& echo);

// options.dcg_form ("self_trim", the default, or "seed_linear"), echoed as "dcg_form".
// Read by /v1/cg-tolerance, /v1/contours (options.cg_tolerance) and /v1/flex.
core::DcgForm read_dcg_form(Reader& options, json& echo);

// The whole /v1/cg-tolerance request. Throws ApiError(invalid_case) with every offending field.
CgRequest read_cg_request(const json& request, json* echo_out);

}  // namespace rollres::api

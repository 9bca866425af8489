// Design checks (POST /v1/checks, `rollres check design.json`): a case plus criteria in,
// pass / fail / unavailable per criterion with its figures out. Internal to api/ and the CLI.
//
// Each criterion names the analysis it needs; that analysis runs through the same facade the
// server uses (api::plan + api::run_shard + api::combine). A criterion whose analysis is not
// implemented, failed, or did not give the figure it needs is "unavailable", which fails the
// check: never a pass by default.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace rollres::api::checks {

using json = nlohmann::json;

// The analysis a criterion kind needs ("motion", "cg-tolerance", "fins/stiffness", "flex", ...).
const char* analysis_for(const std::string& kind);

// Whether a normalized criterion's analysis reads vehicle.structure (the FLEXCOR model:
// /v1/flex, the elastic variant of /v1/contours): flex_cg_tolerance_margin's does, so a design
// variable that changes only the structure (joint_count) moves only that criterion.
bool reads_structure(const json& criterion);

// The sentence of an envelope_margin outcome, made from its figures alone (flown_value,
// flown_holds, margin_fraction, open_range_end, variable), so that figures converted to US
// units (api/json_envelope.hpp margin_figures_to_us) say it in them.
std::string envelope_margin_message(const json& figures);

// Evaluates one normalized criterion against the combined result of its analysis (or an
// "unavailable" reason when the analysis gave none). Returns
// {name, kind, analysis, status: pass|fail|unavailable, message, figures}.
json evaluate(const json& criterion, const json* analysis_result, const std::string& unavailable_reason);

// The criterion's margin, from an outcome of evaluate(): positive where it passes, in the
// criterion's own terms (max_alpha_t: the limit less the peak, deg; cg_tolerance_margin and
// flex_cg_tolerance_margin: the margin factor less the required factor; fin_divergence_margin: the margin less the required
// margin; envelope_margin: the flown value's fraction inside its limit less the required
// fraction; max_lock_in_probability: the allowed probability less the gated upper bound).
// nullopt for a criterion without a graded figure (no_lock_in is a verdict) or an
// outcome without the figure (unavailable, or a pass with no number, e.g. no resonance).
std::optional<double> margin(const json& outcome);

// JUnit XML for a combined checks result: one testsuite, one testcase per criterion;
// "fail" is a <failure>, "unavailable" an <error>.
std::string junit_xml(const json& checks_result, const std::string& suite_name);

// A human-readable table of the criteria (for the CLI's standard error).
std::string text_summary(const json& checks_result);

}  // namespace rollres::api::checks

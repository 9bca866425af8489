// The facade's shard and combination steps on JSON values (api/dispatch.hpp's run_shard and
// combine are these, written as text). For an analysis that runs another inside its own
// shard (the checks run motion, flex, ...): the same result, without writing each shard and
// the combined result as JSON text and reading it back.
#pragma once

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/dispatch.hpp"

namespace rollres::api {

// One shard's result, its non-finite numbers refused (warnings say where).
nlohmann::json shard_value(const Plan& plan, std::size_t index, const RunContext& ctx);
// The combined result with its provenance (null entries for shards not done); with
// embed_plots, options.plots' SVG as its `plots` member.
nlohmann::json combined_value(const Plan& plan, std::vector<nlohmann::json> shards, bool partial, bool embed_plots);

}  // namespace rollres::api

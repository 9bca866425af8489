// The request of POST /v1/monte-carlo (docs/service.md, "Monte Carlo"): the case, the motion
// options of every run (api/json_motion_options.hpp), and options.dispersions, samples, seed,
// sampling, shard_size, confidence, exceedance_alpha_t_deg and listed_samples. Degrees on the wire, radians in
// core (units.hpp); the echo keeps the wire values with every default filled in.
#pragma once

#include <cstdint>

#include "api/json_case.hpp"
#include "api/json_reader.hpp"
#include "core/monte_carlo.hpp"
#include "core/motion.hpp"

namespace rollres::api {

inline constexpr long kMaxMonteCarloSamples = 1'000'000;
inline constexpr long kDefaultMonteCarloShard = 250;
inline constexpr long kMaxListedSamples = 10'000;  // options.listed_samples: the result's bound

struct MonteCarloRequest {
  core::Case c;
  core::AeroModel model = core::AeroModel::linear;
  core::MotionOptions motion;
  core::mc::Dispersions dispersions;
  long samples = 1000;
  std::uint64_t seed = 1;
  core::mc::Sampling sampling = core::mc::Sampling::random;
  long shard_size = kDefaultMonteCarloShard;
  double confidence = 0.95;
  double exceedance_alpha_t_rad = 0.0;  // default: the run's alpha_T limit
  long listed_samples = 1000;           // samples listed in the result (the CSV has them all)
};

// Reads and validates the request; fills `echo` (when given) with the options used. Throws
// ApiError(invalid_case) naming every offending field.
MonteCarloRequest read_monte_carlo_request(const json& request, json* echo);

// options.dispersions alone, into `out` (echoed with defaults into `echo`).
void read_dispersions(Reader& dispersions, core::mc::Dispersions& out, json& echo);

}  // namespace rollres::api

// Monte Carlo lock-in probability (docs/physics.md §12): the build tolerances as
// distributions, applied to a case to give sample i, and the motion run of each sample.
//
// Sample i is a pure function of (seed, i): its unit point comes from a counter-based
// generator (a keyed hash of (seed, i, dimension)) or from the Sobol sequence with a
// seed-derived digital shift, never from a stream shared between samples, so a shard, a
// resumed job or another replica computes the same sample bit for bit. The statistics of
// the ensemble are in core/monte_carlo_stats.hpp.
//
// Thread safety: plain values and pure functions, except UnitSampler (one per thread).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/flight_condition.hpp"
#include "core/monte_carlo_stats.hpp"
#include "core/motion.hpp"
#include "core/rule.hpp"

namespace rollres::core::mc {

// A scalar distribution, sampled by its inverse CDF at a unit point u in (0, 1).
struct Distribution {
  enum class Kind { fixed, normal, uniform };
  Kind kind = Kind::fixed;
  double value = 0.0;                // fixed
  double mean = 0.0, sigma = 0.0;    // normal
  std::optional<double> lower, upper;  // normal: truncated to [lower, upper] when given
  double low = 0.0, high = 0.0;      // uniform on [low, high]

  static Distribution fixed_at(double v);
  static Distribution normal_of(double mean, double sigma, std::optional<double> lower = {},
                                std::optional<double> upper = {});
  static Distribution uniform_on(double low, double high);

  // The quantile at u (0 < u < 1). A truncated normal maps u into [F(lower), F(upper)].
  double at(double u) const;
  bool is_fixed() const { return kind == Kind::fixed || (kind == Kind::uniform && low == high); }
};
// sigma >= 0; low <= high; lower < upper, and the truncation keeps some probability.
Issues validate(const Distribution& d, const std::string& prefix);

// A lateral (complex) quantity: a magnitude with an orientation (default uniform over a
// turn), or its y and z components. Added to the case's own value (docs/physics.md §1).
struct VectorDispersion {
  enum class Form { polar, axes };
  Form form = Form::polar;
  Distribution magnitude, orientation_rad;  // polar
  Distribution y, z;                        // axes
};

// Fin cant per fin: the mean cant plus each fin's misalignment (independent, alike). The
// roll drive follows the mean of the fin cants; the uneven part adds a trim
//   C_m0 e^{i theta_m} += trim_c_m0_per_rad * sum_k e_k i e^{i phi_k}
// (phi_k the roll angle of fin k: the fin's normal force is along i e^{i phi_k} for a
// positive cant, and the trim it causes is in its direction).
struct FinCantDispersion {
  std::optional<Distribution> mean_cant_rad;  // none: the case's cant
  Distribution misalignment_rad;              // per fin
  double trim_c_m0_per_rad = 0.0;             // C_m0 per rad of one fin's misalignment
};

// Scale factors of the mass properties and the linear aerodynamics (every table entry).
enum class Scale { mass, pitch_inertia, roll_inertia, x_cg, c_n_alpha, c_l_delta, c_lp, x_cp };
inline constexpr int kScaleCount = 8;
const char* to_string(Scale s);  // the wire name, e.g. "mass_scale"

struct Dispersions {
  std::optional<VectorDispersion> cg_offset_m;
  std::optional<FinCantDispersion> fin_cant;
  std::optional<VectorDispersion> thrust_misalignment_rad;
  std::optional<VectorDispersion> nozzle_offset_m;
  std::optional<VectorDispersion> c_m0;
  std::optional<Distribution> scale[kScaleCount];
};

// One dispersed scalar: its name on the wire ("cg_offset.magnitude_m", "fin_cant.misalignment_deg[2]",
// "mass_scale") and its distribution. Angles are radians here; `angle` says the wire shows degrees.
struct Input {
  std::string name;
  Distribution distribution;
  bool angle = false;
};
// The dispersed scalars in their fixed order (one dimension of the unit point each).
std::vector<Input> inputs(const Dispersions& d, int fin_count);

enum class Sampling { random, sobol };
const char* to_string(Sampling s);

// The counter-based generator: a unit value in (0, 1) from (seed, i, dimension), the one
// hash of this file (SplitMix64's finalizer, keyed by the seed).
double hashed_unit(std::uint64_t seed, std::uint64_t index, std::uint64_t dimension);

// Unit points of the samples: independent hashed values (random), or point i of the Sobol
// sequence (Boost's, Joe-Kuo direction numbers) XORed with a random digital shift drawn from
// the seed. A digital shift is not Owen scrambling: it keeps the net's structure and only
// moves it. Not thread-safe (the Sobol engine's state): one per thread.
class UnitSampler {
 public:
  UnitSampler(Sampling sampling, std::uint64_t seed, std::size_t dimensions);
  ~UnitSampler();
  UnitSampler(const UnitSampler&) = delete;
  UnitSampler& operator=(const UnitSampler&) = delete;
  // u[0..dimensions) of sample `index`.
  void point(std::uint64_t index, double* u);
  std::size_t dimensions() const { return dimensions_; }

 private:
  struct Sobol;
  Sampling sampling_;
  std::uint64_t seed_;
  std::size_t dimensions_;
  std::unique_ptr<Sobol> sobol_;
  std::vector<std::uint64_t> shift_;
};

// The values of the inputs at sample `index` (in inputs() order).
std::vector<double> sample_values(const std::vector<Input>& in, UnitSampler& sampler, std::uint64_t index);

// The case of one sample: the nominal case with `values` (in inputs() order) applied.
Case apply(const Case& nominal, const Dispersions& d, const std::vector<double>& values);

enum class Outcome { locked_in, passes_through, no_resonance, limit_exceeded, integrator_failed, invalid_sample };
inline constexpr int kOutcomeCount = 6;
const char* to_string(Outcome o);

struct SampleResult {
  Outcome outcome = Outcome::no_resonance;
  double peak_alpha_t_rad = 0.0;
  double time_near_resonance_s = 0.0;
  // The smallest |p|/p_res over the integrator's internal steps from the first arrival at
  // resonance on (LockInSummary::min_ratio_after_resonance: how far the spin fell back below
  // it), whatever the output rows; NaN when the spin never reached resonance.
  double min_p_over_p_res_after_resonance = 0.0;
  long steps = 0;
  std::string message;  // why, for integrator_failed and invalid_sample
};

// The motion run of one sample case. A sampled case that breaks a rule of the case model
// is invalid_sample (its first broken rule in message), never a run.
SampleResult run_sample(const Case& c, AeroModel model, const MotionOptions& options);

// Whether a sample has a verdict (every outcome but integrator_failed and invalid_sample).
bool evaluated(Outcome o);

// The ensemble's statistics (core/monte_carlo_stats.hpp), over the samples with a verdict.
struct EnsembleSummary {
  long samples = 0;
  long outcome_counts[kOutcomeCount] = {};  // by Outcome
  long evaluated = 0;           // samples with a verdict: the denominator
  long locked_in = 0;
  double probability = 0.0;     // locked_in / evaluated (NaN when none was evaluated)
  Interval wilson, clopper_pearson;
  // Wilson's upper bound with every failed or invalid sample counted as a lock-in: the bound
  // a design is gated on (no failed run can hide a lock-in).
  double upper_counting_failures = 1.0;
  long exceeding = 0;           // evaluated samples whose peak alpha_T >= exceedance_alpha_t_rad
  double exceedance_probability = 0.0;
  Interval exceedance_wilson;
  std::vector<std::pair<double, double>> peak_alpha_t_quantiles_rad;  // (q, value)
  double peak_alpha_t_mean_rad = 0.0, peak_alpha_t_max_rad = 0.0;
  std::vector<ConvergencePoint> convergence;  // of the lock-in estimate, samples in index order
  std::vector<Driver> drivers;                // the non-fixed inputs, sorted
};
// `values[i]` are sample i's input values (inputs() order); results and values in index order.
EnsembleSummary summarize(const std::vector<SampleResult>& results, const std::vector<Input>& in,
                          const std::vector<std::vector<double>>& values, double confidence,
                          double exceedance_alpha_t_rad);

}  // namespace rollres::core::mc

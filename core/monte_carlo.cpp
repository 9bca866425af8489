#include "core/monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include <boost/math/distributions/normal.hpp>
#include <boost/random/sobol.hpp>

#include "core/units.hpp"

namespace rollres::core::mc {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
// A truncation must keep at least this much of the normal's probability.
constexpr double kMinTruncatedMass = 1e-9;

double std_normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// The standard normal quantile at v in (0, 1).
double std_normal_quantile(double v) {
  const double tiny = std::numeric_limits<double>::min();
  v = std::clamp(v, tiny, 1.0 - std::numeric_limits<double>::epsilon() / 2);
  return boost::math::quantile(boost::math::normal_distribution<double>(), v);
}

// SplitMix64's finalizer (Steele, Lea and Flood 2014): a bijection of 64-bit words.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t hashed_bits(std::uint64_t seed, std::uint64_t index, std::uint64_t dimension) {
  return mix(mix(mix(seed) ^ index) ^ dimension);
}

// The top 53 bits of a word as a unit value, centred in its cell: in (0, 1), never 0 or 1.
double unit_of(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

// The digital shift of dimension d: the hash at an index no sample uses.
constexpr std::uint64_t kShiftIndex = ~std::uint64_t{0};

// The drawn quantities of one sample. draw() is the one walk over the dispersions: it fixes
// the order of the inputs (inputs()) and the meaning of each value (apply()).
struct Drawn {
  std::optional<cplx> cg_offset_m, thrust_misalignment_rad, nozzle_offset_m, c_m0;
  std::optional<double> mean_cant_rad;
  std::vector<double> misalignment_rad;  // per fin
  std::optional<double> scale[kScaleCount];
};

// value_of(name, distribution, angle) gives each dispersed scalar, in order.
template <class ValueOf>
std::optional<cplx> draw_vector(const std::optional<VectorDispersion>& v, const std::string& base, const char* unit,
                                bool angle, ValueOf& value_of) {
  if (!v) return std::nullopt;
  if (v->form == VectorDispersion::Form::polar) {
    const double m = value_of(base + ".magnitude" + unit, v->magnitude, angle);
    const double o = value_of(base + ".orientation_deg", v->orientation_rad, true);
    return std::polar(1.0, o) * m;
  }
  const double y = value_of(base + ".y" + unit, v->y, angle);
  const double z = value_of(base + ".z" + unit, v->z, angle);
  return cplx(y, z);
}

template <class ValueOf>
Drawn draw(const Dispersions& d, int fin_count, ValueOf&& value_of) {
  Drawn out;
  out.cg_offset_m = draw_vector(d.cg_offset_m, "cg_offset", "_m", false, value_of);
  if (d.fin_cant) {
    if (d.fin_cant->mean_cant_rad) out.mean_cant_rad = value_of("fin_cant.mean_cant_deg", *d.fin_cant->mean_cant_rad, true);
    for (int k = 0; k < fin_count; ++k)
      out.misalignment_rad.push_back(
          value_of("fin_cant.misalignment_deg[" + std::to_string(k) + "]", d.fin_cant->misalignment_rad, true));
  }
  out.thrust_misalignment_rad = draw_vector(d.thrust_misalignment_rad, "thrust_misalignment", "_deg", true, value_of);
  out.nozzle_offset_m = draw_vector(d.nozzle_offset_m, "nozzle_offset", "_m", false, value_of);
  out.c_m0 = draw_vector(d.c_m0, "c_m0", "", false, value_of);
  for (int s = 0; s < kScaleCount; ++s)
    if (d.scale[s]) out.scale[s] = value_of(to_string(static_cast<Scale>(s)), *d.scale[s], false);
  return out;
}

// magnitude e^{i angle} += add, written back as a magnitude >= 0 and an angle.
void add_vector(double& magnitude, double& angle_rad, cplx add) {
  const cplx sum = std::polar(magnitude, angle_rad) + add;
  magnitude = std::abs(sum);
  if (magnitude > 0) angle_rad = std::arg(sum);
}

void scale_all(std::vector<double>& v, double s) {
  for (double& x : v) x *= s;
}

void apply_scales(Vehicle& v, const Drawn& dr) {
  auto s = [&](Scale k, std::vector<double>& table) {
    if (const auto& f = dr.scale[static_cast<int>(k)]) scale_all(table, *f);
  };
  s(Scale::mass, v.mass.mass_kg);
  s(Scale::pitch_inertia, v.mass.pitch_inertia_kg_m2);
  s(Scale::roll_inertia, v.mass.roll_inertia_kg_m2);
  s(Scale::x_cg, v.mass.x_cg_m);
  s(Scale::c_n_alpha, v.aero.c_n_alpha);
  s(Scale::c_l_delta, v.aero.c_l_delta);
  s(Scale::c_lp, v.aero.c_lp);
  s(Scale::x_cp, v.aero.x_cp_m);
}

}  // namespace

Distribution Distribution::fixed_at(double v) {
  Distribution d;
  d.kind = Kind::fixed;
  d.value = v;
  return d;
}

Distribution Distribution::normal_of(double mean, double sigma, std::optional<double> lower, std::optional<double> upper) {
  Distribution d;
  d.kind = Kind::normal;
  d.mean = mean;
  d.sigma = sigma;
  d.lower = lower;
  d.upper = upper;
  return d;
}

Distribution Distribution::uniform_on(double low, double high) {
  Distribution d;
  d.kind = Kind::uniform;
  d.low = low;
  d.high = high;
  return d;
}

double Distribution::at(double u) const {
  switch (kind) {
    case Kind::fixed: return value;
    case Kind::uniform: return low + u * (high - low);
    case Kind::normal: break;
  }
  const double lo = lower.value_or(-std::numeric_limits<double>::infinity());
  const double hi = upper.value_or(std::numeric_limits<double>::infinity());
  if (sigma == 0.0) return std::clamp(mean, lo, hi);
  // Inverse CDF of the normal truncated to [lo, hi]: F^-1(F(lo) + u (F(hi) - F(lo))).
  const double f_lo = lower ? std_normal_cdf((lo - mean) / sigma) : 0.0;
  const double f_hi = upper ? std_normal_cdf((hi - mean) / sigma) : 1.0;
  return std::clamp(mean + sigma * std_normal_quantile(f_lo + u * (f_hi - f_lo)), lo, hi);
}

Issues validate(const Distribution& d, const std::string& prefix) {
  Issues out;
  switch (d.kind) {
    case Distribution::Kind::fixed: check(out, prefix + "/value", d.value, Bound{}); break;
    case Distribution::Kind::uniform:
      check(out, prefix + "/low", d.low, Bound{});
      if (check(out, prefix + "/high", d.high, Bound{}) && std::isfinite(d.low) && d.high < d.low)
        out.push_back({prefix + "/high", "must be at least low (" + std::to_string(d.low) + ")"});
      break;
    case Distribution::Kind::normal: {
      check(out, prefix + "/mean", d.mean, Bound{});
      const bool sigma_ok = check(out, prefix + "/sigma", d.sigma, Bound::at_least(0.0));
      const bool lo_ok = !d.lower || check(out, prefix + "/lower", *d.lower, Bound{});
      const bool hi_ok = !d.upper || check(out, prefix + "/upper", *d.upper, Bound{});
      if (!(sigma_ok && lo_ok && hi_ok && std::isfinite(d.mean))) break;
      if (d.lower && d.upper && !(*d.upper > *d.lower)) {
        out.push_back({prefix + "/upper", "must be greater than lower"});
        break;
      }
      const double lo = d.lower.value_or(-std::numeric_limits<double>::infinity());
      const double hi = d.upper.value_or(std::numeric_limits<double>::infinity());
      const bool kept = d.sigma == 0.0 ? (d.mean >= lo && d.mean <= hi)
                                       : std_normal_cdf((hi - d.mean) / d.sigma) - std_normal_cdf((lo - d.mean) / d.sigma) >=
                                             kMinTruncatedMass;
      if (!kept)
        out.push_back({prefix + (d.lower ? "/lower" : "/upper"),
                       "the truncation [lower, upper] keeps (almost) none of the normal's probability"});
      break;
    }
  }
  return out;
}

const char* to_string(Scale s) {
  switch (s) {
    case Scale::mass: return "mass_scale";
    case Scale::pitch_inertia: return "pitch_inertia_scale";
    case Scale::roll_inertia: return "roll_inertia_scale";
    case Scale::x_cg: return "x_cg_scale";
    case Scale::c_n_alpha: return "c_n_alpha_scale";
    case Scale::c_l_delta: return "c_l_delta_scale";
    case Scale::c_lp: return "c_lp_scale";
    case Scale::x_cp: return "x_cp_scale";
  }
  return "?";
}

const char* to_string(Sampling s) { return s == Sampling::sobol ? "sobol" : "random"; }

std::vector<Input> inputs(const Dispersions& d, int fin_count) {
  std::vector<Input> out;
  draw(d, fin_count, [&](const std::string& name, const Distribution& dist, bool angle) {
    out.push_back({name, dist, angle});
    return 0.0;
  });
  return out;
}

double hashed_unit(std::uint64_t seed, std::uint64_t index, std::uint64_t dimension) {
  return unit_of(hashed_bits(seed, index, dimension));
}

struct UnitSampler::Sobol {
  explicit Sobol(std::size_t d) : engine(d) {}
  boost::random::sobol engine;  // 64-bit coordinates
};

UnitSampler::UnitSampler(Sampling sampling, std::uint64_t seed, std::size_t dimensions)
    : sampling_(sampling), seed_(seed), dimensions_(dimensions) {
  if (sampling_ == Sampling::sobol && dimensions_ > 0) {
    sobol_ = std::make_unique<Sobol>(dimensions_);
    for (std::size_t d = 0; d < dimensions_; ++d) shift_.push_back(hashed_bits(seed_, kShiftIndex, d));
  }
}

UnitSampler::~UnitSampler() = default;

void UnitSampler::point(std::uint64_t index, double* u) {
  if (!sobol_) {
    for (std::size_t d = 0; d < dimensions_; ++d) u[d] = hashed_unit(seed_, index, d);
    return;
  }
  // Point 0 is the origin (Gray code 0). Boost's engine leaves it out: its seed(n) gives
  // the point of Gray code n + 1, so point i > 0 is seed(i - 1). With the origin, the first
  // 2^m points are a (t, m, s)-net.
  if (index == 0) {
    for (std::size_t d = 0; d < dimensions_; ++d) u[d] = unit_of(shift_[d]);
    return;
  }
  sobol_->engine.seed(index - 1);
  for (std::size_t d = 0; d < dimensions_; ++d) u[d] = unit_of(static_cast<std::uint64_t>(sobol_->engine()) ^ shift_[d]);
}

std::vector<double> sample_values(const std::vector<Input>& in, UnitSampler& sampler, std::uint64_t index) {
  if (sampler.dimensions() != in.size()) throw std::invalid_argument("sample_values: the sampler's dimensions differ from the inputs");
  std::vector<double> u(in.size());
  sampler.point(index, u.data());
  std::vector<double> out(in.size());
  for (std::size_t d = 0; d < in.size(); ++d) out[d] = in[d].distribution.at(u[d]);
  return out;
}

Case apply(const Case& nominal, const Dispersions& d, const std::vector<double>& values) {
  Case c = nominal;
  std::size_t next = 0;
  const Drawn dr = draw(d, c.vehicle.fins.count, [&](const std::string&, const Distribution&, bool) {
    if (next >= values.size()) throw std::invalid_argument("apply: fewer values than dispersed inputs");
    return values[next++];
  });
  if (next != values.size()) throw std::invalid_argument("apply: more values than dispersed inputs");
  Asymmetries& a = c.asymmetries;
  if (dr.cg_offset_m) add_vector(a.cg_offset_m, a.cg_offset_angle_rad, *dr.cg_offset_m);
  if (dr.thrust_misalignment_rad) add_vector(a.thrust_misalignment_rad, a.thrust_misalignment_angle_rad, *dr.thrust_misalignment_rad);
  if (dr.nozzle_offset_m) add_vector(a.nozzle_offset_m, a.nozzle_offset_angle_rad, *dr.nozzle_offset_m);
  if (dr.c_m0) add_vector(a.c_m0, a.c_m0_angle_rad, *dr.c_m0);
  if (d.fin_cant) {
    Fins& f = c.vehicle.fins;
    if (dr.mean_cant_rad) f.cant_rad = *dr.mean_cant_rad;
    cplx trim = 0.0;
    double sum = 0.0;
    for (int k = 0; k < f.count; ++k) {
      const double e = dr.misalignment_rad[static_cast<std::size_t>(k)];
      sum += e;
      trim += cplx(0.0, e) * std::polar(1.0, f.fin1_roll_rad + kTwoPi * k / f.count);
    }
    if (f.count > 0) f.cant_rad += sum / f.count;
    add_vector(a.c_m0, a.c_m0_angle_rad, d.fin_cant->trim_c_m0_per_rad * trim);
  }
  apply_scales(c.vehicle, dr);
  return c;
}

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::locked_in: return "locked_in";
    case Outcome::passes_through: return "passes_through";
    case Outcome::no_resonance: return "no_resonance";
    case Outcome::limit_exceeded: return "limit_exceeded";
    case Outcome::integrator_failed: return "integrator_failed";
    case Outcome::invalid_sample: return "invalid_sample";
  }
  return "?";
}

namespace {

Outcome outcome_of(LockInVerdict v) {
  switch (v) {
    case LockInVerdict::locked_in: return Outcome::locked_in;
    case LockInVerdict::passes_through: return Outcome::passes_through;
    case LockInVerdict::limit_exceeded: return Outcome::limit_exceeded;
    case LockInVerdict::no_resonance: break;
  }
  return Outcome::no_resonance;
}

}  // namespace

SampleResult run_sample(const Case& c, AeroModel model, const MotionOptions& options) {
  SampleResult out;
  const Issues issues = validate(c);
  if (!issues.empty()) {
    out.outcome = Outcome::invalid_sample;
    out.message = issues.front().pointer + " " + issues.front().detail;
    out.min_p_over_p_res_after_resonance = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  MotionResult r;
  try {
    r = simulate_motion(c, model, options);
  } catch (const std::invalid_argument& e) {  // options against this sample's flight
    out.outcome = Outcome::invalid_sample;
    out.message = e.what();
    out.min_p_over_p_res_after_resonance = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  out.steps = r.steps;
  out.peak_alpha_t_rad = r.peak_alpha_t;
  out.time_near_resonance_s = r.lock_in.time_near_resonance_s;
  out.min_p_over_p_res_after_resonance = r.lock_in.min_ratio_after_resonance;  // over the internal steps
  if (r.status == MotionStatus::integrator_failed || r.status == MotionStatus::cancelled) {
    out.outcome = Outcome::integrator_failed;
    out.message = r.message;
  } else {
    out.outcome = outcome_of(r.lock_in.verdict);
  }
  return out;
}

}  // namespace rollres::core::mc

namespace rollres::core::mc {

bool evaluated(Outcome o) { return o != Outcome::integrator_failed && o != Outcome::invalid_sample; }

namespace {

void fill_peak_statistics(EnsembleSummary& s, std::vector<double> peaks) {
  std::sort(peaks.begin(), peaks.end());
  for (double q : {0.01, 0.05, 0.25, 0.5, 0.75, 0.95, 0.99}) s.peak_alpha_t_quantiles_rad.emplace_back(q, quantile_sorted(peaks, q));
  double sum = 0;
  for (double p : peaks) sum += p;
  s.peak_alpha_t_mean_rad = peaks.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / static_cast<double>(peaks.size());
  s.peak_alpha_t_max_rad = peaks.empty() ? std::numeric_limits<double>::quiet_NaN() : peaks.back();
}

// Rank correlations of each non-fixed input with the lock-in indicator and the peak, over the
// evaluated samples.
std::vector<Driver> drivers_of(const std::vector<SampleResult>& results, const std::vector<Input>& in,
                               const std::vector<std::vector<double>>& values) {
  std::vector<double> lock, peak;
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < results.size(); ++i)
    if (evaluated(results[i].outcome)) {
      kept.push_back(i);
      lock.push_back(results[i].outcome == Outcome::locked_in ? 1.0 : 0.0);
      peak.push_back(results[i].peak_alpha_t_rad);
    }
  std::vector<Driver> out;
  for (std::size_t d = 0; d < in.size(); ++d) {
    if (in[d].distribution.is_fixed()) continue;
    std::vector<double> x;
    for (std::size_t i : kept) x.push_back(values[i][d]);
    out.push_back({in[d].name, spearman(x, lock), spearman(x, peak)});
  }
  sort_drivers(out);
  return out;
}

}  // namespace

EnsembleSummary summarize(const std::vector<SampleResult>& results, const std::vector<Input>& in,
                          const std::vector<std::vector<double>>& values, double confidence,
                          double exceedance_alpha_t_rad) {
  if (values.size() != results.size()) throw std::invalid_argument("summarize: values and results differ in length");
  EnsembleSummary s;
  s.samples = static_cast<long>(results.size());
  std::vector<double> peaks;
  std::vector<bool> hits;
  for (const SampleResult& r : results) {
    ++s.outcome_counts[static_cast<int>(r.outcome)];
    if (!evaluated(r.outcome)) continue;
    ++s.evaluated;
    hits.push_back(r.outcome == Outcome::locked_in);
    s.locked_in += hits.back() ? 1 : 0;
    s.exceeding += r.peak_alpha_t_rad >= exceedance_alpha_t_rad ? 1 : 0;
    peaks.push_back(r.peak_alpha_t_rad);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (s.evaluated > 0) {
    s.probability = static_cast<double>(s.locked_in) / static_cast<double>(s.evaluated);
    s.wilson = wilson(s.locked_in, s.evaluated, confidence);
    s.clopper_pearson = clopper_pearson(s.locked_in, s.evaluated, confidence);
    s.exceedance_probability = static_cast<double>(s.exceeding) / static_cast<double>(s.evaluated);
    s.exceedance_wilson = wilson(s.exceeding, s.evaluated, confidence);
  } else {
    s.probability = s.exceedance_probability = nan;
    s.wilson = s.clopper_pearson = s.exceedance_wilson = {nan, nan};
  }
  s.upper_counting_failures = upper_counting_failures(s.locked_in, s.evaluated, s.samples, confidence);
  fill_peak_statistics(s, std::move(peaks));
  s.convergence = convergence(hits, confidence);
  s.drivers = drivers_of(results, in, values);
  return s;
}

}  // namespace rollres::core::mc

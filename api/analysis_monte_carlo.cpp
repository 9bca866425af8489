// POST /v1/monte-carlo: the lock-in probability over the build tolerances (docs/physics.md
// §12, docs/service.md "Monte Carlo"). Always a job: one shard per block of samples
// (options.shard_size, default 250). A shard holds only its samples' outcomes; sample i's
// inputs are a pure function of (seed, i) and are drawn again in combine(), so shards computed
// in any order, on any worker or replica, or after a resume combine to the same bytes.
// The result's size does not grow with the samples: it lists the first options.listed_samples
// of them (for the scatter plot) and a histogram of peak alpha_T; the CSV of every sample is
// made from the shards (csv_from_shards: the job store keeps them), drawing the inputs again.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"
#include "api/json_monte_carlo.hpp"
#include "api/plots.hpp"
#include "core/monte_carlo.hpp"
#include "core/monte_carlo_stats.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

namespace mc = core::mc;
using units::rad_to_deg;

constexpr std::size_t kMaxListedFailures = 20;  // per shard: failed or invalid samples with their message
constexpr std::size_t kMaxResultFailures = 100;  // in the result, over the shards in index order
constexpr int kHistogramBins = 40;               // of peak alpha_T, from 0 to the largest

json finite(double v) { return std::isfinite(v) ? json(v) : json(); }

std::size_t shards_of(long samples, long shard_size) {
  return static_cast<std::size_t>((samples + shard_size - 1) / shard_size);
}

// One shard: the motion run of every sample of its block, as columns.
json run_block(const MonteCarloRequest& r, long first, long count, const RunContext& ctx) {
  const std::vector<mc::Input> in = mc::inputs(r.dispersions, r.c.vehicle.fins.count);
  mc::UnitSampler sampler(r.sampling, r.seed, in.size());
  core::MotionOptions motion = r.motion;
  motion.cancel = ctx.cancel;
  json outcome = json::array(), peak = json::array(), near = json::array(), min_ratio = json::array();
  json failures = json::array();
  long steps = 0;
  for (long i = first; i < first + count; ++i) {
    if (ctx.cancel && ctx.cancel->load()) break;  // a cancelled shard is not kept
    const std::vector<double> values = mc::sample_values(in, sampler, static_cast<std::uint64_t>(i));
    const mc::SampleResult s = mc::run_sample(mc::apply(r.c, r.dispersions, values), r.model, motion);
    ctx.add_motion_runs(s.outcome == mc::Outcome::invalid_sample ? 0 : 1);
    ctx.add_work(1);
    steps += s.steps;
    outcome.push_back(mc::to_string(s.outcome));
    peak.push_back(s.peak_alpha_t_rad);
    near.push_back(s.time_near_resonance_s);
    min_ratio.push_back(finite(s.min_p_over_p_res_after_resonance));
    if (!s.message.empty() && failures.size() < kMaxListedFailures)
      failures.push_back({{"index", i}, {"outcome", mc::to_string(s.outcome)}, {"message", s.message}});
  }
  ctx.add_integrator_steps(steps);
  return {{"first", first},
          {"outcome", std::move(outcome)},
          {"peak_alpha_t_rad", std::move(peak)},  // radians in the shard: the exceedance compares them
          {"time_near_resonance_s", std::move(near)},
          {"min_p_over_p_res", std::move(min_ratio)},
          {"failures", std::move(failures)}};
}

mc::Outcome outcome_of(const std::string& name) {
  for (int o = 0; o < mc::kOutcomeCount; ++o)
    if (name == mc::to_string(static_cast<mc::Outcome>(o))) return static_cast<mc::Outcome>(o);
  throw ApiError(ErrorCode::internal, "monte-carlo: a shard holds an unknown outcome '" + name + "'");
}

// The samples of the finished shards, in index order.
struct Collected {
  std::vector<long> index;
  std::vector<mc::SampleResult> results;
  std::vector<double> min_ratio;
  json failures = json::array();  // the first kMaxResultFailures
  long failures_total = 0;         // samples without a verdict, listed or not
  std::size_t shards_done = 0;
};

Collected collect(const std::vector<json>& shards) {
  Collected c;
  for (const json& s : shards) {
    if (s.is_null()) continue;
    ++c.shards_done;
    const long first = s.at("first").get<long>();
    const json& outcome = s.at("outcome");
    for (std::size_t k = 0; k < outcome.size(); ++k) {
      mc::SampleResult r;
      r.outcome = outcome_of(outcome[k].get<std::string>());
      r.peak_alpha_t_rad = s.at("peak_alpha_t_rad")[k].get<double>();
      r.time_near_resonance_s = s.at("time_near_resonance_s")[k].get<double>();
      const json& m = s.at("min_p_over_p_res")[k];
      c.min_ratio.push_back(m.is_number() ? m.get<double>() : std::nan(""));
      c.index.push_back(first + static_cast<long>(k));
      c.results.push_back(std::move(r));
    }
    for (const json& f : s.at("failures"))
      if (c.failures.size() < kMaxResultFailures) c.failures.push_back(f);
  }
  for (const mc::SampleResult& r : c.results) c.failures_total += mc::evaluated(r.outcome) ? 0 : 1;
  return c;
}

json interval_json(const mc::Interval& i) { return {{"lower", finite(i.lower)}, {"upper", finite(i.upper)}}; }

json summary_json(const mc::EnsembleSummary& s, const MonteCarloRequest& r) {
  json outcomes = json::object();
  for (int o = 0; o < mc::kOutcomeCount; ++o) outcomes[mc::to_string(static_cast<mc::Outcome>(o))] = s.outcome_counts[o];
  json quantiles = json::array();
  for (const auto& [q, v] : s.peak_alpha_t_quantiles_rad) quantiles.push_back({{"q", q}, {"alpha_t_deg", finite(rad_to_deg(v))}});
  json convergence = json::array();
  for (const auto& c : s.convergence)
    convergence.push_back({{"samples", c.samples}, {"locked_in", c.hits}, {"estimate", c.estimate},
                           {"lower", c.interval.lower}, {"upper", c.interval.upper}});
  json drivers = json::array();
  for (const auto& d : s.drivers)
    drivers.push_back({{"input", d.input}, {"with_lock_in", finite(d.with_lock_in)}, {"with_peak_alpha_t", finite(d.with_peak_alpha_t)}});
  return {{"outcomes", std::move(outcomes)},
          {"lock_in_probability",
           {{"estimate", finite(s.probability)}, {"confidence", r.confidence}, {"evaluated", s.evaluated},
            {"locked_in", s.locked_in}, {"wilson", interval_json(s.wilson)},
            {"clopper_pearson", interval_json(s.clopper_pearson)},
            {"upper_counting_failures", finite(s.upper_counting_failures)}}},
          {"exceedance",
           {{"alpha_t_deg", rad_to_deg(r.exceedance_alpha_t_rad)}, {"samples", s.exceeding},
            {"estimate", finite(s.exceedance_probability)}, {"wilson", interval_json(s.exceedance_wilson)}}},
          {"peak_alpha_t_deg",
           {{"quantiles", std::move(quantiles)}, {"mean", finite(rad_to_deg(s.peak_alpha_t_mean_rad))},
            {"max", finite(rad_to_deg(s.peak_alpha_t_max_rad))}}},
          {"convergence", std::move(convergence)},
          {"drivers", std::move(drivers)}};
}

// An input's value on the wire (degrees for angles).
double wire_value(const mc::Input& in, double v) { return in.angle ? rad_to_deg(v) : v; }

// The first `listed` samples (in index order) as columns, inputs in wire units.
json samples_json(const Collected& c, const std::vector<mc::Input>& in, const std::vector<std::vector<double>>& values,
                  std::size_t listed) {
  const std::size_t n = std::min(listed, c.results.size());
  json index = json::array(), outcome = json::array(), peak = json::array(), near = json::array(), ratio = json::array();
  for (std::size_t k = 0; k < n; ++k) {
    index.push_back(c.index[k]);
    outcome.push_back(mc::to_string(c.results[k].outcome));
    peak.push_back(rad_to_deg(c.results[k].peak_alpha_t_rad));
    near.push_back(c.results[k].time_near_resonance_s);
    ratio.push_back(finite(c.min_ratio[k]));
  }
  json inputs = json::object();
  for (std::size_t d = 0; d < in.size(); ++d) {
    json col = json::array();
    for (std::size_t k = 0; k < n; ++k) col.push_back(wire_value(in[d], values[k][d]));
    inputs[in[d].name] = std::move(col);
  }
  return {{"index", std::move(index)}, {"outcome", std::move(outcome)}, {"peak_alpha_t_deg", std::move(peak)},
          {"time_near_resonance_s", std::move(near)}, {"min_p_over_p_res", std::move(ratio)},
          {"inputs", std::move(inputs)}};
}

// Peak alpha_T of the samples with a verdict in kHistogramBins bins from 0 to the largest.
json histogram_json(const Collected& c) {
  std::vector<double> peaks_deg;
  for (const mc::SampleResult& r : c.results)
    if (mc::evaluated(r.outcome)) peaks_deg.push_back(rad_to_deg(r.peak_alpha_t_rad));
  if (peaks_deg.empty()) return nullptr;
  const double top = *std::max_element(peaks_deg.begin(), peaks_deg.end());
  const mc::Histogram h = mc::histogram(peaks_deg, 0.0, top > 0 ? top : 1.0, kHistogramBins);
  return {{"edges_deg", h.edges}, {"counts", h.counts}};
}

// The CSV: one row per sample, index, outcome, peak alpha_T, time near resonance, min p/p_res,
// then the inputs in wire units, by name. The one writer of the result's and the shards' CSV.
class SampleCsv {
 public:
  explicit SampleCsv(std::vector<std::string> input_names) : names_(std::move(input_names)) {
    order_.resize(names_.size());
    for (std::size_t d = 0; d < order_.size(); ++d) order_[d] = d;
    std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return names_[a] < names_[b]; });
    out_ = "index,outcome,peak_alpha_t_deg,time_near_resonance_s,min_p_over_p_res";
    for (std::size_t d : order_) out_ += "," + names_[d];
    out_ += '\n';
  }
  // inputs in the order of the names given to the constructor.
  void row(long index, const std::string& outcome, double peak_deg, double near_s, const json& min_ratio,
           const std::vector<double>& inputs) {
    out_ += std::to_string(index) + "," + outcome;
    put(peak_deg);
    put(near_s);
    if (min_ratio.is_number()) put(min_ratio.get<double>());
    else out_ += ',';
    for (std::size_t d : order_) put(inputs[d]);
    out_ += '\n';
  }
  // What was written since the last take(): first the header, then the rows.
  std::string take() { return std::exchange(out_, std::string()); }

 private:
  void put(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, ",%.10g", v);
    out_ += buf;
  }
  std::vector<std::string> names_;
  std::vector<std::size_t> order_;
  std::string out_;
};

json warnings_of(const mc::EnsembleSummary& s) {
  json w = json::array();
  const long failed = s.samples - s.evaluated;
  if (failed > 0)
    w.push_back(std::to_string(failed) + " sample(s) have no verdict (integrator_failed or invalid_sample, listed in "
                "failures): the estimate leaves them out; lock_in_probability.upper_counting_failures counts them as "
                "lock-ins");
  if (s.exceeding > 0 && s.exceedance_probability > 0)
    w.push_back("some runs reached the alpha_T limit and stopped there; their peak alpha_T is the limit");
  return w;
}

class MonteCarloAnalysis final : public Analysis {
 public:
  AnalysisInfo info() const override {
    return {"monte-carlo", "/v1/monte-carlo", "lock-in probability over dispersed build tolerances", true, "samples"};
  }

  json normalize(const json& request) const override {
    json echo;
    read_monte_carlo_request(request, &echo);
    return canonical_request(request, std::move(echo));
  }

  std::size_t shard_count(const json& normalized) const override {
    const json& o = normalized.at("options");
    return shards_of(o.at("samples").get<long>(), o.at("shard_size").get<long>());
  }

  std::optional<long> work_total(const json& normalized) const override {
    return normalized.at("options").at("samples").get<long>();
  }

  json run_shard(const json& normalized, std::size_t index, const RunContext& ctx) const override {
    const MonteCarloRequest r = read_monte_carlo_request(normalized, nullptr);
    const long first = static_cast<long>(index) * r.shard_size;
    if (first >= r.samples) throw ApiError(ErrorCode::internal, "monte-carlo: shard index beyond the samples");
    return run_block(r, first, std::min(r.shard_size, r.samples - first), ctx);
  }

  json combine(const json& normalized, std::vector<json> shards, bool partial) const override {
    const MonteCarloRequest r = read_monte_carlo_request(normalized, nullptr);
    const Collected c = collect(shards);
    const std::vector<mc::Input> in = mc::inputs(r.dispersions, r.c.vehicle.fins.count);
    std::vector<std::vector<double>> values;
    values.reserve(c.index.size());
    {
      mc::UnitSampler sampler(r.sampling, r.seed, in.size());
      for (long i : c.index) values.push_back(mc::sample_values(in, sampler, static_cast<std::uint64_t>(i)));
    }
    const mc::EnsembleSummary s = mc::summarize(c.results, in, values, r.confidence, r.exceedance_alpha_t_rad);
    json out = summary_json(s, r);
    out["status"] = partial ? "partial" : "completed";
    out["message"] = partial ? "the job was cancelled; " + std::to_string(c.results.size()) + " of " +
                                   std::to_string(r.samples) + " samples are in the result"
                             : "every sample was run";
    out["samples_requested"] = r.samples;
    out["samples_done"] = c.results.size();
    out["shards_done"] = c.shards_done;
    out["failures"] = c.failures;
    out["failures_total"] = c.failures_total;
    out["peak_alpha_t_deg"]["histogram"] = histogram_json(c);
    out["samples_listed"] = std::min(static_cast<std::size_t>(r.listed_samples), c.results.size());
    out["samples"] = samples_json(c, in, values, static_cast<std::size_t>(r.listed_samples));
    out["warnings"] = warnings_of(s);
    return out;
  }

  std::string svg(const json& result) const override { return plots::monte_carlo_svg(result); }

  // The listed samples of a combined result (a job's CSV is shards_csv(), every sample).
  std::string csv(const json& result) const override {
    const json& s = result.at("samples");
    std::vector<std::string> names;
    for (const auto& [name, col] : s.at("inputs").items()) names.push_back(name);
    SampleCsv out(names);
    std::vector<double> inputs(names.size());
    for (std::size_t k = 0; k < s.at("index").size(); ++k) {
      for (std::size_t d = 0; d < names.size(); ++d) inputs[d] = s.at("inputs").at(names[d])[k].get<double>();
      out.row(s.at("index")[k].get<long>(), s.at("outcome")[k].get<std::string>(), s.at("peak_alpha_t_deg")[k].get<double>(),
              s.at("time_near_resonance_s")[k].get<double>(), s.at("min_p_over_p_res")[k], inputs);
    }
    return out.take();
  }

  // Every sample of the finished shards, in index order, written shard by shard.
  bool csv_from_shards() const override { return true; }
  std::unique_ptr<ShardCsv> shard_csv(const json& normalized) const override;
};

// A shard's rows: its outcomes and figures, with the inputs drawn again from (seed, i).
class MonteCarloShardCsv final : public ShardCsv {
 public:
  explicit MonteCarloShardCsv(const json& normalized)
      : r_(read_monte_carlo_request(normalized, nullptr)),
        in_(mc::inputs(r_.dispersions, r_.c.vehicle.fins.count)),
        sampler_(r_.sampling, r_.seed, in_.size()),
        out_(names(in_)),
        wire_(in_.size()) {}
  std::string header() override { return out_.take(); }
  std::string rows(const std::string& shard_result) override {
    const json shard = json::parse(shard_result);
    const long first = shard.at("first").get<long>();
    const json& outcome = shard.at("outcome");
    for (std::size_t k = 0; k < outcome.size(); ++k) {
      const long i = first + static_cast<long>(k);
      const std::vector<double> values = mc::sample_values(in_, sampler_, static_cast<std::uint64_t>(i));
      for (std::size_t d = 0; d < in_.size(); ++d) wire_[d] = wire_value(in_[d], values[d]);
      out_.row(i, outcome[k].get<std::string>(), rad_to_deg(shard.at("peak_alpha_t_rad")[k].get<double>()),
               shard.at("time_near_resonance_s")[k].get<double>(), shard.at("min_p_over_p_res")[k], wire_);
    }
    return out_.take();
  }

 private:
  static std::vector<std::string> names(const std::vector<mc::Input>& in) {
    std::vector<std::string> out;
    for (const mc::Input& i : in) out.push_back(i.name);
    return out;
  }
  MonteCarloRequest r_;
  std::vector<mc::Input> in_;
  mc::UnitSampler sampler_;
  SampleCsv out_;
  std::vector<double> wire_;
};

std::unique_ptr<ShardCsv> MonteCarloAnalysis::shard_csv(const json& normalized) const {
  return std::make_unique<MonteCarloShardCsv>(normalized);
}

}  // namespace

std::unique_ptr<Analysis> make_monte_carlo_analysis() { return std::make_unique<MonteCarloAnalysis>(); }

}  // namespace rollres::api

// `selftest`: a diagnostic analysis for the job-queue tests, registered only when the
// environment has ROLLRES_ENABLE_SELFTEST=1 (registry.cpp). No physics: each shard sleeps
// `shard_ms` milliseconds, checking cancellation every 10 ms, and returns a deterministic
// value (the sum of k^2 for k = 0..index), so that a resumed job can be compared with an
// uninterrupted one. Optional `fail_shard` makes that shard throw (the "failed" state).
// Its work unit is "samples": shard i counts i + 1 of them when it finishes, so a whole job's
// is N (N + 1) / 2 (the job-progress tests' closed form).
#include <chrono>
#include <stdexcept>
#include <thread>

#include "api/analysis.hpp"
#include "api/json_reader.hpp"

namespace rollres::api {
namespace {

class SelftestAnalysis final : public Analysis {
 public:
  AnalysisInfo info() const override {
    return {"selftest", "/v1/selftest", "diagnostic: N sleeping shards (test-only, ROLLRES_ENABLE_SELFTEST=1)", false,
            "samples"};
  }

  json normalize(const json& request) const override {
    Errors errors;
    json out = json::object();
    {
      Reader r(request, "", errors);
      if (r.ok()) {
        if (!r.has("shards")) errors.add("/shards", "is required");
        if (!r.has("shard_ms")) errors.add("/shard_ms", "is required");
      }
      out["shards"] = r.integer("shards", 1, 1, 10000);
      out["shard_ms"] = r.integer("shard_ms", 0, 0, 60000);
      out["fail_shard"] = r.integer("fail_shard", -1, -1, 10000);
    }
    errors.throw_if_any();
    return out;
  }

  std::size_t shard_count(const json& n) const override { return n.at("shards").get<std::size_t>(); }
  std::optional<long> work_total(const json& n) const override {
    const long shards = n.at("shards").get<long>();
    return shards * (shards + 1) / 2;
  }

  json run_shard(const json& n, std::size_t index, const RunContext& ctx) const override {
    using clock = std::chrono::steady_clock;
    const auto end = clock::now() + std::chrono::milliseconds(n.at("shard_ms").get<long>());
    while (clock::now() < end) {
      if (ctx.cancel && ctx.cancel->load()) throw std::runtime_error("selftest shard cancelled");
      std::this_thread::sleep_for(std::min<clock::duration>(std::chrono::milliseconds(10), end - clock::now()));
    }
    if (n.at("fail_shard").get<long>() == static_cast<long>(index))
      throw std::runtime_error("selftest shard " + std::to_string(index) + " failed as asked (fail_shard)");
    ctx.add_work(static_cast<long>(index) + 1);
    long long sum = 0;  // sum of k^2, k = 0..index: index (index + 1) (2 index + 1) / 6
    for (std::size_t k = 0; k <= index; ++k) sum += static_cast<long long>(k * k);
    return {{"index", index}, {"value", sum}};
  }

  json combine(const json&, std::vector<json> shards, bool partial) const override {
    json values = json::array();
    std::size_t done = 0;
    for (const json& s : shards) {
      values.push_back(s.is_null() ? json() : s.at("value"));
      done += s.is_null() ? 0 : 1;
    }
    return {{"values", values}, {"shards_done", done}, {"partial", partial}};
  }

  std::string csv(const json& result) const override {
    std::string out = "index,value\n";
    const json& v = result.at("values");
    for (std::size_t i = 0; i < v.size(); ++i) out += std::to_string(i) + "," + (v[i].is_null() ? "" : v[i].dump()) + "\n";
    return out;
  }
};

}  // namespace

std::unique_ptr<Analysis> make_selftest_analysis() { return std::make_unique<SelftestAnalysis>(); }

}  // namespace rollres::api

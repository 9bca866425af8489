// The facade the server, the CLI and the tests share: one call per analysis, taking the
// request text and returning the reply text. No HTTP and no json.hpp in this header.
//
// A run is planned into shards (one for most analyses; one per magnitude for contour
// sweeps) so that a job can persist finished shards and a resumed job redoes only the
// unfinished ones. run() does plan + every shard + combine in one go.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rollres::api {

// png and pdf are the SVG plots rendered by librsvg (api/render_raster.hpp).
enum class Format { json, csv, svg, png, pdf };

struct Reply {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
};

struct RunContext {
  const std::atomic<bool>* cancel = nullptr;  // set: stop soon, keep what is done
  std::function<void(std::size_t done, std::size_t total)> progress;  // shards done
  // Counters for /metrics, added to by the analysis: integrator steps, and full motion
  // runs (core::simulate_motion calls, in any analysis).
  std::atomic<long>* integrator_steps = nullptr;
  std::atomic<long>* motion_runs = nullptr;
  // The shard's work done so far, in its analysis's AnalysisInfo::work_unit (job progress).
  std::atomic<long>* work_done = nullptr;

  void add_integrator_steps(long n) const {
    if (integrator_steps) integrator_steps->fetch_add(n);
  }
  void add_motion_runs(long n) const {
    if (motion_runs) motion_runs->fetch_add(n);
  }
  void add_work(long n) const {
    if (work_done) work_done->fetch_add(n);
  }
};

struct AnalysisInfo {
  AnalysisInfo(std::string name_, std::string path_, std::string summary_, bool always_job_ = false,
               std::string work_unit_ = {})
      : name(std::move(name_)), path(std::move(path_)), summary(std::move(summary_)), always_job(always_job_),
        work_unit(std::move(work_unit_)) {}
  std::string name;         // "motion", used in /v1/<path> and `rollres run <name>`
  std::string path;         // "/v1/motion"
  std::string summary;
  bool always_job = false;  // contour sweeps
  // What a job's progress counts besides shards ("runs", "samples"); empty: shards only.
  std::string work_unit;
};
const std::vector<AnalysisInfo>& analyses();
const AnalysisInfo* find_analysis(std::string_view name_or_path);

// A validated, canonical request: defaults filled in, keys sorted. Its SHA-256 is the
// request's identity (provenance, idempotency).
struct Plan {
  std::string analysis;
  std::string canonical_request;  // JSON text
  std::string request_sha256;
  std::size_t shards = 1;
  std::string work_unit;              // AnalysisInfo::work_unit
  std::optional<long> work_total;     // known in advance (samples), else nullopt (bisection runs)
};

// Validates the body. Throws ApiError (400/413/422) on bad input.
Plan plan(std::string_view analysis, std::string_view body);
// Computes one shard; returns its JSON text. Throws ApiError on misuse.
std::string run_shard(const Plan& plan, std::size_t index, const RunContext& ctx);
// Assembles shard results (empty entries for shards not done, e.g. after cancellation)
// into the final result document, with provenance, rendered in the format asked for.
Reply combine(const Plan& plan, const std::vector<std::string>& shard_results, Format format,
              bool partial = false);
// Renders an already-combined JSON result in another format (CSV, SVG, PNG, PDF).
Reply render(std::string_view analysis, const std::string& result_json, Format format);
// Whether the analysis makes its CSV from the shard results (the Monte Carlo's samples): the
// job store then keeps a finished job's shards, and its CSV is shards_csv() of them.
bool csv_from_shards(std::string_view analysis);


// US customary units (api/units_us.hpp, docs/service.md "Units"). A case may be written in
// either system ("units": "us" converts it to SI in plan(), and errors point at the fields
// as spelled); results are computed and stored in SI and converted on the way out.
enum class Units { si, us };

// That CSV, from the shard results in index order (empty entries for shards not done).
Reply shards_csv(const Plan& plan, const std::vector<std::string>& shard_results);
// The same CSV written a shard at a time, so that a download holds one shard, not the whole
// table (up to 1e6 samples): header() once, then rows() of each finished shard's result in
// index order, in the units asked for. Not thread-safe: one writer per download.
class ShardCsv {
 public:
  virtual ~ShardCsv() = default;
  virtual std::string header() = 0;
  virtual std::string rows(const std::string& shard_result) = 0;
};
// Throws ApiError(not_acceptable) for an analysis that makes no CSV from its shards.
std::unique_ptr<ShardCsv> shards_csv_writer(const Plan& plan, Units to);

// plan + all shards + combine, in `units` when given (an Accept-Units header), else in the
// units the request asked for; errors become problem+json replies, never exceptions (an
// internal error is a 500 whose detail names the exception).
Reply run(std::string_view analysis, std::string_view body, Format format, const RunContext& ctx = {},
          std::optional<Units> units = std::nullopt);

// An Accept-Units header: "si" or "us" (any case); nullopt when empty. Throws
// ApiError(not_acceptable) for anything else.
std::optional<Units> parse_accept_units(std::string_view value);
// The system a plan's results were asked for in: options.units, else the case's units.
Units result_units(const Plan& plan);
// The same, from a combined JSON result (its provenance.options.units).
Units result_units(std::string_view result_json);
// The reply in that system: JSON and CSV bodies converted (SI leaves them as they are);
// problem+json and SVG bodies unchanged (plots are drawn in SI).
Reply in_units(Reply reply, Units units);

// The bundled examples (examples/*.json), by name.
std::vector<std::string> example_names();
std::string example(std::string_view name);  // throws ApiError(not_found)

std::string version();

}  // namespace rollres::api

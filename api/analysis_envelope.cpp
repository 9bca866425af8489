// POST /v1/envelope: design envelopes (docs/physics.md §13). A case, one or two design
// variables (api/json_envelope.hpp) and one criterion of `rollres check` in; the limiting
// values where the criterion stops holding out, found by the staged search of
// core/envelope.hpp, with the criterion's margin along the range.
//
// Every evaluation is a design check of one criterion (api/analysis_checks.cpp, through the
// facade: plan, shards, combine), on the case with the variables set: the criterion's rule
// lives in one place (api/checks_criteria.cpp), and a criterion that needs an analysis the
// case cannot run is a 422 here, as it is there.
//
// Always a job. Shards: one per grid point (stage 0), then `evaluations_per_stage` per
// bisection stage (slot k of a stage evaluates the stage's points k, k + n, ...: with n = 2, two
// workers evaluate a stage at once, two brackets' midpoints or one bracket's two interior
// points). A stage's shard replays the search up to that stage, taking the earlier
// evaluations from the memo (api/envelope_memo.hpp: waiting for a worker computing one) or
// computing them again, so each shard is a pure function of the canonical request and its
// index; combine() replays the whole search on the shards' points.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"
#include "api/checks.hpp"
#include "api/envelope_memo.hpp"
#include "api/json_envelope.hpp"
#include "api/plots.hpp"
#include "api/sha256.hpp"
#include "api/units_us.hpp"

namespace rollres::api {
namespace {

namespace ce = core::envelope;
namespace ae = envelope;
using Values = std::array<double, 2>;

constexpr std::size_t kMaxGrid2d = 1681;  // 41 x 41 points
constexpr int kDefaultPointsPerStage = 2;  // two workers evaluate each bisection stage

// The parts of a canonical request an evaluation needs.
struct Request {
  std::vector<ae::Variable> vars;
  json checks;  // the design check of one criterion, for the case as given
  int per_stage = 1;  // evaluations per bisection stage (1 in a canonical request from before)
};

Request parse(const json& normalized) {
  Request r;
  for (const json& v : normalized.at("design")) r.vars.push_back(ae::variable(v));
  r.per_stage = normalized.value("evaluations_per_stage", 1);
  r.checks = json::object();
  for (const char* k : {"vehicle", "asymmetries", "trajectory", "options", "analyses"})
    if (normalized.contains(k)) r.checks[k] = normalized[k];
  r.checks["options"].erase("plots");  // the envelope's own option
  json c = normalized.at("criterion");
  c.erase("analysis");  // the checks reader derives it
  for (auto it = c.begin(); it != c.end();) it = it->is_null() ? c.erase(it) : std::next(it);
  r.checks["criteria"] = json::array({c});
  return r;
}

// The design check at `x` (the variables set in order).
json point_checks(const Request& r, const Values& x) {
  json req = r.checks;
  for (std::size_t k = 0; k < r.vars.size(); ++k) ae::apply(req, r.vars[k], x[k]);
  return req;
}

json unavailable(const Values& x, std::size_t dims, const std::string& why) {
  json xs = dims == 1 ? json::array({x[0]}) : json::array({x[0], x[1]});
  return {{"x", xs}, {"outcome", "unavailable"}, {"margin", nullptr}, {"message", why}, {"figures", json::object()}};
}

// One evaluation: the criterion's outcome, margin, sentence and figures at x.
json evaluate_point(const Request& r, const Values& x, const RunContext& ctx) {
  const std::size_t dims = r.vars.size();
  json out = unavailable(x, dims, "");
  try {
    const Plan p = api::plan("checks", point_checks(r, x).dump());
    std::vector<std::string> shards(p.shards);
    RunContext sub = ctx;  // the cancel flag and the counters; progress is the envelope's own
    sub.progress = nullptr;
    for (std::size_t i = 0; i < p.shards; ++i) shards[i] = api::run_shard(p, i, sub);
    const json result = json::parse(api::combine(p, shards, Format::json).body);
    const json& c = result.at("criteria").at(0);
    out["outcome"] = c.at("status");
    out["message"] = c.at("message");
    out["figures"] = c.at("figures");
    const std::optional<double> m = checks::margin(c);
    out["margin"] = m ? json(*m) : json();
  } catch (const ApiError& e) {
    std::string why = e.detail();
    for (const FieldError& f : e.errors()) why += "; " + f.pointer + " " + f.detail;
    out["message"] = "the case at this value is not one the service accepts: " + why;
  }
  return out;
}

// Through the memo: the same bits as evaluate_point, computed once per process.
json evaluate(const Request& r, const std::string& sha, const Values& x, const RunContext& ctx) {
  if (ctx.cancel && ctx.cancel->load()) return unavailable(x, r.vars.size(), "not evaluated: the job was cancelled");
  std::string key = sha;
  key.append(reinterpret_cast<const char*>(x.data()), sizeof(double) * r.vars.size());
  auto cancelled = [&] { return ctx.cancel && ctx.cancel->load(); };
  return ae::EvaluationMemo::instance().get(
      key, [&] { return evaluate_point(r, x, ctx); }, [&](const json&) { return !cancelled(); });
}

ce::Evaluation to_core(const json& e) {
  const std::string o = e.at("outcome");
  ce::Evaluation out;
  out.outcome = o == "pass" ? ce::Outcome::pass : o == "fail" ? ce::Outcome::fail : ce::Outcome::unavailable;
  if (e.at("margin").is_number()) out.margin = e.at("margin").get<double>();
  return out;
}

// The stage-0 values in shard order: the 1-D grid, or the 2-D grid row by row.
std::vector<Values> stage0(const Request& r) {
  std::vector<Values> out;
  if (r.vars.size() == 1) {
    for (double x : ce::grid(r.vars[0].axis)) out.push_back({x, 0.0});
    return out;
  }
  ce::Axis a = r.vars[0].axis, b = r.vars[1].axis;
  a.nominal.reset(), b.nominal.reset();
  for (double x : ce::grid(a))
    for (double y : ce::grid(b)) out.push_back({x, y});
  return out;
}

int stages(const Request& r) {
  if (r.vars.size() == 1) return ce::bisection_stages(r.vars[0].axis);
  ce::Axis a = r.vars[0].axis, b = r.vars[1].axis;
  a.nominal.reset(), b.nominal.reset();
  return std::max(ce::bisection_stages(a), ce::bisection_stages(b));
}

// Runs the search with `eval` (JSON evaluations of a stage's values, `skipped` for those it
// leaves to another shard) up to `last` stages (all when negative); `points` receives each
// evaluation's JSON with its stage, the skipped ones left out.
struct Searched {
  std::optional<ce::Result1D> one;
  std::optional<ce::Result2D> two;
  std::vector<json> points;  // in the order made, each with "stage"
};
using JsonBatch = std::function<std::vector<json>(const std::vector<Values>&, int stage)>;

Searched search(const Request& r, const JsonBatch& eval, int last) {
  Searched s;
  auto f = [&](const std::vector<Values>& xs, int stage) {
    std::vector<ce::Evaluation> out;
    for (json& e : eval(xs, stage)) {
      out.push_back(to_core(e));
      if (e.value("skipped", false)) continue;
      e["stage"] = stage;
      s.points.push_back(std::move(e));
    }
    return out;
  };
  ce::SearchOptions o;
  o.stages = last;
  o.points_per_stage = r.per_stage;
  if (r.vars.size() == 1) s.one = ce::search_1d(r.vars[0].axis, f, o);
  else s.two = ce::search_2d(r.vars[0].axis, r.vars[1].axis, f, o);
  return s;
}

// A batch evaluated value by value.
JsonBatch each(const std::function<json(const Values&)>& eval) {
  return [eval](const std::vector<Values>& xs, int) {
    std::vector<json> out;
    for (const Values& x : xs) out.push_back(eval(x));
    return out;
  };
}

std::string fmt(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

json crossing_json(const ce::Crossing& c) {
  json out = {{"limit", c.passing()},
              {"kind", c.upper() ? "upper" : "lower"},
              {"bracket", {c.lo, c.hi}},
              {"status", ce::to_string(c.status)}};
  out["unavailable_at"] = c.unavailable_at ? json(*c.unavailable_at) : json();
  return out;
}

// The curve: every evaluation, by value.
json curve_json(const Searched& s) {
  std::vector<json> pts = s.points;
  std::stable_sort(pts.begin(), pts.end(), [](const json& a, const json& b) { return a["x"] < b["x"]; });
  json out = json::array();
  for (json& p : pts) {
    json row = {{"stage", p["stage"]}, {"outcome", p["outcome"]}, {"margin", p["margin"]}, {"message", p["message"]},
                {"figures", p["figures"]}};
    if (p["x"].size() == 1) row["value"] = p["x"][0];
    else row["values"] = p["x"];
    out.push_back(std::move(row));
  }
  return out;
}

// The limits of the interval where the criterion holds that contains the nominal value:
// each a crossing's passing side, or null (the range ends there, or a value is undecided).
json nominal_json(const ce::Result1D& r, const ce::Axis& a) {
  json out = {{"value", a.nominal ? json(*a.nominal) : json()}, {"holds", nullptr}, {"lower_limit", nullptr}, {"upper_limit", nullptr}};
  if (!a.nominal) return out;
  const double x = ce::value_of(a, *a.nominal);
  for (std::size_t i = 0; i < r.grid.size(); ++i)
    if (r.grid[i] == x) out["holds"] = r.grid_outcomes[i].outcome == ce::Outcome::pass;
  for (const ce::Interval& h : r.holds) {
    if (!(x >= h.lo && x <= h.hi)) continue;
    out["holds"] = true;
    for (const ce::Crossing& c : r.crossings) {
      if (!c.upper() && c.passing() == h.lo) out["lower_limit"] = c.passing();
      if (c.upper() && c.passing() == h.hi) out["upper_limit"] = c.passing();
    }
  }
  return out;
}

std::string status_1d(const ce::Result1D& r) {
  const bool decided = std::all_of(r.grid_outcomes.begin(), r.grid_outcomes.end(),
                                   [](const ce::Evaluation& e) { return e.outcome != ce::Outcome::unavailable; });
  const bool closed = std::all_of(r.crossings.begin(), r.crossings.end(),
                                  [](const ce::Crossing& c) { return c.status == ce::BracketStatus::converged; });
  if (r.crossings.empty() && decided) return r.grid_outcomes.front().outcome == ce::Outcome::pass ? "holds_everywhere" : "fails_everywhere";
  return decided && closed ? "found" : "undecided";
}

// Whether the criterion gave the same outcome and figures at every decided evaluation (two or
// more): its analysis then does not read the variable in this case, and a flat envelope would
// say nothing about it.
bool same_everywhere(const json& curve) {
  const json* first = nullptr;
  int decided = 0;
  for (const json& p : curve) {
    if (p.value("outcome", "") == "unavailable") continue;
    ++decided;
    if (!first) first = &p;
    else if (p["outcome"] != (*first)["outcome"] || p["figures"] != (*first)["figures"]) return false;
  }
  return decided >= 2;
}

std::string same_everywhere_sentence(const std::string& var) {
  return "the criterion gave the same outcome and figures at every value of " + var + ": its analysis does not read " + var +
         " in this case, so this envelope says nothing about it";
}

// The 1-D result's sentence, from its own members (status, crossings, the grid pass in the
// curve), so that a result converted to other units says it in them; `var` names the variable.
std::string message_1d(const json& r, const std::string& var) {
  const std::string crit = r["criterion"].value("name", std::string("the criterion")), status = r.value("status", "");
  std::vector<double> grid;
  bool decided = true;
  for (const json& p : r["curve"])
    if (p.value("stage", -1) == 0) grid.push_back(p["value"].get<double>()), decided = decided && p["outcome"] != "unavailable";
  std::ostringstream m;
  if (status == "holds_everywhere" || status == "fails_everywhere") {
    m << crit << (status == "holds_everywhere" ? " holds" : " fails") << " at every value of " << var << " evaluated, from "
      << fmt(*std::min_element(grid.begin(), grid.end())) << " to " << fmt(*std::max_element(grid.begin(), grid.end()))
      << (same_everywhere(r["curve"]) ? "; but " + same_everywhere_sentence(var) : ": the limit, if any, lies outside the range") << ".";
    return m.str();
  }
  const json& crossings = r["crossings"];
  m << crit << " crosses " << crossings.size() << (crossings.size() == 1 ? " time" : " times") << " in " << var;
  for (const json& c : crossings) {
    const bool upper = c["kind"] == "upper";
    m << "; holds " << (upper ? "up to " : "from ") << fmt(c["limit"].get<double>()) << " (fails " << (upper ? "from " : "up to ")
      << fmt(c["bracket"][upper ? 1 : 0].get<double>()) << (c["status"] == "converged" ? "" : ", bracket not closed") << ")";
  }
  if (!decided) m << "; some grid values could not be decided (see the curve's messages)";
  if (crossings.size() > 1) m << "; the criterion is not monotonic in " << var;
  return m.str() + ".";
}

json result_1d(const Request& rq, const Searched& s, const json& normalized) {
  const ce::Result1D& r = *s.one;
  const ae::Variable& v = rq.vars[0];
  const std::string status = status_1d(r);
  json crossings = json::array();
  for (const ce::Crossing& c : r.crossings) crossings.push_back(crossing_json(c));
  json holds = json::array();
  for (const ce::Interval& h : r.holds) holds.push_back({h.lo, h.hi});
  std::size_t not_run = 0;
  for (const json& p : s.points) not_run += p["message"].get<std::string>().rfind("not evaluated", 0) == 0;
  json out = {{"status", status},
          {"message", ""},
          {"dimensions", 1},
          {"design", normalized["design"]},
          {"criterion", normalized["criterion"]},
          {"monotonic", r.monotonic()},
          {"crossings", std::move(crossings)},
          {"holds", std::move(holds)},
          {"nominal", nominal_json(r, v.axis)},
          {"curve", curve_json(s)},
          {"runs", s.points.size() - not_run},
          {"grid_points", r.grid.size()},
          {"bisection_stages", r.stages_run},
          {"evaluations_per_stage", rq.per_stage}};
  out["message"] = message_1d(out, v.name);
  if (same_everywhere(out["curve"])) out["warnings"] = json::array({same_everywhere_sentence(v.name)});
  return out;
}

json result_2d(const Request& rq, const Searched& s, const json& normalized) {
  const ce::Result2D& r = *s.two;
  json outcome = json::array(), margin = json::array();
  for (std::size_t i = 0; i < r.grid_a.size(); ++i) {
    json o = json::array(), m = json::array();
    for (std::size_t j = 0; j < r.grid_b.size(); ++j) {
      const ce::Evaluation& e = r.grid_outcomes[i * r.grid_b.size() + j];
      o.push_back(ce::to_string(e.outcome));
      m.push_back(std::isfinite(e.margin) ? json(e.margin) : json());
    }
    outcome.push_back(std::move(o));
    margin.push_back(std::move(m));
  }
  json edges = json::array();
  for (const ce::Edge& e : r.edges) {
    json j = crossing_json(e.bracket);
    j["along"] = rq.vars[static_cast<std::size_t>(e.axis)].name;
    j["at"] = e.fixed;
    edges.push_back(std::move(j));
  }
  json boundary = json::array();
  for (const auto& line : r.boundary) {
    json l = json::array();
    for (const auto& v : line) l.push_back({v[0], v[1]});
    boundary.push_back(std::move(l));
  }
  const bool decided = std::all_of(r.grid_outcomes.begin(), r.grid_outcomes.end(),
                                   [](const ce::Evaluation& e) { return e.outcome != ce::Outcome::unavailable; });
  std::size_t pass = 0;
  for (const ce::Evaluation& e : r.grid_outcomes) pass += e.outcome == ce::Outcome::pass;
  const std::string status = !decided ? "undecided" : r.edges.empty() ? (pass ? "holds_everywhere" : "fails_everywhere") : "found";
  std::ostringstream m;
  m << normalized["criterion"].value("name", std::string("the criterion")) << " holds at " << pass << " of "
    << r.grid_outcomes.size() << " grid points; the boundary crosses " << r.edges.size() << " grid edges in "
    << r.boundary.size() << (r.boundary.size() == 1 ? " line" : " lines");
  if (r.ambiguous_cells) m << " (" << r.ambiguous_cells << " saddle cells resolved by the corners' mean margin)";
  if (!decided) m << "; some grid points could not be decided (see the curve's messages)";
  json out = {{"status", status},           {"message", m.str() + "."},
          {"dimensions", 2},            {"design", normalized["design"]},
          {"criterion", normalized["criterion"]},
          {"grid", {{"a", r.grid_a}, {"b", r.grid_b}, {"outcome", std::move(outcome)}, {"margin", std::move(margin)}}},
          {"edges", std::move(edges)},  {"boundary", std::move(boundary)},
          {"ambiguous_cells", r.ambiguous_cells},
          {"curve", curve_json(s)},     {"runs", s.points.size()},
          {"bisection_stages", r.stages_run}, {"evaluations_per_stage", rq.per_stage}};
  if (same_everywhere(out["curve"])) out["warnings"] = json::array({same_everywhere_sentence(rq.vars[0].name + " and " + rq.vars[1].name)});
  return out;
}

// The pointer of a design variable as the user wrote it: "/design" (one object) or
// "/design/k" (an array).
std::string design_pointer(const json& request, std::size_t k) {
  return request["design"].is_array() ? "/design/" + std::to_string(k) : "/design";
}

// The design check of the request's criterion on its case, normalized by the checks analysis;
// its errors are added with their pointers in the envelope request.
json checks_normalized(const json& request, Errors& errors) {
  json req = json::object();
  for (const char* k : {"vehicle", "asymmetries", "trajectory", "options", "analyses"})
    if (request.contains(k)) req[k] = request[k];
  req["criteria"] = json::array({request["criterion"]});
  try {
    return find("checks")->normalize(req);
  } catch (const ApiError& e) {
    if (e.code() != ErrorCode::invalid_case) throw;
    for (const FieldError& f : e.errors()) {
      std::string p = f.pointer;
      if (p.rfind("/criteria/0", 0) == 0) p = "/criterion" + p.substr(11);
      errors.add(p, f.detail);
    }
    if (e.errors().empty()) errors.add("/criterion", e.detail());
  }
  return json();
}

// A variable that changes only vehicle.structure (joint_count, a pointer into it) moves no
// criterion whose analysis does not read the structure: a flat envelope would say nothing,
// so it is a 422 naming both.
void check_variables_are_read(const json& request, const json& design, const json& criterion, Errors& errors) {
  if (checks::reads_structure(criterion)) return;
  for (std::size_t k = 0; k < design.size(); ++k) {
    const std::string name = design[k].value("variable", std::string());
    if (name != "joint_count" && name.rfind("/vehicle/structure/", 0) != 0) continue;
    errors.add(design_pointer(request, k) + "/variable",
               name.substr(0, 200) + " changes only vehicle.structure, which the criterion " + criterion.value("kind", std::string()) +
                   " does not read (its analysis, " + criterion.value("analysis", std::string()) +
                   ", runs the rigid vehicle): the envelope would be flat and say nothing about " + name.substr(0, 200) +
                   ". The criterion that reads it is flex_cg_tolerance_margin: the flexible vehicle's c.g. tolerance from "
                   "/v1/flex (FLEXCOR: joint slop and bending corrections)");
  }
}

// Each end of each range must give a case the service accepts: the schema's bounds for the
// field, and every rule across fields (read by the same readers as every analysis).
void check_range_ends(const json& request, const json& design, Errors& errors) {
  for (std::size_t k = 0; k < design.size(); ++k) {
    const ae::Variable v = ae::variable(design[k]);
    for (const char* end : {"from", "to"}) {
      json req = request;
      req.erase("design");
      const std::string where = design_pointer(request, k) + "/" + end;
      try {
        ae::apply(req, v, design[k][end].get<double>());
        Errors sub;
        checks_normalized(req, sub);
        for (const FieldError& f : sub.list()) errors.add(where, "gives a case the service does not accept: " + f.pointer + " " + f.detail);
      } catch (const ApiError& e) {
        errors.add(where, "cannot be applied to this case: " + e.detail());
      }
    }
  }
}

class EnvelopeAnalysis final : public Analysis {
 public:
  AnalysisInfo info() const override {
    return {"envelope", "/v1/envelope", "design envelopes: the limit of a design variable where a check criterion stops holding", true,
            "runs"};
  }

  json normalize(const json& request) const override {
    Errors errors;
    long per_stage = kDefaultPointsPerStage;
    {
      Reader root(request, "", errors);
      for (const char* k : {"vehicle", "asymmetries", "trajectory", "options", "design", "criterion", "analyses"}) root.raw(k);
      per_stage = root.integer("evaluations_per_stage", kDefaultPointsPerStage, 1, ce::kMaxPointsPerStage);
    }
    errors.throw_if_any("the envelope request has invalid fields");
    if (!request.contains("criterion") || !request["criterion"].is_object())
      errors.add("/criterion", "is required: one criterion of rollres check, an object with its kind");
    const json design = ae::read_design(request, errors);
    std::size_t points = 1;
    for (const json& d : design) points *= d.value("points", 1);
    if (design.size() == 2 && points > kMaxGrid2d)
      errors.add("/design/1/points", "the 2-D grid would have " + std::to_string(points) + " points, above the limit of " + std::to_string(kMaxGrid2d));
    errors.throw_if_any("the envelope request has invalid fields");
    if (request.contains("criterion") && request["criterion"].is_object() && request["criterion"].value("kind", json()) == "envelope_margin")
      errors.add("/criterion/kind", "envelope_margin judges an envelope; an envelope's criterion must be one that judges a case");
    errors.throw_if_any("the envelope request has invalid fields");
    json out = checks_normalized(request, errors);
    errors.throw_if_any("the envelope request has invalid fields");
    check_variables_are_read(request, design, out["criteria"][0], errors);
    errors.throw_if_any("the envelope request has invalid fields");
    check_range_ends(request, design, errors);
    errors.throw_if_any("the envelope request has invalid fields");
    out["criterion"] = out["criteria"][0];
    out.erase("criteria");
    out["design"] = design;
    out["evaluations_per_stage"] = per_stage;
    return out;
  }

  std::size_t shard_count(const json& normalized) const override {
    const Request r = parse(normalized);
    return stage0(r).size() + static_cast<std::size_t>(stages(r)) * static_cast<std::size_t>(r.per_stage);
  }

  json run_shard(const json& normalized, std::size_t index, const RunContext& ctx) const override {
    const Request r = parse(normalized);
    const std::string sha = sha256_hex(normalized.dump());
    const std::vector<Values> first = stage0(r);
    if (index < first.size()) {
      json e = evaluate(r, sha, first[index], ctx);
      e["stage"] = 0;
      ctx.add_work(1);  // progress in runs: the evaluations this shard answers for
      return {{"stage", 0}, {"points", json::array({e})}};
    }
    const std::size_t per = static_cast<std::size_t>(r.per_stage), j = index - first.size();
    const int stage = static_cast<int>(j / per) + 1;
    const std::size_t slot = j % per;
    // The earlier stages in full (from the memo), and this slot's share of this stage.
    const Searched s = search(
        r,
        [&](const std::vector<Values>& xs, int at) {
          std::vector<json> out;
          for (std::size_t k = 0; k < xs.size(); ++k) {
            const bool mine = at < stage || k % per == slot;
            out.push_back(mine ? evaluate(r, sha, xs[k], ctx) : json{{"outcome", "unavailable"}, {"margin", nullptr}, {"skipped", true}});
          }
          return out;
        },
        stage);
    json points = json::array();
    for (const json& p : s.points)
      if (p["stage"] == stage) points.push_back(p);
    ctx.add_work(static_cast<long>(points.size()));
    return {{"stage", stage}, {"slot", slot}, {"points", std::move(points)}};
  }

  json combine(const json& normalized, std::vector<json> shards, bool /*partial*/) const override {
    const Request r = parse(normalized);
    std::map<Values, json> table;
    for (const json& s : shards) {
      if (!s.is_object() || !s.contains("points")) continue;
      for (const json& p : s["points"]) {
        Values x{p["x"][0].get<double>(), p["x"].size() > 1 ? p["x"][1].get<double>() : 0.0};
        table.emplace(x, p);
      }
    }
    const Searched s = search(
        r,
        each([&](const Values& x) {
          const auto it = table.find(x);
          return it != table.end() ? it->second : unavailable(x, r.vars.size(), "not evaluated: the job stopped before this point");
        }),
        -1);
    json out = r.vars.size() == 1 ? result_1d(r, s, normalized) : result_2d(r, s, normalized);
    ae::integer_values(out);
    return out;
  }

  std::string csv(const json& result) const override;
  std::string svg(const json& result) const override { return plots::envelope_svg(result); }
  void values_to_us(json& result) const override {
    ae::result_values_to_us(result);
    const bool one = result.contains("design") && result["design"].is_array() && result["design"].size() == 1;
    const json* v = one ? &result["design"][0]["variable"] : nullptr;
    const std::string status = result.value("status", "");
    if (result.value("dimensions", 0) == 1 && v && v->is_string() && status != "non_finite")
      result["message"] = message_1d(result, units::named_us_spelling(v->get<std::string>()));
  }
};

// One row per evaluation, by value.
std::string EnvelopeAnalysis::csv(const json& result) const {
  std::ostringstream o;
  const json& design = result.at("design");
  for (const json& d : design) o << d.value("variable", std::string("value")) << ",";
  o << "outcome,margin,stage,message\n";
  for (const json& p : result.at("curve")) {
    if (p.contains("value")) o << p["value"].dump() << ",";
    else o << p["values"][0].dump() << "," << p["values"][1].dump() << ",";
    std::string msg = p.value("message", std::string());
    std::string q = "\"";
    for (char c : msg) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
    o << p["outcome"].get<std::string>() << "," << (p["margin"].is_number() ? p["margin"].dump() : "") << "," << p["stage"].dump()
      << "," << q << "\"\n";
  }
  return o.str();
}

}  // namespace

std::unique_ptr<Analysis> make_envelope_analysis() { return std::make_unique<EnvelopeAnalysis>(); }

}  // namespace rollres::api

#include "api/json_monte_carlo.hpp"

#include <cmath>

#include "api/json_motion_options.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

using core::mc::Distribution;
using core::mc::VectorDispersion;

constexpr double kFullTurnDeg = 360.0;
constexpr long kMaxSeed = (1L << 53) - 1;  // exact in a JSON number read as a double

// A distribution's parameters carry the unit of the quantity in their names (mean_m,
// sigma_deg; none for C_m0 and scale factors), so that a US case's mean_in is converted on
// arrival like any other field (api/units_us.hpp).
struct Unit {
  const char* suffix;  // "_m", "_deg" or ""
  double to_si;        // wire value * to_si = SI value
};
const Unit kLength{"_m", 1.0};
const Unit kAngle{"_deg", units::deg_to_rad(1.0)};
const Unit kPlain{"", 1.0};

// One distribution at `key`: {"distribution": normal | uniform | fixed, and its parameters
// in `unit`}, converted to SI, echoed as given with the defaults.
Distribution read_distribution(Reader& parent, const char* key, const Unit& unit, json& echo) {
  Reader d = parent.object(key, true);
  if (d.ok() && !d.has("distribution")) d.errors().add(d.child("distribution"), "is required: normal, uniform or fixed");
  const std::string kind = d.string("distribution", "", {"normal", "uniform", "fixed"});
  const std::string u = unit.suffix;
  const std::string mean = "mean" + u, sigma = "sigma" + u, lower = "lower" + u, upper = "upper" + u;
  const std::string low = "low" + u, high = "high" + u, value = "value" + u;
  auto si = [&](std::optional<double> v) { return v ? std::optional(*v * unit.to_si) : std::nullopt; };
  Distribution out;
  json e = {{"distribution", kind}};
  if (kind == "normal") {
    const double m = d.number(mean.c_str()), sd = d.number(sigma.c_str());
    const std::optional<double> lo = d.optional_number(lower.c_str()), hi = d.optional_number(upper.c_str());
    out = Distribution::normal_of(m * unit.to_si, sd * unit.to_si, si(lo), si(hi));
    e[mean] = m;
    e[sigma] = sd;
    if (lo) e[lower] = *lo;
    if (hi) e[upper] = *hi;
  } else if (kind == "uniform") {
    const double a = d.number(low.c_str()), b = d.number(high.c_str());
    out = Distribution::uniform_on(a * unit.to_si, b * unit.to_si);
    e[low] = a;
    e[high] = b;
  } else if (kind == "fixed") {
    const double v = d.number(value.c_str());
    out = Distribution::fixed_at(v * unit.to_si);
    e[value] = v;
  }
  // The rules (sigma >= 0, low <= high, a truncation that keeps probability) are core's; its
  // pointers name the parameters without the unit, so the unit is put back.
  if (!kind.empty())
    for (core::Issue& i : core::mc::validate(out, d.pointer())) d.errors().add(i.pointer + u, i.detail);
  echo[key] = std::move(e);
  return out;
}

// A lateral vector: {magnitude, orientation} (orientation default uniform over a turn) or {y, z}.
std::optional<VectorDispersion> read_vector(Reader& parent, const char* key, const Unit& unit, json& echo) {
  if (!parent.has(key)) return std::nullopt;
  Reader v = parent.object(key, true);
  VectorDispersion out;
  json e = json::object();
  if (v.has("y") || v.has("z")) {
    out.form = VectorDispersion::Form::axes;
    out.y = read_distribution(v, "y", unit, e);
    out.z = read_distribution(v, "z", unit, e);
  } else {
    out.magnitude = read_distribution(v, "magnitude", unit, e);
    if (v.has("orientation")) {
      out.orientation_rad = read_distribution(v, "orientation", kAngle, e);
    } else {
      out.orientation_rad = Distribution::uniform_on(0.0, units::deg_to_rad(kFullTurnDeg));
      e["orientation"] = {{"distribution", "uniform"}, {"low_deg", 0.0}, {"high_deg", kFullTurnDeg}};
    }
  }
  echo[key] = std::move(e);
  return out;
}

void read_fin_cant(Reader& parent, core::mc::Dispersions& out, json& echo) {
  if (!parent.has("fin_cant")) return;
  Reader f = parent.object("fin_cant", true);
  json e = json::object();
  core::mc::FinCantDispersion fc;
  if (f.has("mean_cant")) fc.mean_cant_rad = read_distribution(f, "mean_cant", kAngle, e);
  fc.misalignment_rad = read_distribution(f, "misalignment", kAngle, e);
  const double per_deg = f.number("trim_c_m0_per_deg", Range::closed(-1.0, 1.0));
  fc.trim_c_m0_per_rad = per_deg / units::deg_to_rad(1.0);
  e["trim_c_m0_per_deg"] = per_deg;
  out.fin_cant = fc;
  echo["fin_cant"] = std::move(e);
}

}  // namespace

void read_dispersions(Reader& d, core::mc::Dispersions& out, json& echo) {
  out.cg_offset_m = read_vector(d, "cg_offset", kLength, echo);
  read_fin_cant(d, out, echo);
  out.thrust_misalignment_rad = read_vector(d, "thrust_misalignment", kAngle, echo);
  out.nozzle_offset_m = read_vector(d, "nozzle_offset", kLength, echo);
  out.c_m0 = read_vector(d, "c_m0", kPlain, echo);
  for (int s = 0; s < core::mc::kScaleCount; ++s) {
    const char* key = core::mc::to_string(static_cast<core::mc::Scale>(s));
    if (d.has(key)) out.scale[s] = read_distribution(d, key, kPlain, echo);
  }
}

MonteCarloRequest read_monte_carlo_request(const json& request, json* echo_out) {
  MonteCarloRequest out;
  json echo = json::object();
  read_case_request(request, echo, out.c, [&](Reader& o, bool case_ok, const CommonOptions& common) {
    out.model = common.aero_model;
    MotionOptionRules rules;
    rules.whole_window_output = true;
    rules.allow_hold_spin = false;
    out.motion = read_motion_options(o, out.c, case_ok, common, echo, rules);
    {
      Reader d = o.object("dispersions", true);
      json d_echo = json::object();
      read_dispersions(d, out.dispersions, d_echo);
      echo["dispersions"] = std::move(d_echo);
    }
    out.samples = o.integer("samples", out.samples, 1, kMaxMonteCarloSamples);
    out.seed = static_cast<std::uint64_t>(o.integer("seed", 1, 0, kMaxSeed));
    out.sampling = o.string("sampling", "random", {"random", "sobol"}) == "sobol" ? core::mc::Sampling::sobol
                                                                                  : core::mc::Sampling::random;
    out.shard_size = o.integer("shard_size", out.shard_size, 1, 100'000);
    out.listed_samples = o.integer("listed_samples", out.listed_samples, 0, kMaxListedSamples);
    out.confidence = o.number("confidence", out.confidence, {core::Bound{0.5, 1.0, false, true}});
    const double limit_deg = units::rad_to_deg(out.motion.alpha_t_limit_rad);
    const double exceed_deg = o.number("exceedance_alpha_t_deg", limit_deg, Range::above_to(0.0, 90.0));
    if (exceed_deg > limit_deg * (1 + 1e-12))
      o.errors().add(o.child("exceedance_alpha_t_deg"),
                     "must not exceed alpha_t_limit_deg (" + std::to_string(limit_deg) + "), where every run stops");
    out.exceedance_alpha_t_rad = units::deg_to_rad(exceed_deg);
    echo["samples"] = out.samples;
    echo["seed"] = out.seed;
    echo["sampling"] = core::mc::to_string(out.sampling);
    echo["shard_size"] = out.shard_size;
    echo["listed_samples"] = out.listed_samples;
    echo["confidence"] = out.confidence;
    echo["exceedance_alpha_t_deg"] = exceed_deg;
  });
  if (echo_out) *echo_out = std::move(echo);
  return out;
}

}  // namespace rollres::api

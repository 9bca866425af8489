#include "core/stages.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/format.hpp"
#include "core/table.hpp"
#include "core/units.hpp"

namespace rollres::core {
namespace {

std::string num(double v) { return format_number(v, 8); }

bool follows_thrust(const Stage& s) { return !s.mass_flow_kg_s.has_value(); }

double burn_time(const Stage& s) { return s.thrust_time_s.empty() ? 0.0 : s.thrust_time_s.back(); }

double total_impulse(const Stage& s) {
  double sum = 0;
  for (std::size_t j = 1; j < s.thrust_time_s.size(); ++j)
    sum += 0.5 * (s.thrust_n[j] + s.thrust_n[j - 1]) * (s.thrust_time_s[j] - s.thrust_time_s[j - 1]);
  return sum;
}

// Propellant implied by the flow rule alone (NaN when the rule does not fix it).
double implied_propellant(const Stage& s) {
  if (s.specific_impulse_s) return total_impulse(s) / (units::kG0 * *s.specific_impulse_s);
  if (s.mass_flow_kg_s) return *s.mass_flow_kg_s * burn_time(s);
  return std::nan("");
}

void check_mass(const StageMass& m, const std::string& p, bool mass_may_be_derived, Issues& out) {
  auto positive = [&](double v, const char* key) { check(out, p + "/" + key, v, Bound::above(0)); };
  if (!(mass_may_be_derived && std::isnan(m.mass_kg))) positive(m.mass_kg, "mass_kg");
  positive(m.pitch_inertia_kg_m2, "pitch_inertia_kg_m2");
  positive(m.roll_inertia_kg_m2, "roll_inertia_kg_m2");
  check(out, p + "/x_cg_m", m.x_cg_m, Bound::at_least(0).in("m"));
}

}  // namespace

Issues validate(const std::vector<Stage>& stages, const std::string& prefix) {
  Issues out;
  if (stages.empty()) out.push_back({prefix, "needs at least one stage"});
  if (stages.size() > 8) out.push_back({prefix, "allows at most 8 stages, has " + std::to_string(stages.size())});
  bool one_stays = false;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const Stage& s = stages[i];
    const std::string p = prefix + "/" + std::to_string(i);
    const std::size_t before = out.size();
    check(out, p + "/ignition_s", s.ignition_s, Bound::at_least(0).in("s"));
    if (s.thrust_time_s.size() < 2) {
      out.push_back({p + "/thrust/time_s", "needs at least 2 points (a burn from 0 to the burn time)"});
    } else if (s.thrust_time_s.front() != 0.0) {
      out.push_back({p + "/thrust/time_s/0", "must be 0: times are counted from ignition"});
    } else if (auto e = check_abscissa(s.thrust_time_s); !e.empty()) {
      out.push_back({p + "/thrust/time_s", e});
    }
    if (s.thrust_n.size() != s.thrust_time_s.size())
      out.push_back({p + "/thrust/thrust_n", "has " + std::to_string(s.thrust_n.size()) + " values but time_s has " +
                                                 std::to_string(s.thrust_time_s.size())});
    for (std::size_t j = 0; j < s.thrust_n.size(); ++j)
      if (!check(out, p + "/thrust/thrust_n/" + std::to_string(j), s.thrust_n[j], Bound::at_least(0).in("N"))) break;
    if (s.specific_impulse_s && s.mass_flow_kg_s)
      out.push_back({p + "/mass_flow_kg_s", "give specific_impulse_s or mass_flow_kg_s, not both"});
    if (s.specific_impulse_s) check(out, p + "/specific_impulse_s", *s.specific_impulse_s, Bound{0, 1e4, true, true, "s"});
    if (s.mass_flow_kg_s) check(out, p + "/mass_flow_kg_s", *s.mass_flow_kg_s, Bound::above(0).in("kg/s"));
    const bool derivable = s.specific_impulse_s.has_value() || s.mass_flow_kg_s.has_value();
    check_mass(s.loaded, p + "/loaded", false, out);
    check_mass(s.burnt_out, p + "/burnt_out", derivable, out);
    if (std::isnan(s.burnt_out.mass_kg) && !derivable)
      out.push_back({p + "/burnt_out/mass_kg", "is required unless specific_impulse_s or mass_flow_kg_s is given"});
    check(out, p + "/nozzle_x_m", s.nozzle_x_m, Bound::at_least(0).in("m"));
    if (out.size() != before) continue;  // the checks below need well-formed numbers

    if (follows_thrust(s) && !(total_impulse(s) > 0))
      out.push_back({p + "/thrust/thrust_n", "delivers no impulse: the propellant flow follows the thrust"});
    const double implied = implied_propellant(s);
    double prop = s.loaded.mass_kg - s.burnt_out.mass_kg;
    if (std::isnan(s.burnt_out.mass_kg)) prop = implied;
    if (!(prop > 0))
      out.push_back({p + "/burnt_out/mass_kg", "must be below loaded/mass_kg (the stage burns propellant)"});
    else if (!(prop < s.loaded.mass_kg))
      out.push_back({p + (s.specific_impulse_s ? "/specific_impulse_s" : "/mass_flow_kg_s"),
                     "implies " + num(prop) + " kg of propellant, not less than the loaded mass " + num(s.loaded.mass_kg)});
    if (!std::isnan(s.burnt_out.mass_kg) && std::isfinite(implied) && prop > 0 && std::abs(implied - prop) > 0.02 * prop)
      out.push_back({p + (s.specific_impulse_s ? "/specific_impulse_s" : "/mass_flow_kg_s"),
                     "implies " + num(implied) + " kg of propellant but loaded - burnt_out is " + num(prop) +
                         " kg; they must agree to 2% (or omit burnt_out/mass_kg)"});
    const double t_bo = s.ignition_s + burn_time(s);
    if (s.separation_s) {
      if (!std::isfinite(*s.separation_s) || *s.separation_s < t_bo)
        out.push_back({p + "/separation_s", "must be at or after the stage's burnout at " + num(t_bo) + " s, is " +
                                                num(*s.separation_s)});
    } else {
      one_stays = true;
    }
  }
  if (!stages.empty() && !one_stays)
    out.push_back({prefix, "every stage separates: the last stage (which carries the payload) must have no separation_s"});
  return out;
}

StageModel::StageModel(std::vector<Stage> stages) : stages_(std::move(stages)) {
  if (auto issues = validate(stages_, "/stages"); !issues.empty())
    throw std::invalid_argument("StageModel: " + issues.front().pointer + " " + issues.front().detail);
  for (auto& s : stages_) {
    std::vector<double> cum(s.thrust_time_s.size(), 0.0);
    for (std::size_t j = 1; j < cum.size(); ++j)
      cum[j] = cum[j - 1] + 0.5 * (s.thrust_n[j] + s.thrust_n[j - 1]) * (s.thrust_time_s[j] - s.thrust_time_s[j - 1]);
    total_impulse_.push_back(cum.back());
    cum_impulse_.push_back(std::move(cum));
    if (std::isnan(s.burnt_out.mass_kg)) s.burnt_out.mass_kg = s.loaded.mass_kg - implied_propellant(s);
    prop_.push_back(s.loaded.mass_kg - s.burnt_out.mass_kg);
    breaks_.push_back(s.ignition_s);
    breaks_.push_back(s.ignition_s + burn_time(s));
    if (s.separation_s) breaks_.push_back(*s.separation_s);
  }
  std::sort(breaks_.begin(), breaks_.end());
  breaks_.erase(std::unique(breaks_.begin(), breaks_.end()), breaks_.end());
}

double StageModel::burnout_s(std::size_t i) const { return stages_[i].ignition_s + burn_time(stages_[i]); }

double StageModel::sustainer_nozzle_x_m() const {
  for (std::size_t i = stages_.size(); i-- > 0;)
    if (!stages_[i].separation_s) return stages_[i].nozzle_x_m;
  return stages_.back().nozzle_x_m;
}

double StageModel::fraction(std::size_t i, double t) const {
  const Stage& s = stages_[i];
  const double tau = t - s.ignition_s;
  const double tb = burn_time(s);
  if (tau <= 0) return 0.0;
  if (tau >= tb) return 1.0;
  if (!follows_thrust(s)) return tau / tb;  // constant mass flow
  const Bracket b = bracket(s.thrust_time_s, tau);
  const double t0 = s.thrust_time_s[b.i], f0 = s.thrust_n[b.i];
  const double f1 = s.thrust_n[b.i] + b.frac * (s.thrust_n[b.i + 1] - s.thrust_n[b.i]);
  // Cumulative impulse: trapezoid of the linear thrust segment, exact.
  const double impulse = cum_impulse_[i][b.i] + 0.5 * (f0 + f1) * (tau - t0);
  return impulse / total_impulse_[i];
}

double StageModel::thrust(std::size_t i, double t, bool right) const {
  const Stage& s = stages_[i];
  const double tau = t - s.ignition_s;
  const double tb = burn_time(s);
  const bool burning = right ? (tau >= 0 && tau < tb) : (tau > 0 && tau <= tb);
  if (!burning) return 0.0;
  const Bracket b = bracket(s.thrust_time_s, tau);
  return s.thrust_n[b.i] + b.frac * (s.thrust_n[b.i + 1] - s.thrust_n[b.i]);
}

double StageModel::mass_flow(std::size_t i, double t, bool right) const {
  const Stage& s = stages_[i];
  const double tau = t - s.ignition_s;
  const double tb = burn_time(s);
  const bool burning = right ? (tau >= 0 && tau < tb) : (tau > 0 && tau <= tb);
  if (!burning) return 0.0;
  if (!follows_thrust(s)) return prop_[i] / tb;
  return prop_[i] * thrust(i, t, right) / total_impulse_[i];
}

StageModel::Point StageModel::at(double t, bool right) const {
  Point p;
  double moment = 0;  // sum m_i x_i
  struct Part {
    double m, i, x;
  };
  Part parts[8];
  std::size_t n = 0;
  for (std::size_t k = 0; k < stages_.size(); ++k) {
    const Stage& s = stages_[k];
    if (s.separation_s && (right ? t >= *s.separation_s : t > *s.separation_s)) continue;  // dropped
    const double f = fraction(k, t);
    auto lerp = [f](double a, double b) { return a + f * (b - a); };
    const double m = s.loaded.mass_kg - f * prop_[k];
    const double x = lerp(s.loaded.x_cg_m, s.burnt_out.x_cg_m);
    parts[n++] = {m, lerp(s.loaded.pitch_inertia_kg_m2, s.burnt_out.pitch_inertia_kg_m2), x};
    p.roll_inertia_kg_m2 += lerp(s.loaded.roll_inertia_kg_m2, s.burnt_out.roll_inertia_kg_m2);
    p.mass_kg += m;
    moment += m * x;
    p.thrust_n += thrust(k, t, right);
    p.mass_flow_kg_s += mass_flow(k, t, right);
  }
  p.x_cg_m = moment / p.mass_kg;
  for (std::size_t k = 0; k < n; ++k) {
    const double arm = parts[k].x - p.x_cg_m;
    p.pitch_inertia_kg_m2 += parts[k].i + parts[k].m * arm * arm;  // parallel-axis theorem
  }
  return p;
}

}  // namespace rollres::core

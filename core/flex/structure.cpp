#include "core/flex/structure.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <string>

#include "core/format.hpp"
#include "core/units.hpp"

namespace rollres::core::flex {
namespace {

std::string num(double v) { return format_number(v, 8); }

}  // namespace

double Structure::total_mass_kg() const {
  double m = 0.0;
  for (const auto& b : blocks) m += b.mass_kg;
  for (const auto& g : segments) m += g.mass_per_length_kg_m * (g.x_end_m - g.x_start_m);
  return m;
}

namespace {

using Add = std::function<void(const std::string&, const std::string&)>;

bool finite(double v) { return std::isfinite(v); }

// The rule of `b` at p (core/rule.hpp), through the structure's own sink.
void bounded(const Add& add, const std::string& p, double v, const Bound& b) {
  if (!b.admits(v)) add(p, b.violation(v));
}

void check_segments(const Structure& s, const Add& add) {
  if (s.segments.empty()) add("/segments", "needs at least one beam segment");
  for (std::size_t i = 0; i < s.segments.size(); ++i) {
    const auto& g = s.segments[i];
    const std::string p = "/segments/" + std::to_string(i);
    const double expected_start = i == 0 ? 0.0 : s.segments[i - 1].x_end_m;
    if (!finite(g.x_start_m) || std::fabs(g.x_start_m - expected_start) > 1e-9 * std::max(1.0, std::fabs(expected_start)))
      add(p + "/x_start_m", i == 0 ? "the first segment must start at the nose (0 m), starts at " + num(g.x_start_m)
                                   : "segments must be contiguous: starts at " + num(g.x_start_m) +
                                         " m, the previous one ends at " + num(expected_start) + " m");
    if (!finite(g.x_end_m) || !(g.x_end_m > g.x_start_m))
      add(p + "/x_end_m", "must be greater than x_start_m (" + num(g.x_start_m) + " m), is " + num(g.x_end_m) + " m");
    if (!g.rigid && (!finite(g.ei_y_n_m2) || !(g.ei_y_n_m2 > 0)))
      add(p + "/ei_y_n_m2", "bending stiffness must be > 0 (or the segment rigid), is " + num(g.ei_y_n_m2));
    if (!g.rigid && (!finite(g.ei_z_n_m2) || !(g.ei_z_n_m2 > 0)))
      add(p + "/ei_z_n_m2", "bending stiffness must be > 0 (or the segment rigid), is " + num(g.ei_z_n_m2));
    bounded(add, p + "/gj_n_m2", g.gj_n_m2, Bound::above(0).in("N m^2"));
    bounded(add, p + "/mass_per_length_kg_m", g.mass_per_length_kg_m, Bound::at_least(0).in("kg/m"));
    bounded(add, p + "/roll_inertia_per_length_kg_m", g.roll_inertia_per_length_kg_m, Bound::at_least(0).in("kg m"));
  }
  if (!s.segments.empty() && s.joints.empty() &&
      std::all_of(s.segments.begin(), s.segments.end(), [](const BeamSegment& g) { return g.rigid; }))
    add("/segments", "every segment is rigid and there are no joints: the body has no elastic modes");
}

void check_joints(const Structure& s, const Add& add) {
  const double L = s.length_m();
  for (std::size_t i = 0; i < s.joints.size(); ++i) {
    const auto& j = s.joints[i];
    const std::string p = "/joints/" + std::to_string(i);
    if (!finite(j.x_m) || !(j.x_m > 0.0 && j.x_m < L))
      add(p + "/x_m", "joint at " + num(j.x_m) + " m is outside the body (0, " + num(L) + ") m");
    bounded(add, p + "/k_y_n_m_rad", j.k_y_n_m_rad, Bound::above(0).in("N m/rad"));
    bounded(add, p + "/k_z_n_m_rad", j.k_z_n_m_rad, Bound::above(0).in("N m/rad"));
    bounded(add, p + "/slop_deg", units::rad_to_deg(j.slop_rad), Bound::at_least(0).in("deg"));
    for (std::size_t k = 0; k < i; ++k)
      if (std::fabs(s.joints[k].x_m - j.x_m) < 1e-9 * std::max(1.0, L))
        add(p + "/x_m", "two joints at the same station (" + num(j.x_m) + " m), see joint " + std::to_string(k));
  }
}

void check_blocks(const Structure& s, const Add& add) {
  const double L = s.length_m();
  if (s.blocks.empty()) add("/blocks", "needs at least one mass block");
  for (std::size_t i = 0; i < s.blocks.size(); ++i) {
    const auto& b = s.blocks[i];
    const std::string p = "/blocks/" + std::to_string(i);
    bounded(add, p + "/mass_kg", b.mass_kg, Bound::above(0).in("kg"));
    bounded(add, p + "/length_m", b.length_m, Bound::at_least(0).in("m"));
    if (!finite(b.x_m) || b.x_fore() < -1e-12 || b.x_aft() > L + 1e-12)
      add(p + "/x_m", "block [" + num(b.x_fore()) + ", " + num(b.x_aft()) + "] m is outside the body [0, " + num(L) + "] m");
    bounded(add, p + "/pitch_inertia_kg_m2", b.pitch_inertia_kg_m2, Bound::at_least(0).in("kg m^2"));
    bounded(add, p + "/roll_inertia_kg_m2", b.roll_inertia_kg_m2, Bound::at_least(0).in("kg m^2"));
    bounded(add, p + "/sigma_y_kg_m", b.sigma_y_kg_m, Bound{});
    bounded(add, p + "/sigma_z_kg_m", b.sigma_z_kg_m, Bound{});
  }
}

// Overlap: sort by fore edge; a block overlaps an earlier one if it starts before the
// furthest aft edge seen so far (point blocks overlap when they share a station).
void check_block_overlap(const Structure& s, const Add& add) {
  std::vector<std::size_t> order(s.blocks.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.blocks[a].x_fore() < s.blocks[b].x_fore(); });
  const double tol = 1e-9 * std::max(1.0, s.length_m());
  std::size_t reach = order.empty() ? 0 : order[0];  // the block with the furthest aft edge so far
  for (std::size_t k = 1; k < order.size(); ++k) {
    const auto& prev = s.blocks[reach];
    const auto& cur = s.blocks[order[k]];
    const bool overlap = (cur.length_m == 0 && prev.length_m == 0) ? std::fabs(cur.x_m - prev.x_m) < tol
                                                                   : cur.x_fore() < prev.x_aft() - tol;
    if (overlap)
      add("/blocks/" + std::to_string(order[k]),
          "overlaps block " + std::to_string(reach) + " ([" + num(prev.x_fore()) + ", " + num(prev.x_aft()) + "] m)");
    if (cur.x_aft() > prev.x_aft() || (cur.x_aft() == prev.x_aft() && cur.length_m == 0)) reach = order[k];
  }
}

// Enough inertia for one elastic mode beyond the two rigid ones: distributed mass, or at
// least three lumped inertias (block masses and block pitch inertias).
void check_mass_model(const Structure& s, const Add& add) {
  bool distributed = false;
  int lumped = 0;
  for (const auto& g : s.segments) distributed = distributed || g.mass_per_length_kg_m > 0;
  for (const auto& b : s.blocks) lumped += (b.mass_kg > 0) + (b.pitch_inertia_kg_m2 > 0);
  if (!distributed && lumped < 3 && !s.blocks.empty())
    add("/blocks", "the mass model has no elastic mode: give three blocks, a block pitch inertia, or segment mass");
}

void check_load_stations(const Structure& s, const Add& add) {
  const double L = s.length_m();
  if (s.normal_force.x_m.size() != s.normal_force.weight.size())
    add("/normal_force_distribution/weight", "needs one weight per station");
  double wsum = 0.0;
  for (std::size_t i = 0; i < s.normal_force.x_m.size(); ++i) {
    const double x = s.normal_force.x_m[i];
    if (!finite(x) || x < 0 || x > L) add("/normal_force_distribution/x_m/" + std::to_string(i), "station is outside the body");
    if (i < s.normal_force.weight.size()) wsum += s.normal_force.weight[i];
  }
  if (!s.normal_force.x_m.empty() && !(wsum > 0)) add("/normal_force_distribution/weight", "weights must sum to > 0");
  bounded(add, "/five_point_radius_m", s.five_point_radius_m, Bound::at_least(0).in("m"));
  if (!finite(s.trim_station_m) || s.trim_station_m < 0 || s.trim_station_m > L)
    add("/trim_station_m", "station is outside the body");
}

}  // namespace

Issues validate(const Structure& s, const std::string& prefix) {
  Issues out;
  const Add add = [&](const std::string& p, const std::string& d) { out.push_back({prefix + p, d}); };
  check_segments(s, add);
  check_joints(s, add);
  check_blocks(s, add);
  check_block_overlap(s, add);
  check_mass_model(s, add);
  check_load_stations(s, add);
  return out;
}

}  // namespace rollres::core::flex

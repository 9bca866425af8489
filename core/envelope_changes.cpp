#include "core/envelope_changes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rollres::core::envelope {
namespace {

// The parallel-axis sum of a body and a component, as increments that vanish with m_p.
void combine(double& m, double& x, double& pitch, double& roll, const PointMass& p) {
  const double m1 = m + p.mass_kg;
  const double x1 = x + p.mass_kg * (p.x_m - x) / m1;
  pitch = pitch + p.pitch_inertia_kg_m2 + m * (x - x1) * (x - x1) + p.mass_kg * (p.x_m - x1) * (p.x_m - x1);
  roll = roll + p.roll_inertia_kg_m2;
  m = m1;
  x = x1;
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

StageMass with_point_mass(const StageMass& body, const PointMass& p) {
  StageMass out = body;
  combine(out.mass_kg, out.x_cg_m, out.pitch_inertia_kg_m2, out.roll_inertia_kg_m2, p);
  return out;
}

flex::MassBlock with_point_mass(const flex::MassBlock& block, const PointMass& p) {
  flex::MassBlock out = block;
  combine(out.mass_kg, out.x_m, out.pitch_inertia_kg_m2, out.roll_inertia_kg_m2, p);
  return out;
}

Issues validate(const Lengthening& l, const std::string& prefix) {
  Issues out;
  auto add = [&](const char* key, std::string what) { out.push_back({prefix + "/" + key, std::move(what)}); };
  if (!finite(l.cut_x_m) || l.cut_x_m <= 0) add("station_m", "must be a station aft of the nose tip (> 0)");
  if (!finite(l.added_m)) add("to", "must be a finite length");
  if (!finite(l.forward_mass_kg) || l.forward_mass_kg < 0) add("forward_mass_kg", "must be >= 0");
  if (!finite(l.forward_x_cg_m) || l.forward_x_cg_m < 0 || l.forward_x_cg_m > l.cut_x_m)
    add("forward_x_cg_m", "must lie between the nose tip and the cut (station_m)");
  if (!finite(l.section_mass_per_m_kg) || l.section_mass_per_m_kg < 0) add("mass_per_length_kg_m", "must be >= 0");
  if (!finite(l.section_radius_m) || l.section_radius_m < 0) add("section_radius_m", "must be >= 0");
  if (!finite(l.forward_c_n_alpha) || l.forward_c_n_alpha < 0) add("forward_c_n_alpha_per_rad", "must be >= 0");
  return out;
}

double shifted(double x, const Lengthening& l) { return x > l.cut_x_m ? x + l.added_m : x; }

PointMass section(const Lengthening& l) {
  PointMass p;
  p.mass_kg = l.section_mass_per_m_kg * l.added_m;
  p.x_m = l.cut_x_m + 0.5 * l.added_m;
  p.pitch_inertia_kg_m2 = p.mass_kg * l.added_m * l.added_m / 12.0;  // slender rod about its centre
  p.roll_inertia_kg_m2 = p.mass_kg * l.section_radius_m * l.section_radius_m;
  return p;
}

StageMass shifted(const StageMass& body, const Lengthening& l) {
  StageMass out = body;
  out.x_cg_m = shifted(body.x_cg_m, l);
  return out;
}

StageMass lengthened_carrier(const StageMass& body, const Lengthening& l) {
  const double m = body.mass_kg, m_f = l.forward_mass_kg;
  if (!(m_f < m)) throw std::invalid_argument("the mass forward of the cut must be below the mass of the body that carries it");
  const double m_a = m - m_f;
  const double x_a = (m * body.x_cg_m - m_f * l.forward_x_cg_m) / m_a;
  const double d = x_a - l.forward_x_cg_m, dl = l.added_m;
  StageMass out = body;
  out.x_cg_m = body.x_cg_m + (m_a / m) * dl;
  out.pitch_inertia_kg_m2 = body.pitch_inertia_kg_m2 + (m_f * m_a / m) * ((d + dl) * (d + dl) - d * d);
  return with_point_mass(out, section(l));
}

double lengthened_x_cp(double x_cp_m, double c_n_alpha, const Lengthening& l) {
  const double aft_share = c_n_alpha > 0 ? std::clamp(1.0 - l.forward_c_n_alpha / c_n_alpha, 0.0, 1.0) : 1.0;
  return x_cp_m + l.added_m * aft_share;
}

namespace {

// The bays' ends: 0, the joints' stations in order, the body's length.
std::vector<double> bay_ends(const std::vector<PlacedJoint>& joints, double length_m) {
  std::vector<double> x{0.0};
  for (const auto& j : joints) x.push_back(j.joint.x_m);
  x.push_back(length_m);
  return x;
}

void add_joint(std::vector<PlacedJoint>& joints, double length_m, int serial) {
  const std::vector<double> x = bay_ends(joints, length_m);
  std::size_t widest = 0;
  for (std::size_t k = 1; k + 1 < x.size(); ++k)
    if (x[k + 1] - x[k] > x[widest + 1] - x[widest]) widest = k;
  // Bay k lies between joint k - 1 (forward) and joint k (aft); its middle is as near to
  // both, so the copy is of joint k - 1, or of joint 0 for the bay behind the nose.
  PlacedJoint j = joints[widest == 0 ? 0 : widest - 1];
  j.joint.name = "added " + std::to_string(serial);
  j.joint.x_m = 0.5 * (x[widest] + x[widest + 1]);
  j.added = true;
  joints.insert(joints.begin() + static_cast<std::ptrdiff_t>(widest), j);
}

void remove_joint(std::vector<PlacedJoint>& joints, double length_m) {
  const std::vector<double> x = bay_ends(joints, length_m);
  std::size_t best = 0;  // joint k spans x[k] .. x[k + 2]
  for (std::size_t k = 1; k < joints.size(); ++k)
    if (x[k + 2] - x[k] < x[best + 2] - x[best]) best = k;
  joints.erase(joints.begin() + static_cast<std::ptrdiff_t>(best));
}

}  // namespace

std::vector<PlacedJoint> place_joints(const flex::Structure& s, int count) {
  if (count < 0) throw std::invalid_argument("a joint count cannot be negative");
  std::vector<PlacedJoint> joints;
  for (std::size_t i = 0; i < s.joints.size(); ++i) joints.push_back({s.joints[i], i, false});
  if (static_cast<std::size_t>(count) == joints.size()) return joints;
  std::stable_sort(joints.begin(), joints.end(), [](const PlacedJoint& a, const PlacedJoint& b) { return a.joint.x_m < b.joint.x_m; });
  if (joints.empty()) throw std::invalid_argument("joints can be added only to a structure that has one to copy");
  int serial = 0;
  while (joints.size() < static_cast<std::size_t>(count)) add_joint(joints, s.length_m(), ++serial);
  while (joints.size() > static_cast<std::size_t>(count)) remove_joint(joints, s.length_m());
  return joints;
}

std::vector<flex::Joint> with_joint_count(const flex::Structure& s, int count) {
  std::vector<flex::Joint> out;
  for (const PlacedJoint& p : place_joints(s, count)) out.push_back(p.joint);
  return out;
}

}  // namespace rollres::core::envelope

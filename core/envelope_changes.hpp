// Structured design changes of an envelope (docs/physics.md §13): changes that keep a case
// consistent, applied to the parts of a case they touch. Mass properties combine by the
// parallel-axis theorem (docs/physics.md §8, the stack):
//   m = sum m_i,  x_cg = sum m_i x_i / m,  I = sum (I_i + m_i (x_i - x_cg)^2),  Ix = sum Ix_i.
// A change of zero leaves every value bit for bit as it was (the forms below are written
// as increments that vanish exactly).
//
// The api layer (api/envelope_design.cpp) finds the parts in a wire case and writes them
// back; the arithmetic is here. Thread-safety: pure functions.
#pragma once

#include <string>
#include <vector>

#include "core/flex/structure.hpp"
#include "core/stages.hpp"

namespace rollres::core::envelope {

// A component: mass at a station, with its own inertias about its own c.g.
struct PointMass {
  double mass_kg = 0.0;
  double x_m = 0.0;
  double pitch_inertia_kg_m2 = 0.0;
  double roll_inertia_kg_m2 = 0.0;
};

// The body with the component added:
//   m' = m + m_p,  x' = x + m_p (x_p - x) / m',
//   I' = I + I_p + m (x - x')^2 + m_p (x_p - x')^2,  Ix' = Ix + Ix_p.
// A StageMass is any body's mass properties (a stage, a row of a mass table).
StageMass with_point_mass(const StageMass& body, const PointMass& p);
flex::MassBlock with_point_mass(const flex::MassBlock& block, const PointMass& p);

// The body lengthened at a cut: everything aft of `cut_x_m` moves aft by `added_m`, the
// part forward of the cut stays, and a section (mass and inertias of the added length,
// centred at cut + added / 2) joins the body that carries the forward part.
struct Lengthening {
  double cut_x_m = 0.0;
  double added_m = 0.0;
  double forward_mass_kg = 0.0;  // the mass forward of the cut (in the body that carries it)
  double forward_x_cg_m = 0.0;   // its c.g. (<= cut)
  double section_mass_per_m_kg = 0.0;
  double section_radius_m = 0.0;  // the section is a thin shell of this radius (roll inertia m r^2)
  double forward_c_n_alpha = 0.0;  // the normal-force derivative forward of the cut, per rad
};
// Every rule broken, pointers rooted at prefix ("/design/0").
Issues validate(const Lengthening& l, const std::string& prefix);

// A station after the lengthening: x + added_m aft of the cut, x at and forward of it.
double shifted(double x, const Lengthening& l);
// The added section as a component.
PointMass section(const Lengthening& l);
// A body wholly forward or aft of the cut (a stage without the forward part): its c.g.
// shifted, inertias unchanged.
StageMass shifted(const StageMass& body, const Lengthening& l);
// The body that carries the forward part: its aft part (the body less the forward part,
// m_a = m - m_f at x_a) moves aft by added_m, which gives
//   x' = x + (m_a / m) dL,  I' = I + (m_f m_a / m) ((d + dL)^2 - d^2),  d = x_a - x_f,
// and then the section is added. Throws std::invalid_argument if m_f >= m.
StageMass lengthened_carrier(const StageMass& body, const Lengthening& l);
// The centre of pressure at one Mach: the lift forward of the cut stays, the rest (C_Na -
// C_Na,f) moves aft with the aft body: x_cp' = x_cp + dL (1 - C_Na,f / C_Na). The body's
// added cylinder carries no normal force (slender-body theory, docs/physics.md §11).
double lengthened_x_cp(double x_cp_m, double c_n_alpha, const Lengthening& l);

// The structure with `count` joints (docs/physics.md §13): joints are added one at a time
// at the middle of the longest bay (between consecutive joints, or a joint and an end of
// the body), each a copy of the joint nearest to it (the forward one on a tie), or removed
// one at a time, the joint whose two bays together are the shortest first (the forward one
// on a tie). `count` equal to the present count leaves the joints as they are. Throws
// std::invalid_argument when joints are to be added to a structure that has none.
std::vector<flex::Joint> with_joint_count(const flex::Structure& s, int count);
// The same, with each joint's origin: the index in s.joints of the joint kept or copied.
struct PlacedJoint {
  flex::Joint joint;
  std::size_t source = 0;
  bool added = false;
};
std::vector<PlacedJoint> place_joints(const flex::Structure& s, int count);

}  // namespace rollres::core::envelope

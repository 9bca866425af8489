// The mass model of an OpenRocket design's components (internal to import/): each
// component's mass, c.g. and inertias from its material and shape, as OpenRocket computes
// them from the same data (bulk density times volume; surface density times area; line
// density times length; mass components as given; overrides replace the computed mass and
// c.g.). Shapes: thin-walled or solid tubes, rings and disks; noses and transitions as
// solids of revolution of their profile less the wall; fins by strips along the span;
// parachutes, streamers and cords as point masses at their packed c.g.
//
// The inertias are the component's own: pitch about its own c.g. (a transverse axis),
// roll about the vehicle's axis (off-axis parts by the parallel-axis theorem).
#pragma once

#include <pugixml.hpp>

#include "core/stages.hpp"

namespace rollres::importer::detail {

struct MassPart {
  double mass_kg = 0;
  double x_cg_m = 0;
  double pitch_kg_m2 = 0;  // about the part's own c.g.
  double roll_kg_m2 = 0;   // about the vehicle's axis
  MassPart& operator+=(const MassPart& o);
  core::StageMass as_stage_mass() const;
};

// Where a component sits: its fore station and length, and the radii it takes its "auto"
// dimensions from.
struct Frame {
  double x_m = 0;
  double length_m = 0;
  double body_radius_m = 0;   // outer radius of the body the component is on or in
  double inner_radius_m = 0;  // the inner radius of its parent (auto outer radii)
  double core_radius_m = 0;   // the outer radius of an inner tube beside it (auto inner radii)
};

// A length or number element: "0.0125", "auto 0.0125" (OpenRocket's automatic value with
// the value it resolved); "auto" alone or no element gives the fallback.
double number_of(const pugi::xml_node& n, const char* child, double fallback = 0.0);

// A count element (fincount, instancecount) read by number_of, truncated toward zero and
// clamped to [lo, hi] before it becomes an int: a value beyond int's range (1e300) is
// undefined behaviour to convert.
int count_of(const pugi::xml_node& n, const char* child, int fallback, int lo, int hi);

// The component's extent along the axis, for its placement in its parent (the root chord
// of a fin set, the packed length of a parachute, the length of a tube or ring).
double axial_length(const pugi::xml_node& c);

// The component's own mass (its subcomponents not included), or a zero part for a
// component that has none (a stage, a pod set).
MassPart component_mass(const pugi::xml_node& c, const Frame& f);

// Applies the component's overridemass / overridecg to `own` (the component alone) and
// `subtree` (its subcomponents): with overridesubcomponents(mass) the override replaces both.
MassPart apply_overrides(const pugi::xml_node& c, const Frame& f, MassPart own, const MassPart& subtree);

// The same part moved off the axis by `offset` in every direction on average (instances
// evenly around the axis): roll by m offset^2, pitch by m offset^2 / 2.
MassPart off_axis(MassPart p, double offset_m);

// An inner tube's cluster: its tube count and their distance from the axis (tubes touching in
// a ring, r / sin(pi / n), times the cluster scale; rows and blocks are taken as rings).
struct Cluster {
  int count = 1;
  double offset_m = 0;
};
Cluster cluster_of(const pugi::xml_node& inner_tube);

// A solid cylinder (a motor): mass, aft end station, length and radius.
MassPart cylinder(double mass_kg, double aft_x_m, double length_m, double radius_m);

}  // namespace rollres::importer::detail

// Structure validation: every broken rule with its JSON Pointer.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/flex/structure.hpp"

namespace rollres::core::flex {
namespace {

Structure good() {
  Structure s;
  s.segments = {{0.0, 3.0, 1e6, 1e6, 8e5, 0.0, 0.0}, {3.0, 6.0, 2e6, 2e6, 1.6e6, 0.0, 0.0}};
  s.blocks = {{20, 0.5, 0.4, 0.1, 0, 0, 0}, {30, 2.5, 0.4, 0, 0, 0, 0}, {40, 5.0, 1.0, 0, 0, 0, 0}};
  s.joints = {{"a", 2.0, 1e6, 1e6, 0.001}};
  return s;
}

bool has(const Issues& is, const std::string& p) {
  return std::any_of(is.begin(), is.end(), [&](const Issue& i) { return i.pointer == p; });
}

TEST(StructureValidation, AGoodStructurePasses) { EXPECT_TRUE(validate(good()).empty()); }

TEST(StructureValidation, EveryBrokenRuleHasItsPointer) {
  Structure s = good();
  s.segments[1].x_start_m = 3.1;    // gap
  s.segments[0].gj_n_m2 = 0;        // zero stiffness
  s.joints.push_back({"b", 6.0, 1e6, -1, 0});  // at the base: outside (0, L); negative k
  s.joints.push_back({"c", 2.0, 1e6, 1e6, 0});  // same station as joint 0
  s.blocks[1].length_m = 3.0;       // [1.0, 4.0] overlaps block 0 [0.3, 0.7]? no; overlaps block 2 [4.5, 5.5]? no
  s.blocks[2].length_m = 2.0;       // [4.0, 6.0]: touches block 1's end at 4.0 (no overlap)
  s.blocks.push_back({5, 1.5, 0, 0, 0, 0, 0});  // inside block 1's extent: overlap
  s.blocks.push_back({-1, 7.0, 0, 0, 0, 0, 0}); // negative mass, outside the body
  const Issues is = validate(s, "/vehicle/structure");
  EXPECT_TRUE(has(is, "/vehicle/structure/segments/1/x_start_m"));
  EXPECT_TRUE(has(is, "/vehicle/structure/segments/0/gj_n_m2"));
  EXPECT_TRUE(has(is, "/vehicle/structure/joints/1/x_m"));
  EXPECT_TRUE(has(is, "/vehicle/structure/joints/1/k_z_n_m_rad"));
  EXPECT_TRUE(has(is, "/vehicle/structure/joints/2/x_m"));
  EXPECT_TRUE(has(is, "/vehicle/structure/blocks/3"));
  EXPECT_FALSE(has(is, "/vehicle/structure/blocks/2"));  // touching is not overlapping
  EXPECT_TRUE(has(is, "/vehicle/structure/blocks/4/mass_kg"));
  EXPECT_TRUE(has(is, "/vehicle/structure/blocks/4/x_m"));
  // A long block holding two short ones: both overlap it, not only the first.
  Structure t = good();
  t.blocks = {{20, 2.5, 3.0, 0, 0, 0, 0}, {5, 1.5, 0, 0, 0, 0, 0}, {5, 3.2, 0.2, 0, 0, 0, 0}, {5, 5.5, 0, 0, 0, 0, 0}};
  const Issues it = validate(t);
  EXPECT_TRUE(has(it, "/vehicle/structure/blocks/1"));
  EXPECT_TRUE(has(it, "/vehicle/structure/blocks/2"));
  EXPECT_FALSE(has(it, "/vehicle/structure/blocks/3"));
}

TEST(StructureValidation, RigidSegmentsNeedNoStiffnessButSomethingMustBend) {
  Structure s = good();
  s.segments[1].rigid = true;
  s.segments[1].ei_y_n_m2 = s.segments[1].ei_z_n_m2 = 0.0;  // not needed when rigid
  EXPECT_TRUE(validate(s).empty());
  s.segments[0].ei_y_n_m2 = 0.0;  // an elastic segment still needs its EI
  EXPECT_TRUE(has(validate(s), "/vehicle/structure/segments/0/ei_y_n_m2"));
  s = good();
  for (auto& g : s.segments) g.rigid = true;
  EXPECT_TRUE(validate(s).empty());  // the joint still bends
  s.joints.clear();
  EXPECT_TRUE(has(validate(s), "/vehicle/structure/segments"));
}

TEST(StructureValidation, TwoPointMassesHaveNoElasticMode) {
  Structure s = good();
  s.blocks = {{20, 0.5, 0, 0, 0, 0, 0}, {30, 2.5, 0, 0, 0, 0, 0}};
  EXPECT_TRUE(has(validate(s), "/vehicle/structure/blocks"));
  s.blocks[0].pitch_inertia_kg_m2 = 0.1;  // a third inertia
  EXPECT_FALSE(has(validate(s), "/vehicle/structure/blocks"));
}

}  // namespace
}  // namespace rollres::core::flex

// Beam finite elements for one lateral plane (docs/physics.md §6): two-node
// Euler-Bernoulli elements with deflection and slope per node; blocks lumped at their
// nodes (mass on the deflection, pitch inertia on the slope); a joint is a pair of nodes
// at one station tied in deflection and joined in rotation by its spring k_j.
//
// Coordinates: x from the nose, positive aft; the slope DOF is theta = du/dx. For the
// pitch plane u = w (along z, EI_y, k_y); for the yaw plane u = v (along y, EI_z, k_z).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "core/flex/structure.hpp"

namespace rollres::core::flex {

enum class Plane { pitch, yaw };

struct BeamOptions {
  int min_elements = 60;  // the body is cut into at least this many elements (more at breaks)
};

struct BeamModel {
  std::vector<double> station_m;  // node stations, increasing
  // DOF indices per station: deflection, and the slope on the fore and aft sides of the
  // node (the same DOF except at a joint).
  std::vector<int> w_dof, theta_fore_dof, theta_aft_dof;
  std::vector<int> joint_station;  // station index of each joint, in Structure::joints order
  std::vector<int> block_station;  // station index of each block
  std::vector<int> element_segment;  // Structure::segments index of each element (stations e, e+1)
  Eigen::MatrixXd stiffness;       // K
  Eigen::MatrixXd mass;            // M (lumped blocks + consistent segment mass + rotary inertia)
  Eigen::MatrixXd mass_translational;  // M without the blocks' rotary inertia
  Eigen::VectorXd rotary_roll;     // block roll inertia on each slope DOF (gyroscopic stiffening)
  // With rigid segments: u = T u_r, the DOFs in terms of the independent ones (a rigid
  // segment's nodes follow its first node: u_j = u_a + (x_j - x_a) theta_a, theta_j =
  // theta_a). Its elements add no stiffness to K. Empty when no segment is rigid.
  Eigen::MatrixXd rigid_map;
  int dofs() const { return static_cast<int>(stiffness.rows()); }
  int station_index(double x_m) const;  // nearest node
  // The rotation DOF a block or load at station i uses (the aft side at a joint).
  int theta_dof(int station) const { return theta_aft_dof[station]; }
};

// The node stations of the mesh: the nose, the aft end, every segment end, joint, block and
// extra station, subdivided so that no element is longer than L / min_elements. The mesh
// has size() - 1 elements. Throws std::invalid_argument without segments.
std::vector<double> beam_stations(const Structure& s, const BeamOptions& o = {},
                                  const std::vector<double>& extra_stations = {});

// `extra_stations`: stations that must be nodes (load points: nozzle, aero lumps, trim).
BeamModel build_beam(const Structure& s, Plane plane, const BeamOptions& o = {},
                     const std::vector<double>& extra_stations = {});

// max over elastic elements of EI / l, over min over joints of k (both planes); 0 without
// joints. Past about 1e6 the joints' springs are swamped in K by round-off and the lowest
// modes lose accuracy (tests/core/flex/beam_test.cpp); rigid segments avoid it.
double stiffness_contrast(const Structure& s, const BeamModel& b);

// Rigid-body shapes of the free-free beam, about the c.g.: column 0 translation (u = 1),
// column 1 rotation (u = x - x_cg, theta = 1).
struct RigidProperties {
  double mass_kg = 0.0;
  double x_cg_m = 0.0;
  double pitch_inertia_kg_m2 = 0.0;  // about the c.g.
  Eigen::MatrixXd shapes;            // dofs x 2
};
RigidProperties rigid_properties(const BeamModel& b);

// Element matrices (exposed for the tests' quadrature checks): Hermite cubic element of
// length l; dofs (u1, theta1, u2, theta2).
Eigen::Matrix4d element_stiffness(double ei, double l);
Eigen::Matrix4d element_consistent_mass(double mass_per_length, double l);

}  // namespace rollres::core::flex

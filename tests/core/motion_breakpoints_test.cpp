// The planned stops of a motion run (core/motion_breakpoints.hpp) against independent
// truths: the US76 layer bases' crossings from the published geopotential bases and the
// linear altitude table; Mach points crossed on a linear Mach table, where the times are
// closed-form, and on an altitude trajectory, where a fine scan of FlightModel's Mach counts
// the crossings; the burnout's jump, written as the generated tables write it (two rows 1e-6
// s apart) or as the end of a propulsion table with the motor running.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bench/motion_cases.hpp"
#include "core/flight_condition.hpp"
#include "core/motion_breakpoints.hpp"
#include "tests/support/known_cases.hpp"

namespace rollres::core {
namespace {

// The breakpoint within tol of t, or nullptr.
const Breakpoint* near(const std::vector<Breakpoint>& b, double t, double tol) {
  for (const Breakpoint& x : b)
    if (std::fabs(x.t - t) <= tol) return &x;
  return nullptr;
}

bool contains(const std::vector<double>& v, double t) { return std::find(v.begin(), v.end(), t) != v.end(); }

TEST(MotionBreakpoints, AltitudeTrajectoryStopsAtTheLayerBasesMachPointsAndBurnout) {
  const Case c = bench::aerobee_class_case();  // altitude every 5 s to 59.8 km; motor off at 52 s
  const FlightModel flight(c);
  const std::vector<Breakpoint> b = plan_breakpoints(c, flight, 0.0, 60.0);
  ASSERT_TRUE(std::is_sorted(b.begin(), b.end(), [](const Breakpoint& x, const Breakpoint& y) { return x.t < y.t; }));
  for (std::size_t i = 1; i < b.size(); ++i) EXPECT_LT(b[i - 1].t, b[i].t);
  for (const Breakpoint& x : b) {
    EXPECT_GT(x.t, 0.0);
    EXPECT_LT(x.t, 60.0);
    EXPECT_EQ(x.discontinuous, x.t == 52.0) << x.t;  // the propulsion table ends with thrust on
  }
  for (const double t : c.trajectory.time_s)
    if (t > 0.0 && t < 60.0) {
      EXPECT_NE(near(b, t, 0.0), nullptr) << t;
    }
  // US76 (1976) table 4: layer bases at 11, 20, 32, 47, 51 km geopotential below 59.8 km;
  // geometric Z = r0 H / (r0 - H), r0 = 6356.766 km; crossed where the table's altitude is Z.
  const double r0 = 6356766.0;
  const std::vector<double>& ts = c.trajectory.time_s;
  const std::vector<double>& zs = c.trajectory.altitude_m;
  std::vector<double> layer_times;
  for (const double h : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0}) {
    const double z = r0 * h / (r0 - h);
    const std::size_t i = std::size_t(std::upper_bound(zs.begin(), zs.end(), z) - zs.begin()) - 1;
    const double t = ts[i] + (ts[i + 1] - ts[i]) * (z - zs[i]) / (zs[i + 1] - zs[i]);
    layer_times.push_back(t);
    EXPECT_NE(near(b, t, 1e-9), nullptr) << "layer base " << h << " m at " << t << " s";
  }
  // Every other stop is a Mach point crossed; a 1 ms scan of Mach finds as many crossings.
  std::vector<double> mach_times;
  for (const Breakpoint& x : b)
    if (!contains(ts, x.t) && !contains(c.vehicle.mass.time_s, x.t) && !contains(c.vehicle.propulsion.time_s, x.t) &&
        !std::any_of(layer_times.begin(), layer_times.end(), [&](double t) { return std::fabs(t - x.t) <= 1e-9; })) {
      const double m = flight.at(x.t).mach;
      const auto& pts = c.vehicle.aero.mach;
      EXPECT_TRUE(std::any_of(pts.begin(), pts.end(), [&](double p) { return std::fabs(m - p) <= 1e-9; })) << x.t;
      mach_times.push_back(x.t);
    }
  int scanned = 0;
  double prev = flight.at(0.0).mach;
  for (int k = 1; k <= 60000; ++k) {
    const double m = flight.at(1e-3 * k).mach;
    for (const double p : c.vehicle.aero.mach) scanned += (prev - p) * (m - p) < 0 ? 1 : 0;
    prev = m;
  }
  EXPECT_EQ(int(mach_times.size()), scanned);
  EXPECT_GE(scanned, 2);  // Mach 1.5 and 4 on the way up (0.5 is passed before 0 s: M 0.59 at launch)
}

TEST(MotionBreakpoints, LinearMachTableIsStoppedAtItsClosedFormCrossings) {
  core::Case c = testing::constant_case();  // qbar/Mach form over 2000 s, aero Mach points 0.5 and 3
  c.trajectory.mach = {0.3, 5.3};
  const FlightModel flight(c);
  const std::vector<Breakpoint> b = plan_breakpoints(c, flight, 0.0, 2000.0);
  ASSERT_EQ(b.size(), 2u);
  const double span = c.trajectory.time_s.back() - c.trajectory.time_s.front();
  for (std::size_t i = 0; i < 2; ++i) {
    const double m = c.vehicle.aero.mach[i];
    EXPECT_NEAR(b[i].t, c.trajectory.time_s.front() + span * (m - 0.3) / 5.0, 1e-9 * span) << m;
    EXPECT_FALSE(b[i].discontinuous);
  }
  // Within a window that holds one crossing only that one; none outside the window.
  EXPECT_EQ(plan_breakpoints(c, flight, 0.0, 300.0).size(), 1u);
  EXPECT_TRUE(plan_breakpoints(c, flight, 1500.0, 2000.0).empty());
}

TEST(MotionBreakpoints, BurnoutWrittenAsTwoCloseRowsIsAJump) {
  testing::ConstantConditions cc;
  cc.thrust_n = 5000.0;
  cc.mass_flow_kg_s = 5.0;
  core::Case c = testing::constant_case(cc);
  Propulsion& pr = c.vehicle.propulsion;
  pr.time_s = {0.0, 10.0, 10.0 + 1e-6, 2000.0};
  pr.thrust_n = {5000.0, 5000.0, 0.0, 0.0};
  pr.mass_flow_kg_s = {5.0, 5.0, 0.0, 0.0};
  const FlightModel flight(c);
  const std::vector<Breakpoint> b = plan_breakpoints(c, flight, 0.0, 2000.0);
  const Breakpoint* jump = near(b, 10.0, 0.0);
  ASSERT_NE(jump, nullptr);
  EXPECT_TRUE(jump->discontinuous);  // thrust from 5 kN to 0
  const Breakpoint* after = near(b, 10.0 + 1e-6, 0.0);
  ASSERT_NE(after, nullptr);
  EXPECT_FALSE(after->discontinuous);  // the narrow segment's far row: thrust already 0 on both sides
}

}  // namespace
}  // namespace rollres::core

// The lock-in verdict rules of docs/physics.md §2 on synthetic spin-ratio histories.
#include "core/lock_in.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace rollres::core {
namespace {

LockInInput history(const std::function<double(double)>& ratio, double t_end, std::vector<double> crossings) {
  LockInInput in;
  for (double t = 0; t <= t_end + 1e-9; t += 0.01) {
    in.time_s.push_back(t);
    in.ratio.push_back(ratio(t));
  }
  in.crossings_s = std::move(crossings);
  in.lock_in_duration_s = 10.0;
  return in;
}

TEST(LockIn, FastPassageIsPassesThrough) {
  // ratio = 0.5 + 0.05 t crosses 1 at t = 10 and leaves the band at t = 11.
  const LockInSummary s = diagnose_lock_in(history([](double t) { return 0.5 + 0.05 * t; }, 30, {10.0}));
  EXPECT_EQ(s.verdict, LockInVerdict::passes_through);
  EXPECT_NEAR(s.time_near_resonance_s, 2.0, 0.02);
  ASSERT_TRUE(s.breakout_time_s.has_value());
  EXPECT_NEAR(*s.breakout_time_s, 11.0, 0.01);
}

// With a refined crossing the closest approach is exactly 1, not the nearest sample's ratio.
TEST(LockIn, ClosestApproachIsOneWhenACrossingWasFound) {
  const LockInSummary s = diagnose_lock_in(history([](double t) { return 0.5 + 0.0503 * t; }, 30, {9.94}));
  EXPECT_EQ(s.closest_ratio, 1.0);
  const LockInSummary none = diagnose_lock_in(history([](double t) { return 0.5 + 0.01 * t; }, 30, {}));
  EXPECT_NEAR(none.closest_ratio, 0.8, 1e-9);
}

TEST(LockIn, HeldAtResonanceLongerThanTheDurationIsLockedIn) {
  auto r = [](double t) { return t < 10 ? 0.5 + 0.05 * t : (t < 25 ? 1.0 : 1.0 + 0.05 * (t - 25)); };
  EXPECT_EQ(diagnose_lock_in(history(r, 40, {10.0})).verdict, LockInVerdict::locked_in);
}

// A spin that passes p_res, dips out of the band, then returns just below resonance and
// stays there to the end is held by the asymmetry: locked in, with no breakout.
TEST(LockIn, ReturnToTheBandAfterResonanceCountsAsLockIn) {
  auto r = [](double t) {
    if (t < 10) return 0.5 + 0.05 * t;           // up to 1 at t = 10
    if (t < 12) return 1.0 - 0.04 * (t - 10);    // dips to 0.92 (out of the band)
    if (t < 14) return 0.92 + 0.02 * (t - 12);   // back to 0.96
    return 0.96;                                  // held to the end of the window (t = 20)
  };
  const LockInSummary s = diagnose_lock_in(history(r, 20, {10.0}));
  EXPECT_EQ(s.verdict, LockInVerdict::locked_in);
  EXPECT_FALSE(s.breakout_time_s.has_value());
}

TEST(LockIn, NeverReachingTheBandIsNoResonance) {
  const LockInSummary s = diagnose_lock_in(history([](double) { return 0.8; }, 5, {}));
  EXPECT_EQ(s.verdict, LockInVerdict::no_resonance);
  EXPECT_NEAR(s.closest_ratio, 0.8, 1e-12);
}

TEST(LockIn, ApproachingTheBandWithoutResonanceIsNotLockIn) {
  // Creeps up to 0.97 at the end of the window without reaching 1: not a lock-in.
  const LockInSummary s = diagnose_lock_in(history([](double t) { return 0.9 + 0.0035 * t; }, 20, {}));
  EXPECT_NE(s.verdict, LockInVerdict::locked_in);
}

// Held under p_res below the band after reaching it: locked_in (held_below) when the fins'
// steady spin lies above p_res, so that something holds the spin back.
LockInSummary held_at_0_92(double steady_ratio, double t_end, double duration = 10.0) {
  auto r = [](double t) { return t < 10 ? 0.5 + 0.05 * t : (t < 12 ? 1.0 - 0.04 * (t - 10) : 0.92); };
  LockInInput in = history(r, t_end, {10.0});
  in.lock_in_duration_s = duration;
  in.steady_ratio_at = [steady_ratio](double) { return steady_ratio; };
  return diagnose_lock_in(in);
}

TEST(LockIn, HeldBelowTheBandWhileTheSteadySpinIsAboveIsLockedIn) {
  const LockInSummary s = held_at_0_92(2.0, 40);
  EXPECT_EQ(s.verdict, LockInVerdict::locked_in);
  EXPECT_EQ(s.cause, LockInCause::held_below);
  ASSERT_TRUE(s.lock_in_start_s.has_value());
  EXPECT_EQ(*s.lock_in_start_s, 10.0);  // the arrival at resonance
  EXPECT_FALSE(s.breakout_time_s.has_value());
  EXPECT_NEAR(s.min_ratio_after_resonance, 0.92, 1e-9);
  EXPECT_NE(s.message.find("held under"), std::string::npos) << s.message;
  // Held for the duration but not to the end of a longer window: still locked_in.
  LockInSummary longer = held_at_0_92(2.0, 40, 20.0);
  EXPECT_EQ(longer.cause, LockInCause::held_below);
}

// The same history with the steady spin under p_res: the spin fell behind a rising p_res, it
// was not held: passes_through. With no steady spin known (a held spin) the rule is off.
TEST(LockIn, FallingBehindResonanceIsNotLockIn) {
  EXPECT_EQ(held_at_0_92(0.9, 40).verdict, LockInVerdict::passes_through);
  auto r = [](double t) { return t < 10 ? 0.5 + 0.05 * t : (t < 12 ? 1.0 - 0.04 * (t - 10) : 0.92); };
  EXPECT_EQ(diagnose_lock_in(history(r, 40, {10.0})).verdict, LockInVerdict::passes_through);
}

// Under p_res for 8 s (less than the 10 s duration), then through 1 and away: passes_through;
// the window ending early while held (a run stopped short) is not a lock-in either.
TEST(LockIn, ABriefDipUnderResonanceIsNotLockIn) {
  auto r = [](double t) {
    if (t < 10) return 0.5 + 0.05 * t;
    if (t < 12) return 1.0 - 0.04 * (t - 10);  // down to 0.92
    if (t < 16) return 0.92;
    return 0.92 + 0.04 * (t - 16);  // through 1 at t = 18
  };
  LockInInput in = history(r, 40, {10.0, 18.0});
  in.steady_ratio_at = [](double) { return 2.0; };
  EXPECT_EQ(diagnose_lock_in(in).verdict, LockInVerdict::passes_through);
  LockInInput cut = history(r, 15, {10.0});
  cut.steady_ratio_at = [](double) { return 2.0; };
  cut.reached_window_end = false;
  EXPECT_EQ(diagnose_lock_in(cut).verdict, LockInVerdict::passes_through);
  cut.reached_window_end = true;  // held to the window's end
  EXPECT_EQ(diagnose_lock_in(cut).cause, LockInCause::held_below);
}

// A spin oscillating about the band's lower edge (0.95 +- 0.01, period 2 s) never stays in the
// band for 10 s, but stays under p_res: held_below.
TEST(LockIn, HeldAtTheBandEdgeIsLockedIn) {
  auto r = [](double t) { return t < 10 ? 0.5 + 0.05 * t : 0.95 - 0.05 * std::exp(-(t - 10)) + 0.01 * std::sin(3.14159 * (t - 10)); };
  LockInInput in = history(r, 60, {10.0});
  in.steady_ratio_at = [](double) { return 2.0; };
  const LockInSummary s = diagnose_lock_in(in);
  EXPECT_LT(s.longest_interval_s, 10.0);
  EXPECT_EQ(s.verdict, LockInVerdict::locked_in);
  EXPECT_EQ(s.cause, LockInCause::held_below);
}

}  // namespace
}  // namespace rollres::core

// The RASP motor file reader (import/rasp.hpp): the real Klima C6 file of the shared data,
// against the motor's own classification, and every malformed input as a 4xx with the line.
#include <gtest/gtest.h>

#include <string>

#include "import/rasp.hpp"
#include "tests/support/shared_data.hpp"

namespace rollres::importer {
namespace {

TEST(Rasp, KlimaC6MatchesItsClassification) {
  const RaspMotor m = read_rasp(testing::shared_openrocket_file("Klima_C6.eng"));
  EXPECT_EQ(m.designation, "C6");
  EXPECT_EQ(m.manufacturer, "Klima");
  EXPECT_EQ(m.delays, "0-3-5-7-P");
  EXPECT_DOUBLE_EQ(m.diameter_m, 0.018);
  EXPECT_DOUBLE_EQ(m.length_m, 0.070);
  EXPECT_DOUBLE_EQ(m.propellant_kg, 0.0096);
  EXPECT_DOUBLE_EQ(m.total_kg, 0.0205);
  ASSERT_EQ(m.time_s.size(), 16u);  // 15 points and the (0, 0) the curve starts from
  EXPECT_EQ(m.time_s.front(), 0.0);
  EXPECT_EQ(m.thrust_n.front(), 0.0);
  EXPECT_DOUBLE_EQ(m.burn_time_s, 1.701);
  // Class C is 5 to 10 N s of total impulse; the 6 of "C6" is the average thrust in N.
  EXPECT_GT(m.total_impulse_ns, 5.0);
  EXPECT_LE(m.total_impulse_ns, 10.0);
  EXPECT_NEAR(m.total_impulse_ns / m.burn_time_s, 6.0, 1.0);
  EXPECT_EQ(m.more_motors, 0u);
  // Written back, it reads to the same motor.
  const RaspMotor again = read_rasp(write_rasp(m));
  EXPECT_EQ(again.time_s, m.time_s);
  EXPECT_EQ(again.thrust_n, m.thrust_n);
  EXPECT_DOUBLE_EQ(again.total_kg, m.total_kg);
}

// Found by fuzz_eng: times of 17 significant digits came back different (10 were written).
TEST(Rasp, WrittenBackItReadsToTheSameDoubles) {
  const RaspMotor m = read_rasp("A8 18 70 3 0.003 0.016 Estes\n0.05 2\n0.3555555555555555 10\n0.7 0\n");
  const RaspMotor again = read_rasp(write_rasp(m));
  EXPECT_EQ(again.time_s, m.time_s);
  EXPECT_EQ(again.thrust_n, m.thrust_n);
}

TEST(Rasp, SeveralMotorsReadTheFirstAndCountTheRest) {
  const std::string one = "A8 18 70 3 0.003 0.016 Estes\n0.1 10\n0.5 0\n";
  const RaspMotor m = read_rasp("; two motors\r\n" + one + "; the next\n" + one);
  EXPECT_EQ(m.designation, "A8");
  EXPECT_EQ(m.more_motors, 1u);
}

int status_of(const std::string& text, std::string* message = nullptr, const RaspLimits& limits = {}) {
  try {
    read_rasp(text, limits);
  } catch (const ImportError& e) {
    EXPECT_EQ(e.pointer(), "/motor");
    if (message) *message = e.what();
    return e.status();
  }
  return 200;
}

TEST(Rasp, MalformedFilesAre4xxNamingTheLine) {
  const std::string header = "C6 18 70 0-3-5-7-P 0.0096 0.0205 Klima\n";
  std::string why;
  EXPECT_EQ(status_of(""), 422);
  EXPECT_EQ(status_of("; only a comment\n\n"), 422);
  EXPECT_EQ(status_of("C6 18 70 P 0.0096\n0.1 5\n", &why), 422);
  EXPECT_NE(why.find("line 1"), std::string::npos) << why;
  EXPECT_EQ(status_of(header), 422);                                   // no thrust point
  EXPECT_EQ(status_of(header + "0.1 5\n0.05 3\n", &why), 422);           // time goes back
  EXPECT_NE(why.find("line 3"), std::string::npos) << why;
  EXPECT_EQ(status_of(header + "0.1 -5\n"), 422);                       // negative thrust
  EXPECT_EQ(status_of(header + "0.1 nan\n"), 422);
  EXPECT_EQ(status_of(header + "0.1 inf\n"), 422);
  EXPECT_EQ(status_of(header + "0.1 1e400\n"), 422);
  EXPECT_EQ(status_of(header + "0.1 5 7\n"), 422);                      // three numbers
  EXPECT_EQ(status_of(header + "0.1 0\n0.2 0\n"), 422);                 // no impulse
  EXPECT_EQ(status_of("C6 18 70 P 0.03 0.02 Klima\n0.1 5\n"), 422);     // propellant above the total
  EXPECT_EQ(status_of("C6 -18 70 P 0.01 0.02 Klima\n0.1 5\n"), 422);
  EXPECT_EQ(status_of("C6 abc 70 P 0.01 0.02 Klima\n0.1 5\n"), 422);
  EXPECT_EQ(status_of(header + "0.1 5\n2000 0\n"), 422);                // past the burn limit
  EXPECT_EQ(status_of(header + std::string("0.1\x01 5\n")), 422);        // a control character
  EXPECT_EQ(status_of(header + std::string(5000, '1') + "\n"), 422);     // a line past the limit
  std::string many = header;
  for (int i = 1; i <= 20; ++i) many += std::to_string(i) + " 1\n";
  RaspLimits small;
  small.max_points = 10;
  EXPECT_EQ(status_of(many, nullptr, small), 422);
  small = {};
  small.max_bytes = 100;
  EXPECT_EQ(status_of(many, nullptr, small), 413);
}

}  // namespace
}  // namespace rollres::importer

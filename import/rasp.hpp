// RASP motor files (.eng), the thrust-curve format of RASP, OpenRocket and thrustcurve.org:
//
//   ; comment lines start with a semicolon
//   NAME DIAMETER_MM LENGTH_MM DELAYS PROPELLANT_KG TOTAL_KG MANUFACTURER
//   TIME_S THRUST_N        (one point a line, time increasing, the last thrust 0)
//
// DELAYS is a dash-separated list of ejection delays in seconds ("0-3-5-7-P", P: plugged).
// A file may hold several motors one after the other; the first is read and the rest
// counted. Bounded: the file size, the line length and the point count have limits; any
// defect is an ImportError at "/motor" whose sentence names the line and the rule.
//
// Thread safety: pure; concurrent calls are safe.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "import/openrocket.hpp"

namespace rollres::importer {

struct RaspLimits {
  std::size_t max_bytes = 1u << 20;   // a real file is a few kB
  std::size_t max_line = 4096;
  std::size_t max_points = 10000;
  double max_burn_s = 1000.0;
  double max_thrust_n = 1.0e8;
};

struct RaspMotor {
  std::string designation, manufacturer, delays;
  double diameter_m = 0, length_m = 0;
  double propellant_kg = 0, total_kg = 0;  // loaded: total; burnt out: total - propellant
  // The thrust curve from ignition: starts at (0, 0) (prepended when the file starts
  // later, as OpenRocket and RASP interpolate from there), time strictly increasing,
  // thrust >= 0, ends at the burnout time.
  std::vector<double> time_s, thrust_n;
  double total_impulse_ns = 0;  // trapezoidal
  double burn_time_s = 0;       // the last time
  std::size_t more_motors = 0;  // motors after the first in the file (not read)
};

// Throws ImportError (status 413 over the size limit, 422 otherwise; pointer "/motor").
RaspMotor read_rasp(std::string_view text, const RaspLimits& limits = {});

// The motor back as RASP text (one point a line), which read_rasp reads to the same motor.
std::string write_rasp(const RaspMotor& m);

}  // namespace rollres::importer

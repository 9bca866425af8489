#include "import/rasp.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/format.hpp"

namespace rollres::importer {
namespace {

const std::string kMotor = "/motor";

[[noreturn]] void fail(std::size_t line, const std::string& message) {
  throw ImportError(422, kMotor, "the motor file's line " + std::to_string(line) + " " + message);
}

std::string num(double v) { return core::format_number(v, 8); }

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// The whole token as a finite number, or false.
bool number(std::string_view t, double* out) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), *out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size() && std::isfinite(*out);
}

double field(std::string_view t, std::size_t line, const char* what, double lo, double hi) {
  double v = 0;
  if (!number(t, &v)) fail(line, std::string("has '") + std::string(t.substr(0, 40)) + "' for the " + what + ": not a number");
  if (!(v > lo) || v > hi) fail(line, std::string("has the ") + what + " " + num(v) + ": it must be above " + num(lo) + " and at most " + num(hi));
  return v;
}

// Lines without their end-of-line characters; control characters other than tab are refused.
std::vector<std::string_view> lines(std::string_view text, const RaspLimits& limits) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(start, end - start);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    const std::size_t n = out.size() + 1;
    if (l.size() > limits.max_line) fail(n, "is longer than " + std::to_string(limits.max_line) + " characters");
    for (char c : l)
      if (static_cast<unsigned char>(c) < 0x20 && c != '\t') fail(n, "holds a control character: the file is not a RASP text file");
    out.push_back(l);
    if (end == text.size()) break;
    start = end + 1;
  }
  return out;
}

bool skip(std::string_view l) {
  const auto t = tokens(l);
  return t.empty() || t.front().front() == ';';
}

void read_header(const std::vector<std::string_view>& t, std::size_t line, RaspMotor& m) {
  if (t.size() < 7)
    fail(line, "is the header but has " + std::to_string(t.size()) +
                   " fields; it needs 7: name, diameter (mm), length (mm), delays, propellant mass (kg), total mass (kg), manufacturer");
  m.designation = std::string(t[0]);
  m.diameter_m = field(t[1], line, "diameter (mm)", 0.0, 10000.0) / 1000.0;
  m.length_m = field(t[2], line, "length (mm)", 0.0, 100000.0) / 1000.0;
  m.delays = std::string(t[3]);
  m.propellant_kg = field(t[4], line, "propellant mass (kg)", 0.0, 1.0e6);
  m.total_kg = field(t[5], line, "total mass (kg)", 0.0, 1.0e6);
  if (m.total_kg < m.propellant_kg)
    fail(line, "has a total mass " + num(m.total_kg) + " kg below the propellant mass " + num(m.propellant_kg) + " kg");
  for (std::size_t i = 6; i < t.size(); ++i) m.manufacturer += (i > 6 ? " " : "") + std::string(t[i]);
}

// One data point; false when the line is not one (the next motor's header).
bool read_point(const std::vector<std::string_view>& t, std::size_t line, RaspMotor& m, const RaspLimits& limits) {
  double time = 0, thrust = 0;
  if (!number(t[0], &time)) return false;
  if (t.size() != 2 || !number(t[1], &thrust))
    fail(line, "is a thrust point but is not two numbers (time in s, thrust in N)");
  if (time < 0 || time > limits.max_burn_s) fail(line, "has the time " + num(time) + " s: it must be from 0 to " + num(limits.max_burn_s) + " s");
  if (thrust < 0 || thrust > limits.max_thrust_n) fail(line, "has the thrust " + num(thrust) + " N: it must be from 0 to " + num(limits.max_thrust_n) + " N");
  if (!m.time_s.empty() && !(time > m.time_s.back()))
    fail(line, "has the time " + num(time) + " s after " + num(m.time_s.back()) + " s: times must increase");
  if (m.time_s.size() >= limits.max_points) fail(line, "is past " + std::to_string(limits.max_points) + " thrust points");
  m.time_s.push_back(time);
  m.thrust_n.push_back(thrust);
  return true;
}

void finish(RaspMotor& m, std::size_t line) {
  if (m.time_s.empty()) fail(line, "ends the file before any thrust point follows the header");
  if (m.time_s.front() > 0) {
    m.time_s.insert(m.time_s.begin(), 0.0);
    m.thrust_n.insert(m.thrust_n.begin(), 0.0);
  }
  for (std::size_t i = 1; i < m.time_s.size(); ++i)
    m.total_impulse_ns += 0.5 * (m.thrust_n[i] + m.thrust_n[i - 1]) * (m.time_s[i] - m.time_s[i - 1]);
  m.burn_time_s = m.time_s.back();
  if (!(m.total_impulse_ns > 0)) fail(line, "ends a thrust curve with no impulse (every thrust is 0)");
}

}  // namespace

RaspMotor read_rasp(std::string_view text, const RaspLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw ImportError(413, kMotor, "the motor file is " + std::to_string(text.size()) + " bytes, over the limit of " +
                                       std::to_string(limits.max_bytes) + " (a RASP file is a few kB)");
  const std::vector<std::string_view> ls = lines(text, limits);
  RaspMotor m;
  std::size_t i = 0;
  while (i < ls.size() && skip(ls[i])) ++i;
  if (i == ls.size()) throw ImportError(422, kMotor, "the motor file holds no motor: only comments or blank lines");
  read_header(tokens(ls[i]), i + 1, m);
  for (++i; i < ls.size(); ++i) {
    if (skip(ls[i])) continue;
    if (!read_point(tokens(ls[i]), i + 1, m, limits)) break;
  }
  finish(m, i);
  for (; i < ls.size(); ++i) {  // the headers of further motors
    if (skip(ls[i])) continue;
    double ignored = 0;
    if (!number(tokens(ls[i]).front(), &ignored)) ++m.more_motors;
  }
  return m;
}

std::string write_rasp(const RaspMotor& m) {
  std::ostringstream out;
  out.precision(std::numeric_limits<double>::max_digits10);  // round trip: read_rasp gives the same doubles
  out << "; written by rollres\n"
      << (m.designation.empty() ? "motor" : m.designation) << ' ' << m.diameter_m * 1000.0 << ' ' << m.length_m * 1000.0 << ' '
      << (m.delays.empty() ? "P" : m.delays) << ' ' << m.propellant_kg << ' ' << m.total_kg << ' '
      << (m.manufacturer.empty() ? "unknown" : m.manufacturer) << '\n';
  for (std::size_t i = 0; i < m.time_s.size(); ++i) out << m.time_s[i] << ' ' << m.thrust_n[i] << '\n';
  return out.str();
}

}  // namespace rollres::importer

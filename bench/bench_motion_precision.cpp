// Work-precision of the motion integrators (issue 17), as ODE solver benchmarks report it:
// CVODE Adams and BDF and ARKODE ERK (Dormand-Prince 5, Verner 6, Fehlberg 8), each at
// options.accuracy from 1e-4 to 1e-11 (its rtol and per-component atol derived as a user's
// run derives them), and beside them scipy's solve_ivp LSODA and DOP853 on the same
// equations (bench/motion_reference.py, rtol = tol and the same per-component atol
// structure, segment by segment like the C++ driver) at tol 1e-4 to 1e-11. Two cases: the
// 60 s Aerobee-class trajectory with linear aerodynamics, and the same with nonlinear
// principal tables (bench/motion_cases.hpp).
//
// Error: max over the 0.1 s output grid of |alpha_T - alpha_T,ref| / max alpha_T,ref,
// against CVODE Adams at rtol 1e-12, atol 1e-14 (the second column checks that reference
// against ARKODE Fehlberg 8 at the same tolerances). Time per run: Google Benchmark, in
// the same command. Writes a table (Markdown) and an SVG plot (error against time, log-log)
// into --out=DIR (default .), and prints the speedup over scipy at the default accuracy's
// measured error (log-log interpolation of scipy's points).
//
//   ./build/release/bench/bench_motion_precision --out=bench/results
//   ./build/release/bench/bench_motion_precision --single=linear,adams,1e-6,5   # for callgrind
//
// A method is left out at an accuracy where its derived rtol would fall below 1e-13.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench/motion_cases.hpp"
#include "core/motion.hpp"
#include "core/motion_tolerances.hpp"

namespace {

using namespace rollres;
using Method = core::IntegratorOptions::Method;
using Table = core::IntegratorOptions::ErkTable;

struct Config {
  const char* name;
  Method method;
  Table table;
};
const Config kConfigs[] = {{"adams", Method::adams, Table::dormand_prince_5},
                           {"bdf", Method::bdf, Table::dormand_prince_5},
                           {"erk_dormand_prince_5", Method::erk, Table::dormand_prince_5},
                           {"erk_verner_6", Method::erk, Table::verner_6},
                           {"erk_fehlberg_8", Method::erk, Table::fehlberg_8}};
const double kTolerances[] = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11};

struct BenchCase {
  std::string name;
  core::Case c;
  core::AeroModel model;
};

std::vector<BenchCase> cases() {
  return {{"linear", bench::aerobee_class_case(), core::AeroModel::linear},
          {"nonlinear", bench::aerobee_class_nonlinear_case(), core::AeroModel::nonlinear}};
}

core::MotionOptions options(const Config& k, double accuracy) {
  core::MotionOptions o;
  o.t_start_s = 0.0;
  o.t_end_s = 60.0;
  o.output_interval_s = 0.1;
  o.accuracy = accuracy;
  o.integrator.method = k.method;
  o.integrator.erk_table = k.table;
  return o;
}

std::vector<double> grid_alpha_t(const core::MotionResult& r) {
  std::vector<double> a;
  for (const auto& s : r.samples)
    if (s.on_grid) a.push_back(s.alpha_t);
  return a;
}

// max |a - ref| / max ref over the grid.
double relative_error(const std::vector<double>& a, const std::vector<double>& ref) {
  double worst = 0, peak = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    peak = std::max(peak, ref[i]);
    worst = std::max(worst, i < a.size() ? std::fabs(a[i] - ref[i]) : INFINITY);
  }
  return worst / peak;
}

struct Point {
  std::string case_name, method;
  double tol = 0, rtol = 0, error = 0, time_ms = 0, error_over_scale = 0;
  long steps = 0, rhs = 0;
  bool scipy = false;
};

// The reference runs of a case: CVODE Adams, and ARKODE Fehlberg 8 to check it.
std::vector<double> reference(const BenchCase& bc, double* check) {
  core::MotionOptions o = options(kConfigs[0], 1e-6);
  o.integrator.rtol = 1e-12;
  o.integrator.atol = 1e-14;
  const std::vector<double> ref = grid_alpha_t(core::simulate_motion(bc.c, bc.model, o));
  o.integrator.method = Method::erk;
  o.integrator.erk_table = Table::fehlberg_8;
  *check = relative_error(grid_alpha_t(core::simulate_motion(bc.c, bc.model, o)), ref);
  return ref;
}

// Collects each benchmark's CPU time per run (this shared machine's wall clock counts other jobs).
class Collector : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ms;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (!r.error_occurred) ms[r.benchmark_name()] = r.GetAdjustedCPUTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

std::string json_array(const std::vector<double>& v) {
  std::ostringstream s;
  s.precision(17);
  s << '[';
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << ']';
  return s.str();
}

// The case and the sweep's fields for bench/motion_reference.py.
std::string sweep_json(const BenchCase& bc, const core::MotionOptions& o) {
  std::vector<double> breaks;
  for (const double t : bc.c.trajectory.time_s) breaks.push_back(t);
  for (const double t : bc.c.vehicle.mass.time_s) breaks.push_back(t);
  for (const double t : bc.c.vehicle.propulsion.time_s) breaks.push_back(t);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  // The per-component atol structure of core/motion_tolerances.hpp at unit accuracy and factor.
  const core::FlightCondition fc0 = core::FlightModel(bc.c).at(0.0);
  const double a = core::alpha_t_scale(fc0, bc.c.asymmetries, core::MotionState{});
  const double w = fc0.omega() > 0 ? fc0.omega() : 1.0;
  std::vector<double> tols(std::begin(kTolerances), std::end(kTolerances));
  std::ostringstream extra;
  extra << "\"methods\": [\"LSODA\", \"DOP853\"], \"tolerances\": " << json_array(tols)
        << ", \"breakpoints\": " << json_array(breaks)
        << ", \"atol_scale\": " << json_array({a, a, a * w, a * w, 1.0, 1.0, a, a});
  return bench::case_json(bc.c, o, extra.str());
}

// Fields of one line of the reference's output.
std::string text_field(const std::string& line, const std::string& key) {
  const std::size_t at = line.find("\"" + key + "\": \"");
  if (at == std::string::npos) return "";
  const std::size_t from = at + key.size() + 5;
  return line.substr(from, line.find('"', from) - from);
}
double number_field(const std::string& line, const std::string& key) {
  const std::size_t at = line.find("\"" + key + "\": ");
  return at == std::string::npos ? NAN : std::strtod(line.c_str() + at + key.size() + 4, nullptr);
}
std::vector<double> array_field(const std::string& line, const std::string& key) {
  std::vector<double> v;
  std::size_t at = line.find("\"" + key + "\": [");
  if (at == std::string::npos) return v;
  const char* p = line.c_str() + at + key.size() + 5;
  for (char* end = nullptr;; p = end + 1) {
    const double x = std::strtod(p, &end);
    if (end == p) break;
    v.push_back(x);
    if (*end != ',') break;
  }
  return v;
}

// scipy's runs of a case (bench/motion_reference.py sweep).
std::vector<Point> scipy_points(const BenchCase& bc, const std::vector<double>& ref) {
  const core::MotionOptions o = options(kConfigs[0], 1e-6);
  const std::string path = "/tmp/rollres_bench_motion_precision_" + bc.name + ".json";
  std::ofstream(path) << sweep_json(bc, o);
  const std::string cmd =
      std::string("/usr/bin/python3 ") + ROLLRES_SOURCE_DIR + "/bench/motion_reference.py sweep " + path;
  std::vector<Point> out;
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return out;
  std::string line;
  for (int ch; (ch = std::fgetc(f)) != EOF;) {
    if (ch != '\n') {
      line += char(ch);
      continue;
    }
    Point p;
    p.case_name = bc.name;
    p.scipy = true;
    p.method = "scipy_" + text_field(line, "method");
    p.tol = p.rtol = number_field(line, "tol");
    p.time_ms = 1e3 * number_field(line, "per_run_s");
    p.rhs = long(number_field(line, "nfev"));
    p.error = relative_error(array_field(line, "alpha_t"), ref);
    out.push_back(p);
    line.clear();
  }
  pclose(f);
  return out;
}

std::string bench_name(const Point& p) {
  char tol[16];
  std::snprintf(tol, sizeof tol, "%.0e", p.tol);
  return "motion/" + p.case_name + "/" + p.method + "/accuracy:" + tol;
}

// One run of every method and accuracy of a case (error, steps, evaluations), and its
// timing benchmark.
void measure_case(const BenchCase& bc, const std::vector<double>& ref, std::vector<Point>& points) {
  for (const Config& k : kConfigs)
    for (const double acc : kTolerances) {
      const core::MotionOptions o = options(k, acc);
      if (core::tolerance_factor(k.method, k.table) * acc < 1e-13) continue;
      const core::MotionResult r = core::simulate_motion(bc.c, bc.model, o);
      Point p;
      p.case_name = bc.name;
      p.method = k.name;
      p.tol = acc;
      p.rtol = r.tolerances.rtol;
      p.steps = r.steps;
      p.rhs = r.rhs_evaluations;
      p.error = relative_error(grid_alpha_t(r), ref);
      double peak = 0;
      for (const double x : ref) peak = std::max(peak, x);
      p.error_over_scale = p.error * peak / r.tolerances.alpha_t_scale_rad;
      points.push_back(p);
      const core::Case* c = &bc.c;
      const core::AeroModel model = bc.model;
      benchmark::RegisterBenchmark(bench_name(p).c_str(), [c, model, o](benchmark::State& st) {
        for (auto _ : st) benchmark::DoNotOptimize(core::simulate_motion(*c, model, o).samples.data());
      })->Unit(benchmark::kMillisecond);
    }
}

// scipy's time at a measured error, by log-log interpolation between its points of one
// method and case (NaN outside their range).
double scipy_time_at(const std::vector<Point>& pts, const std::string& case_name, const std::string& method, double err) {
  std::vector<std::pair<double, double>> xy;
  for (const Point& p : pts)
    if (p.scipy && p.case_name == case_name && p.method == method && p.error > 0 && p.time_ms > 0)
      xy.push_back({std::log10(p.error), std::log10(p.time_ms)});
  std::sort(xy.begin(), xy.end());
  const double x = std::log10(err);
  for (std::size_t i = 1; i < xy.size(); ++i)
    if (x >= xy[i - 1].first && x <= xy[i].first && xy[i].first > xy[i - 1].first)
      return std::pow(10.0, xy[i - 1].second + (x - xy[i - 1].first) / (xy[i].first - xy[i - 1].first) *
                                                   (xy[i].second - xy[i - 1].second));
  return NAN;
}

// Error against time, log-log, one panel per case, one line per method.
std::string svg(const std::vector<Point>& pts, const std::vector<std::string>& case_names) {
  const double W = 460, H = 360, L = 70, R = 15, T = 30, B = 50;
  const double ex0 = -12, ex1 = -1, ty0 = 0, ty1 = 4;  // decades: error 1e-12..1e-1, time 1..1e4 ms
  const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2"};
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W * double(case_names.size()) << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  for (std::size_t ci = 0; ci < case_names.size(); ++ci) {
    const double ox = W * double(ci);
    auto px = [&](double e) { return ox + L + (std::log10(e) - ex0) / (ex1 - ex0) * (W - L - R); };
    auto py = [&](double t) { return T + (ty1 - std::log10(t)) / (ty1 - ty0) * (H - T - B); };
    s << "<rect x=\"" << ox + L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\"" << H - T - B
      << "\" fill=\"none\" stroke=\"#444\"/>\n<text x=\"" << ox + L << "\" y=\"13\" font-size=\"13\">60 s Aerobee-class, "
      << case_names[ci] << " aerodynamics</text>\n";
    for (int d = int(ex0); d <= int(ex1); d += 2)
      s << "<text x=\"" << px(std::pow(10.0, d)) - 12 << "\" y=\"" << H - B + 15 << "\">1e" << d << "</text>\n";
    for (int d = int(ty0); d <= int(ty1); ++d)
      s << "<text x=\"" << ox + 20 << "\" y=\"" << py(std::pow(10.0, d)) + 4 << "\">1e" << d << "</text>\n";
    s << "<text x=\"" << ox + L + 60 << "\" y=\"" << H - 12 << "\">max |alpha_T - ref| / max alpha_T</text>\n"
      << "<text x=\"" << ox + 12 << "\" y=\"" << T - 6 << "\">ms per run</text>\n";
    std::vector<std::string> methods;
    for (const Point& p : pts)
      if (p.case_name == case_names[ci] && std::find(methods.begin(), methods.end(), p.method) == methods.end())
        methods.push_back(p.method);
    for (std::size_t mi = 0; mi < methods.size(); ++mi) {
      std::ostringstream line;
      for (const Point& p : pts)
        if (p.case_name == case_names[ci] && p.method == methods[mi] && p.error > 0 && std::isfinite(p.error) &&
            p.time_ms > 0)
          line << std::clamp(px(p.error), ox + L, ox + W - R) << ',' << std::clamp(py(p.time_ms), T, H - B) << ' ';
      const char* col = colours[mi % 7];
      s << "<polyline fill=\"none\" stroke=\"" << col << "\" stroke-width=\"1.5\"" << (mi >= 5 ? " stroke-dasharray=\"5,3\"" : "")
        << " points=\"" << line.str() << "\"/>\n<text x=\"" << ox + L + 8 << "\" y=\"" << H - B - 10 - 13 * double(methods.size() - 1 - mi)
        << "\" fill=\"" << col << "\">" << methods[mi] << "</text>\n";
    }
  }
  s << "</svg>\n";
  return s.str();
}

void report(const std::vector<Point>& pts, const std::map<std::string, double>& ref_check, const std::string& dir) {
  std::ostringstream t;
  t << "| case | method | accuracy (scipy: tol) | rtol | error / max alpha_T | error / scale | ms per run | steps | RHS evaluations |\n"
    << "|---|---|---|---|---|---|---|---|---|\n";
  char row[320];
  for (const Point& p : pts) {
    char over_scale[16] = "";
    if (!p.scipy) std::snprintf(over_scale, sizeof over_scale, "%.2e", p.error_over_scale);
    std::snprintf(row, sizeof row, "| %s | %s | %.0e | %.1e | %.2e | %s | %.3g | %s | %ld |\n", p.case_name.c_str(),
                  p.method.c_str(), p.tol, p.rtol, p.error, over_scale, p.time_ms,
                  p.scipy ? "" : std::to_string(p.steps).c_str(), p.rhs);
    t << row;
  }
  for (const auto& [name, d] : ref_check)
    t << "\nReference check (" << name << "): ARKODE Fehlberg 8 at rtol 1e-12 differs from the CVODE Adams reference by "
      << d << " of max alpha_T.\n";
  t << "\nAt the default accuracy (1e-6), against scipy at the same measured error (NaN: outside scipy's range):\n";
  for (const Point& p : pts)
    if (!p.scipy && p.tol == core::kDefaultAccuracy) {
      t << "\n- " << p.case_name << ", " << p.method << ": " << p.time_ms << " ms per run at error " << p.error;
      for (const char* m : {"scipy_LSODA", "scipy_DOP853"}) {
        const double s = scipy_time_at(pts, p.case_name, m, p.error);
        t << "; " << m << " " << s << " ms (" << s / p.time_ms << "x)";
      }
    }
  t << "\n";
  std::ofstream(dir + "/motion_work_precision.md") << t.str();
  std::ofstream(dir + "/motion_work_precision.svg") << svg(pts, {"linear", "nonlinear"});
  std::printf("\n%s\nWrote %s/motion_work_precision.md and .svg\n", t.str().c_str(), dir.c_str());
}

// --single=CASE,CONFIG,ACCURACY,RUNS: that many runs and nothing else (for callgrind).
int single(const std::string& spec) {
  std::stringstream ss(spec);
  std::string case_name, config, acc, runs;
  std::getline(ss, case_name, ',');
  std::getline(ss, config, ',');
  std::getline(ss, acc, ',');
  std::getline(ss, runs, ',');
  for (const BenchCase& bc : cases())
    for (const Config& k : kConfigs)
      if (bc.name == case_name && config == k.name) {
        core::MotionResult r;
        for (int i = 0, n = std::max(1, std::atoi(runs.c_str())); i < n; ++i)
          r = core::simulate_motion(bc.c, bc.model, options(k, std::atof(acc.c_str())));
        std::printf("%s %s accuracy %s: %ld steps, %ld rhs evaluations\n", case_name.c_str(), k.name, acc.c_str(),
                    r.steps, r.rhs_evaluations);
        return 0;
      }
  std::fprintf(stderr, "unknown case or config in --single=%s\n", spec.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = ".";
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--single=", 9) == 0) return single(argv[i] + 9);
    if (std::strncmp(argv[i], "--out=", 6) == 0) out_dir = argv[i] + 6;
    else rest.push_back(argv[i]);
  }
  int n = int(rest.size());
  benchmark::Initialize(&n, rest.data());
  std::vector<Point> points;
  std::map<std::string, double> reference_check;
  const std::vector<BenchCase> all = cases();
  std::vector<std::vector<double>> refs;
  for (const BenchCase& bc : all) refs.push_back(reference(bc, &reference_check[bc.name]));
  for (std::size_t ci = 0; ci < all.size(); ++ci) measure_case(all[ci], refs[ci], points);
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  for (Point& p : points) p.time_ms = collector.ms[bench_name(p)];
  for (std::size_t ci = 0; ci < all.size(); ++ci)
    for (const Point& p : scipy_points(all[ci], refs[ci])) points.push_back(p);
  report(points, reference_check, out_dir);
  benchmark::Shutdown();
  return 0;
}

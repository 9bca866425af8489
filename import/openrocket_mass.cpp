#include "import/openrocket_mass.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/barrowman.hpp"
#include "core/units.hpp"

namespace rollres::importer::detail {
namespace {

using units::kPi;

std::string text_of(const pugi::xml_node& n, const char* child) { return n.child(child).child_value(); }

// The density of the component's <material> (or another material element), in its own
// unit: kg/m^3 (bulk), kg/m^2 (surface), kg/m (line).
double density_of(const pugi::xml_node& c, const char* element = "material") {
  const double v = c.child(element).attribute("density").as_double(0.0);
  return std::isfinite(v) && v > 0 ? v : 0.0;
}

bool is_auto(const pugi::xml_node& c, const char* child) {
  const char* t = c.child(child).child_value();
  while (*t == ' ') ++t;
  return std::strncmp(t, "auto", 4) == 0;
}

// A radius that may be "auto": the resolved value when the file gives one, else `automatic`.
double radius_of(const pugi::xml_node& c, const char* child, double automatic) {
  const double v = number_of(c, child, -1.0);
  if (v > 0) return v;
  return is_auto(c, child) || !c.child(child) ? automatic : std::max(0.0, v);
}

// A hollow cylinder (tube, ring, disk with inner radius 0) on the axis, from x over len.
MassPart tube(double density, double r_out, double r_in, double x, double len) {
  r_in = std::clamp(r_in, 0.0, r_out);
  MassPart p;
  p.mass_kg = density * kPi * (r_out * r_out - r_in * r_in) * std::max(0.0, len);
  p.x_cg_m = x + 0.5 * len;
  const double rr = r_out * r_out + r_in * r_in;
  p.roll_kg_m2 = 0.5 * p.mass_kg * rr;
  p.pitch_kg_m2 = p.mass_kg * (rr / 4.0 + len * len / 12.0);
  return p;
}


// Instances along the axis: instancecount copies instanceseparation apart.
MassPart instances(const pugi::xml_node& c, const MassPart& one) {
  const int n = count_of(c, "instancecount", 1, 1, 64);
  const double sep = number_of(c, "instanceseparation");
  MassPart sum;
  for (int i = 0; i < n; ++i) {
    MassPart k = one;
    k.x_cg_m += i * sep;
    sum += k;
  }
  return sum;
}

// A solid of revolution with outer radius r(x) over [x0, x0 + len], the wall t thick (solid
// when filled or thicker than the radius), by the midpoint rule on 200 slices.
template <class Radius>
MassPart revolution(double density, Radius r, double x0, double len, double t, bool filled) {
  constexpr int kSlices = 200;
  const double h = len / kSlices;
  MassPart sum;
  for (int i = 0; i < kSlices; ++i) {
    const double x = (i + 0.5) * h, ro = r(x), ri = filled ? 0.0 : std::max(0.0, ro - t);
    sum += tube(density, ro, ri, x0 + i * h, h);
  }
  return sum;
}

core::NoseCone nose_of(const pugi::xml_node& c) {
  core::NoseCone n;
  using S = core::NoseCone::Shape;
  const std::string shape = text_of(c, "shape");
  const double k = number_of(c, "shapeparameter", 1.0);
  n.length_m = number_of(c, "length");
  n.shape = shape == "conical" ? S::cone : shape == "ellipsoid" ? S::ellipsoid : shape == "power" ? S::power
            : shape == "parabolic" ? S::parabolic : shape == "haack" ? S::haack : S::ogive;
  n.shape_parameter = n.shape == S::haack ? std::min(k, 1.0 / 3.0) : k;
  return n;
}

// A shoulder (the tube inside the next component) and its cap.
MassPart shoulder(const pugi::xml_node& c, const char* side, double density, double x) {
  const std::string s(side);
  const double r = number_of(c, (s + "shoulderradius").c_str()), len = number_of(c, (s + "shoulderlength").c_str());
  const double t = number_of(c, (s + "shoulderthickness").c_str());
  if (!(r > 0 && len > 0)) return {};
  const bool fore = s == "fore";
  MassPart p = tube(density, r, r - t, fore ? x - len : x, len);
  if (text_of(c, (s + "shouldercapped").c_str()) == "true") p += tube(density, r, 0.0, fore ? x - len : x + len - t, t);
  return p;
}

MassPart nose_mass(const pugi::xml_node& c, const Frame& f) {
  const core::NoseCone n = nose_of(c);
  const double r = number_of(c, "aftradius", f.body_radius_m), rho = density_of(c);
  if (!(n.length_m > 0 && r > 0)) return {};
  MassPart p = revolution(rho, [&](double x) { return core::nose_radius(n, r, x); }, f.x_m, n.length_m,
                          number_of(c, "thickness"), text_of(c, "filled") == "true");
  p += shoulder(c, "aft", rho, f.x_m + n.length_m);
  return p;
}

MassPart transition_mass(const pugi::xml_node& c, const Frame& f) {
  const double r0 = number_of(c, "foreradius"), r1 = number_of(c, "aftradius"), len = number_of(c, "length");
  const double rho = density_of(c);
  if (!(len > 0)) return {};
  MassPart p = revolution(rho, [&](double x) { return r0 + (r1 - r0) * x / len; }, f.x_m, len, number_of(c, "thickness"),
                          text_of(c, "filled") == "true");
  p += shoulder(c, "fore", rho, f.x_m);
  p += shoulder(c, "aft", rho, f.x_m + len);
  return p;
}

// A fin's planform as a polygon in (x aft of the root leading edge, y out along the span).
std::vector<std::pair<double, double>> fin_polygon(const pugi::xml_node& c) {
  const std::string tag = c.name();
  const double cr = number_of(c, "rootchord"), s = number_of(c, "height");
  std::vector<std::pair<double, double>> pts;
  if (tag == "trapezoidfinset") {
    const double ct = number_of(c, "tipchord"), xt = number_of(c, "sweeplength");
    pts = {{0.0, 0.0}, {xt, s}, {xt + ct, s}, {cr, 0.0}};
  } else if (tag == "ellipticalfinset") {  // chord c(y) = cr sqrt(1 - (y/s)^2), symmetric about mid-chord
    constexpr int kSides = 32;
    for (int i = 0; i <= kSides; ++i) {
      const double th = kPi * i / kSides;
      pts.push_back({0.5 * cr * (1.0 - std::cos(th)), s * std::sin(th)});
    }
  } else if (tag == "freeformfinset") {
    for (pugi::xml_node p : c.child("finpoints").children("point"))
      if (pts.size() < 1000) pts.push_back({p.attribute("x").as_double(0.0), p.attribute("y").as_double(0.0)});
  }
  return pts;
}

// Fins: strips of the planform polygon, N fins around the body at radius R + y.
MassPart fin_mass(const pugi::xml_node& c, const Frame& f) {
  const auto pts = fin_polygon(c);
  const int n = count_of(c, "fincount", 1, 0, 64);
  const double sheet = density_of(c) * number_of(c, "thickness");  // kg/m^2
  double a = 0, ax = 0, ay = 0, axx = 0, ayy = 0;  // polygon area and moments (shoelace)
  for (std::size_t i = 0; pts.size() >= 3 && i < pts.size(); ++i) {
    const auto [x0, y0] = pts[i];
    const auto [x1, y1] = pts[(i + 1) % pts.size()];
    const double cross = x0 * y1 - x1 * y0;
    a += cross / 2;
    ax += (x0 + x1) * cross / 6;
    ay += (y0 + y1) * cross / 6;
    axx += (x0 * x0 + x0 * x1 + x1 * x1) * cross / 12;
    ayy += (y0 * y0 + y0 * y1 + y1 * y1) * cross / 12;
  }
  if (a < 0) a = -a, ax = -ax, ay = -ay, axx = -axx, ayy = -ayy;
  if (!(a > 0) || n == 0) return {};
  const double m1 = sheet * a, xc = ax / a, R = f.body_radius_m;
  MassPart p;
  p.mass_kg = n * m1;
  p.x_cg_m = f.x_m + xc;
  const double roll_one = sheet * (R * R * a + 2 * R * ay + ayy);  // int (R + y)^2 dm
  p.roll_kg_m2 = n * roll_one;
  p.pitch_kg_m2 = n * sheet * (axx - a * xc * xc) + 0.5 * p.roll_kg_m2;  // chordwise spread, and sin^2 averaged
  return p;
}

MassPart point_mass(double mass, const Frame& f, double radius) {
  MassPart p = tube(1.0, std::max(radius, 1e-6), 0.0, f.x_m, f.length_m);
  const double scale = p.mass_kg > 0 ? mass / p.mass_kg : 0.0;
  p.mass_kg = mass;
  p.roll_kg_m2 *= scale;
  p.pitch_kg_m2 *= scale;
  if (!(f.length_m > 0)) p.pitch_kg_m2 = p.roll_kg_m2 = 0, p.x_cg_m = f.x_m;
  return p;
}

// Packed recovery items and mass components: a solid cylinder of the packed size.
MassPart packed_mass(const pugi::xml_node& c, const Frame& f) {
  const std::string tag = c.name();
  double m = 0;
  if (tag == "masscomponent") m = number_of(c, "mass");
  else if (tag == "shockcord") m = density_of(c) * number_of(c, "cordlength");
  else if (tag == "streamer") m = density_of(c) * number_of(c, "striplength") * number_of(c, "stripwidth");
  else if (tag == "parachute")
    m = density_of(c) * kPi * std::pow(0.5 * number_of(c, "diameter"), 2) +
        density_of(c, "linematerial") * number_of(c, "linecount") * number_of(c, "linelength");
  return point_mass(m, f, number_of(c, "packedradius", f.inner_radius_m));
}


MassPart inner_parts(const pugi::xml_node& c, const Frame& f, const std::string& tag) {
  const double rho = density_of(c), len = number_of(c, "length");
  if (tag == "innertube") {
    const double ro = number_of(c, "outerradius"), t = number_of(c, "thickness");
    const Cluster k = cluster_of(c);
    const MassPart one = tube(rho, ro, ro - t, f.x_m, len);
    MassPart all;
    for (int i = 0; i < k.count; ++i) all += one;
    return off_axis(all, k.offset_m);
  }
  if (tag == "centeringring" || tag == "bulkhead") {
    const double ro = radius_of(c, "outerradius", f.inner_radius_m);
    const double ri = tag == "bulkhead" ? 0.0 : radius_of(c, "innerradius", f.core_radius_m);
    return instances(c, tube(rho, ro, ri, f.x_m, len));
  }
  if (tag == "engineblock" || tag == "tubecoupler") {
    const double ro = radius_of(c, "outerradius", f.inner_radius_m);
    return tube(rho, ro, ro - number_of(c, "thickness"), f.x_m, len);
  }
  return {};
}

MassPart outer_parts(const pugi::xml_node& c, const Frame& f, const std::string& tag) {
  const double rho = density_of(c);
  if (tag == "launchlug") {
    const double r = number_of(c, "radius"), len = number_of(c, "length");
    return instances(c, off_axis(tube(rho, r, r - number_of(c, "thickness"), f.x_m, len), f.body_radius_m + r));
  }
  if (tag == "railbutton") {
    const double r = 0.5 * number_of(c, "outerdiameter"), h = number_of(c, "height");
    return instances(c, off_axis(tube(rho, r, 0.0, f.x_m, 2 * r), f.body_radius_m + 0.5 * h));
  }
  if (tag == "tubefinset") {
    const double r = radius_of(c, "radius", f.body_radius_m), len = number_of(c, "length");
    const int n = count_of(c, "fincount", 1, 0, 64);
    MassPart s;
    for (int i = 0; i < n; ++i) s += tube(rho, r, r - number_of(c, "thickness"), f.x_m, len);
    return off_axis(s, f.body_radius_m + r);
  }
  return {};
}

}  // namespace

MassPart off_axis(MassPart p, double offset) {
  p.roll_kg_m2 += p.mass_kg * offset * offset;
  p.pitch_kg_m2 += 0.5 * p.mass_kg * offset * offset;
  return p;
}

Cluster cluster_of(const pugi::xml_node& inner_tube) {
  const std::string configuration = text_of(inner_tube, "clusterconfiguration");
  Cluster k;
  if (configuration.empty() || configuration == "single") return k;
  k.count = configuration == "double" ? 2 : std::clamp(std::atoi(configuration.c_str()), 1, 32);
  if (k.count > 1)
    k.offset_m = number_of(inner_tube, "outerradius") * number_of(inner_tube, "clusterscale", 1.0) / std::sin(kPi / k.count);
  return k;
}

MassPart& MassPart::operator+=(const MassPart& o) {
  const double m = mass_kg + o.mass_kg;
  if (!(m > 0)) return *this;
  const double x = (mass_kg * x_cg_m + o.mass_kg * o.x_cg_m) / m;
  pitch_kg_m2 += mass_kg * (x_cg_m - x) * (x_cg_m - x) + o.pitch_kg_m2 + o.mass_kg * (o.x_cg_m - x) * (o.x_cg_m - x);
  roll_kg_m2 += o.roll_kg_m2;
  mass_kg = m;
  x_cg_m = x;
  return *this;
}

core::StageMass MassPart::as_stage_mass() const { return {mass_kg, pitch_kg_m2, roll_kg_m2, x_cg_m}; }

double number_of(const pugi::xml_node& n, const char* child, double fallback) {
  const pugi::xml_node c = n.child(child);
  if (!c) return fallback;
  const char* text = c.child_value();
  while (*text == ' ') ++text;
  if (std::strncmp(text, "auto", 4) == 0) text += 4;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || !std::isfinite(v)) return fallback;
  return v;
}

int count_of(const pugi::xml_node& n, const char* child, int fallback, int lo, int hi) {
  const double v = std::trunc(number_of(n, child, fallback));
  return static_cast<int>(std::clamp(v, static_cast<double>(lo), static_cast<double>(hi)));
}

double axial_length(const pugi::xml_node& c) {
  const std::string tag = c.name();
  if (tag == "trapezoidfinset" || tag == "ellipticalfinset") return number_of(c, "rootchord");
  if (tag == "freeformfinset") {
    double lo = 0, hi = 0;
    for (const auto& [x, y] : fin_polygon(c)) lo = std::min(lo, x), hi = std::max(hi, x);
    return hi - lo;
  }
  if (tag == "railbutton") return number_of(c, "outerdiameter");
  return number_of(c, "length", number_of(c, "packedlength"));
}

MassPart component_mass(const pugi::xml_node& c, const Frame& f) {
  const std::string tag = c.name();
  if (tag == "nosecone") return nose_mass(c, f);
  if (tag == "transition") return transition_mass(c, f);
  if (tag == "bodytube") {
    const double r = f.body_radius_m;
    return tube(density_of(c), r, text_of(c, "filled") == "true" ? 0.0 : r - number_of(c, "thickness"), f.x_m, f.length_m);
  }
  if (tag == "trapezoidfinset" || tag == "ellipticalfinset" || tag == "freeformfinset") return fin_mass(c, f);
  if (tag == "masscomponent" || tag == "shockcord" || tag == "streamer" || tag == "parachute") return packed_mass(c, f);
  if (MassPart p = inner_parts(c, f, tag); p.mass_kg > 0) return p;
  return outer_parts(c, f, tag);
}

MassPart apply_overrides(const pugi::xml_node& c, const Frame& f, MassPart own, const MassPart& subtree) {
  const bool whole = text_of(c, "overridesubcomponentsmass") == "true" || text_of(c, "overridesubcomponents") == "true";
  MassPart out = own;
  if (c.child("overridemass")) {
    const double m = std::max(0.0, number_of(c, "overridemass"));
    MassPart base = own;
    if (whole) base += subtree;
    const double scale = base.mass_kg > 0 ? m / base.mass_kg : 0.0;
    out = base;
    out.mass_kg = m;
    out.pitch_kg_m2 *= scale;
    out.roll_kg_m2 *= scale;
    if (!(base.mass_kg > 0)) out.x_cg_m = f.x_m + 0.5 * f.length_m;
  }
  if (c.child("overridecg")) out.x_cg_m = f.x_m + number_of(c, "overridecg");
  if (!(c.child("overridemass") && whole)) out += subtree;
  return out;
}

MassPart cylinder(double mass_kg, double aft_x_m, double length_m, double radius_m) {
  return point_mass(mass_kg, {aft_x_m - length_m, length_m, radius_m, 0.0, 0.0}, radius_m);
}

}  // namespace rollres::importer::detail

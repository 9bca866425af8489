#include "import/openrocket.hpp"

#include <zip.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <pugixml.hpp>

#include "core/units.hpp"
#include "import/openrocket_mass.hpp"

namespace rollres::importer {

const std::vector<double>* FlightBranch::column(const std::string& type) const {
  auto it = columns.find(type);
  return it == columns.end() ? nullptr : &it->second;
}

namespace {

const std::string kDesign = "/design";

[[noreturn]] void fail(int status, const std::string& message) { throw ImportError(status, kDesign, message); }

std::string mib(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

// ---- zip -------------------------------------------------------------------------------

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

// Reads one entry into a string, stopping at the limit whatever its header declares.
std::string read_entry(zip_t* archive, zip_uint64_t index, std::size_t limit) {
  std::unique_ptr<zip_file_t, ZipFileCloser> file(zip_fopen_index(archive, index, 0));
  if (!file) fail(422, std::string("the design's rocket.ork cannot be opened: ") + zip_strerror(archive));
  std::string out;
  char buffer[1 << 16];
  for (;;) {
    const zip_int64_t n = zip_fread(file.get(), buffer, sizeof buffer);
    if (n < 0) fail(422, "the design's rocket.ork is corrupt (its compressed data does not decode)");
    if (n == 0) break;
    if (out.size() + static_cast<std::size_t>(n) > limit)
      fail(413, "the design's rocket.ork expands beyond " + mib(limit) + "; a real design is far smaller");
    out.append(buffer, static_cast<std::size_t>(n));
  }
  return out;
}

// ---- XML helpers ---------------------------------------------------------------------------

using detail::count_of;
using detail::number_of;

std::string text_of(const pugi::xml_node& n, const char* child) { return n.child(child).child_value(); }

std::size_t depth_of(const pugi::xml_node& root, std::size_t limit) {
  // Iterative walk: no recursion on hostile nesting.
  pugi::xml_node n = root.first_child();
  std::size_t depth = 1, deepest = 1;
  while (n) {
    if (n.first_child()) {
      n = n.first_child();
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) return deepest;
      continue;
    }
    while (!n.next_sibling()) {
      n = n.parent();
      --depth;
      if (!n || n == root) return deepest;
    }
    n = n.next_sibling();
  }
  return deepest;
}

// ---- the component tree ----------------------------------------------------------------------

struct Walker {
  Walker(Design& design, std::size_t depth_limit) : d(design), max_depth(depth_limit) {}
  Design& d;
  std::size_t max_depth;
  double max_radius = 0;
  std::size_t stage_index = 0;                  // of the stage being walked
  std::vector<core::TrapezoidalFins> fins;      // one per fin set, before merging
  std::vector<double> fin_cant_rad, fin_rotation_rad;
  std::vector<std::string> fin_names;
  std::vector<std::size_t> fin_stage;

  void radius(double r) {
    max_radius = std::max(max_radius, r);
    d.stages.back().max_radius_m = std::max(d.stages.back().max_radius_m, r);
  }
  void transition(const core::ConicalTransition& t) {
    d.geometry.transitions.push_back(t);
    d.transition_stage.push_back(stage_index);
  }

  void warn(const std::string& code, const std::string& message) { d.warnings.push_back({code, message}); }

  // Position of an internal component from its parent's extent [x0, x0 + len].
  static double place(const pugi::xml_node& c, double x0, double parent_len, double own_len) {
    const pugi::xml_node a = c.child("axialoffset") ? c.child("axialoffset") : c.child("position");
    const std::string method = a ? a.attribute("method").as_string(a.attribute("type").as_string("top")) : "top";
    const double v = a ? std::strtod(a.child_value(), nullptr) : 0.0;
    const double off = std::isfinite(v) ? v : 0.0;
    if (method == "bottom") return x0 + parent_len - own_len + off;
    if (method == "middle") return x0 + 0.5 * (parent_len - own_len) + off;
    if (method == "absolute") return off;
    return x0 + off;  // top, after
  }

  void mass_override(const pugi::xml_node& c, double x0) {
    if (c.child("overridemass"))
      d.masses.push_back({text_of(c, "name"), "override", number_of(c, "overridemass"), x0});
  }

  void fin_set(const pugi::xml_node& c, double x0, double len, double radius) {
    const std::string tag = c.name(), name = text_of(c, "name");
    const int count = count_of(c, "fincount", 0, 0, 1024);  // more than 16 is refused below
    if (tag == "tubefinset") return warn("tube_fins", "tube fin set '" + name + "' cannot be represented: it is left out of the aerodynamics");
    if (tag == "freeformfinset")
      return warn("freeform_fins", "freeform fin set '" + name + "' cannot be represented: it is left out of the aerodynamics");
    core::TrapezoidalFins f;
    f.count = count;
    f.root_chord_m = number_of(c, "rootchord");
    f.span_m = number_of(c, "height");
    if (tag == "ellipticalfinset") {
      // Equal area, span and root chord, mid-chord unswept: Barrowman's subsonic lift of
      // the ellipse exactly (the same A, s and G_c).
      f.tip_chord_m = f.root_chord_m * (units::kPi / 2.0 - 1.0);
      f.sweep_m = 0.5 * (f.root_chord_m - f.tip_chord_m);
      warn("elliptical_fins_as_trapezoid", "elliptical fin set '" + name +
                                               "' is represented by the trapezoid of equal area, span and root chord with an unswept mid-chord");
    } else {
      f.tip_chord_m = number_of(c, "tipchord");
      f.sweep_m = number_of(c, "sweeplength");
    }
    f.root_le_x_m = place(c, x0, len, f.root_chord_m);
    f.body_diameter_m = 2.0 * radius;
    f.thickness_m = number_of(c, "thickness");
    const std::string section = text_of(c, "crosssection");
    f.section = section == "square" ? core::TrapezoidalFins::Section::square
                : section == "airfoil" ? core::TrapezoidalFins::Section::airfoil
                                       : core::TrapezoidalFins::Section::rounded;
    if (!(count >= 1 && count <= 16) || !(f.root_chord_m > 0) || !(f.span_m > 0))
      return warn("invalid_fins", "fin set '" + name + "' has no usable count, root chord or span: left out");
    fins.push_back(f);
    fin_cant_rad.push_back(units::deg_to_rad(number_of(c, "cant")));
    fin_rotation_rad.push_back(units::deg_to_rad(number_of(c, "rotation", number_of(c, "angleoffset"))));
    fin_names.push_back(name);
    fin_stage.push_back(stage_index);
  }

  // The outer radius of the largest inner tube among a parent's subcomponents (the "auto"
  // inner radius of its centering rings).
  static double core_radius(const pugi::xml_node& parent) {
    double r = 0;
    for (pugi::xml_node c : parent.child("subcomponents").children("innertube")) r = std::max(r, number_of(c, "outerradius"));
    return r;
  }

  // Internal components of a body component (its extent and radii in `pf`); their mass.
  detail::MassPart internals(const pugi::xml_node& parent, const detail::Frame& pf, int depth) {
    if (static_cast<std::size_t>(depth) > max_depth) fail(422, "the design nests components deeper than " + std::to_string(max_depth));
    detail::MassPart sum;
    const double core = core_radius(parent);
    for (pugi::xml_node c : parent.child("subcomponents").children()) {
      const std::string tag = c.name(), name = text_of(c, "name");
      const double own = detail::axial_length(c);
      detail::Frame f{place(c, pf.x_m, pf.length_m, own), own, pf.body_radius_m, pf.inner_radius_m, core};
      detail::Frame inside = f;  // the frame of its own subcomponents
      if (tag.find("finset") != std::string::npos) {
        fin_set(c, pf.x_m, pf.length_m, pf.body_radius_m);
      } else if (tag == "masscomponent") {
        d.masses.push_back({name, "mass_component", number_of(c, "mass"), f.x_m + 0.5 * own});
      } else if (tag == "innertube") {
        const std::string cluster = text_of(c, "clusterconfiguration");
        if (!cluster.empty() && cluster != "single")
          warn("cluster", "inner tube '" + name + "' is a motor cluster (" + cluster +
                              "): rollres models one motor on the axis; its thrust and mass come from the flight data");
        mount(c, f.x_m, own);
        inside.inner_radius_m = number_of(c, "outerradius") - number_of(c, "thickness");
      } else if (tag == "launchlug" || tag == "railbutton") {
        launch_guide(c);
      } else if (tag == "tubecoupler") {
        inside.inner_radius_m = detail::number_of(c, "outerradius", pf.inner_radius_m) - number_of(c, "thickness");
      } else if (tag == "podset" || tag == "parallelstage" || tag == "boosterset") {
        warn("pod", std::string(tag == "podset" ? "pod set '" : "side booster '") + name +
                        "' cannot be represented: it and its components are left out of the aerodynamics (their mass is kept)");
      }
      mass_override(c, f.x_m);
      const detail::MassPart sub = internals(c, inside, depth + 1);
      sum += detail::apply_overrides(c, f, detail::component_mass(c, f), sub);
    }
    return sum;
  }

  void launch_guide(const pugi::xml_node& c) {
    core::LaunchGuide g;
    g.count = count_of(c, "instancecount", 1, 1, 64);
    if (std::string(c.name()) == "launchlug") {
      g.outer_radius_m = number_of(c, "radius");
      g.inner_radius_m = g.outer_radius_m - number_of(c, "thickness");
      g.length_m = number_of(c, "length");
    } else {  // a rail button: the lug of its frontal area, as long as it is wide
      g.outer_radius_m = std::sqrt(number_of(c, "outerdiameter") * number_of(c, "height") / units::kPi);
      g.length_m = 2.0 * g.outer_radius_m;
    }
    if (g.outer_radius_m > 0 && g.inner_radius_m >= 0) {
      d.geometry.launch_guides.push_back(g);
      d.launch_guide_stage.push_back(stage_index);
    }
  }

  void mount(const pugi::xml_node& tube, double x0, double len) {
    const pugi::xml_node mm = tube.child("motormount");
    if (!mm) return;
    MotorMount mount{stage_index, x0 + len + number_of(mm, "overhang"), 1, 0.0};
    if (std::string(tube.name()) == "innertube") {
      const detail::Cluster k = detail::cluster_of(tube);
      mount.count = k.count;
      mount.offset_m = k.offset_m;
    }
    d.mounts.push_back(mount);
    for (pugi::xml_node m : mm.children("motor")) {
      if (std::string(m.attribute("configid").as_string()) != d.default_config_id) continue;
      Motor motor;
      motor.config_id = d.default_config_id;
      motor.manufacturer = text_of(m, "manufacturer");
      motor.designation = text_of(m, "designation");
      motor.diameter_m = number_of(m, "diameter");
      motor.length_m = number_of(m, "length");
      motor.mount_aft_x_m = mount.aft_x_m;
      motor.stage = stage_index;
      motor.count = mount.count;
      motor.offset_m = mount.offset_m;
      d.motors.push_back(motor);
    }
  }

  // The body components of a stage, end to end from x; its dry mass into d.stage_mass.
  double stage(const pugi::xml_node& s, double x) {
    stage_index = d.stages.size();
    d.stages.push_back({});
    d.stages.back().name = text_of(s, "name");
    d.stages.back().x_fore_m = x;
    const double x_fore = x;
    detail::MassPart sum;
    for (pugi::xml_node c : s.child("subcomponents").children()) {
      const std::string tag = c.name(), name = text_of(c, "name");
      const double len = number_of(c, "length");
      double outer = 0;
      if (tag == "nosecone") {
        nose(c, x);
        outer = number_of(c, "aftradius");
      } else if (tag == "bodytube") {
        outer = number_of(c, "radius", number_of(c, "outerradius"));
        radius(outer);
        diameter_at(x, 2.0 * outer, name);
        finish(c, len);
        mount(c, x, len);
      } else if (tag == "transition") {
        const double r0 = number_of(c, "foreradius"), r1 = number_of(c, "aftradius");
        outer = std::max(r0, r1);
        radius(outer);
        if (text_of(c, "shape") != "conical")
          warn("transition_shape", "transition '" + name + "' (" + text_of(c, "shape") + ") is represented as conical");
        if (r0 != r1 && len > 0) transition({x, len, 2.0 * r0, 2.0 * r1});
        last_diameter = 2.0 * r1;
      } else {
        warn("unknown_component", "component <" + tag + "> '" + name + "' is not understood: left out");
      }
      const double inner = text_of(c, "filled") == "true" ? 0.0 : outer - number_of(c, "thickness");
      const detail::Frame f{x, std::max(0.0, len), outer, inner, 0.0};
      const detail::MassPart sub = outer > 0 ? internals(c, f, 1) : detail::MassPart{};
      sum += detail::apply_overrides(c, f, outer > 0 ? detail::component_mass(c, f) : detail::MassPart{}, sub);
      mass_override(c, x);
      x += std::max(0.0, len);
    }
    d.stages.back().x_aft_m = x;
    d.stage_mass.push_back(detail::apply_overrides(s, {x_fore, x - x_fore, 0, 0, 0}, {}, sum).as_stage_mass());
    return x;
  }

  // The surface roughness: OpenRocket's finish of the longest body tube.
  double finish_length = -1;
  void finish(const pugi::xml_node& c, double len) {
    if (len <= finish_length) return;
    finish_length = len;
    const std::string f = text_of(c, "finish");
    d.geometry.roughness_m = f == "rough" ? 500e-6 : f == "unfinished" ? 150e-6 : f == "smooth" ? 20e-6
                             : f == "polished" ? 2e-6 : f == "mirror" ? 0.0 : 60e-6;
  }

  void nose(const pugi::xml_node& c, double x) {
    auto& n = d.geometry.nose;
    const std::string shape = text_of(c, "shape"), name = text_of(c, "name");
    const double k = number_of(c, "shapeparameter", 1.0);
    n.length_m = number_of(c, "length");
    const double r = number_of(c, "aftradius");
    n.base_diameter_m = 2.0 * r;
    radius(r);
    last_diameter = 2.0 * r;
    using S = core::NoseCone::Shape;
    if (shape == "conical") n.shape = S::cone;
    else if (shape == "ellipsoid") n.shape = S::ellipsoid;
    else if (shape == "power") n.shape = S::power, n.shape_parameter = k;
    else if (shape == "parabolic") n.shape = S::parabolic, n.shape_parameter = k;
    else if (shape == "haack") n.shape = S::haack, n.shape_parameter = std::min(k, 1.0 / 3.0);
    else {
      n.shape = S::ogive;
      if (shape != "ogive" || std::fabs(k - 1.0) > 1e-9)
        warn("nose_shape", "nose cone '" + name + "' (" + shape + ", parameter " + std::to_string(k) +
                               ") is represented as a tangent ogive");
    }
    if (x != 0.0) warn("nose_position", "the nose cone does not start the stack");
  }

  // A body tube whose diameter differs from the one before it, without a transition: a step.
  double last_diameter = 0;
  void diameter_at(double x, double dia, const std::string& name) {
    if (last_diameter > 0 && std::fabs(dia - last_diameter) > 1e-6) {
      warn("diameter_step", "body tube '" + name + "' steps the diameter without a transition: modelled as a short cone");
      const double l = std::max(1e-4, 0.01 * dia);
      transition({std::max(0.0, x - l), l, last_diameter, dia});
    }
    last_diameter = dia;
  }
};

// Fin sets at one station with the same planform and count 1 (or any count) evenly spaced
// in roll: one set of their total count (OpenRocket's single-fin sets of a 3-fin design).
void merge_fins(Walker& w, Design& d) {
  std::vector<bool> used(w.fins.size(), false);
  double aft = -1;
  for (std::size_t i = 0; i < w.fins.size(); ++i) {
    if (used[i]) continue;
    core::TrapezoidalFins f = w.fins[i];
    std::vector<double> rolls = {w.fin_rotation_rad[i]};
    int total = f.count;
    for (std::size_t j = i + 1; j < w.fins.size(); ++j) {
      const auto& g = w.fins[j];
      const bool same = std::fabs(g.root_le_x_m - f.root_le_x_m) < 1e-6 && std::fabs(g.root_chord_m - f.root_chord_m) < 1e-9 &&
                        std::fabs(g.tip_chord_m - f.tip_chord_m) < 1e-9 && std::fabs(g.span_m - f.span_m) < 1e-9 &&
                        std::fabs(g.sweep_m - f.sweep_m) < 1e-9 && g.count == f.count;
      if (same) {
        used[j] = true;
        total += g.count;
        rolls.push_back(w.fin_rotation_rad[j]);
      }
    }
    if (rolls.size() > 1) {
      f.count = total;
      w.warn("fin_sets_merged", std::to_string(rolls.size()) + " fin sets like '" + w.fin_names[i] +
                                    "' at one station are one set of " + std::to_string(total) + " fins");
    }
    if (f.count == 2 || f.count == 1)
      w.warn("fin_set_not_axisymmetric", "fin set '" + w.fin_names[i] + "' has " + std::to_string(f.count) +
                                             " fins: its normal force depends on the roll angle; the roll average N/2 is used");
    if (f.count > 16) {
      w.warn("invalid_fins", "fin set '" + w.fin_names[i] + "' has more than 16 fins: left out");
      continue;
    }
    d.geometry.fin_sets.push_back(f);
    d.fin_set_stage.push_back(w.fin_stage[i]);
    d.fin_set_roll.push_back({f.count, w.fin_cant_rad[i], w.fin_rotation_rad[i]});
    if (f.root_le_x_m >= aft) {
      aft = f.root_le_x_m;
      d.fins = d.fin_set_roll.back();
    }
  }
}

std::vector<double> parse_row(const char* text, std::size_t expect) {
  std::vector<double> row;
  row.reserve(expect);
  const char* p = text;
  while (*p) {
    char* end = nullptr;
    double v = std::strtod(p, &end);
    if (end == p) {  // "NaN" parses; anything else is not a number
      v = std::numeric_limits<double>::quiet_NaN();
      while (*end && *end != ',') ++end;
    }
    row.push_back(v);
    p = end;
    if (*p == ',') ++p;
    else if (*p) break;
  }
  return row;
}

std::vector<std::string> split_types(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = s.find(',', start);
    out.push_back(s.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void read_simulations(const pugi::xml_node& root, Design& d, const ImportLimits& limits) {
  for (pugi::xml_node sim : root.child("simulations").children("simulation")) {
    Simulation s;
    s.name = text_of(sim, "name");
    s.calculator = text_of(sim, "calculator");
    const pugi::xml_node cond = sim.child("conditions");
    s.motor_config_id = cond.child("configid").child_value();
    s.launch_altitude_m = number_of(cond, "launchaltitude");
    s.rail_length_m = number_of(cond, "launchrodlength");
    s.rail_angle_rad = units::deg_to_rad(number_of(cond, "launchrodangle"));
    for (pugi::xml_node db : sim.child("flightdata").children("databranch")) {
      FlightBranch b;
      b.name = db.attribute("name").as_string();
      b.optimum_altitude_m = db.attribute("optimumAltitude").as_double(-1.0);
      if (!std::isfinite(b.optimum_altitude_m)) b.optimum_altitude_m = -1.0;
      const std::vector<std::string> types = split_types(db.attribute("types").as_string());
      std::vector<std::vector<double>> cols(types.size());
      std::size_t n = 0;
      for (pugi::xml_node dp : db.children("datapoint")) {
        if (++n > limits.max_datapoints)
          fail(413, "simulation '" + s.name + "' has more than " + std::to_string(limits.max_datapoints) + " data points in one branch");
        const std::vector<double> row = parse_row(dp.child_value(), types.size());
        if (row.size() != types.size()) continue;  // a malformed row is skipped, the rest kept
        for (std::size_t k = 0; k < row.size(); ++k) cols[k].push_back(row[k]);
      }
      for (std::size_t k = 0; k < types.size(); ++k) b.columns[types[k]] = std::move(cols[k]);
      for (pugi::xml_node ev : db.children("event"))
        b.events[ev.attribute("type").as_string()].push_back(ev.attribute("time").as_double());
      s.branches.push_back(std::move(b));
    }
    d.simulations.push_back(std::move(s));
  }
}

}  // namespace

std::string ork_xml(std::string_view upload, const ImportLimits& limits) {
  if (upload.size() > limits.max_archive_bytes)
    fail(413, "the design is " + std::to_string(upload.size()) + " bytes, over the limit of " + mib(limits.max_archive_bytes));
  if (upload.size() >= 5 && (upload.substr(0, 5) == "<?xml" || upload.substr(0, 1) == "<")) return std::string(upload);
  if (upload.size() >= 2 && static_cast<unsigned char>(upload[0]) == 0x1f && static_cast<unsigned char>(upload[1]) == 0x8b)
    fail(422, "the design is gzip-compressed (an old OpenRocket format): save it again in OpenRocket as .ork");
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* src = zip_source_buffer_create(upload.data(), upload.size(), 0, &error);
  if (!src) fail(422, "the design is not a zip archive");
  std::unique_ptr<zip_t, ZipCloser> archive(zip_open_from_source(src, ZIP_RDONLY, &error));
  if (!archive) {
    zip_source_free(src);
    zip_error_fini(&error);
    fail(422, "the design is neither an OpenRocket zip archive nor XML");
  }
  zip_error_fini(&error);
  const zip_int64_t entries = zip_get_num_entries(archive.get(), 0);
  if (entries < 0 || static_cast<std::size_t>(entries) > limits.max_entries)
    fail(413, "the design's archive has " + std::to_string(entries) + " entries, over the limit of " + std::to_string(limits.max_entries));
  zip_int64_t index = zip_name_locate(archive.get(), "rocket.ork", 0);
  if (index < 0) {  // any single .ork entry
    for (zip_int64_t i = 0; i < entries && index < 0; ++i) {
      const char* name = zip_get_name(archive.get(), static_cast<zip_uint64_t>(i), 0);
      const std::size_t len = name ? std::strlen(name) : 0;
      if (len > 4 && std::strcmp(name + len - 4, ".ork") == 0) index = i;
    }
  }
  if (index < 0) fail(422, "the design's archive holds no rocket.ork");
  return read_entry(archive.get(), static_cast<zip_uint64_t>(index), limits.max_xml_bytes);
}

Design parse_design(std::string_view xml, const ImportLimits& limits) {
  if (xml.size() > limits.max_xml_bytes) fail(413, "the design's XML is over the limit of " + mib(limits.max_xml_bytes));
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!parsed)
    fail(422, std::string("the design's XML does not parse: ") + parsed.description() + " at byte " + std::to_string(parsed.offset));
  if (depth_of(doc, limits.max_depth + 8) > limits.max_depth + 8)
    fail(422, "the design's XML nests elements deeper than " + std::to_string(limits.max_depth + 8));
  const pugi::xml_node root = doc.child("openrocket");
  if (!root) fail(422, "the design's XML has no <openrocket> root element");
  const pugi::xml_node rocket = root.child("rocket");
  if (!rocket) fail(422, "the design's XML has no <rocket> element");
  Design d;
  d.name = text_of(rocket, "name");
  for (pugi::xml_node mc : rocket.children("motorconfiguration")) {
    if (d.default_config_id.empty() || mc.attribute("default").as_bool(false))
      d.default_config_id = mc.attribute("configid").as_string();
  }
  Walker w(d, limits.max_depth);
  double x = 0;
  bool any_stage = false;
  for (pugi::xml_node s : rocket.child("subcomponents").children("stage")) {
    x = w.stage(s, x);
    any_stage = true;
  }
  if (!any_stage || !(d.geometry.nose.length_m > 0)) fail(422, "the design has no stage with a nose cone");
  d.geometry.length_m = x;
  d.geometry.reference_diameter_m = 2.0 * w.max_radius;  // OpenRocket's referencetype "maximum"
  if (std::string(text_of(rocket, "referencetype")) != "maximum" && !text_of(rocket, "referencetype").empty())
    w.warn("reference", "the design's reference length is '" + text_of(rocket, "referencetype") +
                            "'; rollres uses the maximum body diameter");
  merge_fins(w, d);
  if (d.geometry.fin_sets.empty()) d.fins = {0, 0.0, 0.0};
  for (auto& f : d.geometry.fin_sets)
    if (std::fabs(f.body_diameter_m - d.geometry.reference_diameter_m) < 1e-12) f.body_diameter_m = 0.0;
  if (d.stages.size() > 1)
    w.warn("stages", std::to_string(d.stages.size()) +
                         " stages: the geometry is the full stack at lift-off; after a separation the flight data's mass "
                         "and c.g. change, the aerodynamic tables do not");
  read_simulations(root, d, limits);
  return d;
}

Design read_ork(std::string_view upload, const ImportLimits& limits) { return parse_design(ork_xml(upload, limits), limits); }

StackGeometry stack_geometry(const Design& d, std::size_t attached) {
  StackGeometry out{d.geometry, d.fins};
  if (attached >= d.stages.size() || attached == 0) return out;
  auto& g = out.geometry;
  g.transitions.clear();
  g.fin_sets.clear();
  double radius = 0;
  for (std::size_t s = 0; s < attached; ++s) radius = std::max(radius, d.stages[s].max_radius_m);
  g.reference_diameter_m = 2.0 * radius;
  g.length_m = d.stages[attached - 1].x_aft_m;
  for (std::size_t i = 0; i < d.geometry.transitions.size(); ++i)
    if (d.transition_stage[i] < attached) g.transitions.push_back(d.geometry.transitions[i]);
  g.launch_guides.clear();
  for (std::size_t i = 0; i < d.geometry.launch_guides.size(); ++i)
    if (d.launch_guide_stage[i] < attached) g.launch_guides.push_back(d.geometry.launch_guides[i]);
  double aft = -1;
  out.fins = {0, 0.0, 0.0};
  for (std::size_t i = 0; i < d.geometry.fin_sets.size(); ++i) {
    if (d.fin_set_stage[i] >= attached) continue;
    core::TrapezoidalFins f = d.geometry.fin_sets[i];
    if (f.body_diameter_m == 0.0) f.body_diameter_m = d.geometry.reference_diameter_m;
    if (std::fabs(f.body_diameter_m - g.reference_diameter_m) < 1e-12) f.body_diameter_m = 0.0;
    g.fin_sets.push_back(f);
    if (f.root_le_x_m >= aft) {
      aft = f.root_le_x_m;
      out.fins = d.fin_set_roll[i];
    }
  }
  return out;
}

core::StageMass with_motors(const core::StageMass& stack, const MotorMount& mount, double motor_kg, double length_m,
                            double diameter_m) {
  detail::MassPart sum{stack.mass_kg, stack.x_cg_m, stack.pitch_inertia_kg_m2, stack.roll_inertia_kg_m2};
  const detail::MassPart one = detail::cylinder(motor_kg, mount.aft_x_m, length_m, 0.5 * diameter_m);
  detail::MassPart motors;
  for (int k = 0; k < mount.count; ++k) motors += one;
  sum += detail::off_axis(motors, mount.offset_m);
  return sum.as_stage_mass();
}

core::StageMass stack_dry_mass(const Design& d, std::size_t attached) {
  detail::MassPart sum;
  for (std::size_t i = 0; i < std::min(attached, d.stage_mass.size()); ++i) {
    const core::StageMass& m = d.stage_mass[i];
    sum += {m.mass_kg, m.x_cg_m, m.pitch_inertia_kg_m2, m.roll_inertia_kg_m2};
  }
  return sum.as_stage_mass();
}

}  // namespace rollres::importer

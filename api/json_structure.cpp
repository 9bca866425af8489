#include "api/json_structure.hpp"

#include "api/physical_limits.hpp"

#include "core/units.hpp"

namespace rollres::api {
namespace {

const json* member(const json& request, const char* a, const char* b) {
  if (!request.is_object()) return nullptr;
  auto i = request.find(a);
  if (i == request.end() || !i->is_object()) return nullptr;
  auto j = i->find(b);
  return j == i->end() ? nullptr : &*j;
}

// Each element of an array of objects, through a Reader at its pointer.
template <class F>
void each(Reader& parent, const char* key, bool required, std::size_t max, F&& f) {
  const json* arr = parent.array(key, required, max);
  if (!arr) return;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    Reader r((*arr)[i], parent.child(key) + "/" + std::to_string(i), parent.errors());
    if (r.ok()) f(r);
  }
}

constexpr std::size_t kMaxBlocks = 2000, kMaxJoints = 200, kMaxSegments = 2000;

}  // namespace

std::optional<core::flex::Structure> read_structure(const json& request, Errors& errors, bool required) {
  const json* j = member(request, "vehicle", "structure");
  if (!j) {
    if (required) errors.add("/vehicle/structure", "is required: the FLEXCOR structure model (blocks, segments, joints)");
    return std::nullopt;
  }
  const std::size_t before = errors.list().size();
  core::flex::Structure s;
  {
    Reader r(*j, "/vehicle/structure", errors);
    each(r, "blocks", true, kMaxBlocks, [&](Reader& b) {
      core::flex::MassBlock m;
      m.mass_kg = b.number("mass_kg");
      m.x_m = b.number("x_m");
      m.length_m = b.number("length_m", 0.0);
      m.pitch_inertia_kg_m2 = b.number("pitch_inertia_kg_m2", 0.0);
      m.roll_inertia_kg_m2 = b.number("roll_inertia_kg_m2", 0.0);
      m.sigma_y_kg_m = b.number("sigma_y_kg_m", 0.0);
      m.sigma_z_kg_m = b.number("sigma_z_kg_m", 0.0);
      b.optional_string("name");
      b.raw("source");
      s.blocks.push_back(m);
    });
    each(r, "segments", true, kMaxSegments, [&](Reader& g) {
      core::flex::BeamSegment seg;
      seg.x_start_m = g.number("x_start_m");
      seg.x_end_m = g.number("x_end_m");
      seg.rigid = g.boolean("rigid", false);
      // A rigid segment needs no EI (one given is kept, unused).
      const Range ei = physical::section_stiffness_n_m2();
      seg.ei_y_n_m2 = seg.rigid ? g.optional_number("ei_y_n_m2", ei).value_or(0.0) : g.number("ei_y_n_m2", ei);
      seg.ei_z_n_m2 = seg.rigid ? g.optional_number("ei_z_n_m2", ei).value_or(seg.ei_y_n_m2)
                                : g.number("ei_z_n_m2", seg.ei_y_n_m2, ei);
      seg.gj_n_m2 = g.number("gj_n_m2", ei);
      seg.mass_per_length_kg_m = g.number("mass_per_length_kg_m", 0.0);
      seg.roll_inertia_per_length_kg_m = g.number("roll_inertia_per_length_kg_m", 0.0);
      g.raw("source");
      s.segments.push_back(seg);
    });
    each(r, "joints", false, kMaxJoints, [&](Reader& jr) {
      core::flex::Joint jt;
      if (auto n = jr.optional_string("name")) jt.name = *n;
      jt.x_m = jr.number("x_m");
      jt.k_y_n_m_rad = jr.number("k_y_n_m_rad", physical::joint_stiffness_n_m_rad());
      jt.k_z_n_m_rad = jr.number("k_z_n_m_rad", jt.k_y_n_m_rad, physical::joint_stiffness_n_m_rad());
      jt.slop_rad = units::deg_to_rad(jr.number("slop_deg", 0.0, Range::closed(0.0, 10.0)));
      jr.raw("source");
      s.joints.push_back(jt);
    });
    if (r.has("normal_force_distribution")) {
      Reader nf = r.object("normal_force_distribution");
      s.normal_force.x_m = nf.numbers("x_m");
      s.normal_force.weight = nf.numbers("weight", 1, Range::non_negative());
      nf.raw("source");
    } else {
      r.raw("normal_force_distribution");
    }
    s.five_point_radius_m = r.number("five_point_radius_m", 0.0, Range::non_negative());
    s.trim_station_m = r.number("trim_station_m", 0.0, Range::non_negative());
    r.raw("source");
  }
  if (errors.list().size() != before) return std::nullopt;
  const core::Issues issues = core::flex::validate(s, "/vehicle/structure");
  for (const auto& i : issues) errors.add(i.pointer, i.detail);
  if (!issues.empty()) return std::nullopt;
  return s;
}

std::optional<FinStructure> read_fin_structure(const json& request, Errors& errors, bool required, double diameter_m) {
  const json* j = member(request, "vehicle", "fin_structure");
  if (!j) {
    if (required) errors.add("/vehicle/fin_structure", "is required: the fin planform and torque box");
    return std::nullopt;
  }
  const std::size_t before = errors.list().size();
  FinStructure f;
  {
    Reader r(*j, "/vehicle/fin_structure", errors);
    auto& p = f.planform;
    p.root_chord_m = r.number("root_chord_m", physical::dimension_m());
    p.tip_chord_m = r.number("tip_chord_m", physical::dimension_m(0.0));
    p.span_m = r.number("span_m", physical::dimension_m());
    p.sweep_m = r.number("sweep_m", 0.0, physical::station_m());
    p.root_thickness_m = r.number("root_thickness_m", physical::dimension_m());
    p.body_radius_m = r.number("body_radius_m", 0.5 * diameter_m, Range::non_negative());
    p.elastic_axis_chord_fraction = r.number("elastic_axis_chord_fraction", 0.5, Range::closed(0.0, 1.0));
    f.shear_modulus_pa = r.number("shear_modulus_pa", 0.0, Range::positive());  // absent: no flutter estimate
    if (r.has("cells")) {
      Reader c = r.object("cells");
      core::fins::CellSection cs;
      cs.cell_area_m2 = c.numbers("cell_area_m2", 1, Range::positive(), 20);
      const long ncell = static_cast<long>(cs.cell_area_m2.size());
      each(c, "walls", true, 100, [&](Reader& w) {
        core::fins::Wall wall;
        wall.length_m = w.number("length_m", physical::dimension_m());
        wall.thickness_m = w.number("thickness_m", physical::dimension_m());
        wall.cell_a = static_cast<int>(w.integer("cell_a", 0, 0, std::max(0L, ncell - 1)));
        wall.cell_b = static_cast<int>(w.integer("cell_b", -1, -1, std::max(0L, ncell - 1)));
        if (wall.cell_b == wall.cell_a) errors.add(w.child("cell_b"), "a web joins two different cells");
        cs.walls.push_back(wall);
      });
      f.cells = cs;
    } else {
      r.raw("cells");
    }
    Reader b = r.object("torque_box", true);
    f.box.span_m = p.span_m;
    f.box.root_width_m = b.number("root_width_m", physical::dimension_m());
    f.box.tip_width_m = b.number("tip_width_m", physical::dimension_m());
    f.box.root_depth_m = b.number("root_depth_m", physical::dimension_m());
    f.box.tip_depth_m = b.number("tip_depth_m", physical::dimension_m());
    f.box.ei_root_n_m2 = b.number("ei_root_n_m2", physical::section_stiffness_n_m2());
    const auto gj = b.optional_number("gj_root_n_m2", physical::section_stiffness_n_m2());
    f.box.elastic_axis_tip_m = b.number("elastic_axis_tip_m", 0.0);
    if (errors.list().size() == before) {
      if (f.cells) {
        try {
          f.torsion_constant_m4 = core::fins::torsion_constant_m4(*f.cells);
        } catch (const std::invalid_argument& e) {
          errors.add("/vehicle/fin_structure/cells", e.what());
        }
      }
      if (gj) {
        f.box.gj_root_n_m2 = *gj;
      } else if (f.cells && f.shear_modulus_pa > 0) {
        f.box.gj_root_n_m2 = f.shear_modulus_pa * f.torsion_constant_m4;
      } else {
        errors.add(b.child("gj_root_n_m2"), "is required unless cells and shear_modulus_pa give G J");
      }
    }
    b.raw("source");
    r.raw("source");
  }
  if (errors.list().size() != before) return std::nullopt;
  return f;
}

core::flex::FinCoupling fin_coupling(const FinStructure& f) {
  return {f.planform, core::fins::generalized_stiffness(f.box)};
}

}  // namespace rollres::api

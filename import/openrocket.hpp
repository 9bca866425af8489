// OpenRocket design files (.ork) read into core types: the import layer. It owns the zip
// and XML parsing (libzip, pugixml) so that core/ stays free of formats and api/ free of
// parsers; api/import_openrocket.cpp turns its result into a rollres case (docs/service.md,
// "Importing OpenRocket designs").
//
// Bounded: the archive, its entry count, the XML's expanded size and its element depth all
// have limits (ImportLimits); a hostile file (zip bomb, huge entry, deep nesting, garbage)
// is an ImportError naming the limit or the element, never a crash.
//
// Thread safety: the functions are pure; concurrent calls are safe.
#pragma once

#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/barrowman.hpp"
#include "core/case.hpp"
#include "core/stages.hpp"

namespace rollres::importer {

struct ImportLimits {
  std::size_t max_archive_bytes = 16u << 20;  // the .ork as sent
  std::size_t max_entries = 4096;             // zip entries
  std::size_t max_xml_bytes = 64u << 20;      // rocket.ork expanded
  std::size_t max_depth = 64;                 // XML element nesting
  std::size_t max_datapoints = 200000;        // per flight-data branch
};

// A file that cannot be read. `what` is one sentence; `pointer` names the part of the
// upload ("/design", "/motor") and `status` the HTTP class (413 for a limit, 422 else).
class ImportError : public std::runtime_error {
 public:
  ImportError(int status, std::string pointer, const std::string& message)
      : std::runtime_error(message), status_(status), pointer_(std::move(pointer)) {}
  int status() const { return status_; }
  const std::string& pointer() const { return pointer_; }

 private:
  int status_;
  std::string pointer_;
};

// Something the file has that rollres cannot use, by name (never silently dropped).
struct ImportWarning {
  std::string code;     // e.g. "tube_fins", "cluster", "freeform_fins", "pod"
  std::string message;  // a sentence naming the component
};

// One column set of a simulation's flight data (<databranch>), SI as stored.
struct FlightBranch {
  std::string name;
  std::map<std::string, std::vector<double>> columns;  // by OpenRocket's type name
  std::map<std::string, std::vector<double>> events;   // event type -> times
  double optimum_altitude_m = -1;  // OpenRocket's apogee had the recovery not deployed early (-1: absent)
  const std::vector<double>* column(const std::string& type) const;
};

struct Simulation {
  std::string name;
  std::string calculator;
  std::string motor_config_id;
  double launch_altitude_m = 0;   // conditions/launchaltitude
  double rail_length_m = 0;       // conditions/launchrodlength
  double rail_angle_rad = 0;      // conditions/launchrodangle, from the vertical
  std::vector<FlightBranch> branches;
};

struct MassItem {  // a mass component or a mass override
  std::string name;
  std::string kind;  // "mass_component" or "override"
  double mass_kg = 0;
  double x_m = 0;    // station of its position from the nose tip
};

struct Stage {
  std::string name;
  double x_fore_m = 0, x_aft_m = 0;
  double max_radius_m = 0;  // of its body components
};

struct Motor {
  std::string config_id;
  std::string manufacturer, designation;
  double diameter_m = 0, length_m = 0;
  double mount_aft_x_m = 0;  // aft end of the motor (its mount's aft end plus overhang) from the nose tip
  std::size_t stage = 0;     // index into Design::stages
  int count = 1;             // motors in the mount's cluster
  double offset_m = 0;       // their distance from the axis
};

// Where motors go: an inner tube or body tube with a <motormount>, whatever the configuration.
struct MotorMount {
  std::size_t stage = 0;
  double aft_x_m = 0;   // the motor's aft end (the mount's aft end plus overhang)
  int count = 1;        // motors in its cluster
  double offset_m = 0;  // their distance from the axis
};

struct Design {
  std::string name;
  core::AeroGeometry geometry;   // full stack, nose tip to the last stage's base
  core::Fins fins;               // the aft-most fin set's count and cant
  std::vector<Stage> stages;     // fore (the sustainer, OpenRocket's stage 0) to aft
  // The stage (index into stages) of each geometry.transitions and geometry.fin_sets entry,
  // and the roll orientation and cant of each fin set.
  std::vector<std::size_t> transition_stage, fin_set_stage, launch_guide_stage;
  std::vector<core::Fins> fin_set_roll;
  // Each stage's dry mass (without motors) from its components' materials and shapes, as
  // OpenRocket computes them, with the design's mass overrides (import/openrocket_mass.hpp).
  std::vector<core::StageMass> stage_mass;
  std::vector<MassItem> masses;
  std::vector<Motor> motors;     // of the default configuration, one per mount
  std::vector<MotorMount> mounts;
  std::string default_config_id;
  std::vector<Simulation> simulations;
  std::vector<ImportWarning> warnings;
};

// The XML text of an .ork: the zip's rocket.ork entry, or the text itself when the upload
// is plain XML. Throws ImportError.
std::string ork_xml(std::string_view upload, const ImportLimits& limits = {});

// The design and its stored simulations from the XML text. Throws ImportError.
Design parse_design(std::string_view xml, const ImportLimits& limits = {});

// Both steps.
Design read_ork(std::string_view upload, const ImportLimits& limits = {});

// The aerodynamic geometry and fins of the fore `attached` stages alone (1 <= attached <=
// stages.size()): the vehicle after the aft stages have separated. `attached` equal to the
// stage count gives the design's own geometry and fins.
struct StackGeometry {
  core::AeroGeometry geometry;
  core::Fins fins;
};
StackGeometry stack_geometry(const Design& d, std::size_t attached);

// The stack with the mount's motors added, each a solid cylinder of the given mass and size
// with its aft end at the mount's (a cluster's around the axis at its offset).
core::StageMass with_motors(const core::StageMass& stack, const MotorMount& mount, double motor_kg, double length_m,
                            double diameter_m);

// The dry mass of the fore `attached` stages together (parallel-axis sum; pitch inertia
// about their common c.g.).
core::StageMass stack_dry_mass(const Design& d, std::size_t attached);

}  // namespace rollres::importer

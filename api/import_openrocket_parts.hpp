// Internal to api/: the parts of an imported case shared by its two trajectory sources, the
// simulation's flight data (api/import_openrocket.cpp) and the flight generated with a RASP
// motor (api/import_openrocket_parts.cpp, generated_case).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/errors.hpp"
#include "api/import_openrocket.hpp"
#include "import/openrocket.hpp"
#include "import/rasp.hpp"

namespace rollres::api::import_parts {

using json = nlohmann::json;

inline constexpr double kMachStep = 0.05;           // of the case's aero tables
inline constexpr std::size_t kMaxMachPoints = 200;  // M 10 at that step

[[noreturn]] void reject(ErrorCode code, const std::string& pointer, const std::string& sentence);

struct Warnings {
  json list = json::array();
  void add(const std::string& code, const std::string& message) { list.push_back({{"code", code}, {"message", message}}); }
};

// 0, 0.05, ... one step past max_mach (at least to 0.3, at most 200 points).
std::vector<double> mach_grid(double max_mach);

// The vehicle members both sources share: name, reference diameter, fins, aero (the estimate
// of the geometry on the grid, with the c_a given and c_mq about x_cg), the body-lift tables
// and the geometry.
json vehicle_common(const importer::Design& d, const importer::StackGeometry& stack, const std::vector<double>& grid,
                    const std::vector<double>& c_a, double x_cg, const ImportOptions& o);

json asymmetries_json();
// What the user must still add, and why (the result's to_complete).
json to_complete(const core::Fins& fins);

// The case generated with a motor: vehicle (no mass, no propulsion: the stage fills them),
// trajectory {"generate": ...}, the flight summary (apogee, burnout velocity, and
// OpenRocket's of `conditions` beside them when given), and its launch conditions from
// `conditions` (rail, angle, site altitude) or OpenRocket's defaults.
struct GeneratedCase {
  json vehicle, trajectory, flight;
};
GeneratedCase generated_case(const importer::Design& d, const importer::RaspMotor& motor,
                             const importer::Simulation* conditions, std::size_t attached, const ImportOptions& o,
                             Warnings& w);

}  // namespace rollres::api::import_parts

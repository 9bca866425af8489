// US customary units at the boundary (docs/service.md, "Units"). A case that declares
// "units": "us" spells each dimensional field with its US suffix (reference_diameter_in,
// mass_lbm, thrust_lbf, pitch_inertia_slug_ft2, qbar_psf, altitude_ft); case_to_si()
// converts it once, on arrival, into the SI case every analysis reads, and remembers how
// the user spelled each field so that errors point at it. Results asked for in US units
// are converted once, on the way out (result_to_us, csv_to_us). The one table of
// conversions is api/units_us.json (embedded); a field's unit is the suffix of its name.
// Internal to api/.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "api/errors.hpp"
#include "api/json_reader.hpp"

namespace rollres::api::units {

enum class System { si, us };

// One row of api/units_us.json: names ending in `si` are SI, the same quantity in US
// customary units ends in `us`, and one US unit is `factor` SI units.
struct Rule {
  std::string si;
  std::string us;
  double factor = 1;
  std::string what;
};
const std::vector<Rule>& rules();

// The rule of an SI (or US) field name; nullptr for names without a unit to convert
// (times, angles, coefficients, names without a dimensional suffix).
const Rule* si_rule(const std::string& name);
const Rule* us_rule(const std::string& name);
std::string us_name(const std::string& si_name, const Rule& r);
std::string si_name(const std::string& us_name, const Rule& r);

// A field named by a value (api/units_us.json "named_field": a design envelope's `variable`):
// a field name (payload_mass_kg), or a JSON Pointer whose last key that is not an array index
// gives the unit (/vehicle/mass/x_cg_m/0). The rule of its SI spelling, or nullptr; and the
// same name spelled in US units (every key of a pointer renamed by its rule).
const Rule* named_si_rule(const std::string& name_or_pointer);
std::string named_us_spelling(const std::string& si_name_or_pointer);

// What case_to_si found: the system the case is written in, the system its results are
// asked for in (options.units, else the case's), and for each renamed field its SI JSON
// Pointer and the pointer as the user spelled it.
struct Boundary {
  System input = System::si;
  System output = System::si;
  std::vector<std::pair<std::string, std::string>> spelled;  // {si pointer, user pointer}
  // The pointer as the user spelled it (the longest renamed prefix replaced).
  std::string user_pointer(const std::string& si_pointer) const;
  // The same error with every pointer (and the detail's) as the user spelled it.
  ApiError as_spelled(const ApiError& e) const;
};

// Reads and removes the top-level "units" ("si" | "us", default si) and "options.units"
// (the results' system; default: the case's), and converts a US case into SI in place.
// Throws ApiError(invalid_case) naming every field written in the other system (a mixed
// case) and any bad "units" value.
Boundary case_to_si(json& request);

// A result (or any JSON document of SI-named fields) in US units: SI fields renamed to
// their US spelling with values converted; `source` members are left alone.
void result_to_us(json& result);
// A CSV table whose header names SI fields: the columns renamed and converted.
std::string csv_to_us(const std::string& csv);
// The same, a piece at a time (a CSV written as it is sent): the first line given is the
// header; each call takes whole lines and returns them converted.
class CsvToUs {
 public:
  std::string lines(std::string_view csv);

 private:
  std::string line(const std::string& text);
  std::vector<const Rule*> column_;
  bool header_ = true;
};

const char* name(System s);
std::optional<System> parse(const std::string& value);  // "si" | "us", any case

}  // namespace rollres::api::units

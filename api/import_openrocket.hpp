// POST /v1/import/openrocket and `rollres import openrocket`: an OpenRocket design (.ork),
// optionally with a RASP motor file (.eng), to a rollres case (docs/service.md, "Importing
// OpenRocket designs"). The facade call the server and the CLI share; no HTTP and no
// json.hpp here. The parsers live in import/ (the .ork zip and XML, the .eng text).
//
// The result holds `case` (a request every analysis accepts as it is), the named warnings
// of what the file has that rollres cannot represent, `to_complete` (what the user must
// still add and why), OpenRocket's own flight figures for comparison, and provenance.
#pragma once

#include <string>
#include <string_view>

#include "api/dispatch.hpp"

namespace rollres::api {

struct ImportOptions {
  // The simulation whose flight data becomes the trajectory, by name. Empty: the one of
  // the design's default motor configuration, else the first that holds flight data.
  std::string simulation;
  // "auto": the flight data when a simulation holds some, else generated from the motor;
  // "flight_data" or "generate" to insist on one.
  std::string trajectory = "auto";
  // The flight phase: the fore `stages_attached` stages still flying (0: all, the launch).
  long stages_attached = 0;
  // As /v1/aero/estimate's options.roll_model.
  std::string roll_model = "strip_theory";
};

// The parts of an import request. `motor` empty: no motor file.
struct ImportInput {
  std::string_view design;
  std::string_view motor;
  std::string design_name = "design.ork";  // the upload's file name, for provenance
  std::string motor_name;
};

// Never throws: a bad upload is a 413/422 problem+json naming the part ("/design",
// "/motor") or the option ("/options/<name>") and saying why in a sentence.
Reply import_openrocket(const ImportInput& input, const ImportOptions& options);

}  // namespace rollres::api

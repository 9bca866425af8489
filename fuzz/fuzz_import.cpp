// libFuzzer target for the import request path (api/import_openrocket.hpp, the facade the
// HTTP route and `rollres import` call): the input is a design, optionally followed by the
// line "--motor--" and a motor file; its first byte picks the options (bits 0-1 the
// trajectory, 2-3 the stages attached, 4 the roll model: the seeds of fuzz/corpus/fuzz_import
// use '@' auto, 'A' flight_data, 'B' generate, so that they stay text). Every input must give
// a 200 whose body is JSON, or a 4xx problem; a 5xx (an unexpected exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <nlohmann/json.hpp>

#include "api/import_openrocket.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const unsigned mode = data[0];
  std::string_view rest(reinterpret_cast<const char*>(data + 1), size - 1);
  rollres::api::ImportInput in;
  const std::size_t cut = rest.find("\n--motor--\n");
  in.design = rest.substr(0, cut);
  if (cut != std::string_view::npos) in.motor = rest.substr(cut + 11);
  rollres::api::ImportOptions o;
  const char* trajectories[] = {"auto", "flight_data", "generate", "sideways"};
  o.trajectory = trajectories[mode & 3u];
  o.stages_attached = static_cast<long>((mode >> 2) & 3u);
  o.roll_model = (mode & 16u) ? "openrocket_like" : "strip_theory";
  const rollres::api::Reply r = rollres::api::import_openrocket(in, o);
  if (r.status >= 500) __builtin_trap();
  if (r.status == 200 && !nlohmann::json::accept(r.body)) __builtin_trap();
  return 0;
}

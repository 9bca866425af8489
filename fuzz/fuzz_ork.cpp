// libFuzzer target for the OpenRocket design reader (import/openrocket.hpp): the zip and XML
// parsing, the component walk, the mass model and the stack geometry. Every input must
// either read or throw ImportError; anything else (a crash, a sanitizer report, another
// exception) is a bug. Small limits keep each run short.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "import/openrocket.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view upload(reinterpret_cast<const char*>(data), size);
  rollres::importer::ImportLimits limits;
  limits.max_xml_bytes = 1u << 20;
  limits.max_datapoints = 2000;
  try {
    const rollres::importer::Design d = rollres::importer::read_ork(upload, limits);
    for (std::size_t attached = 1; attached <= d.stages.size(); ++attached) {
      (void)rollres::importer::stack_geometry(d, attached);
      (void)rollres::importer::stack_dry_mass(d, attached);
    }
  } catch (const rollres::importer::ImportError&) {
  }
  return 0;
}

// libFuzzer target for the RASP motor file reader (import/rasp.hpp): every input must read
// to a motor whose curve starts at 0 and increases, or throw ImportError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "import/rasp.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const rollres::importer::RaspMotor m = rollres::importer::read_rasp(text);
    if (m.time_s.empty() || m.time_s.front() != 0.0 || !(m.total_impulse_ns > 0) || !std::isfinite(m.total_impulse_ns))
      __builtin_trap();
    for (std::size_t i = 1; i < m.time_s.size(); ++i)
      if (!(m.time_s[i] > m.time_s[i - 1]) || m.thrust_n[i] < 0) __builtin_trap();
    if (rollres::importer::read_rasp(rollres::importer::write_rasp(m)).time_s != m.time_s) __builtin_trap();
  } catch (const rollres::importer::ImportError&) {
  }
  return 0;
}

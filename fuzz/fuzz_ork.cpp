// libFuzzer target for the OpenRocket design reader (import/openrocket.hpp): the zip and XML
// parsing, the component walk, the mass model and the stack geometry. Every input must
// either read or throw ImportError; anything else (a crash, a sanitizer report, another
// exception) is a bug. Small limits keep each run short.
//
// Each input is read twice: as the upload it is (a zip, or the bare XML OpenRocket also
// saves), and stored as rocket.ork inside a zip made here, so that every XML mutation also
// goes through the archive path. The seeds are text (fuzz/corpus/fuzz_ork/*.xml): the
// repository holds no binary (scripts/check_source.py).
#include <zip.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "import/openrocket.hpp"

namespace {

// `xml` as the single entry rocket.ork of a deflated zip, in memory; empty if libzip fails.
std::string zipped(std::string_view xml) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* buffer = zip_source_buffer_create(nullptr, 0, 0, &error);
  std::string out;
  if (!buffer) return out;
  zip_source_keep(buffer);
  zip_t* archive = zip_open_from_source(buffer, ZIP_TRUNCATE, &error);
  if (archive) {
    zip_source_t* entry = zip_source_buffer(archive, xml.data(), xml.size(), 0);
    if (!entry || zip_file_add(archive, "rocket.ork", entry, ZIP_FL_OVERWRITE) < 0) {
      if (entry) zip_source_free(entry);
      zip_discard(archive);
      archive = nullptr;
    } else if (zip_close(archive) < 0) {
      zip_discard(archive);
      archive = nullptr;
    } else {
      zip_stat_t st;
      if (zip_source_stat(buffer, &st) == 0 && (st.valid & ZIP_STAT_SIZE) && zip_source_open(buffer) == 0) {
        out.resize(static_cast<std::size_t>(st.size));
        if (zip_source_read(buffer, out.data(), st.size) != static_cast<zip_int64_t>(st.size)) out.clear();
        zip_source_close(buffer);
      }
    }
  }
  zip_source_free(buffer);
  zip_error_fini(&error);
  return out;
}

void read_one(std::string_view upload) {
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
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view upload(reinterpret_cast<const char*>(data), size);
  read_one(upload);
  const std::string archive = zipped(upload);
  if (!archive.empty()) read_one(archive);
  return 0;
}

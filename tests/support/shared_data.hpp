// The real design files of ../shared/data/openrocket (beside the checkout; see its
// README.md for their source and licence), read whole. A missing file fails the test.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace rollres::testing {

inline std::string shared_openrocket_path(const std::string& name) {
  return std::string(ROLLRES_SOURCE_DIR) + "/../shared/data/openrocket/" + name;
}

inline std::string shared_openrocket_file(const std::string& name) {
  const std::string path = shared_openrocket_path(name);
  std::ifstream in(path, std::ios::binary);
  if (!in) ADD_FAILURE() << "missing test data " << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace rollres::testing

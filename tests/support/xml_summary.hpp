// Test helper: parses SVG text with Python's standard XML parser (tests/support/svg_summary.py)
// and returns its JSON summary. Throws when the document is not well-formed XML, so a test
// that calls it fails on any malformed SVG; and fails the test when a label overlaps a line or
// another label, or leaves the page (tests/support/svg_layout.py, real DejaVu Sans metrics).
#pragma once

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace rollres::testing {

inline std::string run_command(const std::string& cmd, int* status = nullptr) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run: " + cmd);
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = pclose(p);
  if (status) *status = rc;
  return out;
}

inline nlohmann::json svg_summary(const std::string& svg_text, const std::string& tag = "svg") {
  char name[] = "/tmp/rollres_svg_XXXXXX";
  const int fd = mkstemp(name);
  if (fd < 0) throw std::runtime_error("mkstemp failed");
  close(fd);
  const std::string path = std::string(name) + "_" + tag + ".svg";
  std::rename(name, path.c_str());
  { std::ofstream(path, std::ios::binary) << svg_text; }
  int status = 0;
  const std::string out = run_command(std::string("/usr/bin/python3 ") + ROLLRES_SOURCE_DIR +
                                          "/tests/support/svg_summary.py " + path + " 2>&1",
                                      &status);
  std::remove(path.c_str());
  if (status != 0) throw std::runtime_error("the SVG is not well-formed XML: " + out);
  nlohmann::json summary = nlohmann::json::parse(out);
  // Every document any test renders is laid out cleanly: no label over a line or another label.
  EXPECT_TRUE(summary["collisions"].empty()) << tag << ": labels collide: " << summary["collisions"].dump();
  EXPECT_TRUE(summary["outside_page"].empty()) << tag << ": labels leave the page: " << summary["outside_page"].dump();
  return summary;
}

}  // namespace rollres::testing

namespace rollres::testing {

// Parses a JUnit XML file (tests/support/junit_summary.py); throws when it is not well-formed.
inline nlohmann::json junit_summary(const std::string& path) {
  int status = 0;
  const std::string out = run_command(std::string("/usr/bin/python3 ") + ROLLRES_SOURCE_DIR +
                                          "/tests/support/junit_summary.py " + path + " 2>&1",
                                      &status);
  if (status != 0) throw std::runtime_error("the JUnit file is not well-formed XML: " + out);
  return nlohmann::json::parse(out);
}

}  // namespace rollres::testing

// Calls through the api facade (api/dispatch.hpp) for the tests of tests/api: a JSON reply
// checked for its status, and the JSON Pointers a problem+json reply names.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/dispatch.hpp"

namespace rollres::testing {

// Runs `analysis` on `body` for JSON and parses the reply; a status other than
// expected_status fails the test (with the start of the reply).
inline nlohmann::json run_json(const std::string& analysis, const nlohmann::json& body, int expected_status) {
  const api::Reply r = api::run(analysis, body.dump(), api::Format::json);
  EXPECT_EQ(r.status, expected_status) << analysis << ": " << r.body.substr(0, 3000);
  return nlohmann::json::parse(r.body);
}

// The pointers of a problem+json reply, in order.
inline std::vector<std::string> pointers(const nlohmann::json& problem) {
  std::vector<std::string> out;
  for (const auto& e : problem.value("errors", nlohmann::json::array())) out.push_back(e.at("pointer").get<std::string>());
  return out;
}

inline bool has_pointer(const nlohmann::json& problem, const std::string& pointer) {
  for (const auto& p : pointers(problem))
    if (p == pointer) return true;
  return false;
}

}  // namespace rollres::testing

// Strict request parsing through the facade: malformed JSON, unknown keys, NaN, wrong
// types, empty and unsorted tables and oversized bodies each give the right error with a
// JSON Pointer to the field. The analyses share the case reader, so this is checked for
// every analysis that takes a case.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>

#include "api/dispatch.hpp"
#include "api/errors.hpp"
#include "api/sha256.hpp"
#include "tests/support/wire_case.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;

json minimal_case() { return testing::minimal_wire_case(); }

// The analyses whose requests are a full case.
const char* kCaseAnalyses[] = {"motion", "resonance", "cg-tolerance"};

ApiError plan_error(const std::string& analysis, const std::string& body) {
  try {
    (void)plan(analysis, body);
  } catch (const ApiError& e) {
    return e;
  }
  ADD_FAILURE() << analysis << " accepted " << body.substr(0, 200);
  return ApiError(ErrorCode::internal, "no error");
}

bool points_to(const ApiError& e, const std::string& pointer) {
  return std::any_of(e.errors().begin(), e.errors().end(), [&](const FieldError& f) { return f.pointer == pointer; });
}

TEST(RequestValidation, MinimalCaseIsAccepted) {
  for (const char* a : kCaseAnalyses) EXPECT_NO_THROW((void)plan(a, minimal_case().dump())) << a;
}

TEST(RequestValidation, MalformedJsonIs400) {
  for (const char* body : {"{", "", "[1,2", "{\"vehicle\": }", "nul"}) {
    const ApiError e = plan_error("resonance", body);
    EXPECT_EQ(e.status(), 400) << body;
  }
}

TEST(RequestValidation, TopLevelMustBeAnObject) {
  const ApiError e = plan_error("resonance", "[1, 2, 3]");
  EXPECT_EQ(e.status(), 422);
  EXPECT_TRUE(points_to(e, ""));
}

struct Mutation {
  const char* name;
  std::string pointer;  // reported pointer
  void (*mutate)(json&);
};

const Mutation kMutations[] = {
    {"unknown key", "/vehicle/colour", [](json& j) { j["vehicle"]["colour"] = "red"; }},
    {"unknown top-level key", "/extra", [](json& j) { j["extra"] = 1; }},
    {"negative mass", "/vehicle/mass/mass_kg/1", [](json& j) { j["vehicle"]["mass"]["mass_kg"][1] = -3; }},
    {"empty table", "/vehicle/aero/mach", [](json& j) { j["vehicle"]["aero"]["mach"] = json::array(); }},
    {"non-increasing abscissa", "/trajectory/time_s/1", [](json& j) { j["trajectory"]["time_s"] = {0, 0}; }},
    {"unsorted Mach", "/vehicle/aero/mach/1", [](json& j) { j["vehicle"]["aero"]["mach"] = {3, 0.5}; }},
    {"string for a number", "/vehicle/reference_diameter_m", [](json& j) { j["vehicle"]["reference_diameter_m"] = "0.381"; }},
    {"missing required", "/vehicle/aero/x_cp_m", [](json& j) { j["vehicle"]["aero"].erase("x_cp_m"); }},
    {"column length", "/vehicle/aero/c_lp", [](json& j) { j["vehicle"]["aero"]["c_lp"] = {-20}; }},
    {"fin count fraction", "/vehicle/fins/count", [](json& j) { j["vehicle"]["fins"]["count"] = 3.5; }},
    {"cant out of range", "/vehicle/fins/cant_deg", [](json& j) { j["vehicle"]["fins"]["cant_deg"] = 45; }},
    {"options not an object", "/options", [](json& j) { j["options"] = 3; }},
    {"both trajectory forms", "/trajectory", [](json& j) { j["trajectory"]["qbar_pa"] = {1, 2}; j["trajectory"]["mach"] = {1, 2}; }},
    {"too many points", "/trajectory/time_s", [](json& j) { j["trajectory"]["time_s"] = json(std::vector<double>(20001, 1.0)); }},
};

TEST(RequestValidation, EachBrokenRuleIs422WithItsPointer) {
  for (const char* a : kCaseAnalyses)
    for (const Mutation& m : kMutations) {
      json j = minimal_case();
      m.mutate(j);
      const ApiError e = plan_error(a, j.dump());
      EXPECT_EQ(e.status(), 422) << a << ": " << m.name;
      EXPECT_TRUE(points_to(e, m.pointer)) << a << ": " << m.name << " -> " << problem_json(e);
      for (const FieldError& f : e.errors()) EXPECT_FALSE(f.detail.empty());
    }
}

// One rule for a time given against the trajectory (api/trajectory_span.hpp): every analysis
// that takes one refuses a time outside [0, 100] s with the same sentence at its pointer.
TEST(RequestValidation, ATimeOutsideTheTrajectoryIsOneRuleWithOneSentence) {
  struct Place {
    const char* analysis;
    std::string pointer;
    void (*set)(json&);
  };
  const Place places[] = {
      {"resonance", "/options/times_s/1", [](json& j) { j["options"]["times_s"] = {50, 100.5}; }},
      {"resonance", "/options/response_curve/time_s",
       [](json& j) { j["options"]["response_curve"] = {{"time_s", 100.5}}; }},
      {"cg-tolerance", "/options/times_s/1", [](json& j) { j["options"]["times_s"] = {50, 100.5}; }},
      {"cg-tolerance", "/options/window/start_s", [](json& j) { j["options"]["window"] = {{"start_s", 100.5}}; }},
      {"cg-tolerance", "/options/window/end_s", [](json& j) { j["options"]["window"] = {{"end_s", 100.5}}; }},
      {"fins/stiffness", "/options/times_s/1", [](json& j) {
         j = testing::with_fin_structure(j);
         j["options"]["times_s"] = {50, 100.5};
       }},
  };
  for (const Place& place : places) {
    json j = minimal_case();
    place.set(j);
    const ApiError e = plan_error(place.analysis, j.dump());
    EXPECT_EQ(e.status(), 422) << place.analysis << " " << place.pointer;
    const auto at = std::find_if(e.errors().begin(), e.errors().end(),
                                 [&](const FieldError& f) { return f.pointer == place.pointer; });
    ASSERT_NE(at, e.errors().end()) << place.analysis << " " << place.pointer << " -> " << problem_json(e);
    EXPECT_EQ(at->detail, "must lie within the trajectory, which spans 0 to 100 s; is 100.5")
        << place.analysis << " " << place.pointer;
  }
}

TEST(RequestValidation, BareNanAndInfinityAre422AtTheirField) {
  std::string body = minimal_case().dump();
  const std::string needle = "\"c_m0\":0.001";
  ASSERT_NE(body.find(needle), std::string::npos);
  for (const char* tok : {"NaN", "Infinity", "-Infinity"}) {
    std::string b = body;
    b.replace(b.find(needle), needle.size(), std::string("\"c_m0\":") + tok);
    const ApiError e = plan_error("resonance", b);
    EXPECT_EQ(e.status(), 422) << tok;
    EXPECT_TRUE(points_to(e, "/asymmetries/c_m0")) << problem_json(e);
  }
  // "NaN" inside a string is just a string.
  json j = minimal_case();
  j["vehicle"]["name"] = "NaN Infinity";
  EXPECT_NO_THROW((void)plan("resonance", j.dump()));
}

TEST(RequestValidation, NumberOverflowIsRejected) {
  std::string body = minimal_case().dump();
  body.replace(body.find("0.001"), 5, "1e999");
  const ApiError e = plan_error("resonance", body);
  EXPECT_TRUE(e.status() == 400 || e.status() == 422);
}

TEST(RequestValidation, NestingDeeperThan64LevelsIs400NamingTheByteAndThePointer) {
  // 200,000 nested arrays used to overflow the stack of `rollres run` (a recursive copy).
  const std::string deep = "{\"vehicle\": " + std::string(200000, '[') + std::string(200000, ']') + "}";
  for (const char* a : kCaseAnalyses) {
    const ApiError e = plan_error(a, deep);
    EXPECT_EQ(e.status(), 400) << a;
    // The top-level object is level 1, so the array that opens level 65 is at byte 12 + 63.
    EXPECT_NE(std::string(e.what()).find("deeper than 64 levels (at byte 75)"), std::string::npos) << e.what();
    ASSERT_FALSE(e.errors().empty());
    EXPECT_EQ(e.errors()[0].pointer.rfind("/vehicle/0/0/", 0), 0u) << e.errors()[0].pointer.substr(0, 80);
  }
  // 64 levels parse: the unknown key that holds them is the error (422), not the depth.
  json j = minimal_case();
  j["deep"] = json::parse(std::string(63, '[') + std::string(63, ']'));
  EXPECT_EQ(plan_error("resonance", j.dump()).status(), 422);
  // Brackets inside strings (escaped quotes included) do not nest.
  j = minimal_case();
  j["vehicle"]["name"] = "\"" + std::string(150, '[') + "\\\"";  // names are at most 200 characters
  EXPECT_NO_THROW((void)plan("resonance", j.dump()));
}

TEST(RequestValidation, OversizedBodyIs413) {
  const std::string big(9u << 20, ' ');
  EXPECT_EQ(plan_error("resonance", big + "{}").status(), 413);
}

TEST(RequestValidation, UnknownAnalysisIs404) { EXPECT_EQ(plan_error("no-such-analysis", "{}").status(), 404); }

TEST(RequestValidation, EveryErrorRendersAsProblemJson) {
  json j = minimal_case();
  j["vehicle"]["colour"] = 1;
  const Reply r = run("resonance", j.dump(), Format::json);
  EXPECT_EQ(r.status, 422);
  EXPECT_EQ(r.content_type, "application/problem+json");
  const json p = json::parse(r.body);
  for (const char* k : {"type", "title", "status", "detail", "errors"}) EXPECT_TRUE(p.contains(k)) << k;
  EXPECT_EQ(p["status"], 422);
  EXPECT_EQ(p["errors"][0]["pointer"], "/vehicle/colour");
}

TEST(Provenance, CanonicalRequestIsKeyOrderIndependent) {
  const json a = minimal_case();
  const std::string reordered = R"({"trajectory": )" + a["trajectory"].dump() + R"(, "asymmetries": )" +
                                a["asymmetries"].dump() + R"(, "vehicle": )" + a["vehicle"].dump() + "}";
  EXPECT_EQ(plan("resonance", a.dump()).request_sha256, plan("resonance", reordered).request_sha256);
  json b = a;
  b["asymmetries"]["c_m0"] = 0.002;
  EXPECT_NE(plan("resonance", a.dump()).request_sha256, plan("resonance", b.dump()).request_sha256);
}

// FIPS 180-4 test vectors.
TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

}  // namespace
}  // namespace rollres::api

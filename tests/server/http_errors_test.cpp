// The HTTP error paths against a real server (issue 2): every bad request gets the right
// status and problem+json with JSON pointers to the field broken, /metrics counts them,
// and the server is still alive afterwards.
#include <iostream>
#include <set>

#include "tests/server/server_process.hpp"
#include "tests/server/wire_case.hpp"

namespace rollres::testing {
namespace {

class HttpErrors : public SharedServerTest<HttpErrors> {
 public:
  static std::unique_ptr<ServerProcess> make_server(const TempDir& dir) {
    return std::make_unique<ServerProcess>(dir.path(), std::vector<std::string>{"--workers", "1", "--max-body-bytes", "65536"});
  }

 protected:
  static httplib::Result post(const std::string& path, const std::string& body,
                              const std::string& type = "application/json") {
    auto c = server_->client();
    return c.Post(path.c_str(), body, type.c_str());
  }
  // Expects a 422 whose errors all point at `pointer` (or inside it), and at least one.
  static void expect_422_at(const std::string& body, const std::string& pointer) {
    auto r = post("/v1/motion", body);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 422) << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json");
    const json p = json::parse(r->body);
    EXPECT_EQ(p["status"], 422);
    EXPECT_EQ(p["type"], "https://rollres.dev/problems/invalid-case");
    ASSERT_TRUE(p.contains("errors")) << r->body;
    ASSERT_FALSE(p["errors"].empty());
    for (const auto& e : p["errors"]) {
      const std::string got = e["pointer"];
      EXPECT_TRUE(got == pointer || got.rfind(pointer + "/", 0) == 0) << "pointer " << got << ", expected " << pointer;
      EXPECT_FALSE(e["detail"].get<std::string>().empty());
    }
  }
};

TEST_F(HttpErrors, MalformedJsonIs400) {
  for (const std::string body : {"{\"vehicle\": ", "not json", "", "{\"a\":1}}"}) {
    auto r = post("/v1/motion", body);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << body;
    EXPECT_EQ(json::parse(r->body)["type"], "https://rollres.dev/problems/malformed-json");
  }
}

TEST_F(HttpErrors, UnknownKeyIs422WithItsPointer) {
  json c = minimal_case();
  c["vehicle"]["colour"] = "red";
  expect_422_at(c.dump(), "/vehicle/colour");
  c = minimal_case();
  c["flavour"] = 1;
  expect_422_at(c.dump(), "/flavour");
}

TEST_F(HttpErrors, BareNaNIs422AtTheNumber) {
  json c = minimal_case();
  c["vehicle"]["mass"]["pitch_inertia_kg_m2"] = {123456.0, 1500.0};  // a unique token to replace
  std::string text = c.dump();
  const auto at = text.find("123456.0");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 8, "NaN");
  expect_422_at(text, "/vehicle/mass/pitch_inertia_kg_m2/0");
}

TEST_F(HttpErrors, NegativeMassIs422) {
  json c = minimal_case();
  c["vehicle"]["mass"]["mass_kg"][1] = -5.0;
  expect_422_at(c.dump(), "/vehicle/mass/mass_kg/1");
}

TEST_F(HttpErrors, EmptyTableIs422) {
  json c = minimal_case();
  c["vehicle"]["aero"]["mach"] = json::array();
  c["vehicle"]["aero"]["c_n_alpha_per_rad"] = json::array();
  c["vehicle"]["aero"]["x_cp_m"] = json::array();
  c["vehicle"]["aero"].erase("c_a");
  c["vehicle"]["aero"].erase("c_mq");
  c["vehicle"]["aero"].erase("c_lp");
  c["vehicle"]["aero"].erase("c_l_delta_per_rad");
  expect_422_at(c.dump(), "/vehicle/aero");
  auto r = post("/v1/motion", c.dump());
  ASSERT_TRUE(r);
  bool names_mach = false;
  const json p = json::parse(r->body);
  for (const auto& e : p["errors"]) names_mach |= e["pointer"] == "/vehicle/aero/mach";
  EXPECT_TRUE(names_mach) << r->body;
}

TEST_F(HttpErrors, NonIncreasingAbscissaIs422) {
  json c = minimal_case();
  c["trajectory"]["time_s"] = {10.0, 5.0};
  expect_422_at(c.dump(), "/trajectory/time_s");
  c = minimal_case();
  c["vehicle"]["aero"]["mach"] = {1.0, 1.0};
  expect_422_at(c.dump(), "/vehicle/aero/mach");
}

TEST_F(HttpErrors, StringForANumberIs422) {
  json c = minimal_case();
  c["vehicle"]["reference_diameter_m"] = "0.381";
  expect_422_at(c.dump(), "/vehicle/reference_diameter_m");
}

TEST_F(HttpErrors, EveryFieldErrorIsReportedAtOnce) {
  json c = minimal_case();
  c["vehicle"]["reference_diameter_m"] = "wide";
  c["trajectory"]["colour"] = "blue";
  auto r = post("/v1/motion", c.dump());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 422);
  std::set<std::string> pointers;
  const json p = json::parse(r->body);
  for (const auto& e : p["errors"]) pointers.insert(e["pointer"]);
  EXPECT_TRUE(pointers.count("/vehicle/reference_diameter_m")) << r->body;
  EXPECT_TRUE(pointers.count("/trajectory/colour")) << r->body;
}

TEST_F(HttpErrors, OversizedBodyIs413) {
  std::string big = "{\"pad\": \"" + std::string(70000, 'x') + "\"}";  // limit set to 65536 above
  auto r = post("/v1/motion", big);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_EQ(json::parse(r->body)["type"], "https://rollres.dev/problems/payload-too-large");
}

TEST_F(HttpErrors, UnknownPathIs404AndWrongMethodIs405) {
  auto c = server_->client();
  auto r = c.Get("/v1/nothing-here");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  EXPECT_EQ(json::parse(r->body)["type"], "https://rollres.dev/problems/not-found");
  r = c.Post("/v2/motion", "{}", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  r = c.Get("/v1/motion");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 405);
  EXPECT_EQ(r->get_header_value("Allow"), "POST");
  r = c.Delete("/livez");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 405);
  EXPECT_EQ(json::parse(r->body)["type"], "https://rollres.dev/problems/method-not-allowed");
  r = c.Get("/v1/jobs/0123456789abcdef0123456789abcdef");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
}

TEST_F(HttpErrors, WrongMediaTypesAre415And406) {
  auto r = post("/v1/motion", minimal_case().dump(), "text/plain");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 415);
  auto c = server_->client();
  r = c.Post("/v1/motion", {{"Accept", "application/xml"}}, minimal_case().dump(), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 406);
  // The plots as PNG and PDF (librsvg) are representations like the others.
  r = c.Post("/v1/motion", {{"Accept", "application/pdf"}}, minimal_case().dump(), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/pdf");
  EXPECT_EQ(r->body.rfind("%PDF-", 0), 0u);
  r = c.Post("/v1/motion", {{"Accept", "image/png"}}, minimal_case().dump(), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->body.rfind("\x89PNG\r\n\x1a\n", 0), 0u);
}

TEST_F(HttpErrors, AValidCaseIsComputedOrOnlyTheAnalysisOwnPartsAreMissing) {
  // A valid case is never refused for its case parts: every analysis computes (200) or
  // names only what it adds itself (422 under /options, the flex structure, the checks'
  // criteria). curl -d's default Content-Type is read as JSON all the same.
  for (const char* path : {"/v1/motion", "/v1/resonance", "/v1/cg-tolerance", "/v1/flex", "/v1/checks"}) {
    auto r = post(path, minimal_case().dump());
    ASSERT_TRUE(r) << path;
    const json p = json::parse(r->body);
    auto c = server_->client();
    auto form = c.Post(path, minimal_case().dump(), "application/x-www-form-urlencoded");
    ASSERT_TRUE(form) << path;
    EXPECT_EQ(form->status, r->status) << path;
    if (r->status == 422) {
      // Only what the analysis itself adds may be missing: its options, (flex) the structure
      // model that the minimal case does not carry, or (checks) the criteria of a design.
      for (const auto& e : p["errors"]) {
        const std::string ptr = e["pointer"];
        const bool own = ptr.rfind("/options", 0) == 0 || (std::string(path) == "/v1/flex" && ptr == "/vehicle/structure") ||
                         (std::string(path) == "/v1/checks" && ptr == "/criteria");
        EXPECT_TRUE(own) << path << ": " << r->body;
      }
    } else {
      EXPECT_EQ(r->status, 200) << path << ": " << r->body;
    }
  }
}

TEST_F(HttpErrors, CurlsDefaultContentTypeIsReadAsJsonBeyond8KiB) {
  // The same large body (a 600-point mass table) answers the same whether it is labelled
  // application/json or curl -d's application/x-www-form-urlencoded.
  json c = minimal_case();
  json& m = c["vehicle"]["mass"];
  for (const char* k : {"time_s", "mass_kg", "pitch_inertia_kg_m2", "roll_inertia_kg_m2", "x_cg_m"}) m[k] = json::array();
  for (int i = 0; i < 600; ++i) {
    m["time_s"].push_back(2000.0 * i / 599.0);
    m["mass_kg"].push_back(400.0);
    m["pitch_inertia_kg_m2"].push_back(1500.0);
    m["roll_inertia_kg_m2"].push_back(15.0);
    m["x_cg_m"].push_back(4.0);
  }
  const std::string body = c.dump();
  ASSERT_GT(body.size(), 8192u);
  auto as_json = post("/v1/resonance", body);
  auto as_form = post("/v1/resonance", body, "application/x-www-form-urlencoded");
  ASSERT_TRUE(as_json);
  ASSERT_TRUE(as_form);
  EXPECT_NE(as_json->status, 413);
  EXPECT_NE(as_json->status, 422) << as_json->body;
  EXPECT_EQ(as_form->status, as_json->status) << as_form->body;
  // multipart is refused, and the connection stays usable afterwards.
  auto client = server_->client();
  httplib::MultipartFormDataItems items = {{"case", body, "case.json", "application/json"}};
  auto multi = client.Post("/v1/resonance", items);
  ASSERT_TRUE(multi);
  EXPECT_EQ(multi->status, 415);
  auto after = client.Get("/livez");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
}

TEST_F(HttpErrors, MetricsCountEveryStatusAndTheServerSurvives) {
  auto c = server_->client();
  const std::string before = c.Get("/metrics")->body;
  const std::string s400 = R"(rollres_http_requests_total{route="/v1/motion",method="POST",status="400"})";
  const std::string s422 = R"(rollres_http_requests_total{route="/v1/motion",method="POST",status="422"})";
  const std::string s413 = R"(rollres_http_requests_total{route="/v1/motion",method="POST",status="413"})";
  const std::string s404 = R"(rollres_http_requests_total{route="unmatched",method="GET",status="404"})";
  const std::string lat = R"(rollres_http_request_duration_seconds_count{route="/v1/motion"})";
  post("/v1/motion", "{");
  post("/v1/motion", "{");
  json bad = minimal_case();
  bad["vehicle"]["mass"]["mass_kg"][0] = -1.0;
  post("/v1/motion", bad.dump());
  post("/v1/motion", "{\"pad\": \"" + std::string(70000, 'y') + "\"}");
  c.Get("/nowhere");
  const std::string after = c.Get("/metrics")->body;
  EXPECT_EQ(counter(after, s400) - counter(before, s400), 2);
  EXPECT_EQ(counter(after, s422) - counter(before, s422), 1);
  EXPECT_EQ(counter(after, s413) - counter(before, s413), 1);
  EXPECT_EQ(counter(after, s404) - counter(before, s404), 1);
  EXPECT_EQ(counter(after, lat) - counter(before, lat), 4);
  EXPECT_NE(after.find("# TYPE rollres_http_request_duration_seconds histogram"), std::string::npos);
  EXPECT_NE(after.find("rollres_jobs_queued "), std::string::npos);
  EXPECT_NE(after.find("rollres_integrator_steps_total "), std::string::npos);
  auto live = c.Get("/livez");
  ASSERT_TRUE(live);
  EXPECT_EQ(live->status, 200);
  auto ready = c.Get("/readyz");
  ASSERT_TRUE(ready);
  EXPECT_EQ(ready->status, 200);
}

// rollres_motion_runs_total counts full motion runs: one per computed /v1/motion, none for a
// refused request.
TEST_F(HttpErrors, MetricsCountMotionRuns) {
  auto c = server_->client();
  const double before = counter(c.Get("/metrics")->body, "rollres_motion_runs_total");
  post("/v1/motion", "{");
  auto r = post("/v1/motion", minimal_case().dump());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const std::string after = c.Get("/metrics")->body;
  EXPECT_NE(after.find("# TYPE rollres_motion_runs_total counter"), std::string::npos);
  EXPECT_EQ(counter(after, "rollres_motion_runs_total") - before, 1);
}

TEST_F(HttpErrors, OperationsRoutesServeTheirDocuments) {
  auto c = server_->client();
  auto spec = c.Get("/openapi.yaml");
  ASSERT_TRUE(spec);
  EXPECT_EQ(spec->status, 200);
  EXPECT_EQ(spec->body, read_text(std::string(ROLLRES_SOURCE_DIR) + "/openapi.yaml"));  // embedded at build time
  auto ui = c.Get("/ui");
  ASSERT_TRUE(ui);
  EXPECT_EQ(ui->status, 200);
  EXPECT_EQ(ui->get_header_value("Content-Type"), "text/html; charset=utf-8");
  auto ex = c.Get("/v1/examples");
  ASSERT_TRUE(ex);
  ASSERT_EQ(ex->status, 200);
  const json list = json::parse(ex->body);
  for (const auto& e : list["examples"]) {
    auto one = c.Get(e["href"].get<std::string>().c_str());
    ASSERT_TRUE(one);
    EXPECT_EQ(one->status, 200);
    EXPECT_TRUE(json::accept(one->body)) << e["name"];
    // Each analysis said to apply validates the example: never a 4xx.
    for (const auto& a : e["analyses"]) {
      auto run = c.Post(("/v1/" + a.get<std::string>()).c_str(), {{"Prefer", "respond-async"}}, one->body,
                        "application/json");
      ASSERT_TRUE(run);
      EXPECT_EQ(run->status, 202) << e["name"] << " on " << a << ": " << run->body;
      // Only the acceptance is under test. On one worker the next request's checking would
      // queue behind this job's shards (up to a shard's length), so the job is cancelled.
      if (run->status == 202) {
        auto stop = c.Delete(run->get_header_value("Location").c_str());
        ASSERT_TRUE(stop);
        EXPECT_EQ(stop->status, 200) << stop->body;
      }
    }
  }
  auto missing = c.Get("/v1/examples/no-such-example");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

}  // namespace
}  // namespace rollres::testing

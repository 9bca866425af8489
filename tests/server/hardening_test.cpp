// Issue 14, against a real server: what used to crash the process, poison the store or
// hold a connection for ever. Invalid UTF-8 anywhere in a body, bytes that are not text in
// headers and paths, internal errors, oversized heads, broken framing, and a second server
// on a port in use.
#include <fcntl.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <set>
#include <sstream>

#include "tests/server/raw_http.hpp"
#include "tests/server/server_process.hpp"
#include "tests/server/wire_case.hpp"

namespace rollres::testing {
namespace {

const std::vector<std::string> kPostPaths = {"/v1/motion",          "/v1/resonance", "/v1/cg-tolerance",
                                             "/v1/contours",        "/v1/flex",      "/v1/fins/stiffness",
                                             "/v1/trajectory",      "/v1/aero/estimate", "/v1/checks"};

class Hardening : public SharedServerTest<Hardening> {
 public:
  static std::unique_ptr<ServerProcess> make_server(const TempDir& dir) {
    return std::make_unique<ServerProcess>(dir.path(), std::vector<std::string>{"--workers", "1"});
  }

 protected:
  static std::string raw(const std::string& request) {
    RawConnection c(server_->port());
    EXPECT_TRUE(c.connected());
    c.send(request);
    return c.read_reply();
  }
  static void expect_alive() {
    auto c = server_->client();
    auto r = c.Get("/livez");
    ASSERT_TRUE(r) << "the server died";
    EXPECT_EQ(r->status, 200);
  }
};

struct Utf8Case {
  std::string body;
  std::size_t offset;   // of the first invalid byte
  std::string pointer;  // where it sits
};

TEST_F(Hardening, InvalidUtf8AnywhereInABodyIs400NamingTheByteOnEveryEndpoint) {
  const std::vector<Utf8Case> cases = {
      {"{\"vehicle\": \"\xff\xfe\"}", 13, "/vehicle"},                          // the issue's 17 bytes
      {"{\"vehicle\": {\"na\xffme\": 1}}", 16, "/vehicle"},                     // in a key
      {"{\"vehicle\": {\"source\": \"ok \xc3\x28\"}}", 27, "/vehicle/source"},  // a bad continuation
      {"{\"a\": [1, \"\xed\xa0\x80\"]}", 11, "/a/1"},                           // a UTF-16 surrogate
      {"{\"a\": \"\xf4\x90\x80\x80\"}", 7, "/a"},                               // past U+10FFFF
      {"{\"a\": \"\xc0\xaf\"}", 7, "/a"},                                       // overlong
      {"\xff", 0, ""},
  };
  for (const std::string& path : kPostPaths) {
    for (const Utf8Case& k : cases) {
      auto c = server_->client();
      auto r = c.Post(path.c_str(), k.body, "application/json");
      ASSERT_TRUE(r) << path << ": the server died on " << k.pointer;
      EXPECT_EQ(r->status, 400) << path << " " << r->body;
      EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json");
      const json p = json::parse(r->body);  // itself valid UTF-8
      EXPECT_EQ(p["type"], "https://rollres.dev/problems/malformed-json");
      EXPECT_NE(p["detail"].get<std::string>().find("byte " + std::to_string(k.offset)), std::string::npos)
          << path << " " << r->body;
      ASSERT_TRUE(p.contains("errors")) << r->body;
      EXPECT_EQ(p["errors"][0]["pointer"], k.pointer) << r->body;
    }
  }
  expect_alive();
}

TEST_F(Hardening, SyntaxErrorsNameTheByteAndThePointerWithoutEchoingTheBody) {
  auto c = server_->client();
  auto r = c.Post("/v1/motion", R"({"vehicle": {"aero": {"mach": [1, 2,]}}})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  const json p = json::parse(r->body);
  EXPECT_EQ(p["errors"][0]["pointer"], "/vehicle/aero/mach/2") << r->body;
  EXPECT_NE(p["detail"].get<std::string>().find("byte 36"), std::string::npos) << r->body;
  // A long string left open: the detail quotes at most a few words of it.
  const std::string open = "{\"a\": \"" + std::string(100000, 'x');
  r = c.Post("/v1/motion", open, "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_LT(r->body.size(), 2000u);
}

TEST_F(Hardening, ABodyNestedDeeperThan64LevelsIs400WithItsPointerNotACrash) {
  // 600,000 nested arrays (1.2 MB) once exhausted a thread's stack in a recursive copy.
  const std::string deep = "{\"vehicle\": " + std::string(600000, '[') + std::string(600000, ']') + "}";
  for (const char* path : {"/v1/motion", "/v1/trajectory", "/v1/aero/estimate"}) {
    auto c = server_->client();
    auto r = c.Post(path, deep, "application/json");
    ASSERT_TRUE(r) << path << ": the server died";
    ASSERT_EQ(r->status, 400) << path << " " << r->body.substr(0, 400);
    const json p = json::parse(r->body);
    EXPECT_NE(p["detail"].get<std::string>().find("deeper than 64 levels"), std::string::npos) << r->body.substr(0, 400);
    // The pointer of the array that opens level 65: /vehicle, then 63 array indices.
    std::string pointer = "/vehicle";
    for (int i = 0; i < 63; ++i) pointer += "/0";
    EXPECT_EQ(p["errors"][0]["pointer"], pointer) << r->body.substr(0, 400);
  }
  expect_alive();
}

TEST_F(Hardening, BytesThatAreNotTextInHeadersAndPathsAre400AndNothingIsStored) {
  auto c = server_->client();
  const std::string body = minimal_case().dump();
  struct Case {
    std::string what, request;
    std::string header;  // the header the problem names, if any
  };
  const std::string len = std::to_string(body.size());
  const std::vector<Case> cases = {
      {"job id", "GET /v1/jobs/%FF HTTP/1.1\r\nHost: x\r\n\r\n", ""},
      {"raw path byte", "GET /v1/jobs/\xff HTTP/1.1\r\nHost: x\r\n\r\n", ""},
      {"Accept", "POST /v1/motion HTTP/1.1\r\nHost: x\r\nAccept: \xff\r\nContent-Length: " + len + "\r\n\r\n" + body, "Accept"},
      {"Content-Type", "POST /v1/motion HTTP/1.1\r\nHost: x\r\nContent-Type: application/\xff\r\nContent-Length: " + len + "\r\n\r\n" + body, "Content-Type"},
      {"Idempotency-Key", "POST /v1/motion HTTP/1.1\r\nHost: x\r\nPrefer: respond-async\r\nIdempotency-Key: k\xff\r\nContent-Length: " + len + "\r\n\r\n" + body, "Idempotency-Key"},
      {"a control byte", "POST /v1/motion HTTP/1.1\r\nHost: x\r\nPrefer: respond-async\r\nIdempotency-Key: k\x01\r\nContent-Length: " + len + "\r\n\r\n" + body, "Idempotency-Key"},
      {"a space in the key", "POST /v1/motion HTTP/1.1\r\nHost: x\r\nPrefer: respond-async\r\nIdempotency-Key: k k\r\nContent-Length: " + len + "\r\n\r\n" + body, "Idempotency-Key"},
      {"X-Request-Id", "GET /livez HTTP/1.1\r\nHost: x\r\nX-Request-Id: has space\r\n\r\n", "X-Request-Id"},
      {"a header name", "GET /livez HTTP/1.1\r\nHost: x\r\nBad Name: 1\r\n\r\n", ""},
  };
  for (const Case& k : cases) {
    const std::string reply = raw(k.request);
    EXPECT_EQ(status_of(reply), 400) << k.what << ": " << reply;
    const json p = json::parse(body_of(reply), nullptr, false);
    ASSERT_TRUE(p.is_object()) << k.what << ": " << reply;
    EXPECT_EQ(p["type"], "https://rollres.dev/problems/bad-request") << k.what;
    EXPECT_FALSE(p["request_id"].get<std::string>().empty());
    if (!k.header.empty()) {
      EXPECT_EQ(p["errors"][0]["header"], k.header) << reply;
    }
  }
  // The refused job was never stored: the list still reads, now and after a restart.
  auto list = c.Get("/v1/jobs");
  ASSERT_TRUE(list);
  EXPECT_EQ(list->status, 200) << list->body;
  EXPECT_TRUE(json::parse(list->body)["jobs"].empty()) << list->body;
  expect_alive();
}

TEST_F(Hardening, AnInternalErrorIsAGeneric500WithARequestIdAndTheDetailGoesToTheLog) {
  auto c = server_->client();
  auto r = c.Post("/v1/selftest", R"({"shards": 1, "shard_ms": 0, "fail_shard": 0})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 500);
  const json p = json::parse(r->body);
  EXPECT_EQ(p["type"], "https://rollres.dev/problems/internal");
  const std::string id = p["request_id"];
  EXPECT_EQ(r->get_header_value("X-Request-Id"), id);
  EXPECT_EQ(r->body.find("failed as asked"), std::string::npos) << "the internal message leaked: " << r->body;
  EXPECT_NE(p["detail"].get<std::string>().find(id), std::string::npos);
  // The log line that explains it carries the same id (written and flushed before the reply).
  const std::string log = server_->stderr_text();
  const std::size_t at = log.find("failed as asked");
  ASSERT_NE(at, std::string::npos) << log;
  const std::size_t begin = log.rfind('\n', at), end = log.find('\n', at);
  const json line = json::parse(log.substr(begin == std::string::npos ? 0 : begin + 1, end - begin - 1), nullptr, false);
  EXPECT_EQ(line.value("request_id", ""), id) << line.dump();
  EXPECT_EQ(line.value("level", ""), "error");
  expect_alive();
}

TEST_F(Hardening, AJobThatFailsInternallyShowsNoExceptionText) {
  // A shard that throws used to leave "shard 0 failed: <the exception's message>" in the
  // job's error, served by GET job, the job list and GET result.
  auto c = server_->client();
  auto r = c.Post("/v1/selftest", {{"Prefer", "respond-async"}}, R"({"shards": 2, "shard_ms": 0, "fail_shard": 1})",
                  "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  const std::string location = r->get_header_value("Location");
  const json job = poll_job(c, location, is_finished, 60000ms);
  ASSERT_EQ(job["state"], "failed") << job.dump();
  EXPECT_EQ(job["error"]["type"], "https://rollres.dev/problems/internal");
  EXPECT_EQ(job.dump().find("failed as asked"), std::string::npos) << job.dump();
  EXPECT_NE(job["error"]["detail"].get<std::string>().find("internal error"), std::string::npos) << job.dump();
  auto result = c.Get((location + "/result").c_str());
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, 500);
  EXPECT_EQ(result->body.find("failed as asked"), std::string::npos) << result->body;
  auto list = c.Get("/v1/jobs?limit=200");
  ASSERT_TRUE(list);
  EXPECT_EQ(list->body.find("failed as asked"), std::string::npos);
}

TEST_F(Hardening, TheRequestIdIsEchoedOrMadeAndLoggedWithEveryReply) {
  auto c = server_->client();
  auto r = c.Get("/livez", {{"X-Request-Id", "trace-abc.123"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->get_header_value("X-Request-Id"), "trace-abc.123");
  r = c.Get("/no/such/thing");
  ASSERT_TRUE(r);
  const std::string made = r->get_header_value("X-Request-Id");
  EXPECT_EQ(made.size(), 32u);
  EXPECT_EQ(json::parse(r->body)["request_id"], made);
  // The access log: one JSON line per reply, written (and flushed) before the reply.
  std::istringstream log(server_->stderr_text());
  std::string line;
  bool seen_echoed = false, seen_made = false;
  while (std::getline(log, line)) {
    const json j = json::parse(line, nullptr, false);
    if (!j.is_object() || j.value("log", "") != "access") continue;
    for (const char* key : {"ts", "method", "path", "status", "bytes", "duration_ms", "request_id"})
      EXPECT_TRUE(j.contains(key)) << key << " in " << line;
    seen_echoed |= j["request_id"] == "trace-abc.123" && j["path"] == "/livez" && j["status"] == 200;
    seen_made |= j["request_id"] == made && j["status"] == 404;
  }
  EXPECT_TRUE(seen_echoed);
  EXPECT_TRUE(seen_made);
}

TEST_F(Hardening, ARunningSweepOutlivesRequestsThatUsedToCrashTheServer) {
  auto c = server_->client();
  auto job = c.Post("/v1/selftest", {{"Prefer", "respond-async"}}, R"({"shards": 10, "shard_ms": 30})", "application/json");
  ASSERT_TRUE(job);
  ASSERT_EQ(job->status, 202);
  for (int i = 0; i < 3; ++i) {
    auto r = c.Post("/v1/motion", "{\"vehicle\": \"\xff\xfe\"}", "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400);
  }
  const json done = poll_job(c, job->get_header_value("Location"), is_finished, 20000ms);
  EXPECT_EQ(done["state"], "succeeded") << done.dump();
  EXPECT_EQ(done["interruptions"], 0);
}

TEST_F(Hardening, AFineOutputGridOnAGeneratedTrajectoryIsAnsweredNotA500) {
  // The issue's valid request: output_interval_s = 0.001 with max_time_s = 20 used to fail
  // in CVodeGetDky (a grid time a rounding error before a reset) on trajectory, motion and
  // resonance, which generate the trajectory with the same function. Resonance is not sent
  // here: it solves a steady trim at each of the 20,000 output points (about 5 ms each on a
  // loaded 2-core machine), so it runs into --sync-wall-limit-s (a 503, not a 500).
  auto c = server_->client();
  auto ex = c.Get("/v1/examples/aerobee150");
  ASSERT_TRUE(ex);
  json request = json::parse(ex->body);
  request["trajectory"]["generate"]["output_interval_s"] = 0.001;
  request["trajectory"]["generate"]["max_time_s"] = 20;
  for (const char* path : {"/v1/trajectory", "/v1/motion"}) {
    auto r = c.Post(path, request.dump(), "application/json");
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 200) << path << ": " << r->body.substr(0, 400);
  }
}

// ---- whole validation and finite results ---------------------------------------------------

// Expects a 422 with an error at `pointer` (or inside it).
void expect_422_at(const httplib::Result& r, const std::string& pointer) {
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 422) << pointer << ": " << r->body.substr(0, 400);
  bool found = false;
  const json problem = json::parse(r->body);
  for (const auto& e : problem["errors"]) {
    const std::string p = e.value("pointer", "");
    found |= p == pointer || p.rfind(pointer + "/", 0) == 0;
  }
  EXPECT_TRUE(found) << "no error at " << pointer << ": " << r->body.substr(0, 400);
}

json small_geometry() {
  return {{"reference_diameter_m", 0.2},
          {"nose", {{"shape", "ogive"}, {"length_m", 0.6}}},
          {"fins", {{{"count", 4}, {"root_chord_m", 0.3}, {"tip_chord_m", 0.1}, {"span_m", 0.2}, {"sweep_m", 0.1},
                     {"root_le_x_m", 2.5}}}}};
}

TEST_F(Hardening, EverySubObjectIsValidatedWhateverTheAnalysis) {
  auto c = server_->client();
  json bad = minimal_case();
  bad["vehicle"]["structure"] = {{"blocks", "not an array"}};
  expect_422_at(c.Post("/v1/motion", bad.dump(), "application/json"), "/vehicle/structure/blocks");
  bad = minimal_case();
  bad["vehicle"]["geometry"] = small_geometry();
  bad["vehicle"]["geometry"]["nose"]["colour"] = "red";
  expect_422_at(c.Post("/v1/motion", bad.dump(), "application/json"), "/vehicle/geometry/nose/colour");
  bad = minimal_case();
  bad["vehicle"]["fin_structure"] = {{"span_m", "wide"}};
  expect_422_at(c.Post("/v1/resonance", bad.dump(), "application/json"), "/vehicle/fin_structure/span_m");
  // aero/estimate of a whole case checks the whole case.
  json whole = minimal_case();
  whole["vehicle"]["geometry"] = small_geometry();
  auto ok = c.Post("/v1/aero/estimate", whole.dump(), "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200) << ok->body.substr(0, 400);
  whole["vehicle"]["reference_diameter_m"] = "abc";
  expect_422_at(c.Post("/v1/aero/estimate", whole.dump(), "application/json"), "/vehicle/reference_diameter_m");
}

TEST_F(Hardening, InputsThatWouldGiveNonFiniteResultsAre422sAndNoResultWithOneIsOk) {
  auto c = server_->client();
  // flex with a 1e-300 m diameter used to answer NaN corrections with status ok.
  json tiny = minimal_case();
  tiny["vehicle"]["reference_diameter_m"] = 1e-300;
  expect_422_at(c.Post("/v1/flex", tiny.dump(), "application/json"), "/vehicle/reference_diameter_m");
  // fins/stiffness with G = 0 used to say "no flutter-estimate exceedance".
  json fins = minimal_case();
  fins["vehicle"]["fin_structure"] = json::parse(R"({
    "root_chord_m": 0.99, "tip_chord_m": 0.69, "span_m": 0.41, "sweep_m": 0.3, "root_thickness_m": 0.012,
    "elastic_axis_chord_fraction": 0.4, "shear_modulus_pa": 0,
    "torque_box": {"root_width_m": 0.3, "tip_width_m": 0.3, "root_depth_m": 0.012, "tip_depth_m": 0.012,
                   "gj_root_n_m2": 4000, "ei_root_n_m2": 12000}})");
  expect_422_at(c.Post("/v1/fins/stiffness", fins.dump(), "application/json"), "/vehicle/fin_structure/shear_modulus_pa");
  fins["vehicle"]["fin_structure"].erase("shear_modulus_pa");
  auto r = c.Post("/v1/fins/stiffness", fins.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body.substr(0, 400);
  EXPECT_NE(json::parse(r->body)["message"].get<std::string>().find("not estimated"), std::string::npos) << r->body.substr(0, 400);
  // A fin span of 1e300 m used to give NaN derivatives with 200: a 422 at the span, or a
  // result whose status says it holds a non-finite number.
  json huge = {{"geometry", small_geometry()}};
  huge["geometry"]["fins"][0]["span_m"] = 1e300;
  r = c.Post("/v1/aero/estimate", huge.dump(), "application/json");
  ASSERT_TRUE(r);
  if (r->status == 200) {
    EXPECT_EQ(json::parse(r->body)["status"], "non_finite") << r->body.substr(0, 400);
  } else {
    expect_422_at(r, "/geometry/fins/0/span_m");
  }
}

// ---- protocol -----------------------------------------------------------------------------

TEST_F(Hardening, AnOversizedHeadOrTooManyFieldsIs431) {
  std::string reply = raw("GET /livez HTTP/1.1\r\nHost: x\r\nX-Big: " + std::string(65536, 'a') + "\r\n\r\n");
  EXPECT_EQ(status_of(reply), 431) << reply.substr(0, 300);
  EXPECT_EQ(json::parse(body_of(reply))["type"], "https://rollres.dev/problems/headers-too-large");
  std::string many = "GET /livez HTTP/1.1\r\nHost: x\r\n";
  for (int i = 0; i < 200; ++i) many += "X-" + std::to_string(i) + ": 1\r\n";
  reply = raw(many + "\r\n");
  EXPECT_EQ(status_of(reply), 431) << reply;
  expect_alive();
}

// A Range header is ignored, valid or not: every reply is whole (httplib sliced a problem to
// its first bytes with the status unchanged, and would a 200 result; found by
// fuzz_http_request), and a malformed Range is no 416 before routing.
TEST_F(Hardening, ARangeHeaderIsIgnoredAndEveryReplyIsWhole) {
  const std::string aero = R"({"geometry": {"reference_diameter_m": 0.2, "nose": {"shape": "ogive", "length_m": 0.6},
    "fins": [{"count": 4, "root_chord_m": 0.3, "tip_chord_m": 0.1, "span_m": 0.2, "sweep_m": 0.1, "root_le_x_m": 2.5}]}})";
  for (const auto& [request, status] : std::vector<std::pair<std::string, int>>{
           {"GET /v1/jobs/0123456789abcdef0123456789abcdef HTTP/1.1\r\nHost: x\r\nRange: bytes=0-1\r\n\r\n", 404},
           {"POST /v1/motion HTTP/1.1\r\nHost: x\r\nRange: bytes=0-1\r\nContent-Type: application/json\r\n"
            "Content-Length: 2\r\n\r\n{]", 400},
           {"POST /v1/aero/estimate HTTP/1.1\r\nHost: x\r\nRange: bytes=2-5\r\nContent-Type: application/json\r\n"
            "Content-Length: " + std::to_string(aero.size()) + "\r\n\r\n" + aero, 200},
           {"GET /livez HTTP/1.1\r\nHost: x\r\nRange: lines=0-1\r\n\r\n", 200},
           {"GET /livez HTTP/1.1\r\nrange: bytes=5-1\r\nHost: x\r\nRANGE: bytes=abc\r\n\r\n", 200},
           {"GET /v1/jobs/0123456789abcdef0123456789abcdef HTTP/1.1\r\nHost: x\r\nRange: bytes=z\r\n\r\n", 404}}) {
    const std::string reply = raw(request);
    EXPECT_EQ(status_of(reply), status) << reply.substr(0, 400);
    EXPECT_EQ(reply.find("Content-Range"), std::string::npos) << reply.substr(0, 400);
    const json body = json::parse(body_of(reply), nullptr, false);
    EXPECT_TRUE(body.is_object()) << reply.substr(0, 400);
    if (status >= 400) {
      EXPECT_EQ(body.value("status", 0), status) << reply.substr(0, 400);
    }
  }
  expect_alive();
}

TEST_F(Hardening, AnInvalidContentLengthOrTransferEncodingIsAnImmediate400) {
  for (const std::string& framing : {std::string("Content-Length: -1"), std::string("Content-Length: 1e30"),
                                     std::string("Content-Length: 12abc"), std::string("Content-Length: 5\r\nContent-Length: 6"),
                                     std::string("Transfer-Encoding: gzip, chunked"), std::string("Transfer-Encoding: identity"),
                                     std::string("Transfer-Encoding: chunked\r\nContent-Length: 4")}) {
    RawConnection c(server_->port());
    ASSERT_TRUE(c.connected());
    const auto t0 = std::chrono::steady_clock::now();
    c.send("POST /v1/motion HTTP/1.1\r\nHost: x\r\n" + framing + "\r\n\r\n{}");
    const std::string reply = c.read_reply(5000ms);
    EXPECT_EQ(status_of(reply), 400) << framing << ": " << reply;
    EXPECT_LT(std::chrono::steady_clock::now() - t0, 3s) << framing;
    EXPECT_TRUE(c.closed_within(3000ms)) << framing << ": the connection stayed open";
  }
  // A body without any length: 411 at once, not a wait for the connection to close.
  const std::string reply = raw("POST /v1/motion HTTP/1.1\r\nHost: x\r\n\r\n{}");
  EXPECT_EQ(status_of(reply), 411) << reply;
  // A declared body over the limit is refused before it is sent.
  RawConnection c(server_->port());
  c.send("POST /v1/motion HTTP/1.1\r\nHost: x\r\nContent-Length: 2147483648\r\n\r\n");
  EXPECT_EQ(status_of(c.read_reply(3000ms)), 413);
  expect_alive();
}

TEST_F(Hardening, AReplyIsCountedInMetricsBeforeTheClientHasIt) {
  // The count used to be taken after the reply was written (and, for a refused head, after
  // the wait for the client to close): a client reading /metrics right after its reply
  // could miss it. Here the refused client keeps its connection open while /metrics is read.
  const std::string s413 = R"(rollres_http_requests_total{route="/v1/motion",method="POST",status="413"})";
  const std::string s404 = R"(rollres_http_requests_total{route="unmatched",method="GET",status="404"})";
  auto c = server_->client();
  const std::string before = c.Get("/metrics")->body;
  RawConnection refused(server_->port());
  ASSERT_TRUE(refused.connected());
  refused.send("POST /v1/motion HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 1000000000\r\n\r\n");
  ASSERT_EQ(status_of(refused.read_reply()), 413);
  RawConnection other(server_->port());  // a reply read, its connection left open
  ASSERT_TRUE(other.connected());
  other.send("GET /nowhere HTTP/1.1\r\nHost: x\r\n\r\n");
  ASSERT_EQ(status_of(other.read_reply()), 404);
  const std::string after = c.Get("/metrics")->body;
  EXPECT_EQ(counter(after, s413) - counter(before, s413), 1);
  EXPECT_EQ(counter(after, s404) - counter(before, s404), 1);
}

// Runs `rollres serve` with exactly `args` (ServerProcess adds its own --port) and returns
// its exit code (nullopt when it kept running past `wait`) and its standard error.
std::pair<std::optional<int>, std::string> run_serve(const std::vector<std::string>& args, std::chrono::milliseconds wait) {
  TempDir logs;
  const std::string log = logs / "stderr.log";
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (FILE* f = std::freopen(log.c_str(), "w", stderr)) (void)f;
    std::vector<std::string> a = {ROLLRES_BINARY, "serve"};
    a.insert(a.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + wait;
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid)
      return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), read_text(log)};
    std::this_thread::sleep_for(20ms);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return {std::nullopt, read_text(log)};
}

TEST(Ports, ASecondServerOnAPortInUseExits1NamingThePort) {
  TempDir a, b;
  ServerProcess first(a.path());
  first.start();
  const std::string port = std::to_string(first.port());
  const auto [code, log] = run_serve({"--host", "127.0.0.1", "--port", port, "--data-dir", b.path()}, 10000ms);
  ASSERT_TRUE(code.has_value()) << "the second server kept running";
  EXPECT_EQ(*code, 1) << log;
  EXPECT_NE(log.find("port " + port), std::string::npos) << log;
  auto c = first.client();
  auto r = c.Get("/livez");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

// The listening socket's backlog (bench/http_bench.sh: p99s of 1 s, 3 s and 5.5 s at 64 and
// 256 connections were SYNs dropped by httplib's backlog of 5 and retransmitted by TCP). With
// the server stopped (SIGSTOP: nothing accepts), the kernel alone completes the handshakes of
// connections that fit in the backlog; past it, it drops their SYNs and they stay pending.
TEST(Connections, ABurstOfConnectionsWaitsInTheBacklogWhileNothingAccepts) {
  constexpr int kBurst = 100;  // under every kernel's net.core.somaxconn (128 before Linux 5.4)
  TempDir dir;
  ServerProcess s(dir.path());
  s.start();
  ASSERT_EQ(::kill(s.pid(), SIGSTOP), 0);
  std::vector<int> fds;
  for (int i = 0; i < kBurst; ++i) {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(s.port()));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const int rc = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    EXPECT_TRUE(rc == 0 || errno == EINPROGRESS) << std::strerror(errno);
    fds.push_back(fd);
  }
  // A handshake on loopback is the kernel's work alone; a dropped SYN is retried after 1 s,
  // 3 s, 7 s and is dropped again while the server stays stopped.
  int established = 0;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  std::vector<bool> done(fds.size(), false);
  while (established < kBurst && std::chrono::steady_clock::now() < deadline) {
    for (std::size_t i = 0; i < fds.size(); ++i) {
      pollfd p{fds[i], POLLOUT, 0};
      if (done[i] || ::poll(&p, 1, 0) != 1) continue;
      int err = 0;
      socklen_t len = sizeof err;
      ::getsockopt(fds[i], SOL_SOCKET, SO_ERROR, &err, &len);
      EXPECT_EQ(err, 0) << std::strerror(err);
      done[i] = true;
      ++established;
    }
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_EQ(::kill(s.pid(), SIGCONT), 0);
  EXPECT_EQ(established, kBurst) << "connections completed while the server accepted nothing";
  // Each of them is then served.
  int served = 0;
  for (const int fd : fds) {
    const int flags = ::fcntl(fd, F_GETFL);
    ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    const std::string get = "GET /livez HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n";
    if (::send(fd, get.data(), get.size(), MSG_NOSIGNAL) == ssize_t(get.size())) {
      char buf[64] = {};
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 30000) == 1 && ::recv(fd, buf, sizeof buf - 1, 0) > 12 &&
          std::string(buf).rfind("HTTP/1.1 200", 0) == 0)
        ++served;
    }
    ::close(fd);
  }
  EXPECT_EQ(served, kBurst);
}

// A place on the workers (--sync-queue-limit) is free again before its reply reaches the
// client. It used to be given back only when the worker's task object was destroyed, after
// the worker took the job manager's mutex again, which the connection threads contend for:
// with as many clients as places, a client that sent its next request at once found its own
// place still taken and got a 503 (26% of the replies at 8 connections with the limit of 8,
// bench/http_bench.sh). Validation runs on a worker under the same place, so an invalid case
// (a 422) takes the same path as an analysis.
TEST(SyncQueue, ClientsAsManyAsThePlacesNeverFindThemTaken) {
  constexpr int kClients = 4, kRequests = 250;
  TempDir dir;
  ServerProcess s(dir.path(), {"--workers", "2", "--sync-queue-limit", std::to_string(kClients)});
  s.start();
  std::vector<std::map<int, int>> statuses(kClients);
  std::vector<std::thread> clients;
  for (int k = 0; k < kClients; ++k)
    clients.emplace_back([&s, &mine = statuses[k]] {
      auto c = s.client();
      for (int i = 0; i < kRequests; ++i) {
        auto r = c.Post("/v1/motion", "{}", "application/json");
        ++mine[r ? r->status : -1];
      }
    });
  for (auto& t : clients) t.join();
  for (int k = 0; k < kClients; ++k)
    EXPECT_EQ(statuses[k][422], kRequests) << "client " << k << ": 503s " << statuses[k][503] << ", no reply "
                                           << statuses[k][-1];
}

TEST(Flags, HttpThreadsIsAcceptedIgnoredAndTheStartSaysSo) {
  TempDir dir;
  ServerProcess s(dir.path(), {"--http-threads", "4"});
  s.start();
  auto c = s.client();
  auto r = c.Get("/livez");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  const std::string log = s.stderr_text();
  EXPECT_NE(log.find("--http-threads (ROLLRES_HTTP_THREADS) is deprecated and ignored: each connection has its own "
                     "thread, up to --max-connections"),
            std::string::npos)
      << log;
}

TEST(Flags, AnHttpThreadsValueOutOfItsRangeIsStillAUsageError) {
  TempDir dir;
  const auto [code, log] = run_serve({"--port", "0", "--data-dir", dir.path(), "--http-threads", "0"}, 10000ms);
  ASSERT_TRUE(code.has_value()) << "the server kept running";
  EXPECT_EQ(*code, 2) << log;
  EXPECT_NE(log.find("http-threads = '0'"), std::string::npos) << log;
}

}  // namespace
}  // namespace rollres::testing

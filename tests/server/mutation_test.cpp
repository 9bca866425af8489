// Issue 14: a mutation corpus over every POST endpoint and every header, against a real
// server. From one valid request per endpoint: invalid UTF-8 at every string position (keys
// and values), wrong types, null, NaN, huge and tiny numbers, negative numbers, and an
// unknown key in every object; then odd values in every header. Every reply is a 4xx
// problem+json that names a pointer (or a header), or a 2xx whose numbers are all finite (a
// 503 at the synchronous limit is a failure: a small request's work grew with a value); the
// server is alive after each request.
//
// Its cost (11 minutes under load at first): the requests are sent by four clients at once
// (the server computes on its two workers meanwhile), the cases fly 100 s instead of 2000 s,
// an accepted job (contours) is cancelled at once (its acceptance is what is judged), and
// the wrong types are tried at the first element of an array of numbers only (the reader
// reads every element alike); every class of mutation is still tried at every place.
#include <atomic>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

#include "tests/server/raw_http.hpp"
#include "tests/server/server_process.hpp"
#include "tests/server/wire_case.hpp"
#include "tests/support/wire_case.hpp"

namespace rollres::testing {
namespace {

const char* kMark = "\x01mutate\x01";  // a string the mutations find again in the JSON text

json fin_structure() {
  return json::parse(R"({
    "root_chord_m": 0.99, "tip_chord_m": 0.69, "span_m": 0.41, "sweep_m": 0.3, "root_thickness_m": 0.012,
    "elastic_axis_chord_fraction": 0.4, "shear_modulus_pa": 2.6e10,
    "torque_box": {"root_width_m": 0.3, "tip_width_m": 0.3, "root_depth_m": 0.012, "tip_depth_m": 0.012,
                   "gj_root_n_m2": 4000, "ei_root_n_m2": 12000}})");
}

json flex_structure() {
  return json::parse(R"({
    "blocks": [{"mass_kg": 100, "x_m": 1, "roll_inertia_kg_m2": 1}, {"mass_kg": 100, "x_m": 3},
               {"mass_kg": 100, "x_m": 5}, {"mass_kg": 100, "x_m": 7, "roll_inertia_kg_m2": 1}],
    "segments": [{"x_start_m": 0, "x_end_m": 8, "ei_y_n_m2": 5e6, "gj_n_m2": 4e6}],
    "joints": [{"name": "a", "x_m": 4.0, "k_y_n_m_rad": 2e6, "slop_deg": 0.02}]})");
}

// minimal_case() over 100 s (its 2000 s cost every accepted mutation a long motion run).
json short_case() {
  json c = minimal_case();
  c["vehicle"]["mass"]["time_s"] = {0.0, 100.0};
  c["trajectory"]["time_s"] = {0.0, 100.0};
  return c;
}

struct Endpoint {
  std::string path;
  json body;
};

std::vector<Endpoint> endpoints() {
  json fins = short_case();
  fins["vehicle"]["fin_structure"] = fin_structure();
  json checks = fins;
  checks["criteria"] = {{{"kind", "max_alpha_t"}, {"max_alpha_t_deg", 5.0}}};
  json contours = short_case();
  contours["options"] = {{"sweep", {{"parameter", "c_m0"}, {"values", {0.0, 0.002}}}}};
  json flex = short_case();
  flex["vehicle"]["structure"] = flex_structure();
  flex["options"] = {{"time_s", 50}};
  const json trajectory = generated_trajectory_wire_case();
  return {{"/v1/motion", short_case()},       {"/v1/resonance", short_case()},
          {"/v1/cg-tolerance", short_case()}, {"/v1/contours", contours},
          {"/v1/flex", flex},                   {"/v1/fins/stiffness", fins},
          {"/v1/trajectory", trajectory},       {"/v1/aero/estimate", aero_estimate_wire_body()},
          {"/v1/checks", checks}};
}

// Every value and every key of `j`, each visited with its pointer and a setter; `later` is
// true for the elements after the first of an array of numbers.
using ValueVisit = std::function<void(json&, const std::string&, bool later)>;
void each_place(json& j, const std::string& at, const ValueVisit& value,
                const std::function<void(json& object, const std::string& key, const std::string&)>& key,
                bool later = false) {
  value(j, at, later);
  if (j.is_object()) {
    std::vector<std::string> keys;
    for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
    for (const std::string& k : keys) {
      key(j, k, at);
      each_place(j[k], at + "/" + k, value, key);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      each_place(j[i], at + "/" + std::to_string(i), value, key, i > 0 && j[i].is_number() && j[0].is_number());
  }
}

// The JSON text of `j` with the marker string replaced: `in_string` inside a string (the
// marker's own escapes), otherwise the whole quoted marker.
std::string render(const json& j, const std::string& in_string, const std::string& bare) {
  std::string text = j.dump();
  const std::string escaped = "\\u0001mutate\\u0001";
  std::size_t at = text.find(escaped);
  if (at == std::string::npos) return text;
  const bool whole = text[at - 1] == '"' && text[at + escaped.size()] == '"';
  if (whole && !bare.empty()) return text.replace(at - 1, escaped.size() + 2, bare);
  return text.replace(at, escaped.size(), in_string);
}

struct Mutant {
  std::string what, body, pointer;  // pointer: where a 4xx should point (empty: anywhere)
};

std::vector<Mutant> mutants(const json& base) {
  std::vector<Mutant> out;
  json j = base;
  const auto value = [&](json& v, const std::string& at, bool later) {
    if (at.empty()) return;
    const json saved = v;
    if (v.is_string()) {
      v = std::string(kMark) + v.get<std::string>();
      out.push_back({"invalid UTF-8 in the string at " + at, render(j, "\xff", ""), at});
    }
    if (!v.is_structured() || v.empty()) {
      const std::vector<std::pair<std::string, json>> types = {
          {"a string", "x"}, {"null", nullptr}, {"true", true}, {"an object", json::object()}, {"an array", json::array()}};
      const std::vector<std::pair<std::string, json>> magnitudes = {
          {"1e308", 1e308}, {"-1e308", -1e308}, {"1e-308", 1e-308}, {"-1", -1}, {"0", 0}, {"2^53", 9007199254740993.0}};
      for (const auto* set : {&types, &magnitudes}) {
        if (later && set == &types) continue;  // as at the array's first element
        for (const auto& [name, x] : *set) {
          v = x;
          out.push_back({name + " at " + at, j.dump(), ""});
        }
      }
      v = kMark;
      out.push_back({"NaN at " + at, render(j, "", "NaN"), at});
      out.push_back({"-Infinity at " + at, render(j, "", "-Infinity"), at});
    }
    v = saved;
  };
  const auto key = [&](json& object, const std::string& k, const std::string& at) {
    json v = object[k];
    object.erase(k);
    object[std::string(kMark) + k] = v;
    out.push_back({"invalid UTF-8 in the key " + at + "/" + k, render(j, "\xff", ""), at});
    object.erase(std::string(kMark) + k);
    object[k] = v;
  };
  each_place(j, "", value, key);
  // An unknown key in every object.
  const auto unknown = [&](json& v, const std::string& at, bool) {
    if (!v.is_object()) return;
    v["no_such_field"] = 1;
    out.push_back({"an unknown key in " + (at.empty() ? std::string("the top level") : at), j.dump(), at + "/no_such_field"});
    v.erase("no_such_field");
  };
  each_place(j, "", unknown, [](json&, const std::string&, const std::string&) {});
  return out;
}

// The verdict on a 2xx: JSON (so no NaN or Infinity token, which the JSON writer cannot
// write: it writes a non-finite number as null) that the server did not mark non_finite (its
// one rule, which sees the numbers before they are written). Null itself is a documented
// value of many result fields ("no breakout", "no amplification at p_res = 0"), so a null is
// not judged here.
std::string judge_success(const httplib::Result& r, const json& body) {
  if (r->status == 202) return body.is_object() ? "" : "a 202 whose body is not a job";
  if (r->get_header_value("Content-Type") != "application/json") return "a 2xx that is not JSON";
  if (!body.is_object()) return "a 2xx whose body is not a JSON object";
  if (body.value("status", "") == "non_finite") return "a 2xx with status non_finite: " + body.value("message", "");
  return "";
}

// The reply's verdict: "" when it is acceptable, else why not.
std::string judge(const httplib::Result& r, const Mutant& m) {
  if (!r) return "no reply (the server died or hung)";
  const json body = json::parse(r->body, nullptr, false);
  if (r->status >= 200 && r->status < 300) return judge_success(r, body);
  // A small request's mutant that runs into the synchronous limit (10 s) is work that grows
  // with a value (it is refused, or bounded well inside the limit, by the analyses).
  if (r->status == 503 && body.value("type", "") == "https://rollres.dev/problems/time-limit")
    return "ran past the 10 s synchronous limit: " + r->body.substr(0, 300);
  if (r->status < 400 || r->status >= 500) return "status " + std::to_string(r->status) + ": " + r->body.substr(0, 300);
  if (r->get_header_value("Content-Type") != "application/problem+json") return "a 4xx that is not problem+json";
  if (!body.is_object() || !body.contains("errors") || body["errors"].empty()) return "a 4xx without errors: " + r->body;
  for (const json& e : body["errors"]) {
    if (!e.contains("pointer") && !e.contains("header") && !e.contains("parameter")) return "an error naming no place: " + r->body;
    if (e.value("detail", "").size() < 8) return "an error without a sentence: " + r->body.substr(0, 300);
  }
  if (!m.pointer.empty()) {
    bool found = false;
    for (const auto& x : body["errors"]) {
      const std::string p = x.value("pointer", "");
      found |= p == m.pointer || p.rfind(m.pointer + "/", 0) == 0;
    }
    if (!found) return "no error at " + m.pointer + ": " + r->body.substr(0, 400);
  }
  return "";
}

class Mutation : public SharedServerTest<Mutation> {
 public:
  static std::unique_ptr<ServerProcess> make_server(const TempDir& dir) {
    return std::make_unique<ServerProcess>(dir.path(), std::vector<std::string>{"--workers", "2", "--sync-wall-limit-s", "10",
                                                                               "--queue-limit", "100000", "--access-log", "off"});
  }
};

TEST_F(Mutation, EveryBodyMutationOnEveryEndpointIsAProblemWithAPointerOrAFiniteResult) {
  // A client for the mutants: its read timeout is past the server's synchronous limit (10 s),
  // so that a computation the limit stops is seen as its 503, not as a missing reply.
  const auto mutant_client = [] {
    auto c = std::make_unique<httplib::Client>(server_->client());
    c->set_read_timeout(std::chrono::seconds(40));
    return c;
  };
  std::size_t sent = 0;
  for (const Endpoint& ep : endpoints()) {
    auto base = mutant_client()->Post(ep.path.c_str(), ep.body.dump(), "application/json");
    ASSERT_TRUE(base) << ep.path;
    ASSERT_LT(base->status, 300) << ep.path << ": the base request is not valid: " << base->body;
    const std::vector<Mutant> all = mutants(ep.body);
    std::atomic<std::size_t> next{0};
    std::mutex failures_mutex;
    std::vector<std::string> failures;
    std::map<int, std::size_t> statuses;  // printed: the corpus reaches the analyses, not only the reader
    const auto send = [&] {
      auto c = mutant_client();
      for (std::size_t i = next++; i < all.size(); i = next++) {
        const Mutant& m = all[i];
        auto r = c->Post(ep.path.c_str(), m.body, "application/json");
        const std::string verdict = judge(r, m);
        {
          std::lock_guard<std::mutex> lock(failures_mutex);
          ++statuses[r ? r->status : 0];
          if (!verdict.empty()) failures.push_back(m.what + ": " + verdict);
        }
        if (r && r->status == 202 && r->has_header("Location"))  // a job: its acceptance is judged
          c->Delete(r->get_header_value("Location").c_str());
        if (!r) c = mutant_client();
      }
    };
    std::vector<std::thread> clients;
    for (int k = 0; k < 4; ++k) clients.emplace_back(send);
    for (auto& t : clients) t.join();
    for (const std::string& f : failures) ADD_FAILURE() << ep.path << ", " << f;
    std::cout << ep.path << ": " << all.size() << " mutants, by status:";
    for (const auto& [status, n] : statuses) std::cout << " " << status << " x" << n;
    std::cout << std::endl;
    EXPECT_GT(statuses[200] + statuses[202], 0u) << ep.path << ": no mutant reached the analysis";
    EXPECT_GT(statuses[422], 0u) << ep.path;
    sent += all.size();
    auto live = server_->client().Get("/livez");
    ASSERT_TRUE(live) << "the server died during " << ep.path;
  }
  EXPECT_GT(sent, 1000u);
}

// One request with the header `h: v`: a sync POST, an async one (Prefer: respond-async, where
// an odd Idempotency-Key used to store a job that every later GET /v1/jobs failed on), or a GET.
struct HeaderRequest {
  std::string method, path;
  bool async = false;
};

std::string header_request(const HeaderRequest& q, const std::string& h, const std::string& v, const std::string& body) {
  std::string head = q.method + " " + q.path + " HTTP/1.1\r\nHost: x\r\n" + h + ": " + v + "\r\n";
  if (q.async && h != "Prefer") head += "Prefer: respond-async\r\n";
  if (q.method != "POST") return head + "\r\n";
  return head + "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

TEST_F(Mutation, EveryHeaderWithOddValuesIsAProblemNamingItOrAnAnswer) {
  const std::string body = short_case().dump();
  const std::vector<std::string> headers = {"Accept", "Content-Type", "Prefer", "Idempotency-Key", "X-Request-Id",
                                            "Authorization", "Content-Encoding", "Expect", "Range", "Connection",
                                            "Cookie", "Host", "User-Agent", "Accept-Units"};
  const std::vector<std::string> values = {"\xff", "", "a\x01" "b", std::string(5000, 'x'), "*/*;q=NaN",
                                           "application/json;charset=\xc3\x28", "\xed\xa0\x80", "=", ";;;,,,"};
  const std::vector<HeaderRequest> requests = {
      {"POST", "/v1/resonance"}, {"POST", "/v1/resonance", true}, {"GET", "/v1/jobs"}, {"GET", "/livez"}};
  std::map<int, std::size_t> statuses;
  for (const HeaderRequest& q : requests) {
    for (const std::string& h : headers) {
      for (const std::string& v : values) {
        RawConnection c(server_->port());
        ASSERT_TRUE(c.connected());
        c.send(header_request(q, h, v, body));
        const std::string reply = c.read_reply(40000ms);
        const int status = status_of(reply);
        ++statuses[status];
        const std::string what = q.method + " " + q.path + (q.async ? " async" : "") + ", " + h + ": ";
        EXPECT_TRUE(status == 200 || status == 202 || (status >= 400 && status < 500)) << what << reply.substr(0, 300);
        if (status >= 400) {
          const json p = json::parse(body_of(reply), nullptr, false);
          ASSERT_TRUE(p.is_object()) << what << reply.substr(0, 300);
          EXPECT_FALSE(p.value("request_id", "").empty()) << what << reply.substr(0, 300);
          EXPECT_GE(p.value("detail", "").size(), 8u) << what << reply.substr(0, 300);
        }
        if (status == 202) {  // its acceptance is judged; the work is not needed
          const std::string location = "/v1/jobs/" + json::parse(body_of(reply), nullptr, false).value("id", "");
          server_->client().Delete(location.c_str());
        }
      }
      auto live = server_->client().Get("/livez");
      ASSERT_TRUE(live) << "the server died on header " << h;
      // Nothing invalid was stored: the job list still renders.
      auto jobs = server_->client().Get("/v1/jobs");
      ASSERT_TRUE(jobs);
      EXPECT_EQ(jobs->status, 200) << "after " << q.path << " with odd " << h << ": " << jobs->body.substr(0, 300);
    }
  }
  std::cout << "headers, by status:";
  for (const auto& [status, n] : statuses) std::cout << " " << status << " x" << n;
  std::cout << std::endl;
  EXPECT_GT(statuses[202], 0u);  // the async form was accepted where its headers were valid
}

}  // namespace
}  // namespace rollres::testing

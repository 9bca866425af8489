// `rollres check DESIGN.json [--junit FILE] [--output FILE] [--quiet] [--server URL [--token-file FILE]]`
//
// Runs POST /v1/checks, in-process through the same facade as the server (api::run), or on a
// running server (--server) as a job, so that no synchronous limit stops it; prints the result JSON on standard output and a PASS/FAIL table
// on standard error, and writes JUnit XML (one testcase per criterion) for the CI system on
// every exit: a design that cannot be judged is one failed testcase saying why.
#include "server/cli_check.hpp"

#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "api/checks.hpp"
#include "api/dispatch.hpp"

namespace rollres::server {
namespace {

using json = nlohmann::json;

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) std::cerr << "rollres check: cannot write " << path << "\n";
  return static_cast<bool>(out);
}

bool read_input(const std::string& path, std::string* text) {
  std::stringstream body;
  if (path == "-") {
    body << std::cin.rdbuf();
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    body << in.rdbuf();
  }
  *text = body.str();
  return true;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

// The token of a token file written as the server's --auth-token-file is: the first line
// that is neither blank nor a '#' comment, without its surrounding blanks. Empty when none.
std::string first_token(const std::string& text) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t a = line.find_first_not_of(" \t\r");
    if (a == std::string::npos || line[a] == '#') continue;
    return line.substr(a, line.find_last_not_of(" \t\r") + 1 - a);
  }
  return "";
}

// The finished job at `location` (a 202's Location): polled at the pace its Retry-After asks
// (1 s, at most 10 s), then its result, or the problem of a failed job, as the server gives it.
api::Reply await_job(httplib::Client& cli, const httplib::Headers& headers, const std::string& location) {
  for (;;) {
    const auto j = cli.Get(location.c_str(), headers);
    if (!j) return {503, "text/plain", "no answer about the check's job " + location + " (" + httplib::to_string(j.error()) + ")"};
    const json job = json::parse(j->body, nullptr, false);
    if (j->status != 200 || !job.is_object()) return {j->status, j->get_header_value("Content-Type"), j->body};
    const std::string state = job.value("state", "");
    if (state == "succeeded" || state == "failed" || state == "cancelled") {
      const std::string result = job.value("/links/result"_json_pointer, location + "/result");
      const auto r = cli.Get(result.c_str(), headers);
      if (!r) return {503, "text/plain", "no answer with the check's result " + result + " (" + httplib::to_string(r.error()) + ")"};
      return {r->status, r->get_header_value("Content-Type"), r->body};
    }
    const int wait_s = std::clamp(std::atoi(j->get_header_value("Retry-After").c_str()), 1, 10);
    std::this_thread::sleep_for(std::chrono::seconds(wait_s));
  }
}

// POST /v1/checks on a running server, as a job (Prefer: respond-async): a check may run
// longer than the server's synchronous limit (an envelope, a Monte Carlo). A transport failure
// is a 503-like reply of our own; an unusable token file a 400-like one (a usage error, exit 2).
api::Reply post_to_server(const CheckOptions& o, const std::string& body) {
  std::string text, token;
  if (!o.token_file.empty()) {
    if (!read_input(o.token_file, &text)) return {400, "text/plain", "cannot read the token file " + o.token_file};
    token = first_token(text);
    if (token.empty()) return {400, "text/plain", "the token file " + o.token_file + " holds no token"};
  }
  httplib::Client cli(o.server);
  cli.set_connection_timeout(10);
  cli.set_read_timeout(3600);
  httplib::Headers headers{{"Accept", "application/json"}};
  if (!token.empty()) headers.emplace("Authorization", "Bearer " + token);
  httplib::Headers post = headers;
  post.emplace("Prefer", "respond-async");
  const auto r = cli.Post("/v1/checks", post, body, "application/json");
  if (!r) return {503, "text/plain", "no answer from " + o.server + " (" + httplib::to_string(r.error()) + ")"};
  if (r->status == 202 && r->has_header("Location")) return await_job(cli, headers, r->get_header_value("Location"));
  return {r->status, r->get_header_value("Content-Type"), r->body};
}

// The problem of a rejected design as one line per offending field.
std::string problem_text(const api::Reply& reply) {
  const json p = json::parse(reply.body, nullptr, false);
  if (!p.is_object()) return std::to_string(reply.status) + ": " + trim(reply.body);
  std::string out = std::to_string(reply.status) + " " + p.value("title", "") + ": " + p.value("detail", "");
  for (const auto& e : p.value("errors", json::array()))
    out += "\n  " + e.value("pointer", "") + ": " + e.value("detail", "");
  return out;
}

}  // namespace

bool write_check_junit_error(const std::string& junit_path, const std::string& design, const std::string& message) {
  if (junit_path.empty()) return true;
  const json result = {{"criteria",
                        {{{"name", "the design can be checked"}, {"kind", "design"}, {"status", "fail"},
                          {"message", message}}}}};
  return write_file(junit_path, api::checks::junit_xml(result, design.empty() || design == "-" ? "design" : design));
}

int run_check(const CheckOptions& o) {
  const std::string suite = o.design == "-" ? "design" : o.design;
  std::string body;
  if (!read_input(o.design, &body)) {
    std::cerr << "rollres check: cannot read " << o.design << "\n";
    write_check_junit_error(o.junit, o.design, "cannot read " + o.design);
    return 2;
  }
  const api::Reply reply = o.server.empty() ? api::run("checks", body, api::Format::json) : post_to_server(o, body);
  if (reply.status == 200 || reply.content_type.rfind("application/", 0) == 0) {
    if (!o.output.empty()) {
      if (!write_file(o.output, reply.body + "\n")) return 2;
    } else {
      std::cout << reply.body << "\n";
    }
  }
  if (reply.status != 200) {
    // An invalid design (4xx: the problem names every offending field), or no server answer.
    const std::string why = problem_text(reply);
    const bool refused = reply.status == 401 || reply.status == 403;  // the token, not the design
    std::cerr << "rollres check: " << suite
              << (refused ? " was not checked, the server refused the request: "
                          : reply.status < 500 ? " is not a valid design: " : " was not checked: ")
              << why << "\n";
    write_check_junit_error(o.junit, o.design, why);
    return reply.status < 500 ? 2 : 1;
  }
  const json result = json::parse(reply.body, nullptr, false);
  if (!result.is_object() || !result.contains("criteria")) {
    write_check_junit_error(o.junit, o.design, "the server's answer is not a checks result");
    return 1;
  }
  if (!o.quiet) std::cerr << api::checks::text_summary(result);
  if (!o.junit.empty() && !write_file(o.junit, api::checks::junit_xml(result, suite))) return 2;
  return result.value("passed", false) ? 0 : 1;
}

}  // namespace rollres::server

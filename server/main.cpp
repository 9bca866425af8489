// rollres: `serve` starts the service; `worker` runs job shards from a shared store; `run
// ANALYSIS FILE` runs one analysis offline; `check DESIGN` gates a design; `import
// openrocket FILE.ork` makes a case of a design; `health` asks a running server's /livez.
// Parsed by CLI11: each command has its own --help, each
// option its environment variable, and the exit status is 0 pass, 1 fail, 2 usage or
// invalid input, for every command.
//
// A new command is one add_<name>() below that registers a CLI11 subcommand whose
// callback stores its exit status in `exit_code`.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "api/dispatch.hpp"
#include "api/import_openrocket.hpp"
#include "server/cli_check.hpp"
#include "server/cli_health.hpp"
#include "server/config.hpp"
#include "server/serve.hpp"
#include "server/worker.hpp"

namespace {

using rollres::api::Format;

constexpr int kExitUsage = 2;

std::string analysis_list() {
  std::string out = "analyses:";
  for (const auto& a : rollres::api::analyses()) out += " " + a.name;
  return out;
}

// Every flag of server/config.cpp on `sub`, with its environment variable; the values go
// back to parse_config() (flags override the environment, which overrides the defaults).
std::shared_ptr<std::vector<std::string>> add_config_options(CLI::App* sub) {
  auto args = std::make_shared<std::vector<std::string>>();
  for (const rollres::server::ConfigFlag& f : rollres::server::config_flags()) {
    if (f.switch_only) {
      sub->add_flag_function(
             f.flag, [args, flag = f.flag](std::int64_t n) { if (n > 0) args->push_back(flag + "=1"); }, f.help)
          ->envname(f.env);
      continue;
    }
    sub->add_option_function<std::string>(
           f.flag,
           [args, flag = f.flag](const std::string& v) {
             if (!v.empty()) args->push_back(flag + "=" + v);  // an empty variable is unset, as in parse_config
           },
           f.help)
        ->envname(f.env)
        ->type_name("VALUE");
  }
  return args;
}

// `rollres serve`: the HTTP API and the /ui page.
void add_serve(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand("serve", "serve the HTTP API and the /ui page until SIGTERM or SIGINT");
  auto args = add_config_options(sub);
  sub->footer("exit status: 0 after a SIGTERM drain, 1 the data directory or port cannot be used, 2 a bad flag");
  sub->callback([args, &exit_code] { exit_code = rollres::server::run_serve(*args); });
}

// `rollres worker`: job shards from a shared (PostgreSQL) store, without HTTP.
void add_worker(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand(
      "worker", "run job shards from a shared PostgreSQL store (--store), without serving HTTP, until SIGTERM");
  auto args = add_config_options(sub);
  sub->footer("exit status: 0 after a SIGTERM drain, 1 the store cannot be used, 2 a bad flag or an SQLite store");
  sub->callback([args, &exit_code] { exit_code = rollres::server::run_worker(*args); });
}

struct RunOptions {
  std::string analysis, file, format = "json", output;
};

const std::map<std::string, Format>& formats() {
  static const std::map<std::string, Format> m{
      {"json", Format::json}, {"csv", Format::csv}, {"svg", Format::svg}, {"png", Format::png}, {"pdf", Format::pdf}};
  return m;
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

// The same facade call as the server. Exit 0 for a result, 2 for a rejected request (the
// problem+json is the output), 1 when the analysis could not be computed (5xx).
int run_analysis(const RunOptions& o) {
  std::string body;
  if (!read_input(o.file, &body)) {
    std::cerr << "rollres run: cannot read " << o.file << "\n";
    return kExitUsage;
  }
  const rollres::api::Reply r = rollres::api::run(o.analysis, body, formats().at(o.format));
  const bool text = r.content_type.rfind("image/png", 0) != 0 && r.content_type.rfind("application/pdf", 0) != 0;
  std::ofstream file;
  if (!o.output.empty()) {
    file.open(o.output, std::ios::binary);
    if (!file) {
      std::cerr << "rollres run: cannot write " << o.output << "\n";
      return kExitUsage;
    }
  }
  std::ostream& out = o.output.empty() ? std::cout : file;
  out << r.body;
  if (text && !r.body.empty() && r.body.back() != '\n') out << "\n";
  if (r.status >= 400) std::cerr << "rollres run: the request was rejected (" << r.status << ")\n";
  return r.status < 400 ? 0 : r.status < 500 ? kExitUsage : 1;
}

void add_run(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand("run", "run one analysis offline, through the same facade as the server");
  auto o = std::make_shared<RunOptions>();
  std::vector<std::string> names, format_names;
  for (const auto& a : rollres::api::analyses()) names.push_back(a.name);
  for (const auto& [name, format] : formats()) format_names.push_back(name);
  sub->add_option("analysis", o->analysis, "the analysis to run")
      ->required()
      ->check(CLI::IsMember(names))
      ->type_name("ANALYSIS");
  sub->add_option("file", o->file, "the request (a case with its options), or - for standard input")
      ->required()
      ->type_name("FILE");
  sub->add_option("--format,-f", o->format, "the output format")
      ->envname("ROLLRES_FORMAT")
      ->check(CLI::IsMember(format_names))
      ->capture_default_str()
      ->type_name("FORMAT");
  sub->add_option("--output,-o", o->output, "write the output to this file instead of standard output")
      ->type_name("FILE");
  sub->footer(analysis_list() +
              "\nexit status: 0 a result, 1 the analysis could not be computed, 2 usage or an invalid request "
              "(its problem+json is the output)");
  sub->callback([o, &exit_code] { exit_code = run_analysis(*o); });
}

void add_check(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand("check", "check a design against its criteria (for CI), with a JUnit report");
  auto o = std::make_shared<rollres::server::CheckOptions>();
  sub->add_option("design", o->design,
                  "a case plus \"criteria\" (docs/ci-example.md, POST /v1/checks in openapi.yaml), or - for standard input")
      ->required()
      ->type_name("FILE");
  sub->add_option("--junit", o->junit, "write JUnit XML here, one testcase per criterion, on every exit")
      ->envname("ROLLRES_CHECK_JUNIT")
      ->type_name("FILE");
  sub->add_option("--output,-o", o->output, "write the result JSON here instead of standard output")->type_name("FILE");
  sub->add_flag("--quiet,-q", o->quiet, "no PASS/FAIL table on standard error");
  sub->add_option("--server", o->server, "check on this running server (http://host:port) instead of in-process")
      ->envname("ROLLRES_SERVER")
      ->type_name("URL");
  sub->add_option("--token-file", o->token_file, "a file holding the server's bearer token (with --server)")
      ->envname("ROLLRES_TOKEN_FILE")
      ->type_name("FILE");
  sub->footer("exit status: 0 every criterion passed, 1 a criterion failed or was unavailable (or no server answer), "
              "2 usage, an unreadable file or an invalid design");
  sub->callback([o, &exit_code] { exit_code = rollres::server::run_check(*o); });
}

struct ImportCommand {
  std::string design, motor, output;
  bool case_only = false;
  rollres::api::ImportOptions options;
};

// The same facade call as POST /v1/import/openrocket. Exit 0 for a case, 2 for a rejected
// file (the problem+json is the output), 1 when the import failed (5xx).
int run_import(const ImportCommand& o) {
  std::string design, motor;
  if (!read_input(o.design, &design)) {
    std::cerr << "rollres import: cannot read " << o.design << "\n";
    return kExitUsage;
  }
  if (!o.motor.empty() && !read_input(o.motor, &motor)) {
    std::cerr << "rollres import: cannot read " << o.motor << "\n";
    return kExitUsage;
  }
  rollres::api::ImportInput in;
  in.design = design;
  in.motor = motor;
  in.design_name = o.design.substr(o.design.find_last_of('/') + 1);
  in.motor_name = o.motor.substr(o.motor.find_last_of('/') + 1);
  const rollres::api::Reply r = rollres::api::import_openrocket(in, o.options);
  std::string body = r.body;
  if (r.status < 400) {
    const nlohmann::json result = nlohmann::json::parse(r.body);
    for (const auto& w : result.at("warnings"))
      std::cerr << "warning: " << w.at("code").get<std::string>() << ": " << w.at("message").get<std::string>() << "\n";
    for (const auto& t : result.at("to_complete"))
      std::cerr << "to complete: " << t.at("pointer").get<std::string>() << ": " << t.at("why").get<std::string>() << "\n";
    if (o.case_only) body = result.at("case").dump(2);
  }
  std::ofstream file;
  if (!o.output.empty()) {
    file.open(o.output, std::ios::binary);
    if (!file) {
      std::cerr << "rollres import: cannot write " << o.output << "\n";
      return kExitUsage;
    }
  }
  std::ostream& out = o.output.empty() ? std::cout : file;
  out << body << "\n";
  if (r.status >= 400) std::cerr << "rollres import: the design was rejected (" << r.status << ")\n";
  return r.status < 400 ? 0 : r.status < 500 ? kExitUsage : 1;
}

void add_import(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand("import", "make a rollres case of a design from another tool");
  sub->require_subcommand(1);
  CLI::App* ork = sub->add_subcommand("openrocket", "an OpenRocket design (.ork), as POST /v1/import/openrocket does");
  auto o = std::make_shared<ImportCommand>();
  ork->add_option("design", o->design, "the .ork file, or - for standard input")->required()->type_name("FILE.ork");
  ork->add_option("--motor,-m", o->motor, "a RASP motor file (.eng): the trajectory is generated with it when the design "
                                          "holds no flight data")
      ->type_name("FILE.eng");
  ork->add_option("--simulation", o->options.simulation, "the simulation whose flight data is the trajectory (default: the "
                                                         "default motor configuration's)")
      ->type_name("NAME");
  ork->add_option("--trajectory", o->options.trajectory, "where the trajectory comes from")
      ->check(CLI::IsMember({"auto", "flight_data", "generate"}))
      ->capture_default_str();
  ork->add_option("--stages-attached", o->options.stages_attached, "the flight phase: this many fore stages still attached "
                                                                   "(0: all, from the launch)")
      ->capture_default_str();
  ork->add_option("--roll-model", o->options.roll_model, "the estimate's roll model")
      ->check(CLI::IsMember({"strip_theory", "openrocket_like"}))
      ->capture_default_str();
  ork->add_flag("--case-only", o->case_only, "write only the case (the `case` member), ready for `rollres run`");
  ork->add_option("--output,-o", o->output, "write the output to this file instead of standard output")->type_name("FILE");
  ork->footer("warnings and what the case still needs go to standard error.\n"
              "exit status: 0 a case, 1 the import failed, 2 usage or a rejected file (its problem+json is the output)");
  ork->callback([o, &exit_code] { exit_code = run_import(*o); });
}

// `rollres health`: the container's HEALTHCHECK (GET /livez of a running server).
void add_health(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand("health", "ask a running server's /livez (the container's HEALTHCHECK)");
  auto url = std::make_shared<std::string>(rollres::server::default_health_url());
  auto timeout_s = std::make_shared<int>(5);
  sub->add_option("--url", *url, "what to ask")->envname("ROLLRES_HEALTH_URL")->capture_default_str()->type_name("URL");
  sub->add_option("--timeout-s", *timeout_s, "connection and read timeout")->check(CLI::Range(1, 600))->capture_default_str();
  sub->footer("exit status: 0 the server answered 200, 1 it did not, 2 usage");
  sub->callback([url, timeout_s, &exit_code] { exit_code = rollres::server::run_health(*url, *timeout_s); });
}

// A usage error of `check` still leaves the JUnit file the CI report step looks for.
void junit_for_usage_error(CLI::App& app, const std::string& message) {
  CLI::App* check = app.get_subcommand("check");
  if (!check->parsed()) return;
  const std::string junit = check->get_option("--junit")->as<std::string>();
  const std::string design = check->get_option("design")->count() ? check->get_option("design")->as<std::string>() : "";
  rollres::server::write_check_junit_error(junit, design, "usage: " + message);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rollres " + rollres::api::version() +
                   ": roll resonance and roll lock-in of sounding rockets, as a service and a command-line tool",
               "rollres"};
  app.set_version_flag("--version", "rollres " + rollres::api::version());
  app.require_subcommand(1);
  app.footer(analysis_list() + "\n`rollres COMMAND --help` describes each command.");
  int exit_code = 0;
  add_serve(app, exit_code);
  add_worker(app, exit_code);
  add_run(app, exit_code);
  add_check(app, exit_code);
  add_import(app, exit_code);
  add_health(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    if (code == 0) return 0;  // --help, --version
    junit_for_usage_error(app, e.what());
    return kExitUsage;
  }
  return exit_code;
}

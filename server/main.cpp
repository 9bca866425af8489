// rollres: `serve` starts the service; `run ANALYSIS FILE` runs one analysis offline.
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "api/dispatch.hpp"
#include "server/cli_check.hpp"
#include "server/config.hpp"
#include "server/serve.hpp"

namespace {

int usage(std::ostream& out, int code) {
  out << "usage: rollres serve [--host H] [--port P] [--data-dir DIR] [--workers N]\n"
         "       rollres run ANALYSIS FILE|- [--format json|csv|svg]\n"
         "       rollres check DESIGN.json [--junit FILE] [--output FILE] [--quiet]\n"
         "       rollres --version | --help\n"
         "\nanalyses:";
  for (const auto& a : rollres::api::analyses()) out << " " << a.name;
  out << "\n\nserve options (each also an environment variable):\n" << rollres::server::config_help();
  return code;
}

// rollres run ANALYSIS FILE|- [--format json|csv|svg]: the same facade call as the server.
// Exit 0 for a result, 1 for a rejected request (the problem+json goes to stdout), 2 for misuse.
int run(int argc, char** argv) {
  if (argc < 4) return usage(std::cerr, 2);
  const std::string analysis = argv[2], file = argv[3];
  rollres::api::Format format = rollres::api::Format::json;
  for (int i = 4; i < argc; ++i) {
    const std::string a = argv[i];
    std::string value;
    if (a == "--format" && i + 1 < argc) value = argv[++i];
    else if (a.rfind("--format=", 0) == 0) value = a.substr(9);
    else {
      std::cerr << "rollres run: unknown argument '" << a << "'\n";
      return usage(std::cerr, 2);
    }
    if (value == "json") format = rollres::api::Format::json;
    else if (value == "csv") format = rollres::api::Format::csv;
    else if (value == "svg") format = rollres::api::Format::svg;
    else {
      std::cerr << "rollres run: --format must be json, csv or svg, not '" << value << "'\n";
      return 2;
    }
  }
  std::stringstream body;
  if (file == "-") {
    body << std::cin.rdbuf();
  } else {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      std::cerr << "rollres: cannot read " << file << "\n";
      return 2;
    }
    body << in.rdbuf();
  }
  const rollres::api::Reply r = rollres::api::run(analysis, body.str(), format);
  std::cout << r.body;
  if (!r.body.empty() && r.body.back() != '\n') std::cout << "\n";
  return r.status < 400 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage(std::cerr, 2);
  const std::string cmd = argv[1];
  if (cmd == "--version") {
    std::cout << "rollres " << rollres::api::version() << "\n";
    return 0;
  }
  if (cmd == "--help" || cmd == "-h") return usage(std::cout, 0);
  for (int i = 2; i < argc; ++i)  // `rollres serve --help` and the like
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") return usage(std::cout, 0);
  if (cmd == "run") return run(argc, argv);
  const std::vector<std::string> rest(argv + 2, argv + argc);
  if (cmd == "serve") return rollres::server::run_serve(rest);
  if (cmd == "check") return rollres::server::run_check_command(rest);
  return usage(std::cerr, 2);
}

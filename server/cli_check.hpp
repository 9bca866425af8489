// `rollres check DESIGN.json`: the command-line design check (owned by the UI work). Its
// flags are parsed by server/main.cpp (CLI11); this runs the check they describe.
#pragma once

#include <string>

namespace rollres::server {

struct CheckOptions {
  std::string design;      // a file, or "-" for standard input
  std::string junit;       // --junit FILE (ROLLRES_CHECK_JUNIT): written on every exit
  std::string output;      // --output FILE: the result JSON there instead of standard output
  bool quiet = false;      // --quiet: no PASS/FAIL table on standard error
  std::string server;      // --server URL (ROLLRES_SERVER): POST /v1/checks there, not in-process
  std::string token_file;  // --token-file FILE (ROLLRES_TOKEN_FILE): its bearer token, for --server
};

// Exit status: 0 every criterion passed; 1 a criterion failed or was unavailable, or the
// server could not answer; 2 an unreadable file or an invalid design (the problem is printed,
// and is the JUnit file's one failed test case).
int run_check(const CheckOptions& options);

// The JUnit file of a check that could not judge the design (usage error, unreadable or
// invalid design): one failed test case carrying `message`. Returns false when it cannot be written.
bool write_check_junit_error(const std::string& junit_path, const std::string& design, const std::string& message);

}  // namespace rollres::server

// server/log.hpp: lines from many threads share standard error and none is split by
// another (Engines/Jobs.AFailingShardFailsTheJobWithAProblem once read a job's failure line
// cut in two by an access line, when the jobs wrote theirs piecewise through std::cerr).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/log.hpp"

namespace rollres::server {
namespace {

// Runs `body` with file descriptor 2 sent to a temporary file; returns what it wrote.
template <class F>
std::string captured_stderr(F&& body) {
  char path[] = "/tmp/rollres-log-test-XXXXXX";
  const int fd = mkstemp(path);
  EXPECT_GE(fd, 0);
  std::fflush(stderr);
  const int saved = dup(2);
  dup2(fd, 2);
  body();
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  close(fd);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(path);
  return text.str();
}

TEST(Logs, NotesAndJsonLinesFromManyThreadsAreNeverSplit) {
  constexpr int kThreads = 4, kLines = 2000;
  const std::string text = captured_stderr([] {
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([t] {
        for (int i = 0; i < kLines; ++i) {
          log_note("rollres: job " + std::to_string(t) + " shard " + std::to_string(i) + " failed: as asked");
          log_access({"GET", "/v1/jobs/" + std::to_string(t), "r" + std::to_string(i), 200, 10, 0.001});
        }
      });
    for (auto& th : threads) th.join();
  });
  std::istringstream lines(text);
  std::string line;
  int notes = 0, json_lines = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("rollres: job ", 0) == 0) {
      ++notes;
      EXPECT_NE(line.find(" failed: as asked"), std::string::npos) << line;
      EXPECT_EQ(line.find('{'), std::string::npos) << line;
    } else {
      ++json_lines;
      EXPECT_TRUE(nlohmann::json::accept(line)) << line;
    }
  }
  EXPECT_EQ(notes, kThreads * kLines);
  EXPECT_EQ(json_lines, kThreads * kLines);
}

}  // namespace
}  // namespace rollres::server

#include "server/log.hpp"

#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace rollres::server {
namespace {

struct Logs {
  std::mutex mutex;
  std::shared_ptr<spdlog::logger> access, errors, notes;
};

Logs& logs() {
  static Logs l;
  return l;
}

std::shared_ptr<spdlog::logger> make_logger(const char* name, spdlog::sink_ptr sink) {
  auto logger = std::make_shared<spdlog::logger>(name, std::move(sink));
  // {"ts": UTC with milliseconds, then the members written by the caller}
  logger->set_pattern(R"({"ts":"%Y-%m-%dT%H:%M:%S.%eZ",%v})", spdlog::pattern_time_type::utc);
  logger->flush_on(spdlog::level::info);
  return logger;
}

std::shared_ptr<spdlog::logger> get(bool access) {
  Logs& l = logs();
  std::lock_guard<std::mutex> lock(l.mutex);
  if (!l.errors) l.errors = make_logger("errors", std::make_shared<spdlog::sinks::stderr_sink_mt>());
  if (!l.access) l.access = make_logger("access", std::make_shared<spdlog::sinks::stderr_sink_mt>());
  return access ? l.access : l.errors;
}

// stderr_sink_mt: spdlog's console sinks share one lock, so a note and a JSON line never mix.
std::shared_ptr<spdlog::logger> notes() {
  Logs& l = logs();
  std::lock_guard<std::mutex> lock(l.mutex);
  if (!l.notes) {
    l.notes = std::make_shared<spdlog::logger>("notes", std::make_shared<spdlog::sinks::stderr_sink_mt>());
    l.notes->set_pattern("%v");
    l.notes->flush_on(spdlog::level::info);
  }
  return l.notes;
}

// The members of a line, without braces (the pattern adds the timestamp and the braces).
std::string members(const nlohmann::json& j) {
  const std::string s = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return s.size() >= 2 ? s.substr(1, s.size() - 2) : std::string();
}

}  // namespace

void configure_logs(const std::string& access_log) {
  spdlog::sink_ptr sink;
  if (access_log.empty() || access_log == "stderr") sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  else if (access_log == "off") sink = std::make_shared<spdlog::sinks::null_sink_mt>();
  else {
    try {
      sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(access_log);
    } catch (const spdlog::spdlog_ex& e) {
      throw std::runtime_error("cannot open the access log '" + access_log + "': " + e.what());
    }
  }
  auto logger = make_logger("access", std::move(sink));
  if (access_log == "off") logger->set_level(spdlog::level::off);  // log_access() then builds no line
  std::lock_guard<std::mutex> lock(logs().mutex);
  logs().access = std::move(logger);
}

void log_access(const AccessRecord& r) {
  try {
    const std::shared_ptr<spdlog::logger> logger = get(true);
    if (!logger->should_log(spdlog::level::info)) return;
    nlohmann::json j = {{"level", "info"},     {"log", "access"},       {"method", r.method},
                        {"path", r.path},      {"status", r.status},    {"bytes", r.bytes},
                        {"duration_ms", std::round(r.seconds * 1e6) / 1e3}, {"request_id", r.request_id}};
    logger->info(members(j));
  } catch (...) {
  }
}

void log_error(const std::string& request_id, const std::string& detail) {
  try {
    nlohmann::json j = {{"level", "error"}, {"request_id", request_id}, {"detail", detail}};
    get(false)->error(members(j));
  } catch (...) {
  }
}

void log_note(const std::string& line) {
  try {
    notes()->info(line);
  } catch (...) {
  }
}

}  // namespace rollres::server

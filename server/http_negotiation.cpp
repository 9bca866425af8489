#include "server/http_negotiation.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <vector>

namespace rollres::server {
namespace {

std::string lower_trim(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t at = s.find(sep, start);
    out.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return out;
    start = at + 1;
  }
}

std::optional<api::Format> format_of(const std::string& media) {
  if (media == "application/json" || media == "application/*" || media == "*/*" || media == "*")
    return api::Format::json;
  if (media == "text/csv" || media == "text/*") return api::Format::csv;
  if (media == "image/svg+xml" || media == "image/*") return api::Format::svg;
  if (media == "image/png") return api::Format::png;
  if (media == "application/pdf") return api::Format::pdf;
  return std::nullopt;
}

}  // namespace

std::optional<api::Format> negotiate(const std::string& accept) {
  if (lower_trim(accept).empty()) return api::Format::json;
  std::optional<api::Format> best;
  double best_q = 0.0;
  for (const std::string& item : split(accept, ',')) {
    const std::vector<std::string> parts = split(item, ';');
    const auto f = format_of(lower_trim(parts[0]));
    double q = 1.0;
    for (std::size_t i = 1; i < parts.size(); ++i) {
      const std::string p = lower_trim(parts[i]);
      if (p.rfind("q=", 0) == 0) q = std::strtod(p.c_str() + 2, nullptr);
    }
    if (f && q > best_q) {
      best = f;
      best_q = q;
    }
  }
  return best;
}

bool json_content_type(const std::string& content_type) {
  const std::string media = lower_trim(split(content_type, ';')[0]);
  if (media.empty() || media == "application/json" || media == "application/x-www-form-urlencoded") return true;
  return media.size() > 5 && media.compare(media.size() - 5, 5, "+json") == 0;
}

bool prefers_async(const std::string& prefer) {
  for (const std::string& item : split(prefer, ','))
    if (lower_trim(split(item, ';')[0]) == "respond-async") return true;
  return false;
}

}  // namespace rollres::server

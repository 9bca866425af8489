#include "server/http_negotiation.hpp"

#include <cstdlib>
#include <string_view>

namespace rollres::server {
namespace {

// Header values are parsed in place: no copy per list item (a header may be 16 KiB of
// commas). Case is folded in ASCII, as HTTP's tokens are.
using std::string_view;

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

string_view trim(string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// Whether s, case folded, is `lowercase`.
bool is(string_view s, string_view lowercase) {
  if (s.size() != lowercase.size()) return false;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (lower(s[i]) != lowercase[i]) return false;
  return true;
}

bool starts_with(string_view s, string_view lowercase) {
  return s.size() >= lowercase.size() && is(s.substr(0, lowercase.size()), lowercase);
}

// The item of a `sep`-separated list that starts at `from`; `from` moves past it
// (string_view::npos after the last one).
string_view next_item(string_view s, std::size_t& from, char sep) {
  const std::size_t at = s.find(sep, from);
  const string_view item = s.substr(from, at == string_view::npos ? string_view::npos : at - from);
  from = at == string_view::npos ? string_view::npos : at + 1;
  return item;
}

string_view first_item(string_view s, char sep) { return s.substr(0, s.find(sep)); }

std::optional<api::Format> format_of(string_view media) {
  if (is(media, "application/json") || is(media, "application/*") || is(media, "*/*") || is(media, "*"))
    return api::Format::json;
  if (is(media, "text/csv") || is(media, "text/*")) return api::Format::csv;
  if (is(media, "image/svg+xml") || is(media, "image/*")) return api::Format::svg;
  if (is(media, "image/png")) return api::Format::png;
  if (is(media, "application/pdf")) return api::Format::pdf;
  return std::nullopt;
}

// An item's q parameter (1 when it has none; the last one when several).
double quality(string_view item) {
  double q = 1.0;
  std::size_t from = item.find(';');
  if (from == string_view::npos) return q;
  ++from;
  while (from != string_view::npos) {
    const string_view p = trim(next_item(item, from, ';'));
    if (starts_with(p, "q=")) q = std::strtod(std::string(p.substr(2)).c_str(), nullptr);
  }
  return q;
}

}  // namespace

std::optional<api::Format> negotiate(const std::string& accept) {
  if (trim(accept).empty()) return api::Format::json;
  std::optional<api::Format> best;
  double best_q = 0.0;
  for (std::size_t from = 0; from != string_view::npos;) {
    const string_view item = next_item(accept, from, ',');
    const auto f = format_of(trim(first_item(item, ';')));
    if (!f) continue;
    const double q = quality(item);
    if (q > best_q) {
      best = f;
      best_q = q;
    }
  }
  return best;
}

bool json_content_type(const std::string& content_type) {
  const string_view media = trim(first_item(content_type, ';'));
  if (media.empty() || is(media, "application/json") || is(media, "application/x-www-form-urlencoded")) return true;
  return media.size() > 5 && is(media.substr(media.size() - 5), "+json");
}

bool prefers_async(const std::string& prefer) {
  for (std::size_t from = 0; from != string_view::npos;)
    if (is(trim(first_item(next_item(prefer, from, ','), ';')), "respond-async")) return true;
  return false;
}

}  // namespace rollres::server

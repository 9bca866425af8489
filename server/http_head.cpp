#include "server/http_head.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

#include "api/utf8.hpp"

namespace rollres::server {
namespace {

// RFC 9110 section 5.6.2: token characters.
bool is_tchar(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (std::isalnum(u)) return true;
  return std::string_view("!#$%&'*+-.^_`|~").find(c) != std::string_view::npos;
}
bool is_token(std::string_view s) { return !s.empty() && std::all_of(s.begin(), s.end(), is_tchar); }

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return std::tolower(x) == std::tolower(y); });
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

HeadVerdict refuse(HeadVerdict v, int status, std::string detail, std::string header = "") {
  v.status = status;
  v.detail = std::move(detail);
  v.header = std::move(header);
  return v;
}

// Splits the head into CRLF-terminated lines (without the final blank line); false when a
// bare CR or LF appears.
bool split_lines(std::string_view head, std::vector<std::string_view>& lines) {
  std::size_t at = 0;
  while (at < head.size()) {
    const std::size_t lf = head.find('\n', at);
    if (lf == std::string_view::npos || lf == at || head[lf - 1] != '\r') return false;
    const std::string_view line = head.substr(at, lf - 1 - at);
    if (line.find('\r') != std::string_view::npos) return false;
    lines.push_back(line);
    at = lf + 1;
  }
  return true;
}

HeadVerdict check_request_line(std::string_view line, const HeadLimits& limits) {
  HeadVerdict v;
  const std::size_t sp1 = line.find(' ');
  const std::size_t sp2 = sp1 == std::string_view::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp2 == std::string_view::npos || line.find(' ', sp2 + 1) != std::string_view::npos)
    return refuse(v, 400, "the request line must be 'METHOD target HTTP/1.1'");
  const std::string_view method = line.substr(0, sp1), target = line.substr(sp1 + 1, sp2 - sp1 - 1),
                         version = line.substr(sp2 + 1);
  v.method = api::printable(method, 16);
  v.target = api::printable(target, 200);
  if (!is_token(method)) return refuse(v, 400, "the method is not an HTTP token");
  if (target.size() > limits.max_target_bytes)
    return refuse(v, 414, "the request target has " + std::to_string(target.size()) + " bytes; the limit is " +
                              std::to_string(limits.max_target_bytes));
  const bool visible = std::all_of(target.begin(), target.end(), [](char c) { return c > 0x20 && c < 0x7F; });
  if (target.empty() || !visible)
    return refuse(v, 400, "the request target must be visible ASCII (percent-encode other bytes)");
  if (version != "HTTP/1.1" && version != "HTTP/1.0")
    return refuse(v, 400, "the protocol version must be HTTP/1.1 or HTTP/1.0");
  return v;
}

// Content-Length: digits only, every occurrence equal (RFC 9112 section 6.3).
bool read_content_length(std::string_view value, std::uint64_t& out) {
  if (value.empty() || value.size() > 19) return false;
  std::uint64_t x = 0;
  for (char c : value) {
    if (c < '0' || c > '9') return false;
    x = x * 10 + static_cast<std::uint64_t>(c - '0');
  }
  out = x;
  return true;
}

struct Framing {
  bool has_length = false, has_chunked = false;
  std::uint64_t length = 0;
};

HeadVerdict check_field(HeadVerdict v, std::string_view line, Framing& f) {
  if (line.front() == ' ' || line.front() == '\t') return refuse(v, 400, "obsolete line folding is not accepted");
  const std::size_t colon = line.find(':');
  const std::string_view name = colon == std::string_view::npos ? std::string_view() : line.substr(0, colon);
  if (!is_token(name)) return refuse(v, 400, "a header field name is not an HTTP token: '" + api::printable(line, 40) + "'");
  const std::string field(name);
  const std::string_view value = trim(line.substr(colon + 1));
  if (const auto bad = api::first_invalid_utf8(value))
    return refuse(v, 400, "the " + field + " header is not valid UTF-8 (byte " + std::to_string(*bad) + " of its value)",
                  field);
  if (std::any_of(value.begin(), value.end(), [](char c) { return (c >= 0 && c < 0x20 && c != '\t') || c == 0x7F; }))
    return refuse(v, 400, "the " + field + " header holds a control character", field);
  if (iequals(name, "Content-Length")) {
    std::uint64_t n = 0;
    if (!read_content_length(value, n) || (f.has_length && n != f.length))
      return refuse(v, 400, "Content-Length '" + api::printable(value, 40) + "' is not one non-negative integer",
                    "Content-Length");
    f.has_length = true;
    f.length = n;
  } else if (iequals(name, "Transfer-Encoding")) {
    if (f.has_chunked || !iequals(value, "chunked"))
      return refuse(v, 400, "Transfer-Encoding '" + api::printable(value, 40) +
                                "' is not supported: only chunked is (compression goes in Content-Encoding)",
                    "Transfer-Encoding");
    f.has_chunked = true;
  }
  return v;
}

}  // namespace

std::size_t head_length(std::string_view buffer) {
  std::size_t start = 0;
  while (buffer.compare(start, 2, "\r\n") == 0) start += 2;  // empty lines before the request line
  const std::size_t end = buffer.find("\r\n\r\n", start);
  return end == std::string_view::npos ? end : end + 4;
}

std::string without_field(std::string_view head, std::string_view name) {
  std::string out;
  bool dropped = false;
  for (std::size_t at = 0; at < head.size();) {
    const std::size_t lf = head.find('\n', at);
    const std::size_t end = lf == std::string_view::npos ? head.size() : lf + 1;
    const std::string_view line = head.substr(at, end - at);
    const std::size_t colon = line.find(':');
    // A field name is a token; in the request line a space comes before any ':'.
    const bool drop = colon != std::string_view::npos && iequals(line.substr(0, colon), name);
    if (drop) dropped = true;
    else out += line;
    at = end;
  }
  return dropped ? out : std::string(head);
}

HeadVerdict check_head(std::string_view head, const HeadLimits& limits) {
  HeadVerdict v;
  if (head.size() > limits.max_header_bytes)
    return refuse(v, 431, "the request head has " + std::to_string(head.size()) + " bytes; the limit is " +
                              std::to_string(limits.max_header_bytes));
  while (head.compare(0, 2, "\r\n") == 0) head.remove_prefix(2);
  std::vector<std::string_view> lines;
  if (head.size() < 4 || !split_lines(head.substr(0, head.size() - 2), lines) || lines.empty())
    return refuse(v, 400, "every line of the request head must end with CRLF");
  v = check_request_line(lines.front(), limits);
  if (v.status != 0) return v;
  if (lines.size() - 1 > limits.max_headers)
    return refuse(v, 431, "the request has " + std::to_string(lines.size() - 1) + " header fields; the limit is " +
                              std::to_string(limits.max_headers));
  Framing f;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    v = check_field(std::move(v), lines[i], f);
    if (v.status != 0) return v;
  }
  if (f.has_chunked && f.has_length)
    return refuse(v, 400, "a request cannot have both Content-Length and Transfer-Encoding", "Transfer-Encoding");
  if (f.has_chunked && lines.front().substr(lines.front().size() - 8) == "HTTP/1.0")
    return refuse(v, 400, "HTTP/1.0 has no chunked transfer coding", "Transfer-Encoding");
  if (f.has_length && f.length > limits.max_body_bytes)
    return refuse(v, 413, "the request body is " + std::to_string(f.length) + " bytes; the limit is " +
                              std::to_string(limits.max_body_bytes) + " bytes (--max-body-bytes)",
                  "Content-Length");
  if (!f.has_chunked && !f.has_length && (v.method == "POST" || v.method == "PUT" || v.method == "PATCH"))
    return refuse(v, 411, "a " + v.method + " needs a Content-Length or Transfer-Encoding: chunked");
  v.framing = f.has_chunked ? BodyFraming::chunked : f.has_length ? BodyFraming::length : BodyFraming::none;
  v.content_length = f.length;
  return v;
}

}  // namespace rollres::server

// The framing guard: what the connection layer checks in a request's head (request line and
// header fields, as bytes) before httplib parses it. It answers what httplib 0.11 would get
// wrong: oversized heads and too many fields (431), an unusable Content-Length or
// Transfer-Encoding (400, at once, instead of waiting for a body that never ends), a
// declared body over the limit (413 before it is read), a body without a length (411), and
// header values that are not UTF-8 text (400, so that no header can poison a log or a reply).
// Pure: no I/O, no state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace rollres::server {

struct HeadLimits {
  std::size_t max_header_bytes = 16384;  // request line, fields and the blank line
  std::size_t max_headers = 100;         // header fields
  std::size_t max_target_bytes = 8192;   // the request target (414 past it)
  std::size_t max_body_bytes = 8u << 20;
};

enum class BodyFraming { none, length, chunked };

struct HeadVerdict {
  int status = 0;              // 0: the head is acceptable; otherwise answer this and close
  std::string detail;          // why, when refused (printable UTF-8)
  std::string header;          // the header field at fault, if one is
  BodyFraming framing = BodyFraming::none;
  std::uint64_t content_length = 0;
  std::string method, target;  // as far as they could be read (printable), for the log
};

// The length of the head at the front of `buffer`, up to and including its blank line
// (CRLF CRLF); npos when it is not complete yet. Empty lines before the request line
// (RFC 9112 section 2.2) count as part of the head.
std::size_t head_length(std::string_view buffer);

// Checks a complete head, as found by head_length.
HeadVerdict check_head(std::string_view head, const HeadLimits& limits);

// The head without its fields named `name` (case-insensitive), for a head that check_head
// accepted (CRLF lines, token names); the head itself when it has none. The connection layer
// drops Range this way before httplib reads the head: RFC 9110 section 14.2 lets a server
// ignore Range, so every reply is whole and a malformed Range is no error (httplib would
// slice a valid one's reply and answer 416 to an invalid one before routing).
std::string without_field(std::string_view head, std::string_view name);

}  // namespace rollres::server

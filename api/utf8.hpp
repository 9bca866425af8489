// UTF-8 validity (RFC 3629): what every text the service reads or writes must be. Request
// bodies, header values, paths and keys are checked with it before they reach a parser, a
// log or the store; nothing else in the service decides what valid UTF-8 is.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace rollres::api {

// The offset of the first byte that does not belong to a well-formed UTF-8 sequence
// (overlong forms, surrogates and code points past U+10FFFF are ill-formed); nullopt when
// the whole text is valid.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);
inline bool valid_utf8(std::string_view text) { return !first_invalid_utf8(text).has_value(); }

// `text` cut to at most `max_bytes` bytes at a character boundary, with invalid bytes and
// control characters replaced by '?': safe to quote in a sentence, a log line or a header.
std::string printable(std::string_view text, std::size_t max_bytes = 80);

}  // namespace rollres::api

#include "api/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "api/utf8.hpp"
#include "core/format.hpp"

namespace rollres::api {
namespace {

constexpr const char* kNonFiniteMarker = "\x01rollres-nonfinite\x01";

std::string num(double v) { return core::format_number(v, 10); }

const char* type_name(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    default: return "a number";
  }
}

// Replaces bare NaN, Infinity and -Infinity tokens outside strings with a marker string.
std::string mark_non_finite(std::string_view in, bool* changed) {
  std::string out;
  out.reserve(in.size());
  bool in_string = false;
  *changed = false;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const char c = in[i];
    if (in_string) {
      out.push_back(c);
      if (c == '\\' && i + 1 < in.size()) out.push_back(in[++i]);
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
      out.push_back(c);
      continue;
    }
    for (const char* tok : {"-Infinity", "Infinity", "NaN"}) {
      const std::size_t n = std::char_traits<char>::length(tok);
      if (in.substr(i, n) == tok) {
        out += "\"\\u0001rollres-nonfinite\\u0001";  // JSON text of kNonFiniteMarker
        out += tok;
        out += '"';
        i += n - 1;
        *changed = true;
        goto next;
      }
    }
    out.push_back(c);
  next:;
  }
  return out;
}

bool is_marker(const json& v) {
  return v.is_string() && v.get_ref<const std::string&>().rfind(kNonFiniteMarker, 0) == 0;
}

// Where a parse stopped: the JSON Pointer of the value being read (or, in a key, of the
// object that holds it). A SAX pass over the text, run only to explain an error.
struct Location {
  std::string pointer;
  bool in_key = false;
};

class PointerTracker {
 public:
  using string_t = json::string_t;
  bool null() { return value(); }
  bool boolean(bool) { return value(); }
  bool number_integer(json::number_integer_t) { return value(); }
  bool number_unsigned(json::number_unsigned_t) { return value(); }
  bool number_float(json::number_float_t, const string_t&) { return value(); }
  bool string(string_t&) { return value(); }
  bool binary(json::binary_t&) { return value(); }
  bool start_object(std::size_t) { return open(false); }
  bool start_array(std::size_t) { return open(true); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(string_t& k) {
    if (!frames_.empty()) {
      frames_.back().key = k;
      frames_.back().have_key = true;
    }
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) { return false; }

  Location location() const {
    Location at;
    for (const Frame& f : frames_) {
      if (f.array) at.pointer += "/" + std::to_string(f.index);
      else if (f.have_key) at.pointer += "/" + escape_pointer(f.key);
      else at.in_key = &f == &frames_.back();
    }
    return at;
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;
    std::string key;
    bool have_key = false;
  };
  bool value() {
    if (frames_.empty()) return true;
    Frame& f = frames_.back();
    if (f.array) ++f.index;
    else f.have_key = false;
    return true;
  }
  bool open(bool array) {
    frames_.push_back({array, 0, {}, false});
    return true;
  }
  bool close() {
    if (!frames_.empty()) frames_.pop_back();
    return value();
  }
  std::vector<Frame> frames_;
};

Location locate(std::string_view text) {
  PointerTracker tracker;
  json::sax_parse(text.begin(), text.end(), &tracker, json::input_format_t::json, false);
  return tracker.location();
}

// The offset of the bracket that opens level max_depth + 1, outside strings; nullopt when
// the text never nests that deep.
std::optional<std::size_t> too_deep(std::string_view text, std::size_t max_depth) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

std::string quoted(const std::string& pointer) { return pointer.empty() ? "the top level" : pointer; }

std::string hex_byte(char c) {
  static const char* digits = "0123456789abcdef";
  const auto b = static_cast<unsigned char>(c);
  return {digits[b >> 4], digits[b & 0xF]};
}

// A syntax error with the byte where the parser stopped and the pointer of the value it
// was reading. nlohmann's message is kept without its prefix, shortened and made printable.
ApiError syntax_error(std::string_view body, const json::parse_error& e) {
  const std::size_t byte = e.byte > 0 ? e.byte - 1 : 0;  // e.byte counts from 1
  const Location at = locate(body.substr(0, std::min(body.size(), e.byte)));
  std::string reason = e.what();
  if (const auto colon = reason.find(": "); colon != std::string::npos) reason = reason.substr(colon + 2);
  const std::string sentence = "is not valid JSON at byte " + std::to_string(byte) + ": " + printable(reason, 160);
  return ApiError(ErrorCode::malformed_json, "the body " + sentence + " (in " + quoted(at.pointer) + ")",
                  {{at.pointer, sentence}});
}

}  // namespace

std::string escape_pointer(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

json parse_request(std::string_view body) {
  if (body.size() > Limits::kMaxBodyBytes)
    throw ApiError(ErrorCode::payload_too_large, "the body has " + std::to_string(body.size()) +
                                                     " bytes; the limit is " + std::to_string(Limits::kMaxBodyBytes));
  if (const auto bad = first_invalid_utf8(body)) {
    const Location at = locate(body.substr(0, *bad));
    const std::string where = at.in_key ? "a key in " + quoted(at.pointer) : "the string at " + quoted(at.pointer);
    const std::string what = "is not valid UTF-8 at byte " + std::to_string(*bad) + " (0x" + hex_byte(body[*bad]) +
                             (at.in_key ? ", in a key)" : ")");
    throw ApiError(ErrorCode::malformed_json, "the body is not valid UTF-8: byte " + std::to_string(*bad) + " in " + where,
                   {{at.pointer, what}});
  }
  if (const auto deep = too_deep(body, Limits::kMaxDepth)) {
    const Location at = locate(body.substr(0, *deep));
    const std::string what = "nests arrays and objects deeper than " + std::to_string(Limits::kMaxDepth) +
                             " levels (at byte " + std::to_string(*deep) + ")";
    throw ApiError(ErrorCode::malformed_json, "the body " + what, {{at.pointer, what}});
  }
  try {
    return json::parse(body);
  } catch (const json::parse_error& first) {
    bool changed = false;
    const std::string marked = mark_non_finite(body, &changed);
    if (changed) {
      try {
        return json::parse(marked);
      } catch (const json::exception&) {
      }
    }
    throw syntax_error(body, first);
  } catch (const json::exception& e) {
    // e.g. a number too large for a double
    throw ApiError(ErrorCode::malformed_json, std::string("the body is not valid JSON: ") + printable(e.what(), 200),
                   {{"", "is not valid JSON"}});
  }
}

void Errors::add(std::string pointer, const OutOfBounds& b) {
  list_.push_back({std::move(pointer), describe(b), "pointer", b});
}

std::string describe(const OutOfBounds& b, double unit_in_si) {
  std::string s = std::string("must be ") + b.relation + " " + num(b.limit / unit_in_si) + ", is " + num(b.value / unit_in_si);
  return b.rule ? s + ": " + b.rule : s;
}

void Errors::throw_if_any(const std::string& what) const {
  if (list_.empty()) return;
  // A part read by two readers (the whole case, then an analysis's own) reports a broken
  // rule twice: each is listed once, and at most kMaxListedErrors of them.
  std::vector<FieldError> unique;
  std::unordered_set<std::string> seen;
  std::size_t total = 0;
  for (const FieldError& e : list_) {
    if (!seen.insert(e.pointer + '\n' + e.detail).second) continue;
    ++total;
    if (unique.size() < Limits::kMaxListedErrors) unique.push_back(e);
  }
  std::string detail = what + ": " + unique.front().pointer + " " + unique.front().detail;
  if (total > 1) detail += " (and " + std::to_string(total - 1) + " more)";
  if (total > unique.size()) detail += "; the first " + std::to_string(unique.size()) + " are listed";
  throw ApiError(ErrorCode::invalid_case, detail, std::move(unique));
}

const json& Reader::empty_object() {
  static const json e = json::object();
  return e;
}

Reader::Reader(const json& j, std::string pointer, Errors& errors) : ptr_(std::move(pointer)), err_(&errors) {
  if (j.is_object()) obj_ = &j;
  else err_->add(ptr_.empty() ? "" : ptr_, std::string("must be an object, is ") + type_name(j));
}

Reader::Reader(Reader&& o) noexcept
    : obj_(o.obj_), ptr_(std::move(o.ptr_)), err_(o.err_), seen_(std::move(o.seen_)), finished_(o.finished_) {
  o.finished_ = true;
}

Reader::~Reader() { finish(); }

void Reader::finish() {
  if (finished_) return;
  finished_ = true;
  if (!obj_) return;
  for (auto it = obj_->begin(); it != obj_->end(); ++it)
    if (std::find(seen_.begin(), seen_.end(), it.key()) == seen_.end())
      err_->add(ptr_ + "/" + escape_pointer(it.key()), "is not a known field here");
}

bool Reader::has(const char* key) const { return obj_ && obj_->contains(key) && !(*obj_)[key].is_null(); }

const json* Reader::get(const char* key) {
  seen_.emplace_back(key);
  if (!obj_) return nullptr;
  auto it = obj_->find(key);
  if (it == obj_->end() || it->is_null()) return nullptr;
  return &*it;
}

bool Reader::check_number(const json& v, const std::string& p, Range r, double* out) {
  if (is_marker(v)) {
    err_->add(p, "must be a finite number, is " + v.get<std::string>().substr(std::char_traits<char>::length(kNonFiniteMarker)));
    return false;
  }
  if (!v.is_number()) {
    err_->add(p, std::string("must be a number, is ") + type_name(v));
    return false;
  }
  const double x = v.get<double>();
  if (!std::isfinite(x)) {
    err_->add(p, "must be a finite number");
    return false;
  }
  if (const std::optional<core::Breach> b = r.bound.breach(x)) {
    err_->add(p, OutOfBounds{x, b->limit, b->relation, r.rule});
    return false;
  }
  *out = x;
  return true;
}

double Reader::number(const char* key, Range r) {
  const json* v = get(key);
  if (!v) {
    if (obj_) err_->add(child(key), "is required");
    return 0.0;
  }
  double x = 0.0;
  check_number(*v, child(key), r, &x);
  return x;
}

double Reader::number(const char* key, double fallback, Range r) {
  const json* v = get(key);
  if (!v) return fallback;
  double x = fallback;
  check_number(*v, child(key), r, &x);
  return x;
}

std::optional<double> Reader::optional_number(const char* key, Range r) {
  const json* v = get(key);
  if (!v) return std::nullopt;
  double x = 0.0;
  if (!check_number(*v, child(key), r, &x)) return std::nullopt;
  return x;
}

long Reader::integer(const char* key, long fallback, long lo, long hi) {
  const json* v = get(key);
  if (!v) return fallback;
  if (!v->is_number_integer() && !(v->is_number_float() && std::floor(v->get<double>()) == v->get<double>())) {
    err_->add(child(key), std::string("must be an integer, is ") + (v->is_number() ? "a fraction" : type_name(*v)));
    return fallback;
  }
  const double x = v->get<double>();
  if (x < double(lo) || x > double(hi)) {
    err_->add(child(key), "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", is " + num(x));
    return fallback;
  }
  return static_cast<long>(x);
}

bool Reader::boolean(const char* key, bool fallback) {
  const json* v = get(key);
  if (!v) return fallback;
  if (!v->is_boolean()) {
    err_->add(child(key), std::string("must be true or false, is ") + type_name(*v));
    return fallback;
  }
  return v->get<bool>();
}

std::string Reader::string(const char* key, std::string fallback, std::initializer_list<const char*> allowed) {
  const json* v = get(key);
  if (!v) return fallback;
  if (!v->is_string() || is_marker(*v)) {
    err_->add(child(key), std::string("must be a string, is ") + type_name(*v));
    return fallback;
  }
  std::string s = v->get<std::string>();
  if (allowed.size() > 0) {
    bool found = false;
    std::string list;
    for (const char* a : allowed) {
      found = found || s == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!found) {
      err_->add(child(key), "must be one of " + list + "; is \"" + s.substr(0, 80) + "\"");
      return fallback;
    }
  }
  return s;
}

std::optional<std::string> Reader::optional_string(const char* key, std::size_t max_len) {
  const json* v = get(key);
  if (!v) return std::nullopt;
  if (!v->is_string() || is_marker(*v)) {
    err_->add(child(key), std::string("must be a string, is ") + type_name(*v));
    return std::nullopt;
  }
  std::string s = v->get<std::string>();
  if (s.size() > max_len) {
    err_->add(child(key), "must be at most " + std::to_string(max_len) + " characters, has " + std::to_string(s.size()));
    return std::nullopt;
  }
  return s;
}

const json* Reader::array(const char* key, bool required, std::size_t max_size) {
  const json* v = get(key);
  if (!v) {
    if (required && obj_) err_->add(child(key), "is required");
    return nullptr;
  }
  if (!v->is_array()) {
    err_->add(child(key), std::string("must be an array, is ") + type_name(*v));
    return nullptr;
  }
  if (v->size() > max_size) {
    err_->add(child(key), "has " + std::to_string(v->size()) + " entries; the limit is " + std::to_string(max_size));
    return nullptr;
  }
  return v;
}

std::vector<double> Reader::numbers(const char* key, std::size_t min_size, Range r, std::size_t max_size) {
  std::vector<double> out;
  const json* v = array(key, min_size > 0, max_size);
  if (!v) return out;
  if (v->size() < min_size) {
    err_->add(child(key), v->empty() ? "is empty; it needs at least " + std::to_string(min_size) + " values"
                                     : "needs at least " + std::to_string(min_size) + " values, has " + std::to_string(v->size()));
    return out;
  }
  out.reserve(v->size());
  const std::string p = child(key);
  for (std::size_t i = 0; i < v->size(); ++i) {
    double x = 0.0;
    if (!check_number((*v)[i], p + "/" + std::to_string(i), r, &x)) {
      out.clear();
      return out;  // one error per array is enough
    }
    out.push_back(x);
  }
  return out;
}

const json* Reader::raw(const char* key) { return get(key); }

Reader Reader::object(const char* key, bool required) {
  const json* v = get(key);
  if (!v) {
    if (required && obj_) err_->add(child(key), "is required");
    Reader r(empty_object(), child(key), *err_);
    if (required) r.obj_ = nullptr;  // its fields are not reported missing one by one
    return r;
  }
  return Reader(*v, child(key), *err_);
}

}  // namespace rollres::api

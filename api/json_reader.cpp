#include "api/json_reader.hpp"

#include <algorithm>
#include <cmath>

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
    throw ApiError(ErrorCode::malformed_json, first.what());
  } catch (const json::exception& e) {
    // e.g. a number too large for a double
    throw ApiError(ErrorCode::malformed_json, e.what());
  }
}

void Errors::throw_if_any(const std::string& what) const {
  if (list_.empty()) return;
  std::string detail = what + ": " + list_.front().pointer + " " + list_.front().detail;
  if (list_.size() > 1) detail += " (and " + std::to_string(list_.size() - 1) + " more)";
  throw ApiError(ErrorCode::invalid_case, detail, list_);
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
  const std::string why = r.rule ? std::string(": ") + r.rule : std::string();
  if (r.lo_open ? !(x > r.lo) : x < r.lo) {
    err_->add(p, "must be " + std::string(r.lo_open ? "> " : ">= ") + num(r.lo) + ", is " + num(x) + why);
    return false;
  }
  if (x > r.hi) {
    err_->add(p, "must be <= " + num(r.hi) + ", is " + num(x) + why);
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

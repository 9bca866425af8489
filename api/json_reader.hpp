// Strict reading of request JSON: every field is read through a Reader, which knows its
// JSON Pointer, rejects unknown keys and wrong types, and collects every error so that one
// 422 names all offending fields. Internal to api/.
#pragma once

#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/errors.hpp"
#include "core/rule.hpp"

namespace rollres::api {

using json = nlohmann::json;

// Documented request limits (openapi.yaml, info.description).
struct Limits {
  static constexpr std::size_t kMaxTablePoints = 20000;   // any one table
  static constexpr std::size_t kMaxBodyBytes = 8u << 20;  // 8 MiB request body
  static constexpr std::size_t kMaxDepth = 64;            // nesting of arrays and objects
  static constexpr std::size_t kMaxListedErrors = 100;    // in one 422 (the detail counts them all)
};

// Parses request text: valid UTF-8 (a 400 naming the byte and the pointer otherwise), nested
// at most Limits::kMaxDepth deep (deeper input would exhaust a thread's stack in the
// recursive walks that follow). Bare NaN / Infinity tokens (which Python's json.dumps writes) are
// not JSON; they are read as markers so the field that holds one gets a 422 with its
// pointer rather than the whole body a 400. Throws ApiError(malformed_json) otherwise.
json parse_request(std::string_view body);

class Errors {
 public:
  void add(std::string pointer, std::string detail) { list_.push_back({std::move(pointer), std::move(detail)}); }
  // A number outside its Range: the sentence of describe(b), and b itself.
  void add(std::string pointer, const OutOfBounds& b);
  bool empty() const { return list_.empty(); }
  const std::vector<FieldError>& list() const { return list_; }
  // Throws ApiError(invalid_case) when any error was recorded.
  void throw_if_any(const std::string& what = "the request has invalid fields") const;

 private:
  std::vector<FieldError> list_;
};

// A number's admissible interval and why: the interval is a core::Bound (core/rule.hpp), the
// one statement of an interval's test that core's own validators use too.
struct Range {
  core::Bound bound;
  // Why the bounds are what they are, appended to the error ("must be <= 1e+07, is 9e+15:
  // <rule>"); api/physical_limits.hpp gives the physical ones. No dimensional figure in it:
  // a US case is told the bound and the value in its own units, the rule as it is.
  const char* rule = nullptr;
  static Range positive() { return {core::Bound::above(0.0)}; }
  static Range non_negative() { return {core::Bound::at_least(0.0)}; }
  static Range closed(double lo, double hi) { return {core::Bound::closed(lo, hi)}; }
  static Range above_to(double lo, double hi) { return {core::Bound::above_to(lo, hi)}; }  // (lo, hi]
  Range because(const char* why) const { return {bound, why}; }
};

class Reader {
 public:
  // Reads an object at `pointer`; a non-object is an error (and the reader reads nothing).
  Reader(const json& j, std::string pointer, Errors& errors);
  // Records unknown keys; called by the destructor if not called before.
  void finish();
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  Reader(Reader&&) noexcept;

  bool ok() const { return obj_ != nullptr; }
  bool has(const char* key) const;
  const std::string& pointer() const { return ptr_; }
  std::string child(const char* key) const { return ptr_ + "/" + key; }
  Errors& errors() const { return *err_; }

  // Required when no default is given. Missing optional numbers return the default.
  double number(const char* key, Range r = {});
  double number(const char* key, double fallback, Range r = {});
  std::optional<double> optional_number(const char* key, Range r = {});
  long integer(const char* key, long fallback, long lo, long hi);
  bool boolean(const char* key, bool fallback);
  std::string string(const char* key, std::string fallback, std::initializer_list<const char*> allowed = {});
  std::optional<std::string> optional_string(const char* key, std::size_t max_len = 200);
  // Arrays of numbers; min_size 0 makes a missing key an empty vector.
  std::vector<double> numbers(const char* key, std::size_t min_size = 1, Range r = {},
                              std::size_t max_size = Limits::kMaxTablePoints);
  // The raw member (marks it as read); nullptr when absent.
  const json* raw(const char* key);
  // A nested object; when absent and !required, a reader over an empty object.
  Reader object(const char* key, bool required = false);
  // An array member; nullptr when absent (error if required) or not an array.
  const json* array(const char* key, bool required, std::size_t max_size = Limits::kMaxTablePoints);
  // One number `v` at pointer `p` (an element of a table this reader walks itself): false,
  // with the error recorded, unless it is a finite number within `r`.
  bool check_number(const json& v, const std::string& p, Range r, double* out);

 private:
  const json* get(const char* key);
  static const json& empty_object();

  const json* obj_ = nullptr;
  std::string ptr_;
  Errors* err_;
  std::vector<std::string> seen_;
  bool finished_ = false;
};

// "must be <= 1e+07, is 9.007199255e+15: <rule>", the numbers divided by `unit_in_si` (the size
// of the client's unit in SI: 1 for an SI field, 47.88 for one in psf).
std::string describe(const OutOfBounds& b, double unit_in_si = 1.0);

// Pointer escaping for keys (RFC 6901).
std::string escape_pointer(const std::string& key);

}  // namespace rollres::api

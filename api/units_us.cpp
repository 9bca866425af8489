#include "api/units_us.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "api/units_table_data.hpp"

namespace rollres::api::units {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::vector<Rule> load_rules() {
  const json t = json::parse(units_table_json());
  const json& base = t.at("base");
  std::vector<Rule> out;
  for (const json& r : t.at("rules")) {
    double f = 1;
    for (const auto& [unit, power] : r.at("of").items()) f *= std::pow(base.at(unit).get<double>(), power.get<int>());
    out.push_back({r.at("si").get<std::string>(), r.at("us").get<std::string>(), f, r.at("what").get<std::string>()});
  }
  return out;
}

const std::vector<std::string>& coefficient_prefixes() {
  // Never destroyed (read by workers, which may run while exit() destroys statics).
  static const auto* p = new std::vector<std::string>(json::parse(units_table_json()).at("coefficient_prefixes"));
  return *p;
}

bool is_coefficient(const std::string& name) {
  for (const auto& p : coefficient_prefixes())
    if (name.rfind(p, 0) == 0) return true;
  return false;
}

// Deeper than any case's structure: the walks stop there (no deep input can exhaust the
// stack; the case reader rejects such a document at the pointer the user wrote).
constexpr int kMaxDepth = 64;

// Multiplies every number in v (a number, or arrays of them, nested) by f. Other values
// are left for the case reader to reject, at the pointer the user wrote.
void scale(json& v, double f, int depth = 0) {
  if (v.is_number()) v = v.get<double>() * f;
  else if (v.is_array() && depth < kMaxDepth)
    for (json& e : v) scale(e, f, depth + 1);
}

bool skipped(const std::string& key) { return key == "source"; }

// api/units_us.json "named_field": the member that names a field, and its members in that
// field's unit.
struct NamedField {
  std::string member;
  std::vector<std::string> in_its_unit;
};

const NamedField& named_field() {
  static const auto* n = [] {  // never destroyed, as above
    const json t = json::parse(units_table_json()).at("named_field");
    return new NamedField{t.at("member").get<std::string>(), t.at("in_its_unit").get<std::vector<std::string>>()};
  }();
  return *n;
}

// The keys of a name: a JSON Pointer's keys (as written, escapes kept), or the name itself.
std::vector<std::string> keys_of(const std::string& name) {
  if (name.empty() || name[0] != '/') return {name};
  std::vector<std::string> keys;
  for (std::size_t at = 1;;) {
    const std::size_t slash = name.find('/', at);
    keys.push_back(name.substr(at, slash == std::string::npos ? std::string::npos : slash - at));
    if (slash == std::string::npos) return keys;
    at = slash + 1;
  }
}

// The name with every key through `rename`.
template <class F>
std::string map_keys(const std::string& name, F&& rename) {
  const bool pointer = !name.empty() && name[0] == '/';
  std::string out;
  for (const std::string& k : keys_of(name)) out += (pointer ? "/" : "") + rename(k);
  return out;
}

// The key that gives a name its unit: its last key that is not an array index.
std::optional<std::string> unit_key(const std::string& name) {
  const std::vector<std::string> keys = keys_of(name);
  for (auto k = keys.rbegin(); k != keys.rend(); ++k)
    if (k->empty() || k->find_first_not_of("0123456789") != std::string::npos) return *k;
  return std::nullopt;
}

// The member of an object that names a field, when it is a string.
const json* naming_member(const json& object) {
  const auto it = object.find(named_field().member);
  return it != object.end() && it->is_string() ? &*it : nullptr;
}

// The rule of a key spelled in US units (and not also an SI name), or nullptr.
const Rule* us_spelling(const std::string& key) { return si_rule(key) ? nullptr : us_rule(key); }

// Whether any key the walk would read is spelled in US units. An SI case without one needs
// no walk: the walk would rename nothing and find nothing to reject. Read only, no pointers.
bool has_us_spelling(const json& v, int depth = 0) {
  if (depth >= kMaxDepth) return false;
  if (v.is_array())
    return std::any_of(v.begin(), v.end(), [&](const json& e) { return has_us_spelling(e, depth + 1); });
  if (!v.is_object()) return false;
  for (const auto& [key, value] : v.items())
    if (!skipped(key) && (us_spelling(key) || has_us_spelling(value, depth + 1))) return true;
  if (const json* n = naming_member(v))
    for (const std::string& k : keys_of(n->get<std::string>()))
      if (us_spelling(k)) return true;
  return false;
}

struct Walk {
  Boundary& b;
  Errors& errors;

  void node(json& v, const std::string& si_ptr, const std::string& user_ptr, int depth = 0) {
    if (depth >= kMaxDepth) return;
    if (v.is_array()) {
      for (std::size_t i = 0; i < v.size(); ++i)
        node(v[i], si_ptr + "/" + std::to_string(i), user_ptr + "/" + std::to_string(i), depth + 1);
      return;
    }
    if (!v.is_object()) return;
    json out = json::object();
    for (auto& [key, value] : v.items()) {
      const std::string user = user_ptr + "/" + escape_pointer(key);
      if (skipped(key)) {
        out[key] = std::move(value);
        continue;
      }
      std::string si_key = key;
      if (b.input == System::us) si_key = from_us(key, value, user);
      else reject_us(key, user);
      const std::string si = si_ptr + "/" + escape_pointer(si_key);
      if (si_key != key) b.spelled.emplace_back(si, user);
      node(value, si, user, depth + 1);
      if (out.contains(si_key)) errors.add(user, "names the same field as another member of this object");
      out[si_key] = std::move(value);
    }
    named(out, user_ptr);
    v = std::move(out);
  }

  // A US case's field: its SI name, the value converted.
  std::string from_us(const std::string& key, json& value, const std::string& user) {
    const std::string s = key_to_si(key, user);
    if (s != key) scale(value, us_rule(key)->factor);
    return s;
  }

  // An object whose member names a field (api/units_us.json "named_field"): in a US case the
  // name spelled in SI and its values converted with it; in an SI case a US spelling rejected.
  void named(json& object, const std::string& user_ptr) {
    const json* n = naming_member(object);
    if (!n) return;
    const std::string name = n->get<std::string>(), user = user_ptr + "/" + escape_pointer(named_field().member);
    if (b.input != System::us) {
      for (const std::string& k : keys_of(name)) reject_us(k, user);
      return;
    }
    const std::string si = map_keys(name, [&](const std::string& k) { return key_to_si(k, user); });
    object[named_field().member] = si;
    if (const Rule* r = named_si_rule(si))
      for (const std::string& m : named_field().in_its_unit)
        if (object.contains(m)) scale(object[m], r->factor);
  }

  // A key's SI spelling in a US case; the key itself (with an error when it is spelled in SI
  // or is no US spelling) otherwise.
  std::string key_to_si(const std::string& key, const std::string& user) {
    if (const Rule* si = si_rule(key)) {
      errors.add(user, "an SI field in a US customary case (\"units\": \"us\"): write " + us_name(key, *si) + " (" +
                           si->what + " in " + unit_label(*si) + ")");
      return key;
    }
    const Rule* r = us_rule(key);
    if (!r) return key;
    const std::string s = si_name(key, *r);
    const Rule* back = si_rule(s);
    if (back != r) {
      errors.add(user, "not a US customary spelling: " + s + " is written " + us_name(s, *back) + " in a US case");
      return key;
    }
    return s;
  }

  // An SI case's field: a US spelling is a mixed-unit case.
  void reject_us(const std::string& key, const std::string& user) {
    if (const Rule* r = us_spelling(key))
      errors.add(user, "a US customary field in an SI case: declare \"units\": \"us\" at the top of the case, or write " +
                           si_name(key, *r));
  }

  static std::string unit_label(const Rule& r) { return r.us.substr(r.us.find_first_not_of('_')); }
};

// Every SI field in v renamed to its US spelling and converted, recursively.
void to_us(json& v, int depth = 0) {
  if (depth >= kMaxDepth) return;
  if (v.is_array()) {
    for (json& e : v) to_us(e, depth + 1);
    return;
  }
  if (!v.is_object()) return;
  json out = json::object();
  for (auto& [key, value] : v.items()) {
    std::string k = key;
    if (!skipped(key)) {
      if (const Rule* r = si_rule(key)) {
        scale(value, 1 / r->factor);
        k = us_name(key, *r);
      }
      to_us(value, depth + 1);
    }
    out[k] = std::move(value);
  }
  if (const json* n = naming_member(out)) {  // api/units_us.json "named_field"
    const std::string name = n->get<std::string>();
    if (const Rule* r = named_si_rule(name))
      for (const std::string& m : named_field().in_its_unit)
        if (out.contains(m)) scale(out[m], 1 / r->factor);
    out[named_field().member] = named_us_spelling(name);
  }
  v = std::move(out);
}

std::optional<System> read_system(const json& holder, const char* key, const std::string& pointer, Errors& errors) {
  if (!holder.is_object() || !holder.contains(key)) return std::nullopt;
  const json& v = holder.at(key);
  std::optional<System> s;
  if (v.is_string()) s = parse(v.get<std::string>());
  if (!s) errors.add(pointer, "must be \"si\" or \"us\"");
  return s;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"') quoted = !quoted;
    if (ch == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += ch;
    }
  }
  cells.push_back(cell);
  return cells;
}

// A header cell names a field, optionally with a component prefix ("fins 1 x_cp_m") and a
// qualifier ("dcg_req_m[gamma=0]"). Returns the rule and writes the US header.
const Rule* header_rule(const std::string& cell, std::string* us_cell) {
  const std::size_t bracket = std::min(cell.find('['), cell.size());
  const std::string head = cell.substr(0, bracket);
  const std::size_t space = head.rfind(' ');
  const std::size_t start = space == std::string::npos ? 0 : space + 1;
  const std::string field = head.substr(start);
  const Rule* r = named_si_rule(field);  // a field's name, or a pointer to one (an envelope's variable)
  if (r) *us_cell = head.substr(0, start) + named_us_spelling(field) + cell.substr(bracket);
  return r;
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

const std::vector<Rule>& rules() {
  static const auto* r = new std::vector<Rule>(load_rules());  // never destroyed, as above
  return *r;
}

const Rule* si_rule(const std::string& name) {
  if (is_coefficient(name)) return nullptr;
  for (const Rule& r : rules())
    if (name == r.si || ends_with(name, r.si)) return &r;
  return nullptr;
}

const Rule* us_rule(const std::string& name) {
  if (is_coefficient(name)) return nullptr;
  for (const Rule& r : rules())
    if (name == r.us || ends_with(name, r.us)) return &r;
  return nullptr;
}

std::string us_name(const std::string& si, const Rule& r) { return si.substr(0, si.size() - r.si.size()) + r.us; }
std::string si_name(const std::string& us, const Rule& r) { return us.substr(0, us.size() - r.us.size()) + r.si; }

const Rule* named_si_rule(const std::string& name) {
  const std::optional<std::string> k = unit_key(name);
  return k ? si_rule(*k) : nullptr;
}

std::string named_us_spelling(const std::string& name) {
  return map_keys(name, [](const std::string& k) {
    const Rule* r = si_rule(k);
    return r ? us_name(k, *r) : k;
  });
}

const char* name(System s) { return s == System::us ? "us" : "si"; }

std::optional<System> parse(const std::string& value) {
  std::string v;
  for (char c : value) v += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (v == "si") return System::si;
  if (v == "us") return System::us;
  return std::nullopt;
}

std::string Boundary::user_pointer(const std::string& si_pointer) const {
  const std::pair<std::string, std::string>* best = nullptr;
  for (const auto& p : spelled) {
    const std::string& s = p.first;
    const bool prefix = si_pointer.compare(0, s.size(), s) == 0 &&
                        (si_pointer.size() == s.size() || si_pointer[s.size()] == '/');
    if (prefix && (!best || s.size() > best->first.size())) best = &p;
  }
  return best ? best->second + si_pointer.substr(best->first.size()) : si_pointer;
}

namespace {

// The conversion rule of the field a pointer names (its last key; an element of a table
// takes its table's), or nullptr.
const Rule* rule_of_pointer(const std::string& pointer) {
  const std::optional<std::string> k = unit_key(pointer);
  return k ? us_rule(*k) : nullptr;
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

}  // namespace

// A bound the readers checked in SI is restated in the client's unit (value and limit
// divided by the unit's size in SI: the field's name says which); other sentences keep
// their SI figures and say so.
ApiError Boundary::as_spelled(const ApiError& e) const {
  if (spelled.empty()) return e;
  std::vector<FieldError> fields = e.errors();
  std::string detail = e.detail();
  for (FieldError& f : fields) {
    const std::string user = user_pointer(f.pointer);
    if (user == f.pointer) continue;
    const Rule* rule = f.bounds ? rule_of_pointer(user) : nullptr;
    const std::string restated = rule ? describe(*f.bounds, rule->factor) : f.detail + " (checked in SI, as " + f.pointer + ")";
    replace_all(detail, f.pointer + " " + f.detail, user + " " + restated);
    replace_all(detail, f.pointer, user);
    f.detail = restated;
    f.pointer = user;
  }
  return ApiError(e.code(), detail, fields);
}

Boundary case_to_si(json& request) {
  Boundary b;
  Errors errors;
  if (!request.is_object()) return b;
  const std::optional<System> in = read_system(request, "units", "/units", errors);
  json* options = request.contains("options") && request["options"].is_object() ? &request["options"] : nullptr;
  const std::optional<System> out = options ? read_system(*options, "units", "/options/units", errors) : std::nullopt;
  errors.throw_if_any();
  b.input = in.value_or(System::si);
  b.output = out.value_or(b.input);
  request.erase("units");
  if (options) options->erase("units");
  if (b.input == System::us || has_us_spelling(request)) Walk{b, errors}.node(request, "", "");
  errors.throw_if_any("the case mixes unit systems");
  return b;
}

void result_to_us(json& result) { to_us(result); }

std::string CsvToUs::line(const std::string& text) {
  std::vector<std::string> cells = split_csv_line(text);
  if (header_) {
    for (std::string& c : cells) {
      std::string us;
      const Rule* r = header_rule(c, &us);
      column_.push_back(r);
      if (r) c = us;
    }
    header_ = false;
  } else {
    for (std::size_t i = 0; i < cells.size() && i < column_.size(); ++i) {
      if (!column_[i] || cells[i].empty()) continue;
      char* end = nullptr;
      const double v = std::strtod(cells[i].c_str(), &end);
      if (end && *end == '\0') cells[i] = format_number(v / column_[i]->factor);
    }
  }
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
  out += '\n';
  return out;
}

std::string CsvToUs::lines(std::string_view csv) {
  std::string out;
  while (!csv.empty()) {
    const std::size_t end = csv.find('\n');
    out += line(std::string(csv.substr(0, end)));
    csv.remove_prefix(end == std::string_view::npos ? csv.size() : end + 1);
  }
  return out;
}

std::string csv_to_us(const std::string& csv) { return CsvToUs().lines(csv); }

}  // namespace rollres::api::units

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"

namespace rollres::api {

std::unique_ptr<Analysis> make_selftest_analysis();  // analysis_selftest.cpp: test-only

std::string Analysis::csv(const json&) const {
  throw ApiError(ErrorCode::not_acceptable, info().name + " has no CSV form; ask for application/json");
}
std::string Analysis::svg(const json&) const {
  throw ApiError(ErrorCode::not_acceptable, info().name + " has no SVG plot; ask for application/json");
}

const std::vector<std::unique_ptr<Analysis>>& registry() {
  // Never destroyed: a worker may still run an analysis while exit() destroys statics
  // (docs/architecture.md, "Threading model").
  static const auto* all = [] {
    auto* v = new std::vector<std::unique_ptr<Analysis>>;
    for (auto make : analysis_factories()) v->push_back(make());
    if (const char* e = std::getenv("ROLLRES_ENABLE_SELFTEST"); e && std::strcmp(e, "1") == 0) v->push_back(make_selftest_analysis());
    return v;
  }();
  return *all;
}

const Analysis* find(std::string_view key) {
  for (const auto& a : registry()) {
    const AnalysisInfo i = a->info();
    if (i.name == key || i.path == key) return a.get();
  }
  return nullptr;
}

const std::vector<AnalysisInfo>& analyses() {
  static const auto* all = [] {  // never destroyed, as registry()
    auto* v = new std::vector<AnalysisInfo>;
    for (const auto& a : registry()) v->push_back(a->info());
    return v;
  }();
  return *all;
}

const AnalysisInfo* find_analysis(std::string_view key) {
  const auto& all = analyses();
  auto it = std::find_if(all.begin(), all.end(), [&](const AnalysisInfo& i) { return i.name == key || i.path == key; });
  return it == all.end() ? nullptr : &*it;
}

}  // namespace rollres::api

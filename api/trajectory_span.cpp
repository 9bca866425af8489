#include "api/trajectory_span.hpp"

#include "core/rule.hpp"

namespace rollres::api {

void check_within_trajectory(Errors& errors, const std::string& pointer, double time_s, const core::Case& c) {
  const auto& t = c.trajectory.time_s;
  if (t.empty()) return;  // the case's own check reports an empty trajectory
  const core::TimeSpan span{t.front(), t.back()};
  if (!span.admits(time_s)) errors.add(pointer, span.violation(time_s));
}

void check_within_trajectory(Errors& errors, const std::string& pointer, const std::vector<double>& times_s,
                             const core::Case& c) {
  for (std::size_t i = 0; i < times_s.size(); ++i)
    check_within_trajectory(errors, pointer + "/" + std::to_string(i), times_s[i], c);
}

}  // namespace rollres::api

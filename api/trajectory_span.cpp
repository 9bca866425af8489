#include "api/trajectory_span.hpp"

#include "core/format.hpp"

namespace rollres::api {

void check_within_trajectory(Errors& errors, const std::string& pointer, double time_s, const core::Case& c) {
  const auto& t = c.trajectory.time_s;
  if (t.empty()) return;  // the case's own check reports an empty trajectory
  const double t_begin = t.front(), t_end = t.back();
  if (time_s >= t_begin && time_s <= t_end) return;
  errors.add(pointer, "must lie within the trajectory, which spans " + core::format_number(t_begin) + " to " +
                          core::format_number(t_end) + " s; is " + core::format_number(time_s));
}

void check_within_trajectory(Errors& errors, const std::string& pointer, const std::vector<double>& times_s,
                             const core::Case& c) {
  for (std::size_t i = 0; i < times_s.size(); ++i)
    check_within_trajectory(errors, pointer + "/" + std::to_string(i), times_s[i], c);
}

}  // namespace rollres::api

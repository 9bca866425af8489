// The one rule for a time that a request gives against its case's trajectory: it must lie
// within the trajectory's span [t_begin, t_end] (the span every time table is defined on,
// core::FlightModel), and the 422 names the span and the value. The rule and its sentence
// are core::TimeSpan (core/rule.hpp), which core's motion options use for t_start_s.
#pragma once

#include <string>
#include <vector>

#include "api/json_reader.hpp"
#include "core/case.hpp"

namespace rollres::api {

// Adds an error at `pointer` when time_s lies outside the trajectory of a case that validated.
void check_within_trajectory(Errors& errors, const std::string& pointer, double time_s, const core::Case& c);
// The same for each element, at `pointer`/i.
void check_within_trajectory(Errors& errors, const std::string& pointer, const std::vector<double>& times_s,
                             const core::Case& c);

}  // namespace rollres::api

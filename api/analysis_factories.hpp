// The list of analyses: one factory per analysis_<name>.cpp. Add a line to each list below
// when adding an analysis; the order is the order of openapi.yaml.
#pragma once

#include <memory>
#include <vector>

namespace rollres::api {

class Analysis;
using AnalysisFactory = std::unique_ptr<Analysis> (*)();

std::unique_ptr<Analysis> make_motion_analysis();
std::unique_ptr<Analysis> make_resonance_analysis();
std::unique_ptr<Analysis> make_cg_tolerance_analysis();
std::unique_ptr<Analysis> make_contours_analysis();
std::unique_ptr<Analysis> make_flex_analysis();
std::unique_ptr<Analysis> make_fins_stiffness_analysis();
std::unique_ptr<Analysis> make_trajectory_analysis();
std::unique_ptr<Analysis> make_aero_estimate_analysis();
std::unique_ptr<Analysis> make_checks_analysis();
std::unique_ptr<Analysis> make_lock_in_threshold_analysis();
std::unique_ptr<Analysis> make_monte_carlo_analysis();

inline std::vector<AnalysisFactory> analysis_factories() {
  return {make_motion_analysis,       make_resonance_analysis,  make_cg_tolerance_analysis,
          make_contours_analysis,     make_flex_analysis,       make_fins_stiffness_analysis,
          make_trajectory_analysis,   make_aero_estimate_analysis, make_checks_analysis,
          make_lock_in_threshold_analysis, make_monte_carlo_analysis};
}

}  // namespace rollres::api

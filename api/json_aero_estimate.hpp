// `"aero": {"estimate": {...}}` inside a case (docs/service.md, "Aerodynamics from
// geometry"): the linear columns and the body-lift tables of /v1/aero/estimate computed from
// vehicle.geometry when the case is read, so that an imported or hand-written geometry runs
// every analysis (the nonlinear paths included) without pasting a result. Internal to api/.
//
//   "aero": {"estimate": {"roll_model": ..., "interference": ..., "x_cg_m": ..., "altitude_m": ...,
//                         "nonlinear": "auto" | "on" | "off", "angles_deg": [...],
//                         "induced_roll": {"alpha_star_deg": ..., "c_li_peak": ...}},
//            "mach": [...],   optional: the grid (default /v1/aero/estimate's)
//            "c_a": [...],    optional, on that grid: else the drag estimate (0 without length_m)
//            "c_npa": [...]}  optional, on that grid: else 0
// The estimate fills c_n_alpha_per_rad, x_cp_m, c_l_delta_per_rad, c_lp and c_mq (about
// x_cg_m, by default the mean c.g. of the mass table, or of the generated stack); giving
// one of those beside `estimate` is a 422. With body lift (geometry.length_m, nonlinear
// "auto" or "on") it fills vehicle.nonlinear's c_n and c_m about the nose tip; with
// induced_roll, vehicle.nonlinear.c_li in the seed's shape. The case may add the other induced
// tables there, not an estimated one, nor another moment reference for an estimated c_m.
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "api/json_reader.hpp"
#include "core/barrowman.hpp"
#include "core/case.hpp"

namespace rollres::api {

// /v1/aero/estimate's default Mach grid.
const std::vector<double>& default_estimate_mach();
// options.roll_model ("strip_theory" | "openrocket_like").
core::RollModel read_roll_model(Reader& o);
// options.interference ("slender_body" | "barrowman").
core::Interference read_interference(Reader& o);
// The two model options above, read together (the estimate inside a case).
core::EstimateOptions read_estimate_model(Reader& o);
// options.induced_roll {"alpha_star_deg", "c_li_peak"}: the seed's induced-roll shape
// (core::induced_roll_table); nullopt when absent.
std::optional<core::InducedRollShape> read_induced_roll(Reader& o);
// options.angles_deg of the nonlinear tables (from 0, strictly increasing; default
// core::default_nonlinear_angles_rad()), in radians.
std::vector<double> read_table_angles(Reader& o);

// Called by read_vehicle when vehicle.aero has `estimate`: reads aero (the reader `aero`) and
// vehicle.geometry (through `vehicle`), and fills v.aero and v.nonlinear's c_n and c_m (and c_li).
// Returns whether a nonlinear table was filled. Errors go to the readers' list.
bool read_estimated_aero(Reader& aero, Reader& vehicle, core::Vehicle& v);

// The case's own nonlinear members beside estimated tables: only the induced ones. `nl` reads
// vehicle.nonlinear; `user` holds what it read.
void merge_nonlinear(const core::NonlinearAero& user, Reader& nl, core::Vehicle& v);

// After a generated trajectory filled the mass table: c_mq about its mean c.g. when the
// estimate was not given x_cg_m. `vehicle` is the request's vehicle member.
void refine_estimated_pitch_damping(const json& vehicle, core::Vehicle& v);

}  // namespace rollres::api

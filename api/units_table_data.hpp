// api/units_us.json embedded at build time (CMake generates units_table_data.cpp).
#pragma once

#include <string_view>

namespace rollres::api::units {
std::string_view units_table_json();
}  // namespace rollres::api::units

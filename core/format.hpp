// Numbers in messages: the shortest form with a given count of significant digits
// (std::ostream's default float formatting), for the sentences that name a value.
#pragma once

#include <string>

namespace rollres::core {

std::string format_number(double value, int significant_digits = 6);

}  // namespace rollres::core

#include "core/format.hpp"

#include <sstream>

namespace rollres::core {

std::string format_number(double value, int significant_digits) {
  std::ostringstream s;
  s.precision(significant_digits);
  s << value;
  return s.str();
}

}  // namespace rollres::core

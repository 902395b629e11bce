#include "sinew/input_limits.hpp"

#include <cstdio>

namespace sinew::limits {

std::string check(double value, const Bounds& bounds) {
  if (std::isfinite(value) && value >= bounds.lowest && value <= bounds.highest) return {};
  const std::string unit = bounds.unit[0] ? std::string(" ") + bounds.unit : std::string();
  char text[160];
  if (!std::isfinite(value))
    std::snprintf(text, sizeof text, "gives %g%s, which is not finite (at most %g%s)", value, unit.c_str(),
                  bounds.highest, unit.c_str());
  else
    std::snprintf(text, sizeof text, "must be between %g and %g%s, got %g%s", bounds.lowest, bounds.highest,
                  unit.c_str(), value, unit.c_str());
  return text;
}

}  // namespace sinew::limits

#pragma once
// printf-style formatting into a std::string as long as the text needs (never truncated).
#include <cmath>
#include <cstdio>
#include <string>

namespace sinew::cli {

template <class... Args>
std::string format(const char* fmt, Args... args) {
  const int length = std::snprintf(nullptr, 0, fmt, args...);
  if (length <= 0) return {};
  std::string text(static_cast<std::size_t>(length), '\0');
  std::snprintf(text.data(), text.size() + 1, fmt, args...);
  return text;
}

// A value that may lie beyond a double, given with its log10 (e.g. a stress cost in Pa^n):
// "%.6g" where the double holds it, else mantissa and decimal exponent from the logarithm,
// said to be beyond (or below) a double.
inline std::string format_magnitude(double value, double log10_value) {
  const bool beyond = !std::isfinite(value), below = value == 0.0 && std::isfinite(log10_value);
  if ((!beyond && !below) || !std::isfinite(log10_value)) return format("%.6g", value);
  double exponent = std::floor(log10_value), mantissa = std::pow(10.0, log10_value - exponent);
  if (mantissa >= 9.999995) mantissa = 1.0, exponent += 1.0;
  return format("%.5fe%+.0f (%s a double)", mantissa, exponent, beyond ? "beyond" : "below");
}

}  // namespace sinew::cli

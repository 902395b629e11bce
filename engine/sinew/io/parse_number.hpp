#pragma once
// One reading of numbers for every input sinew takes (model and problem files, scenarios,
// tables, the command line), so that each refuses the same things in the same words: the
// whole text must be a decimal number (optional sign, digits, point, exponent) whose value is
// finite. NaN, infinities, hexadecimal, trailing text and values beyond a double's range
// (1e999, which strtod turns into inf) are refused.
#include <optional>
#include <string>
#include <string_view>

namespace sinew {

// The value of `text`, or nothing; `why` (when given) then says what is wrong, e.g.
// "'nan' is not finite", in words that fit after a field name.
std::optional<double> parse_finite_number(std::string_view text, std::string* why = nullptr);

// A whole number (optional sign, digits) that fits in a long long, or nothing.
std::optional<long long> parse_whole_number(std::string_view text, std::string* why = nullptr);

}  // namespace sinew

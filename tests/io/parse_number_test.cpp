// The one reading of numbers every input shares (io/parse_number.hpp): every double reads
// back exactly from its shortest and its 17-digit form; everything that is not a finite
// decimal number is refused, with the reason.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "sinew/io/parse_number.hpp"

namespace sinew {
namespace {

TEST(ParseNumber, EveryFiniteDoubleReadsBackExactly) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 20000; ++i) {
    double v = 0.0;
    do {
      const uint64_t bits = rng();
      std::memcpy(&v, &bits, sizeof v);
    } while (!std::isfinite(v));
    char shortest[64], digits17[64];
    *std::to_chars(shortest, shortest + sizeof shortest, v).ptr = '\0';
    std::snprintf(digits17, sizeof digits17, i % 2 ? "%.17g" : "%+.17e", v);
    for (const char* text : {shortest, digits17}) {
      const std::optional<double> back = parse_finite_number(text);
      ASSERT_TRUE(back.has_value()) << text;
      EXPECT_EQ(*back, v) << text;
    }
  }
}

TEST(ParseNumber, NonFiniteSpellingsAreRefusedAsNotFinite) {
  for (const char* text : {"nan", "NaN", "-nan", "+NAN", "nan(0x7ff)", "inf", "-inf", "+Inf", "infinity", "-Infinity",
                           ".nan", ".NaN", ".inf", "-.inf", "+.Inf"}) {
    std::string why;
    EXPECT_FALSE(parse_finite_number(text, &why).has_value()) << text;
    EXPECT_NE(why.find("is not finite"), std::string::npos) << text << ": " << why;
  }
}

TEST(ParseNumber, BeyondTheRangeOfADoubleIsRefused) {
  for (const char* text : {"1e309", "-1e400", "1e999999", "1e-400"}) {
    std::string why;
    EXPECT_FALSE(parse_finite_number(text, &why).has_value()) << text;
    EXPECT_NE(why.find("beyond the range"), std::string::npos) << text << ": " << why;
  }
}

TEST(ParseNumber, AnythingButOneWholeDecimalNumberIsRefused) {
  for (const char* text : {"", " ", "5 ", " 5", "+-5", "--5", "++5", "0x10", "0x1p3", "1,5", "1.2.3", "5e", "e5", "abc",
                           "5abc", "ninety", "1_000", "+", "-", "."}) {
    std::string why;
    EXPECT_FALSE(parse_finite_number(text, &why).has_value()) << "'" << text << "'";
    EXPECT_NE(why.find("is not a number"), std::string::npos) << text << ": " << why;
  }
  // Random printable text with a number in it somewhere: refused unless it is just the number.
  std::mt19937 rng(12);
  for (int i = 0; i < 5000; ++i) {
    std::string text = std::to_string(static_cast<int>(rng() % 1000));
    const char junk = static_cast<char>(33 + rng() % 94);
    if (std::isdigit(static_cast<unsigned char>(junk)) || junk == '.' || junk == 'e' || junk == 'E') continue;
    text.insert(rng() % (text.size() + 1), 1, junk);
    if (text.front() == '+' || text.front() == '-') continue;  // a sign is a number's own
    EXPECT_FALSE(parse_finite_number(text).has_value()) << text;
  }
  EXPECT_EQ(parse_finite_number("+5").value_or(0), 5.0);
  EXPECT_EQ(parse_finite_number("-.5").value_or(0), -0.5);
  EXPECT_EQ(parse_finite_number("5.").value_or(0), 5.0);
}

TEST(ParseNumber, WholeNumbers) {
  EXPECT_EQ(parse_whole_number("42").value_or(0), 42);
  EXPECT_EQ(parse_whole_number("+42").value_or(0), 42);
  EXPECT_EQ(parse_whole_number("-3").value_or(0), -3);
  for (const char* text : {"", "1.5", "1e3", "nan", "0x10", "+-1", "99999999999999999999", " 1"})
    EXPECT_FALSE(parse_whole_number(text).has_value()) << text;
}

}  // namespace
}  // namespace sinew

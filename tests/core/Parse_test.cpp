// SPDX-License-Identifier: BSD-3-Clause
// The one number parser: whole-text finite doubles, everything else named.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "detail/Parse.h"

using kinosteer::parseDouble;
using kinosteer::ParsedNumber;

TEST(Parse, FiniteNumbers)
{
    for (const auto &[text, want] : std::vector<std::pair<std::string, double>>{
             {"0", 0.0}, {"-5", -5.0}, {"2.5e-3", 2.5e-3}, {" 7", 7.0}, {"+1.25", 1.25}, {"1e-310", 1e-310},
             {"1.7976931348623157e308", 1.7976931348623157e308}, {"0x10", 16.0}})
    {
        double v = -1.0;
        EXPECT_EQ(parseDouble(text, v), ParsedNumber::Ok) << text;
        EXPECT_EQ(v, want) << text;
    }
}

TEST(Parse, RejectsWhatIsNotOneFiniteNumber)
{
    for (const char *text : {"", " ", "x", "5x", "1.0.0", "-", "1e", "1e999", "-1e999", "1 2", "5 "})
    {
        double v = 42.0;
        EXPECT_EQ(parseDouble(text, v), ParsedNumber::NotANumber) << "'" << text << "'";
        EXPECT_EQ(v, 42.0) << "the value is untouched on failure";
    }
    for (const char *text : {"inf", "-inf", "nan", "NaN", "infinity"})
    {
        double v = 42.0;
        EXPECT_EQ(parseDouble(text, v), ParsedNumber::NotFinite) << text;
        EXPECT_EQ(v, 42.0);
    }
}

TEST(Parse, TooSmallReadsAsZeroTooLargeIsRejected)
{
    for (const auto &[text, want] : std::vector<std::pair<std::string, double>>{
             {"1e-400", 0.0}, {"-1e-400", -0.0}, {"0.000001e-330", 0.0}, {"0x1p-2000", 0.0}})
    {
        double v = 42.0;
        EXPECT_EQ(parseDouble(text, v), ParsedNumber::Ok) << text;
        EXPECT_EQ(v, want) << text;
        EXPECT_EQ(std::signbit(v), std::signbit(want)) << text;
    }
    for (const char *text : {"0x1p2000", "123456789e305", "+-1", "0x", "0x+1"})
    {
        double v = 42.0;
        EXPECT_EQ(parseDouble(text, v), ParsedNumber::NotANumber) << text;
    }
}

TEST(Parse, RealTakesTheNonFiniteValuesOfOmplLogs)
{
    double v = 0.0;
    EXPECT_TRUE(kinosteer::parseReal("inf", v));
    EXPECT_EQ(v, std::numeric_limits<double>::infinity());
    EXPECT_TRUE(kinosteer::parseReal("-inf", v));
    EXPECT_EQ(v, -std::numeric_limits<double>::infinity());
    EXPECT_TRUE(kinosteer::parseReal("nan", v));
    EXPECT_TRUE(std::isnan(v));
    EXPECT_TRUE(kinosteer::parseReal("0.25", v));
    EXPECT_EQ(v, 0.25);
    EXPECT_FALSE(kinosteer::parseReal("0,25", v));
    EXPECT_EQ(v, 0.25);
}

TEST(Parse, Integers)
{
    long l = 7;
    EXPECT_TRUE(kinosteer::parseInteger("-12", l));
    EXPECT_EQ(l, -12);
    EXPECT_TRUE(kinosteer::parseInteger("+3", l));
    EXPECT_EQ(l, 3);
    unsigned long u = 9;
    for (const char *text : {"", "-1", "1.5", "1e3", " 1", "1 ", "x", "99999999999999999999999"})
    {
        EXPECT_FALSE(kinosteer::parseInteger(text, u)) << text;
        EXPECT_EQ(u, 9u) << text;
    }
}

TEST(Format, ShortestRoundTripAndFixed)
{
    using kinosteer::formatDouble;
    using kinosteer::formatFixed;
    using kinosteer::formatPrecision;
    EXPECT_EQ(formatDouble(0.1), "0.1");
    EXPECT_EQ(formatDouble(0.1 + 0.2), "0.30000000000000004");
    EXPECT_EQ(formatDouble(2.0), "2");
    EXPECT_EQ(formatDouble(-0.0), "-0");
    EXPECT_EQ(formatDouble(1e21), "1e+21");
    EXPECT_EQ(formatDouble(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(formatDouble(-std::numeric_limits<double>::infinity()), "-inf");
    EXPECT_EQ(formatDouble(std::nan("")), "nan");
    EXPECT_EQ(formatFixed(3.0, 3), "3.000");
    EXPECT_EQ(formatFixed(-2.0 / 3.0, 2), "-0.67");
    EXPECT_EQ(formatFixed(1e300, 1).size(), 303u);
    EXPECT_EQ(formatPrecision(1.0 / 3.0, 5), "0.33333");
    EXPECT_EQ(formatPrecision(123456.0, 5), "1.2346e+05");
}

TEST(Format, EveryDoubleRoundTripsBitExactly)
{
    // Structured cases (extremes, subnormals, powers of two and ten) and seeded random bit patterns.
    std::vector<double> values = {0.0,
                                  -0.0,
                                  std::numeric_limits<double>::min(),
                                  std::numeric_limits<double>::denorm_min(),
                                  -std::numeric_limits<double>::denorm_min(),
                                  std::numeric_limits<double>::max(),
                                  std::numeric_limits<double>::lowest(),
                                  std::numeric_limits<double>::epsilon(),
                                  1.0 / 3.0,
                                  0.1,
                                  5e-324,
                                  2.2250738585072009e-308,
                                  9007199254740993.0};
    for (int e = -1074; e <= 1023; e += 7)
        values.push_back(std::ldexp(1.0, e));
    for (int e = -300; e <= 300; e += 13)
        values.push_back(std::pow(10.0, e));
    const std::uint64_t seed = 20261218;
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 200000; ++i)
    {
        const std::uint64_t bits = rng();
        double v = 0.0;
        std::memcpy(&v, &bits, sizeof v);
        if (std::isfinite(v))
            values.push_back(v);
    }
    std::size_t failures = 0;
    for (double v : values)
    {
        const std::string text = kinosteer::formatDouble(v);
        double back = 42.0;
        const bool ok = parseDouble(text, back) == ParsedNumber::Ok && std::memcmp(&back, &v, sizeof v) == 0;
        if (!ok && ++failures < 10)
            ADD_FAILURE() << "seed " << seed << ": " << text << " does not read back bit-exactly";
    }
    EXPECT_EQ(failures, 0u) << "of " << values.size() << " values (seed " << seed << ")";
}

// The one number parser: whole-text finite doubles, everything else named.

#include <gtest/gtest.h>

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

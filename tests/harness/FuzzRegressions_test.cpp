// SPDX-License-Identifier: BSD-3-Clause
// Regression tests for what the libFuzzer targets of tests/fuzz found (scripts/fuzz.sh):
// each test feeds the (minimized) reproducer bytes to the parser and checks the documented
// answer. They also run under the sanitizers as kinosteer_fuzz_regressions in a fuzz build.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "detail/Parse.h"
#include "harness/BenchmarkLogReader.h"
#include "harness/Report.h"

using namespace kinosteer::harness;

namespace
{
    const std::string kHead = "kinosteer drawing 1\nbounds -8 -7 8 7\nstart -5 0 0\ngoal 5 0 0\n";

    /// The LogFormatError message readDrawing gives for @p text ("" if it reads it).
    std::string drawingError(const std::string &text)
    {
        std::istringstream in(text);
        try
        {
            readDrawing(in, "fuzz.paths");
        }
        catch (const LogFormatError &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

// fuzz_sidecar: a polygon's vertex count too large for size_t (3.3e73, found by the fuzzer;
// also inf) was converted to size_t before being compared with the line's length, which is
// undefined behaviour (UBSan: "outside the range of representable values").
TEST(FuzzRegressions, SidecarPolygonCountTooLargeIsAFormatError)
{
    for (const std::string count : {"33333333333333333333333333333333333333333333333333333333333333333333333334",
                                    "inf", "1e300", "18446744073709551616"})
    {
        const std::string msg = drawingError(kHead + "polygons 1\n" + count + " -0.5 -6 0.5 -6 0.5 0\ncircles 0\n"
                                                                            "warnings 0\npaths 0\nend\n");
        EXPECT_NE(msg.find("fuzz.paths:6: expected a polygon"), std::string::npos) << count << ": " << msg;
    }
}

// fuzz_sidecar (by reading the code the finding pointed at): a path's RUN too large for an
// unsigned int (or inf) was converted to unsigned int unchecked, the same undefined behaviour.
TEST(FuzzRegressions, SidecarPathRunTooLargeIsAFormatError)
{
    for (const std::string run : {"inf", "1e30", "4294967296"})
    {
        const std::string msg = drawingError(kHead + "polygons 0\ncircles 0\nwarnings 0\npaths 1\npath " + run +
                                             " 1 2.5 1\nrrt\n0 0 0\nend\n");
        EXPECT_NE(msg.find("fuzz.paths:9: expected 'path RUN SOLVED LENGTH POSES'"), std::string::npos)
            << run << ": " << msg;
    }
    // The largest RUN still reads.
    EXPECT_EQ(drawingError(kHead + "polygons 0\ncircles 0\nwarnings 0\npaths 1\npath 4294967295 1 2.5 1\nrrt\n"
                                   "0 0 0\nend\n"),
              "");
}

// The polygon line that is right still reads (the check above must not refuse it).
TEST(FuzzRegressions, SidecarPolygonStillReads)
{
    std::istringstream in(kHead + "polygons 1\n3 0 0 1 0 0 1\ncircles 0\nwarnings 0\npaths 0\nend\n");
    const DrawingSidecar s = readDrawing(in, "ok.paths");
    ASSERT_EQ(s.drawing.polygons.size(), 1u);
    EXPECT_EQ(s.drawing.polygons[0].size(), 3u);
    EXPECT_EQ(s.drawing.polygons[0][1][0], 1.0);
}

// fuzz_number: "3.51e9223372036854775807" (found by the fuzzer) overflowed the order of
// magnitude (1 + LONG_MAX, undefined behaviour) in the underflow test of parseDouble; where
// it wrapped, a number far too large read as 0 instead of NotANumber.
TEST(FuzzRegressions, NumberWithExtremeExponentIsNotMisreadAsZero)
{
    double v = 42.0;
    EXPECT_EQ(kinosteer::parseDouble("3.51e9223372036854775807", v), kinosteer::ParsedNumber::NotANumber);
    EXPECT_EQ(kinosteer::parseDouble("-3.51e+9223372036854775807", v), kinosteer::ParsedNumber::NotANumber);
    EXPECT_EQ(kinosteer::parseDouble("12e99999999999999999999", v), kinosteer::ParsedNumber::NotANumber);
    EXPECT_EQ(kinosteer::parseDouble("0x1.8p9223372036854775807", v), kinosteer::ParsedNumber::NotANumber);
    EXPECT_EQ(v, 42.0);
    // Too small: signed zero, also with exponents at and beyond long's range.
    for (const char *tiny : {"0.0001e-9223372036854775808", "5e-9223372036854775807", "1e-99999999999999999999",
                             "0x0.01p-9223372036854775808"})
    {
        v = 42.0;
        EXPECT_EQ(kinosteer::parseDouble(tiny, v), kinosteer::ParsedNumber::Ok) << tiny;
        EXPECT_EQ(v, 0.0) << tiny;
        EXPECT_FALSE(std::signbit(v)) << tiny;
    }
    v = 42.0;
    EXPECT_EQ(kinosteer::parseDouble("-1e-9223372036854775807", v), kinosteer::ParsedNumber::Ok);
    EXPECT_EQ(v, 0.0);
    EXPECT_TRUE(std::signbit(v));
}

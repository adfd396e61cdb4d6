// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_analyze larc: output content, verdicts and exit codes.

#include <gtest/gtest.h>

#include <string>

#include "RunCommand.h"

using kinosteer::test::hasNonFinite;
using kinosteer::test::jsonNumber;
using kinosteer::test::runCommand;

namespace
{
    const std::string kLarc = std::string(KINOSTEER_ANALYZE_EXE) + " larc ";
}

TEST(LarcCli, UnicycleAtAState)
{
    const auto r = runCommand(kLarc + "--system unicycle --state 1,2,0.5");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("[g1,g2]"), std::string::npos) << r.out;
    // [g1, g2] = (sin θ, −cos θ, 0) at θ = 0.5, printed with 10 digits.
    EXPECT_NE(r.out.find("(0.4794255386, -0.8775825619, 0)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("rank: 3 of 3"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("growth vector: (2, 3, 3)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("tolerance: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("verdict: small-time locally controllable"), std::string::npos) << r.out;

    const auto j = runCommand(kLarc + "--system unicycle --state 1,2,0.5 --depth 2 --json");
    ASSERT_EQ(j.exitCode, 0) << j.err;
    EXPECT_EQ(jsonNumber(j.out, "rank"), 3.0);
    EXPECT_NE(j.out.find("\"growth\":[2,3]"), std::string::npos) << j.out;
    EXPECT_NE(j.out.find("\"verdict\":\"controllable\""), std::string::npos) << j.out;
    EXPECT_NE(j.out.find("\"controllable\":true"), std::string::npos) << j.out;
    EXPECT_EQ(jsonNumber(j.out, "tolerance"), jsonNumber(j.out, "tolerance"));  // present and a number
    EXPECT_FALSE(hasNonFinite(j.out));
}

TEST(LarcCli, KinematicCarSampled)
{
    const auto j = runCommand(kLarc + "--system kinematic_car --samples 10 --seed 3 --json");
    ASSERT_EQ(j.exitCode, 0) << j.err;
    EXPECT_NE(j.out.find("\"sampled\":true"), std::string::npos);
    EXPECT_EQ(jsonNumber(j.out, "min_rank"), 4.0);
    EXPECT_EQ(jsonNumber(j.out, "depth"), 4.0);
    EXPECT_NE(j.out.find("\"growth\":[2,3,4,4]"), std::string::npos) << j.out;
    EXPECT_NE(j.out.find("\"verdict\":\"controllable\""), std::string::npos) << j.out;
    const auto t = runCommand(kLarc + "--system kinematic_car --samples 5");
    ASSERT_EQ(t.exitCode, 0) << t.err;
    EXPECT_NE(t.out.find("small-time locally controllable at all 5 sampled states"), std::string::npos) << t.out;
}

TEST(LarcCli, RotationFieldsAreReportedAsFailing)
{
    const auto t = runCommand(kLarc + "--system rotation_fields");
    ASSERT_EQ(t.exitCode, 0) << t.err;
    EXPECT_NE(t.out.find("verdict: NOT small-time locally controllable"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("rank: min 2, max 2 of 3"), std::string::npos) << t.out;
    const auto j = runCommand(kLarc + "--system rotation_fields --state 0.3,-1,2 --json");
    ASSERT_EQ(j.exitCode, 0) << j.err;
    EXPECT_NE(j.out.find("\"growth\":[2,2,2]"), std::string::npos) << j.out;
    EXPECT_NE(j.out.find("\"verdict\":\"not controllable\""), std::string::npos) << j.out;
    EXPECT_NE(j.out.find("\"controllable\":false"), std::string::npos) << j.out;
}

TEST(LarcCli, BadInputFailsCleanly)
{
    struct Case
    {
        std::string args;
        int exitCode;
        std::string message;
    };
    const Case cases[] = {
        {"--system nosuch", 2, "unknown system 'nosuch' (known: brockett, chained3"},
        {"--system unicycle --state 1,2", 2, "--state needs 3 numbers for unicycle, got 2"},
        {"--system unicycle --state nan,0,0", 2, "is not finite"},
        {"--system unicycle --state 0,inf,0", 2, "is not finite"},
        {"--system unicycle --depth 0", 2, "--depth must be an integer in [1, 6], got 0"},
        {"--system unicycle --depth 7", 2, "--depth must be an integer in [1, 6], got 7"},
        {"--system unicycle --depth 2.5", 2, "--depth must be an integer"},
        {"--system unicycle --tolerance 2", 2, "--tolerance must be in (0, 1), got 2"},
        {"--state 1,2,3", 2, "missing required option --system"},
    };
    for (const auto &c : cases)
    {
        const auto r = runCommand(kLarc + c.args);
        EXPECT_EQ(r.exitCode, c.exitCode) << c.args << "\n" << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
        EXPECT_EQ(r.out, "") << c.args;
    }
}

// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_analyze steer --system unicycle_sinusoid: output content and exit codes.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "RunCommand.h"
#include "kinosteer/steering/Angle.h"

using kinosteer::test::hasNonFinite;
using kinosteer::test::jsonNumber;
using kinosteer::test::runCommand;

namespace
{
    const std::string kExe = KINOSTEER_ANALYZE_EXE;
    const std::string kSteer = kExe + " steer --system unicycle_sinusoid ";

    std::size_t count(const std::string &text, const std::string &what)
    {
        std::size_t n = 0;
        for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1))
            ++n;
        return n;
    }
}  // namespace

TEST(SteerCli, ParallelParkingJson)
{
    const auto r = runCommand(kSteer + "--from 0,0,0 --to 0,1,0 --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"system\":\"unicycle_sinusoid\""), std::string::npos) << r.out;
    const double cost = jsonNumber(r.out, "cost");
    // Lateral offset 1 at v_max = ω_max = 1: T = 2√π·√(1 + 1/4) (see the steering tests).
    EXPECT_NEAR(cost, 2.0 * std::sqrt(kinosteer::kPi) * std::sqrt(1.25), 1e-12);
    EXPECT_EQ(jsonNumber(r.out, "duration"), cost);
    EXPECT_LE(jsonNumber(r.out, "end_error"), 1e-9);
    EXPECT_LE(jsonNumber(r.out, "max_abs_v"), 1.0 + 1e-12);
    EXPECT_LE(jsonNumber(r.out, "max_abs_omega"), 1.0 + 1e-12);
    EXPECT_GT(jsonNumber(r.out, "length"), 1.0);  // longer than the 1 m chord
    EXPECT_NE(r.out.find("\"segments\":[{\"type\":\"constant\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("{\"type\":\"sinusoid\""), std::string::npos) << r.out;
    EXPECT_FALSE(hasNonFinite(r.out)) << r.out;
}

TEST(SteerCli, TextOutputAndSamples)
{
    const auto r = runCommand(kSteer + "--from 1,2,0.5 --to -3,4,2.5 --v-max 2 --omega-max 0.5 --samples 5");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("cost (duration): "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("bounds: |v| <= 2 m/s, |omega| <= 0.5 rad/s"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("phase 2 (sinusoid)"), std::string::npos) << r.out;
    EXPECT_EQ(count(r.out, "  t = "), 5u) << r.out;
    const auto j = runCommand(kSteer + "--from 1,2,0.5 --to -3,4,2.5 --v-max 2 --omega-max 0.5 --samples 7 --json");
    ASSERT_EQ(j.exitCode, 0) << j.err;
    EXPECT_LE(jsonNumber(j.out, "end_error"), 1e-9);
    EXPECT_LE(jsonNumber(j.out, "max_abs_v"), 2.0 * (1 + 1e-12));
    EXPECT_LE(jsonNumber(j.out, "max_abs_omega"), 0.5 * (1 + 1e-12));
    // 7 samples of [t, x, y, θ, v, ω].
    const auto at = j.out.find("\"samples\":[");
    ASSERT_NE(at, std::string::npos);
    EXPECT_EQ(count(j.out.substr(at), "["), 8u);
}

TEST(SteerCli, BadInputFailsCleanly)
{
    struct Case
    {
        std::string args;
        int exitCode;
        std::string message;
    };
    const Case cases[] = {
        {"--from 0,0,0 --to 0,1,0 --v-max -1", 1, "v_max must be > 0, got -1"},
        {"--from 0,0,0 --to 0,1,0 --omega-max 0", 1, "omega_max must be > 0, got 0"},
        {"--from nan,0,0 --to 0,1,0", 2, "is not finite"},
        {"--from 0,0,0 --to 0,inf,0", 2, "is not finite"},
        {"--from 0,0 --to 0,1,0", 2, "--from needs X,Y,THETA (3 numbers), got 2"},
        {"--from 0,0,0", 2, "missing required option --to"},
        {"--from 0,0,0 --to 0,1,0 --samples 1", 2, "--samples must be an integer"},
        {"--from 0,0,0 --to 0,1,0 --bogus 3", 2, "unknown option --bogus"},
    };
    for (const auto &c : cases)
    {
        const auto r = runCommand(kSteer + c.args);
        EXPECT_EQ(r.exitCode, c.exitCode) << c.args << "\n" << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
        EXPECT_EQ(r.out, "") << c.args;
    }
    const auto unknown = runCommand(kExe + " steer --system unicycle_sinus --from 0,0,0 --to 1,0,0");
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.err.find("unknown system 'unicycle_sinus'"), std::string::npos) << unknown.err;
    EXPECT_NE(unknown.err.find("unicycle_sinusoid"), std::string::npos) << "known systems are listed";
}

// SPDX-License-Identifier: BSD-3-Clause
// Runs the built kinosteer_analyze and checks its output and exit codes.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#ifndef KINOSTEER_ANALYZE
#error "KINOSTEER_ANALYZE must name the kinosteer_analyze executable"
#endif

namespace
{
    struct Result
    {
        int code{-1};
        std::string out;  ///< stdout and stderr
    };

    Result run(const std::string &args)
    {
        const std::string cmd = std::string("'") + KINOSTEER_ANALYZE + "' " + args + " 2>&1";
        Result r;
        FILE *p = popen(cmd.c_str(), "r");
        if (!p)
            return r;
        char buf[4096];
        std::size_t n;
        while ((n = fread(buf, 1, sizeof buf, p)) > 0)
            r.out.append(buf, n);
        const int status = pclose(p);
        r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        return r;
    }

    /// The number after "key": in a JSON text (NaN when absent).
    double jsonNumber(const std::string &json, const std::string &key)
    {
        const std::string k = "\"" + key + "\":";
        const auto at = json.find(k);
        if (at == std::string::npos)
            return std::nan("");
        return std::strtod(json.c_str() + at + k.size(), nullptr);
    }

    bool contains(const std::string &text, const std::string &part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST(AnalyzeCli, ControllabilityOfTheDoubleIntegrator)
{
    const Result r = run("controllability --A '0 1; 0 0' --B '0; 1' --json");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(jsonNumber(r.out, "rank"), 2.0) << r.out;
    EXPECT_TRUE(contains(r.out, "\"controllable\":true")) << r.out;
    EXPECT_TRUE(contains(r.out, "\"kalman_matrix\":[[0,1],[1,0]]")) << r.out;
    EXPECT_GT(jsonNumber(r.out, "tolerance"), 0.0);
    const Result text = run("controllability --A '0 1; 0 0' --B '0; 1'");
    ASSERT_EQ(text.code, 0);
    EXPECT_TRUE(contains(text.out, "rank 2 of 2")) << text.out;
}

TEST(AnalyzeCli, ControllabilityNamesTheUncontrollableMode)
{
    const Result r = run("controllability --A '1 0; 0 2' --B '1; 0' --json");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(jsonNumber(r.out, "rank"), 1.0);
    EXPECT_TRUE(contains(r.out, "\"controllable\":false"));
    EXPECT_TRUE(contains(r.out, "\"uncontrollable_modes\":\"λ = 2 (left vector [0, 1])\"")) << r.out;
}

TEST(AnalyzeCli, LqrOfTheDoubleIntegrator)
{
    const Result r = run("lqr --A '0 1; 0 0' --B '0; 1' --Q '1 0; 0 1' --R 1 --json");
    ASSERT_EQ(r.code, 0) << r.out;
    // "P":[[√3,1],[1,√3]], "K":[[1,√3]]
    const auto p = r.out.find("\"P\":[[");
    ASSERT_NE(p, std::string::npos);
    EXPECT_NEAR(std::strtod(r.out.c_str() + p + 6, nullptr), std::sqrt(3.0), 1e-12);
    const auto k = r.out.find("\"K\":[[");
    ASSERT_NE(k, std::string::npos);
    char *end = nullptr;
    const double k1 = std::strtod(r.out.c_str() + k + 6, &end);
    const double k2 = std::strtod(end + 1, nullptr);
    EXPECT_NEAR(k1, 1.0, 1e-12);
    EXPECT_NEAR(k2, std::sqrt(3.0), 1e-12);
    EXPECT_LE(jsonNumber(r.out, "residual"), 1e-12);
}

TEST(AnalyzeCli, LqrFailuresSayWhich)
{
    Result r = run("lqr --A '0 1; 0 0' --B '0; 1' --Q '1 0; 0 1' --R -1");
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.out, "R must be positive definite")) << r.out;
    r = run("lqr --A '1 0; 0 1' --B '1; 0' --Q '1 0; 0 1' --R 1");
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.out, "not stabilizable")) << r.out;
    r = run("lqr --A '0 1; 0 0' --B '0; 1' --Q '1 0 0; 0 1 0; 0 0 1' --R 1");
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.out, "Q must be 2x2")) << r.out;
}

TEST(AnalyzeCli, MalformedMatricesShowTheOffendingText)
{
    Result r = run("lqr --A '0 1; 0 x' --B '0; 1' --Q '1 0; 0 1' --R 1");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.out, "--A: 'x' in row 2 is not a number (matrix '0 1; 0 x')")) << r.out;
    EXPECT_TRUE(contains(r.out, "usage: kinosteer_analyze lqr")) << r.out;
    r = run("controllability --A '0 1; 0' --B '0; 1'");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.out, "row 2 has 1 entries but row 1 has 2 (matrix '0 1; 0')")) << r.out;
    r = run("controllability --A '0 1;; 0 0' --B '0; 1'");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.out, "row 2 is empty (matrix '0 1;; 0 0'")) << r.out;
    r = run("controllability --A '' --B '0; 1'");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.out, "empty matrix")) << r.out;
    r = run("controllability --A '0 1; 0 0' --B '0; 1; 2'");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.out, "--B must have 2 rows")) << r.out;
}

TEST(AnalyzeCli, HjbMinimumTimeWithSvg)
{
    const std::string svg = ::testing::TempDir() + "cli_hjb.svg";
    const Result r = run("hjb --system double_integrator --resolution 0.125 --svg '" + svg + "' --json");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(jsonNumber(r.out, "nodes_per_axis"), 33.0);
    EXPECT_TRUE(contains(r.out, "\"converged\":true"));
    // 33² nodes: mean error 0.095 against the closed form (HjbGridSolver_test checks the trend).
    EXPECT_LT(jsonNumber(r.out, "mean_error"), 0.1);
    EXPECT_EQ(jsonNumber(r.out, "exact_at_start"), 2.0);
    EXPECT_NEAR(jsonNumber(r.out, "value_at_start"), 2.0, 0.02);
    std::ifstream in(svg);
    std::stringstream content;
    content << in.rdbuf();
    EXPECT_TRUE(contains(content.str(), "<svg")) << svg;
    EXPECT_TRUE(contains(content.str(), "<polyline"));
    std::remove(svg.c_str());
    const Result bad = run("hjb --system unicycle");
    EXPECT_EQ(bad.code, 2);
    EXPECT_TRUE(contains(bad.out, "unknown --system 'unicycle'")) << bad.out;
}

TEST(AnalyzeCli, HjbRefusesGridsTooCoarseToMeanAnything)
{
    // --resolution 0.7 (6 cells per axis) gave max error 2e5, 0.5 (8 cells) a feedback that
    // takes 0 s from (1, 0), 0.3 (14 cells) an LQR max error of 355: refused with the limit.
    for (const char *h : {"0.7", "0.5", "0.3", "1", "1e300"})
    {
        const Result r = run(std::string("hjb --resolution ") + h);
        EXPECT_EQ(r.code, 2) << h << ": " << r.out;
        EXPECT_TRUE(contains(r.out, std::string("--resolution ") + h + " leaves ")) << r.out;
        EXPECT_TRUE(contains(r.out, "grid cells per axis on [-2, 2]; at least 16 are needed (H <= 0.25)")) << r.out;
    }
    EXPECT_TRUE(contains(run("hjb --resolution 0.7").out, "leaves 6 grid cells"));
    // 2/h beyond an int is refused, not wrapped to a negative node count.
    const Result fine = run("hjb --resolution 1e-9");
    EXPECT_EQ(fine.code, 2) << fine.out;
    EXPECT_TRUE(contains(fine.out, "--resolution 1e-9 needs more than 1025² nodes")) << fine.out;
    const Result zero = run("hjb --resolution 0");
    EXPECT_EQ(zero.code, 2) << zero.out;
    EXPECT_TRUE(contains(zero.out, "--resolution must be a grid spacing > 0 (got 0)")) << zero.out;
    // The coarsest grid allowed (16 cells) is an approximation: the feedback from (1, 0)
    // moves (1.75 s against the exact 2 s) and the errors are below 1, for both costs.
    for (const char *cost : {"min_time", "lqr"})
    {
        const Result r = run(std::string("hjb --cost ") + cost + " --resolution 0.25 --json");
        ASSERT_EQ(r.code, 0) << r.out;
        EXPECT_EQ(jsonNumber(r.out, "nodes_per_axis"), 17.0) << r.out;
        EXPECT_LT(jsonNumber(r.out, "max_error"), 1.0) << r.out;
        EXPECT_GT(jsonNumber(r.out, "trajectory_time"), 1.5) << r.out;
        EXPECT_LT(jsonNumber(r.out, "trajectory_time"), 2.5) << r.out;
    }
    EXPECT_TRUE(contains(run("hjb --help").out, "at most 0.25 (at least 16 cells per axis)"));
}

TEST(AnalyzeCli, SteerLqrDoubleIntegrator)
{
    Result r = run("steer --system lqr_double_integrator --from 0,0 --to 1,0 --json");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "\"cost\":"));
    EXPECT_GT(jsonNumber(r.out, "duration"), 0.0);
    EXPECT_LE(jsonNumber(r.out, "end_error"), 1e-3);
    // Unsaturated here (|a| ≤ 1 is never active): the cost is e₀ᵀPe₀ = √3 up to the O(dt) hold.
    EXPECT_NEAR(jsonNumber(r.out, "cost"), std::sqrt(3.0), 0.01 * std::sqrt(3.0));
    r = run("steer --system lqr_double_integrator --from 0,0 --to 1,0 --mode exact --json");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NEAR(jsonNumber(r.out, "cost"), 8.0 / std::sqrt(6.0), 1e-9);
    EXPECT_NEAR(jsonNumber(r.out, "duration"), std::sqrt(6.0), 1e-9);
    EXPECT_LE(jsonNumber(r.out, "end_error"), 1e-9);
    r = run("steer --system lqr_double_integrator --from 0,0,0,0,0,0 --to 1,-1,2,0,0,0 --json");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(jsonNumber(r.out, "axes"), 3.0);
    EXPECT_LE(jsonNumber(r.out, "end_error"), 1e-3);
    r = run("steer --system lqr_double_integrator --from 0,0,0 --to 1,0,0");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.out, "2d numbers")) << r.out;
}

TEST(AnalyzeCli, IllConditionedKalmanMatrixDoesNotDecideTheVerdict)
{
    // ẋ = diag(1..10)x + 1u is controllable (distinct eigenvalues, every mode driven); its
    // Kalman matrix is Vandermonde with condition number ~1e13, whose SVD loses a rank.
    std::string A, B;
    for (int i = 1; i <= 10; ++i)
    {
        for (int j = 1; j <= 10; ++j)
            A += (j > 1 ? " " : "") + std::to_string(i == j ? i : 0);
        A += i < 10 ? "; " : "";
        B += std::string("1") + (i < 10 ? "; " : "");
    }
    const Result j = run("controllability --A '" + A + "' --B '" + B + "' --json");
    ASSERT_EQ(j.code, 0) << j.out;
    EXPECT_EQ(jsonNumber(j.out, "rank"), 10.0) << j.out;
    EXPECT_TRUE(contains(j.out, "\"controllable\":true")) << j.out;
    EXPECT_LT(jsonNumber(j.out, "kalman_matrix_rank"), 10.0) << j.out;
    EXPECT_TRUE(contains(j.out, "\"verdict_certain\":true")) << j.out;
    const Result t = run("controllability --A '" + A + "' --B '" + B + "'");
    ASSERT_EQ(t.code, 0) << t.out;
    EXPECT_TRUE(contains(t.out, "rank 10 of 10 (from the orthogonal staircase form): controllable")) << t.out;
    EXPECT_TRUE(contains(t.out, "note: the Kalman matrix itself is too ill-conditioned")) << t.out;
    EXPECT_FALSE(contains(t.out, "UNCONTROLLABLE")) << t.out;
}

TEST(AnalyzeCli, LqrBeyondDoublePrecisionIsAnErrorNotAnAnswer)
{
    // R = 1e-100 beside Q = I: the true P11 is ≈ 1; an unscaled solver returns P ≈ 1e-50 with
    // residual ≈ 1. The command must fail and say why, never print such a P.
    const Result r = run("lqr --A '0 1; 0 0' --B '0; 1' --Q '1 0; 0 1' --R '1e-100'");
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "the computed Riccati solution")) << r.out;
    EXPECT_FALSE(contains(r.out, "P =")) << r.out;
    // Within reach: r = 1e-8 gives P11 = √(1 + 2e-4).
    const Result ok = run("lqr --A '0 1; 0 0' --B '0; 1' --Q '1 0; 0 1' --R '1e-8' --json");
    ASSERT_EQ(ok.code, 0) << ok.out;
}

TEST(AnalyzeCli, LqrHugeQEntryIsNamedNotCalledNonFiniteB)
{
    // Q(1, 1) = 1e308 is finite: the command used to say "B has a non-finite entry" (the
    // symmetrised Q overflowed). It must name Q's entry and the precision limit instead.
    const Result r = run("lqr --A '0 1; 0 0' --B '0; 1' --Q '1e308 0; 0 1' --R 1");
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_FALSE(contains(r.out, "B has")) << r.out;
    EXPECT_TRUE(contains(r.out, "|Q(1, 1)| = 1e+308")) << r.out;
    EXPECT_TRUE(contains(r.out, "beyond double precision, rescale the states or inputs")) << r.out;
    EXPECT_FALSE(contains(r.out, "P (stabilizing")) << r.out;
}

TEST(AnalyzeCli, SteeringOutsideDoublePrecisionIsAnError)
{
    // A radius of 1e-300 beside a 3.6 m move, or a goal 1e308 m away, cannot be served in
    // double precision: the path would miss its goal. Refused, never printed with status 0.
    Result r = run("steer --system dubins --from 0,0,0 --to 2,3,0 --radius 1e-300 --json");
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "misses the goal by 3.60555 (turning radius 1e-300)")) << r.out;
    r = run("steer --system dubins --from 0,0,0 --to 1e308,0,0");
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "outside the range double precision serves")) << r.out;
    r = run("steer --system reeds_shepp --from 0,0,0 --to 1e300,1,0 --json");
    EXPECT_EQ(r.code, 1) << r.out;
    // Large but servable queries still answer exactly.
    r = run("steer --system dubins --from 0,0,0 --to 1e6,0,0 --json");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(jsonNumber(r.out, "length"), 1e6) << r.out;
}

TEST(AnalyzeCli, LqrRolloutLimitsAndExactModeOptions)
{
    // 60 s at dt = 1e-9 would be 6e10 steps (it used to report 0 steps, not reached, status 0).
    Result r = run("steer --system lqr_double_integrator --from 0,0 --to 1,0 --dt 1e-9");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "--max-duration / --dt = 6e+10 steps, more than the limit")) << r.out;
    r = run("steer --system lqr_double_integrator --from 0,0 --to 1,0 --max-duration 1e308");
    EXPECT_EQ(r.code, 2) << r.out;
    // Options of the LQR rollout are not silently ignored by the exact connection.
    r = run("steer --system lqr_double_integrator --from 0,0 --to 1,0 --mode exact --dt 0");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "--dt applies to --mode lqr only")) << r.out;
    r = run("steer --system lqr_double_integrator --from 0,0 --to 1,0 --mode exact --q-pos -1");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "--q-pos applies to --mode lqr only")) << r.out;
}

TEST(AnalyzeCli, SteerDefaultsAreThePluginDefaults)
{
    // One table (src/detail/SystemDefaults.h) gives the plugins' [problem] defaults and these
    // options' defaults. The double integrator's speed bound is 2 m/s in both: a 30 m
    // rest-to-rest connection at its cost-optimal duration exceeds it, as with --v-max 2 and
    // unlike an unbounded speed.
    const std::string q = "steer --system lqr_double_integrator --from 0,0 --to 30,0 --mode exact --json";
    const Result byDefault = run(q), explicitPlugin = run(q + " --v-max 2 --a-max 1 --r 1"), unbounded = run(q + " --v-max 1e9");
    ASSERT_EQ(byDefault.code, 0) << byDefault.out;
    EXPECT_EQ(byDefault.out, explicitPlugin.out);
    EXPECT_TRUE(contains(byDefault.out, "\"within_limits\":false")) << byDefault.out;
    EXPECT_TRUE(contains(unbounded.out, "\"within_limits\":true")) << unbounded.out;
    // Cars and the unicycle: defaults equal the plugins' (radius 1, w_rev 1, cusp 0; v, ω 1).
    const std::string rs = "steer --system reeds_shepp --from 0,0,0 --to -1,1,-1.57 --json";
    EXPECT_EQ(run(rs).out, run(rs + " --radius 1 --reverse-weight 1 --cusp-cost 0").out);
    const std::string uni = "steer --system unicycle_sinusoid --from 0,0,0 --to 0,1,0 --json";
    EXPECT_EQ(run(uni).out, run(uni + " --v-max 1 --omega-max 1").out);
}

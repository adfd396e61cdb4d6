// SPDX-License-Identifier: BSD-3-Clause
// Murray–Sastry sinusoidal steering of the bounded unicycle: exact arrival, input bounds,
// closed form versus an independent RK4 integration, arc length, phase recovery, bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "TestSeed.h"
#include "kinosteer/steering/Angle.h"
#include "kinosteer/steering/ChainedForm.h"
#include "kinosteer/steering/UnicycleSinusoidSteering.h"

using namespace kinosteer;

namespace
{
    /// End tolerance of the issue: metres for positions, radians for headings.
    constexpr double kEndTol = 1e-9;
    /// Inputs may exceed their bounds by rounding only (relative).
    constexpr double kBoundSlack = 1e-12;

    double poseError(const Pose2 &a, const Pose2 &b)
    {
        return std::hypot(a.x - b.x, a.y - b.y) + std::fabs(angleDiff(a.theta, b.theta));
    }

    ::testing::AssertionResult posesNear(const Pose2 &a, const Pose2 &b, double tol)
    {
        const double e = poseError(a, b);
        if (e <= tol)
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << toString(a) << " and " << toString(b) << " differ by " << e
                                             << " > " << tol;
    }

    struct PairGen
    {
        std::mt19937_64 rng;
        double half;
        explicit PairGen(std::uint64_t seed, double halfWidth = 10.0) : rng(seed), half(halfWidth) {}
        Pose2 pose()
        {
            std::uniform_real_distribution<double> p(-half, half);
            std::uniform_real_distribution<double> a(-kPi, kPi);
            return Pose2{p(rng), p(rng), a(rng)};
        }
        double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
    };

    /// Unicycle right-hand side ẋ = v cosθ, ẏ = v sinθ, θ̇ = ω.
    Pose2 rhs(const Pose2 &p, const UnicycleInput &u)
    {
        return Pose2{u.v * std::cos(p.theta), u.v * std::sin(p.theta), u.omega};
    }
    Pose2 axpy(const Pose2 &p, double h, const Pose2 &d) { return Pose2{p.x + h * d.x, p.y + h * d.y, p.theta + h * d.theta}; }

    /// Classical RK4 of the unicycle under the maneuver's inputs on [ta, tb] ⊂ one phase,
    /// n steps. The inputs jump at the phase switch T1: inside [ta, tb] they are taken at
    /// times clamped to [ta, tb⁻] so that a phase-1 step never sees the phase-2 inputs.
    Pose2 rk4(const UnicycleSinusoidSteering &st, const SinusoidManeuver &m, Pose2 p, double ta, double tb, int n)
    {
        const double h = (tb - ta) / n;
        const double last = std::nextafter(tb, ta);
        auto in = [&](double t) { return st.inputsAt(m, std::min(t, last)); };
        for (int i = 0; i < n; ++i)
        {
            const double t = ta + i * h;
            const Pose2 k1 = rhs(p, in(t));
            const Pose2 k2 = rhs(axpy(p, 0.5 * h, k1), in(t + 0.5 * h));
            const Pose2 k3 = rhs(axpy(p, 0.5 * h, k2), in(t + 0.5 * h));
            const Pose2 k4 = rhs(axpy(p, h, k3), in(t + h));
            p = Pose2{p.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x), p.y + h / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
                      p.theta + h / 6 * (k1.theta + 2 * k2.theta + 2 * k3.theta + k4.theta)};
        }
        return p;
    }
}  // namespace

TEST(ChainedForm, ChartRoundTripAndChainedDynamics)
{
    PairGen gen(test::seed(301), 50.0);
    for (int i = 0; i < 10000; ++i)
    {
        Pose2 p = gen.pose();
        p.theta *= 3.0;  // the chart is global in θ
        const Pose2 q = fromChained(toChained(p));
        ASSERT_NEAR(q.x, p.x, 1e-12);
        ASSERT_NEAR(q.y, p.y, 1e-12);
        ASSERT_EQ(q.theta, p.theta);
        const UnicycleInput in{gen.uniform(-2, 2), gen.uniform(-2, 2)};
        const ChainedState z = toChained(p);
        const UnicycleInput back = toUnicycleInput(z, toChainedInput(z, in));
        ASSERT_NEAR(back.v, in.v, 1e-12);
        ASSERT_EQ(back.omega, in.omega);
    }
    // ż = (u1, u2, z2 u1) along the unicycle flow: central differences, step 1e-4, tol √α-style.
    for (int i = 0; i < 1000; ++i)
    {
        const Pose2 p = gen.pose();
        const UnicycleInput in{gen.uniform(-2, 2), gen.uniform(-2, 2)};
        const double h = 1e-4;
        const double kappa = in.omega / in.v;
        const ChainedState zp = toChained(advanceArc(p, kappa, in.v * h));
        const ChainedState zm = toChained(advanceArc(p, kappa, -in.v * h));
        const ChainedState z = toChained(p);
        const ChainedInput u = toChainedInput(z, in);
        ASSERT_NEAR((zp.z1 - zm.z1) / (2 * h), u.u1, 1e-6);
        ASSERT_NEAR((zp.z2 - zm.z2) / (2 * h), u.u2, 1e-5 * (1 + std::fabs(z.z3)));
        ASSERT_NEAR((zp.z3 - zm.z3) / (2 * h), z.z2 * u.u1, 1e-5 * (1 + std::fabs(z.z2)));
    }
}

TEST(UnicycleSinusoidSteering, ParallelParking)
{
    const UnicycleSinusoidSteering st(1.0, 1.0);
    const Pose2 a{0, 0, 0};
    const Pose2 b{0, 1, 0};
    const SinusoidManeuver m = st.solve(a, b);
    // Pure lateral offset: no phase 1, one period of sinusoids moving z3 = x sinθ − y cosθ by −1.
    EXPECT_EQ(m.t1, 0.0);
    EXPECT_EQ(m.dz1, 0.0);
    EXPECT_NEAR(m.dz3, -1.0, 1e-15);
    EXPECT_NEAR(kPi * m.alpha * m.beta, -1.0, 1e-15);
    // Balanced amplitudes with L = 1: |α| = |β| = 1/√π.
    EXPECT_NEAR(std::fabs(m.alpha), 1.0 / std::sqrt(kPi), 1e-15);
    EXPECT_NEAR(std::fabs(m.beta), 1.0 / std::sqrt(kPi), 1e-15);
    // π a b / ω² = Δz3 with the actual a, b, ω.
    EXPECT_NEAR(kPi * m.amplitudeA() * m.amplitudeB() / (m.frequency() * m.frequency()), -1.0, 1e-14);
    EXPECT_GT(m.duration(), 0.0);
    EXPECT_TRUE(posesNear(st.poseAt(a, m, m.duration()), b, kEndTol));
    EXPECT_TRUE(posesNear(st.sample(a, m, 1.0), b, kEndTol));
    EXPECT_TRUE(posesNear(st.sample(a, m, 0.0), a, 0.0));
    double peakW = 0.0;
    for (int i = 0; i <= 10000; ++i)
    {
        const UnicycleInput u = st.inputsAt(m, m.duration() * i / 10000);
        ASSERT_LE(std::fabs(u.v), 1.0 + kBoundSlack);
        ASSERT_LE(std::fabs(u.omega), 1.0 + kBoundSlack);
        peakW = std::max(peakW, std::fabs(u.omega));
    }
    // The heading swing bound 2|α| is reached at half period.
    const Pose2 mid = st.sample(a, m, 0.5);
    EXPECT_NEAR(std::fabs(mid.theta), 2.0 * std::fabs(m.alpha), 1e-12);
    EXPECT_GT(peakW, 0.1);
}

TEST(UnicycleSinusoidSteering, RandomPairsEndAtGoal)
{
    PairGen gen(test::seed(302));
    const std::size_t n = test::scaled(100000);
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const UnicycleSinusoidSteering st(gen.uniform(0.2, 5.0), gen.uniform(0.2, 5.0));
        const Pose2 a = gen.pose();
        const Pose2 b = gen.pose();
        const SinusoidManeuver m = st.solve(a, b);
        ASSERT_TRUE(std::isfinite(m.duration()));
        ASSERT_GT(m.duration(), 0.0);
        ASSERT_GE(m.dz1, -kPi);
        ASSERT_LT(m.dz1, kPi);
        ASSERT_LE(std::fabs(m.alpha), UnicycleSinusoidSteering::kMaxHeadingAmplitude);
        const Pose2 e = st.poseAt(a, m, m.duration());
        const double err = poseError(e, b);
        worst = std::max(worst, err);
        ASSERT_LE(err, kEndTol) << "from " << toString(a) << " to " << toString(b);
    }
    std::cout << "[ info     ] worst end error over " << n << " pairs: " << worst << "\n";
}

TEST(UnicycleSinusoidSteering, StructuredCasesEndAtGoal)
{
    const UnicycleSinusoidSteering st(1.0, 1.0);
    const Pose2 cases[][2] = {
        {{0, 0, 0}, {0, 0, 0}},
        {{0, 0, 0}, {1, 0, 0}},
        {{0, 0, 0}, {-1, 0, 0}},
        {{0, 0, 0}, {0, 0, kPi - 1e-9}},
        {{0, 0, 0}, {0, 0, -kPi}},
        {{0, 0, kPi - 1e-12}, {0, 0, -kPi + 1e-12}},
        {{0, 0, 0}, {1e-9, 0, 0}},
        {{0, 0, 0}, {0, 1e-9, 0}},
        {{0, 0, 0}, {0, 0, 1e-12}},
        {{0, 0, 0}, {0, 100, 0}},
        {{0, 0, 0}, {0, -1000, 0}},
        {{1e3, -1e3, 2.0}, {1e3 + 0.5, -1e3 - 0.25, -2.0}},
        {{3, 4, kHalfPi}, {3, 4, -kHalfPi}},
        {{0, 0, 0}, {5, 5, kHalfPi}},
    };
    for (const auto &c : cases)
    {
        // 1e-9 m up to 100 m offsets, then 1e-11 relative (the 1000 m case: 1e-8 m).
        const SinusoidManeuver m = st.solve(c[0], c[1]);
        EXPECT_TRUE(posesNear(st.poseAt(c[0], m, m.duration()), c[1], kEndTol * std::max(1.0, std::fabs(c[1].y) / 100)))
            << toString(c[0]) << " -> " << toString(c[1]);
    }
    // Identical poses: nothing to do.
    EXPECT_EQ(st.solve(Pose2{1, 2, 3}, Pose2{1, 2, 3}).duration(), 0.0);
    // Wrap: θ = π − 1e-12 to −π + 1e-12 is a 2e-12 rad turn, not a full one.
    EXPECT_LT(st.solve(Pose2{0, 0, kPi - 1e-12}, Pose2{0, 0, -kPi + 1e-12}).duration(), 1e-11);
    // Pure rotation: ω_max bound only, T = |Δθ|/ω_max.
    EXPECT_NEAR(st.solve(Pose2{0, 0, 0}, Pose2{0, 0, 1.0}).duration(), 1.0, 1e-15);
    // Straight ahead: T = d/v_max.
    EXPECT_NEAR(st.solve(Pose2{0, 0, 0}, Pose2{2.5, 0, 0}).duration(), 2.5, 1e-15);
    // Far out the heading swing stays below half a turn: |α| ≤ π/2.
    const SinusoidManeuver far = st.solve(Pose2{0, 0, 0}, Pose2{0, 1000, 0});
    EXPECT_LE(std::fabs(far.alpha), UnicycleSinusoidSteering::kMaxHeadingAmplitude);
    EXPECT_GT(std::fabs(far.alpha), 0.1);
}

TEST(UnicycleSinusoidSteering, InputsNeverExceedBounds)
{
    PairGen gen(test::seed(303));
    const std::size_t n = test::scaled(3000);
    double phase1Peak = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const double vMax = gen.uniform(0.2, 5.0);
        const double wMax = gen.uniform(0.2, 5.0);
        const UnicycleSinusoidSteering st(vMax, wMax);
        const SinusoidManeuver m = st.solve(gen.pose(), gen.pose());
        const int samples = 200;
        for (int k = 0; k <= samples; ++k)
        {
            const UnicycleInput u = st.inputsAt(m, m.duration() * k / samples);
            ASSERT_TRUE(std::isfinite(u.v) && std::isfinite(u.omega));
            ASSERT_LE(std::fabs(u.v), vMax * (1 + kBoundSlack));
            ASSERT_LE(std::fabs(u.omega), wMax * (1 + kBoundSlack));
        }
        // Phase 1's duration is the exact minimum: a bound is reached somewhere on it. Sampled
        // on 10⁴ points: |v| is a quadratic in t, so the sampled peak misses the true one by
        // O((T1/10⁴)²) — below 1e-6 relative here.
        if (m.t1 > 0.0)
        {
            double ratio = 0.0;
            for (int k = 0; k <= 10000; ++k)
            {
                // Both ends included (the phase-1 side of T1 for the last sample).
                const UnicycleInput u = st.inputsAt(m, k == 10000 ? std::nextafter(m.t1, 0.0) : m.t1 * k / 10000);
                ratio = std::max({ratio, std::fabs(u.v) / vMax, std::fabs(u.omega) / wMax});
            }
            ASSERT_NEAR(ratio, 1.0, 1e-6);
            phase1Peak = std::max(phase1Peak, ratio);
        }
    }
    EXPECT_NEAR(phase1Peak, 1.0, 1e-6);
}

TEST(UnicycleSinusoidSteering, ClosedFormMatchesRk4)
{
    PairGen gen(test::seed(304), 3.0);
    const std::size_t n = test::scaled(200);
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const UnicycleSinusoidSteering st(gen.uniform(0.5, 2.0), gen.uniform(0.5, 2.0));
        const Pose2 a = gen.pose();
        const SinusoidManeuver m = st.solve(a, gen.pose());
        // The inputs are smooth inside each phase: integrate each phase separately, checking
        // the closed form at 8 points per phase.
        Pose2 p = a;
        double t = 0.0;
        const double bounds[2][2] = {{0.0, m.t1}, {m.t1, m.duration()}};
        for (const auto &ph : bounds)
        {
            if (!(ph[1] > ph[0]))
                continue;
            for (int k = 1; k <= 8; ++k)
            {
                const double tb = ph[0] + (ph[1] - ph[0]) * k / 8;
                p = rk4(st, m, p, t, tb, 400);
                t = tb;
                const double err = poseError(p, st.poseAt(a, m, t));
                worst = std::max(worst, err);
                ASSERT_LE(err, 1e-6) << "t = " << t << " of " << m.duration();
            }
        }
    }
    std::cout << "[ info     ] worst RK4 deviation: " << worst << "\n";
}

TEST(UnicycleSinusoidSteering, ArcLengthMatchesQuadrature)
{
    PairGen gen(test::seed(305), 5.0);
    const std::size_t n = test::scaled(200);
    for (std::size_t i = 0; i < n; ++i)
    {
        const UnicycleSinusoidSteering st(gen.uniform(0.5, 2.0), gen.uniform(0.5, 2.0));
        const Pose2 a = gen.pose();
        const Pose2 b = gen.pose();
        const SinusoidManeuver m = st.solve(a, b);
        // Composite midpoint rule of |v| on 10⁵ points per phase (v jumps at the phase switch;
        // |v| has kinks inside phase 2: O(h²) convergence).
        const int q = 100000;
        double s = 0.0;
        const double h1 = m.t1 / q;
        const double h2 = m.t2 / q;
        for (int k = 0; k < q; ++k)
            s += std::fabs(st.inputsAt(m, (k + 0.5) * h1).v) * h1 +
                 std::fabs(st.inputsAt(m, m.t1 + (k + 0.5) * h2).v) * h2;
        const double len = st.length(m);
        ASSERT_NEAR(len, s, 1e-6 * std::max(1.0, s));
        // The path is no shorter than the chord.
        ASSERT_GE(len, std::hypot(b.x - a.x, b.y - a.y) - 1e-9);
    }
}

TEST(UnicycleSinusoidSteering, TimeOfRecoversThePhase)
{
    PairGen gen(test::seed(306));
    const UnicycleSinusoidSteering st(1.3, 0.7);
    const std::size_t n = test::scaled(5000);
    for (std::size_t i = 0; i < n; ++i)
    {
        const Pose2 a = gen.pose();
        const SinusoidManeuver m = st.solve(a, gen.pose());
        const double t = gen.uniform(0.0, m.duration());
        const Pose2 p = st.poseAt(a, m, t);
        double err = -1.0;
        const double back = st.timeOf(a, m, p, &err);
        ASSERT_LE(err, 1e-9);
        ASSERT_TRUE(posesNear(st.poseAt(a, m, back), p, 1e-9));
        // Same time, or a later visit of the same pose (never an earlier one).
        ASSERT_TRUE(std::fabs(back - t) <= 1e-6 * m.duration() || back > t) << back << " vs " << t;
    }
}

TEST(UnicycleSinusoidSteering, RetimingKeepsTheGeometry)
{
    PairGen gen(test::seed(307));
    const UnicycleSinusoidSteering st(1.0, 1.0);
    for (int i = 0; i < 1000; ++i)
    {
        const Pose2 a = gen.pose();
        const SinusoidManeuver m = st.solve(a, gen.pose());
        const double k = gen.uniform(1.0, 3.0);
        const SinusoidManeuver r = st.retimed(m, k * m.duration());
        ASSERT_NEAR(r.duration(), k * m.duration(), 1e-12 * m.duration());
        const double t = gen.uniform(0.0, m.duration());
        ASSERT_TRUE(posesNear(st.poseAt(a, r, k * t), st.poseAt(a, m, t), 1e-9));
        const UnicycleInput u = st.inputsAt(m, t);
        const UnicycleInput w = st.inputsAt(r, k * t);
        ASSERT_NEAR(w.v * k, u.v, 1e-9);
        ASSERT_NEAR(w.omega * k, u.omega, 1e-9);
    }
}

TEST(UnicycleSinusoidSteering, InvariantUnderRigidMotionsAndBoundedByCostBound)
{
    PairGen gen(test::seed(308), 5.0);
    const UnicycleSinusoidSteering st(0.8, 1.7);
    for (int i = 0; i < 20000; ++i)
    {
        const Pose2 a = gen.pose();
        const Pose2 b = gen.pose();
        const Pose2 g = gen.pose();
        const double c = st.solve(a, b).duration();
        const double d = st.solve(fromLocalFrame(g, a), fromLocalFrame(g, b)).duration();
        ASSERT_NEAR(c, d, 1e-9 * std::max(1.0, c));
        // Positions in [−5, 5]²: diagonal 10√2.
        ASSERT_LE(c, st.costBound(10.0 * std::sqrt(2.0)));
    }
}

TEST(UnicycleSinusoidSteering, LateralOffsetCostInClosedForm)
{
    // Pure lateral offset d ≤ 2, v_max = ω_max = 1: no phase 1; the midpoint chart wins, where
    // z3 runs from d/2 to −d/2 (Z = d/2 ≤ L = 1), so |α| = |β| = √(d/π) and the v bound gives
    // T = 2π·√(β² + α²Z²) = 2√(πd)·√(1 + d²/4): continuous, ∝ √d near the start.
    const UnicycleSinusoidSteering st(1.0, 1.0);
    double previous = HUGE_VAL;
    for (double d = 1.0; d > 1e-12; d *= 0.1)
    {
        const SinusoidManeuver m = st.solve(Pose2{0, 0, 0}, Pose2{0, d, 0});
        EXPECT_EQ(m.t1, 0.0);
        if (d >= 1e-4)  // below, the charts tie to rounding and the start chart is kept
        {
            EXPECT_NEAR(m.frame.y, 0.5 * d, 1e-16) << "the midpoint chart";
        }
        const double c = m.duration();
        EXPECT_NEAR(c, 2.0 * std::sqrt(kPi * d) * std::sqrt(1.0 + 0.25 * d * d), 1e-14 * c) << d;
        EXPECT_LT(c, previous);
        previous = c;
    }
    // The chart choice never loses to the start chart: compare against a start-chart bound.
    EXPECT_LT(st.solve(Pose2{0, 0, 0}, Pose2{0, 1, 0}).duration(), 2.0 * std::sqrt(kPi) * std::sqrt(2.0));
}

TEST(UnicycleSinusoidSteering, BadInputThrowsNamingTheValue)
{
    auto message = [](auto &&fn) {
        try
        {
            fn();
        }
        catch (const std::invalid_argument &e)
        {
            return std::string(e.what());
        }
        return std::string("<no exception>");
    };
    EXPECT_EQ(message([] { UnicycleSinusoidSteering(-1.0, 1.0); }), "v_max must be > 0, got -1");
    EXPECT_EQ(message([] { UnicycleSinusoidSteering(0.0, 1.0); }), "v_max must be > 0, got 0");
    EXPECT_EQ(message([] { UnicycleSinusoidSteering(1.0, 0.0); }), "omega_max must be > 0, got 0");
    EXPECT_EQ(message([] { UnicycleSinusoidSteering(1.0, -2.5); }), "omega_max must be > 0, got -2.5");
    EXPECT_EQ(message([] { UnicycleSinusoidSteering(std::nan(""), 1.0); }), "v_max must be finite and > 0, got nan");
    EXPECT_EQ(message([] { UnicycleSinusoidSteering(1.0, HUGE_VAL); }), "omega_max must be finite and > 0, got inf");
    const UnicycleSinusoidSteering st;
    const double nan = std::nan("");
    EXPECT_NE(message([&] { st.solve(Pose2{nan, 0, 0}, Pose2{}); }).find("start pose"), std::string::npos);
    EXPECT_NE(message([&] { st.solve(Pose2{}, Pose2{0, HUGE_VAL, 0}); }).find("goal pose"), std::string::npos);
    EXPECT_NE(message([&] { st.solve(Pose2{}, Pose2{0, 0, -HUGE_VAL}); }).find("non-finite"), std::string::npos);
    const SinusoidManeuver m = st.solve(Pose2{}, Pose2{1, 1, 1});
    EXPECT_EQ(message([&] { st.retimed(m, -1.0); }), "new maneuver duration must be finite and > 0, got -1");
    EXPECT_EQ(message([&] { st.retimed(m, nan); }), "new maneuver duration must be finite and > 0, got nan");
}

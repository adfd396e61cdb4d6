// SPDX-License-Identifier: BSD-3-Clause
// Property test of the fixed-final-state connection over ~10⁶ random and structured pairs:
// solve() never throws for distinct states, τ* minimizes c(τ) = τ + α/τ − β/τ² + γ/τ³ (a
// stationary point to 1e-6 relative in τ, never beaten on a dense grid, a root of the cost
// quartic to a few ulps) and the path ends at the goal. KINOSTEER_TEST_SCALE scales the count.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "TestSeed.h"
#include "kinosteer/steering/FixedFinalStateSteering.h"
#include "kinosteer/steering/Quartic.h"

using namespace kinosteer;

namespace
{
    constexpr double kEps = std::numeric_limits<double>::epsilon();
    /// Rounding slack of a cost comparison, in ulps of the largest term of
    /// c(τ) = τ + α/τ − β/τ² + γ/τ³: two Horner evaluations of four terms each.
    constexpr double kCostUlps = 16.0;
    /// Relative step of the stationarity check: c(τ*) ≤ c(τ*(1 ± 1e-6)).
    constexpr double kStationaryStep = 1e-6;
    /// Residual of the quartic τ⁴ − ατ² + 2βτ − 3γ at τ*, in ulps of its largest term
    /// (the Newton runs stop at the rounding level of f).
    constexpr double kResidualUlps = 64.0;
    /// Goal reached to this many ulps of the largest term of the end-point formulas
    /// p₀ + v₀τ + c₂τ² + c₃τ³ and v₀ + 2c₂τ + 3c₃τ².
    constexpr double kEndUlps = 64.0;
    /// Pairs per state dimension D = 1, 2, 3 (× KINOSTEER_TEST_SCALE): 3.3·10⁵ each, 10⁶ in all.
    constexpr std::size_t kPairsPerDimension = 340000;

    /// The largest |term| of c(τ): the scale of its rounding.
    double costTermScale(double a, double b, double g, double tau)
    {
        return tau + a / tau + std::fabs(b) / (tau * tau) + g / (tau * tau * tau);
    }

    enum class Kind
    {
        Random,             ///< uniform positions and velocities
        TinyLinearTerm,     ///< v₁ = −v₀ + O(1e-9·v): β ≈ 1e-9 of the other coefficients
        OppositeVelocities, ///< v₁ = −v₀ exactly on every axis: β = 0
        SamePosition,       ///< Δp = 0, v ≠ 0: γ = β = 0, τ* = √α
        NearPair,           ///< Δp ~ 1e-7 of the velocity scale: the loop-back connections
        Coasting,           ///< v₀ ≈ v₁ ≈ Δ/T: almost no energy, τ* ≈ T
        Count
    };

    const char *name(Kind k)
    {
        static const char *names[] = {"random", "tiny linear term", "v0 = -v1", "dp = 0", "near pair", "coasting"};
        return names[static_cast<int>(k)];
    }

    template <int D>
    struct Pair
    {
        DoubleIntegratorVector<D> a, b;
    };

    template <int D>
    Pair<D> makePair(std::mt19937_64 &rng, Kind kind, double scale)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        Pair<D> pr;
        for (int i = 0; i < D; ++i)
        {
            const double p0 = scale * u(rng), v0 = scale * u(rng);
            double p1 = scale * u(rng), v1 = scale * u(rng);
            switch (kind)
            {
            case Kind::Random:
                break;
            case Kind::TinyLinearTerm:
                v1 = -v0 + 1e-9 * scale * u(rng);
                break;
            case Kind::OppositeVelocities:
                v1 = -v0;
                break;
            case Kind::SamePosition:
                p1 = p0;
                break;
            case Kind::NearPair:
                p1 = p0 + 1e-7 * scale * u(rng);
                v1 = v0 + 1e-7 * scale * u(rng);
                break;
            case Kind::Coasting:
            {
                const double T = 0.5 + std::fabs(u(rng));
                v1 = v0 * (1.0 + 1e-6 * u(rng));
                p1 = p0 + 0.5 * (v0 + v1) * T;
                break;
            }
            case Kind::Count:
                break;
            }
            pr.a(i) = p0;
            pr.a(D + i) = v0;
            pr.b(i) = p1;
            pr.b(D + i) = v1;
        }
        // Δp = 0 with v = 0 on all axes would be the same state; keep one velocity.
        if (kind == Kind::SamePosition && pr.a.template tail<D>().isZero() && pr.b.template tail<D>().isZero())
            pr.a(D) = scale;
        return pr;
    }

    /// Every property of one connection; the message names the failing one.
    template <int D>
    ::testing::AssertionResult checkConnection(const FixedFinalStateSteering<D> &steer, const DoubleIntegratorVector<D> &a,
                                               const DoubleIntegratorVector<D> &b)
    {
        std::ostringstream where;
        where.precision(17);
        where << std::hexfloat << "\n  from " << a.transpose() << "\n  to   " << b.transpose() << "\n  r " << steer.energyWeight();
        FixedFinalStatePath<D> path;
        try
        {
            path = steer.solve(a, b);
        }
        catch (const std::exception &e)
        {
            return ::testing::AssertionFailure() << "solve() threw: " << e.what() << where.str();
        }
        const double tau = path.duration;
        if (!(tau > 0.0) || !std::isfinite(tau) || !std::isfinite(path.cost))
            return ::testing::AssertionFailure() << "bad duration " << tau << " / cost " << path.cost << where.str();
        double al, be, ga;
        steer.costCoefficients(a, b, al, be, ga);
        auto c = [&](double t) { return steer.costForDuration(a, b, t); };
        const double slack = kCostUlps * kEps * costTermScale(al, be, ga, tau);
        const double cStar = c(tau);
        if (!(std::fabs(path.cost - cStar) <= slack))
            return ::testing::AssertionFailure() << "path.cost " << path.cost << " != c(τ*) " << cStar << where.str();
        // Stationary: no better cost at τ*(1 ± 1e-6).
        for (double f : {1.0 - kStationaryStep, 1.0 + kStationaryStep})
            if (!(cStar <= c(f * tau) + slack))
                return ::testing::AssertionFailure() << "c(τ*) = " << cStar << " > c(" << f << "·τ*) = " << c(f * tau)
                                                     << " (τ* " << tau << ")" << where.str();
        // Global: never beaten on a logarithmic grid over six decades around τ*.
        for (int s = -60; s <= 60; ++s)
        {
            const double t = tau * std::pow(10.0, s / 20.0);
            if (!(cStar <= c(t) + kCostUlps * kEps * costTermScale(al, be, ga, t)))
                return ::testing::AssertionFailure() << "c(τ*) = " << cStar << " > c(" << t << ") = " << c(t) << " (τ* "
                                                     << tau << ")" << where.str();
        }
        // A root of τ⁴ − ατ² + 2βτ − 3γ to rounding.
        const double q = ((tau * tau - al) * tau + 2.0 * be) * tau - 3.0 * ga;
        const double qScale = std::max({tau * tau * tau * tau, al * tau * tau, 2.0 * std::fabs(be) * tau, 3.0 * ga});
        if (!(std::fabs(q) <= kResidualUlps * kEps * qScale))
            return ::testing::AssertionFailure() << "quartic residual " << q << " at τ* " << tau << " (scale " << qScale << ")"
                                                 << where.str();
        // Ends at the goal.
        const auto end = path.stateAt(tau);
        for (int i = 0; i < D; ++i)
        {
            const double v0 = a(D + i);
            const double pTerms = std::fabs(a(i)) + std::fabs(v0) * tau + std::fabs(path.c2(i)) * tau * tau +
                                  std::fabs(path.c3(i)) * tau * tau * tau + std::fabs(b(i));
            const double vTerms = std::fabs(v0) + 2.0 * std::fabs(path.c2(i)) * tau + 3.0 * std::fabs(path.c3(i)) * tau * tau +
                                  std::fabs(b(D + i));
            if (!(std::fabs(end(i) - b(i)) <= kEndUlps * kEps * pTerms) ||
                !(std::fabs(end(D + i) - b(D + i)) <= kEndUlps * kEps * vTerms))
                return ::testing::AssertionFailure() << "misses the goal on axis " << i << ": " << end.transpose() << where.str();
        }
        return ::testing::AssertionSuccess();
    }

    template <int D>
    void checkManyPairs(std::uint64_t seedValue)
    {
        std::mt19937_64 rng(kinosteer::test::seed(seedValue));
        const std::array<double, 3> weights = {0.01, 1.0, 100.0};
        std::uniform_real_distribution<double> logScale(-6.0, 4.0);
        const std::array<FixedFinalStateSteering<D>, 3> steer = {
            FixedFinalStateSteering<D>(DoubleIntegratorLimits<D>::box(-1e5, 1e5, 1e5, 1e5), weights[0]),
            FixedFinalStateSteering<D>(DoubleIntegratorLimits<D>::box(-1e5, 1e5, 1e5, 1e5), weights[1]),
            FixedFinalStateSteering<D>(DoubleIntegratorLimits<D>::box(-1e5, 1e5, 1e5, 1e5), weights[2])};
        const std::size_t n = kinosteer::test::scaled(kPairsPerDimension);
        const int kinds = static_cast<int>(Kind::Count);
        for (std::size_t k = 0; k < n; ++k)
        {
            // Half random pairs, half spread over the structured kinds; scales 1e-6 … 1e4.
            const Kind kind = k % 2 == 0 ? Kind::Random : static_cast<Kind>(1 + (k / 2) % (kinds - 1));
            const double scale = std::pow(10.0, logScale(rng));
            const auto pr = makePair<D>(rng, kind, scale);
            if (pr.a == pr.b)
                continue;
            ASSERT_TRUE(checkConnection(steer[k % 3], pr.a, pr.b)) << "case " << k << " (" << name(kind) << ", scale " << scale << ")";
        }
    }
}  // namespace

TEST(FixedFinalStateProperty, ManyPairs1D) { checkManyPairs<1>(91); }
TEST(FixedFinalStateProperty, ManyPairs2D) { checkManyPairs<2>(92); }
TEST(FixedFinalStateProperty, ManyPairs3D) { checkManyPairs<3>(93); }

/// The pair that made the solver throw "the cost quartic has no positive root": the linear
/// term 24rΣΔ(v₀ + v₁) is 3.4e-7 against 12.1 and 399 (3.8e-9 after scaling), and the
/// textbook resolvent m lost s² = 2m − p ≈ q²/(p² − 4r) = 3.3e-18 (against |p| = 0.61) to
/// cancellation (s = 0: no roots).
TEST(FixedFinalStateProperty, RegressionTinyLinearTerm)
{
    const FixedFinalStateSteering<2> steer(DoubleIntegratorLimits<2>::box(-10.0, 10.0, 2.0, 1.0), 1.0);
    DoubleIntegratorVector<2> a, b;
    a << 0x1.2c77cc529580fp+2, 0x1.660b2bf834f4ap+2, 0x1.b245b742d6cp-3, -0x1.ba63a2f04a17ap+0;
    b << 8.0, 6.0, 0.0, 0.0;
    ASSERT_TRUE(checkConnection(steer, a, b));
    // β ≈ 0: τ*² ≈ α/2 + √(α²/4 + 3γ), the biquadratic root, to ~β/(∂f/∂τ) ≈ 1e-9.
    double al, be, ga;
    steer.costCoefficients(a, b, al, be, ga);
    const double tauB = std::sqrt(0.5 * al + std::sqrt(0.25 * al * al + 3.0 * ga));
    const auto path = steer.solve(a, b);
    EXPECT_NEAR(path.duration, 5.19055412280896, 1e-13);
    EXPECT_NEAR(path.duration, tauB, 1e-8);
    // The general quartic solver finds the same root (and its negative twin).
    double roots[4];
    ASSERT_EQ(solveDepressedQuartic(-al, 2.0 * be, -3.0 * ga, roots), 2);
    EXPECT_NEAR(roots[1], path.duration, 1e-14 * path.duration);
    EXPECT_LT(roots[0], 0.0);
}

/// Tiny q with r < 0: Ferrari's factor split s = √z, z ≈ q²/(p² − 4r), must survive for every
/// magnitude of q down to the point where q² underflows to the biquadratic branch.
TEST(FixedFinalStateProperty, QuarticKeepsRootsForTinyLinearTerms)
{
    double roots[4];
    for (int e = 0; e <= 300; e += 3)
    {
        // (y² + s·y + u)(y² − s·y + w), u = −3 (real pair), w = 2 (complex pair).
        const double s = std::pow(10.0, -e / 2.0), u = -3.0, w = 2.0;
        const double p = u + w - s * s, q = s * (w - u), r = u * w;
        ASSERT_EQ(solveDepressedQuartic(p, q, r, roots), 2) << "q " << q;
        const double disc = std::sqrt(s * s - 4.0 * u);
        const double lo = -0.5 * (s + disc), hi = u / lo;  // roots of y² + s·y + u
        EXPECT_NEAR(roots[0], lo, 2.0 * kEps * std::fabs(lo)) << "q " << q;
        EXPECT_NEAR(roots[1], hi, 2.0 * kEps * std::fabs(hi)) << "q " << q;
        // Four real roots −2 − ε, −1 + ε, 1, 2 with Σ = 0 and q = O(ε).
        const double eps = std::pow(10.0, -e / 20.0);
        const double x[4] = {-2.0 - eps, -1.0 + eps, 1.0, 2.0};
        const double e2 = x[0] * x[1] + x[0] * x[2] + x[0] * x[3] + x[1] * x[2] + x[1] * x[3] + x[2] * x[3];
        const double e3 = x[0] * x[1] * x[2] + x[0] * x[1] * x[3] + x[0] * x[2] * x[3] + x[1] * x[2] * x[3];
        const double e4 = x[0] * x[1] * x[2] * x[3];
        ASSERT_EQ(solveDepressedQuartic(e2, -e3, e4, roots), 4) << "ε " << eps;
        for (int i = 0; i < 4; ++i)
            EXPECT_NEAR(roots[i], x[i], 1e-14 * std::fabs(x[i])) << "ε " << eps;
    }
}

/// minimizeFreeTimeCost on the shapes of f = τ⁴ − ατ² + 2βτ − 3γ: one root on the convex
/// part, one on the concave part (0, √(α/6)], three roots with either local minimum the
/// global one, and the degenerate γ = 0 (Δp = 0) and α = 0 (at rest) cases.
TEST(FixedFinalStateProperty, FreeTimeCostShapes)
{
    auto c = [](double a, double b, double g, double t) { return t + ((g / t - b) / t + a) / t; };
    auto globalMin = [&](double a, double b, double g) {
        double best = std::numeric_limits<double>::infinity();
        for (double t = 1e-3; t < 1e3; t *= 1.0001)
            best = std::min(best, c(a, b, g, t));
        return best;
    };
    // α = 0 (at rest at both ends, r = 1, Δ = 1): τ⁴ = 3γ = 36, τ* = √6.
    EXPECT_NEAR(minimizeFreeTimeCost(0.0, 0.0, 12.0).tau, std::sqrt(6.0), 4.0 * kEps * std::sqrt(6.0));
    // γ = 0: f = τ²(τ² − α), τ* = √α, c* = 2√α.
    EXPECT_NEAR(minimizeFreeTimeCost(4.0, 0.0, 0.0).tau, 2.0, 4.0 * kEps);
    EXPECT_NEAR(minimizeFreeTimeCost(4.0, 0.0, 0.0).cost, 4.0, 8.0 * kEps);
    // f = (τ − 1)(τ − 2)(τ − 3)(τ + 6) = τ⁴ − 25τ² + 60τ − 36: α = 25, β = 30, γ = 12; roots
    // 1 (concave part, τᵢ = √(25/6) = 2.04) and 3 (convex part) are the local minima.
    {
        const auto m = minimizeFreeTimeCost(25.0, 30.0, 12.0);
        const double c1 = c(25.0, 30.0, 12.0, 1.0), c3 = c(25.0, 30.0, 12.0, 3.0);
        EXPECT_NEAR(m.tau, c1 < c3 ? 1.0 : 3.0, 1e-14);
        EXPECT_NEAR(m.cost, std::min(c1, c3), 1e-14);
        EXPECT_LE(m.cost, globalMin(25.0, 30.0, 12.0) + 1e-14);
    }
    // Three positive roots (r₀ and r₂ the local minima) with Σ = 0: 0.5, 1, 4, −5.5 and
    // 0.2, 3, 3.5, −6.7.
    for (const auto &r : {std::array<double, 4>{0.5, 1.0, 4.0, -5.5}, std::array<double, 4>{0.2, 3.0, 3.5, -6.7}})
    {
        const double e2 = r[0] * r[1] + r[0] * r[2] + r[0] * r[3] + r[1] * r[2] + r[1] * r[3] + r[2] * r[3];
        const double e3 = r[0] * r[1] * r[2] + r[0] * r[1] * r[3] + r[0] * r[2] * r[3] + r[1] * r[2] * r[3];
        const double e4 = r[0] * r[1] * r[2] * r[3];
        // Π(τ − rᵢ) = τ⁴ + e₂τ² − e₃τ + e₄ = τ⁴ − ατ² + 2βτ − 3γ.
        const double a = -e2, b = -0.5 * e3, g = -e4 / 3.0;
        ASSERT_GE(a, 0.0);
        ASSERT_GE(g, 0.0);
        const auto m = minimizeFreeTimeCost(a, b, g);
        const double cl = c(a, b, g, r[0]), cr = c(a, b, g, r[2]);
        EXPECT_NEAR(m.tau, cl < cr ? r[0] : r[2], 1e-13) << r[0];
        EXPECT_LE(m.cost, globalMin(a, b, g) + 1e-13);
    }
    // Identical states (α = β = γ = 0): τ* = 0, c* = 0, no throw.
    EXPECT_EQ(minimizeFreeTimeCost(0.0, 0.0, 0.0).tau, 0.0);
}

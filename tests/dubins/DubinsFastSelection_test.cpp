// SPDX-License-Identifier: BSD-3-Clause
// The fast word selection of DubinsSteering (bound-ordered pruning, LSL/RSR lengths from
// sign tests in distance(), snap penalty) against a brute-force evaluation of all six words
// (candidates()), and the near pair whose split identity the kArcSnap slack used to break.

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "CarCases.h"
#include "TestSeed.h"
#include "kinosteer/steering/DubinsSteering.h"

using namespace kinosteer;

TEST(DubinsFastSelection, MatchesBruteForceOverAllWords)
{
    std::mt19937_64 rng(test::seed(77001));
    std::array<DubinsPath, 6> all;
    std::size_t cases = 0;
    for (double rho : {1.0, 0.3, 2.5, 40.0})
    {
        const DubinsSteering dub(rho);
        auto pairs = test::randomPairs(rng, test::scaled(20000), 12.0 * rho);
        const auto structured = test::structuredPairs(rng, test::scaled(800), rho);
        pairs.insert(pairs.end(), structured.begin(), structured.end());
        for (const auto &p : pairs)
        {
            const double tol = 1e-9 * test::scale(p, rho);
            const std::size_t n = dub.candidates(p.from, p.to, all);
            ASSERT_GE(n, 1u);
            double brute = all[0].length();
            for (std::size_t i = 1; i < n; ++i)
                brute = std::min(brute, all[i].length());
            const double fast = dub.distance(p.from, p.to);
            const DubinsPath path = dub.solve(p.from, p.to);
            ASSERT_TRUE(std::isfinite(fast)) << p.kind << " " << toString(p.from) << " -> " << toString(p.to);
            ASSERT_NEAR(fast, brute, tol) << p.kind << " " << toString(p.from) << " -> " << toString(p.to);
            ASSERT_NEAR(path.length(), fast, tol) << p.kind << " " << toString(p.from) << " -> " << toString(p.to);
            ++cases;
        }
    }
    EXPECT_GE(cases, test::scaled(100000));
}

TEST(DubinsFastSelection, SnappedWordDoesNotUndercutTheSplit)
{
    // Long-run failure (seed 7, scale 100): an LRL whose last arc was snapped by ~4e-10
    // undercut the exact remainder by 1.05e-9 at f = 0.25.
    const Pose2 from{3.4797256876920066, -2.2370426292288226, 1.9381297151280394};
    const Pose2 to{3.4797256888722736, -2.2370426318498922, 1.9381297172015677};
    for (double rho : {1.0})
    {
        const DubinsSteering dub(rho);
        const Pose2 origin{0.0, 0.0, 0.0};
        const Pose2 goal = toLocalFrame(from, to);
        const auto local = dub.solve(origin, goal);
        const double tol = 1e-9 * (rho + std::hypot(to.x - from.x, to.y - from.y));
        ASSERT_LE(test::poseError(endPose(origin, local.path), goal, rho), tol);
        for (double f : {0.25, 0.5, 0.75})
        {
            const Pose2 mid = dub.sample(origin, local, f);
            const double split = dub.distance(origin, mid) + dub.distance(mid, goal);
            EXPECT_NEAR(split, local.length(), tol) << "f=" << f;
        }
    }
}

TEST(DubinsFastSelection, SignTestAndPruningBoundaries)
{
    // distance() and solve() take LSL/RSR lengths from sign tests (t ≤ W decided by the half
    // planes of A and e^{iφ} and the sign of A × e^{iφ}), fall back to arctangents within
    // 1e-9 of a boundary, and prune LSR/RSL/CCC against the exact outer lengths. Goals placed
    // on and around each switch of those rules, at several radii and offsets from 0 to 1e-6
    // on both sides: the result must equal the brute force over all six words.
    std::mt19937_64 rng(test::seed(77002));
    std::uniform_real_distribution<double> ang(-kPi, kPi), len(0.0, 12.0);
    std::array<DubinsPath, 6> all;
    std::size_t cases = 0;
    const double offsets[] = {0.0, 1e-13, -1e-13, 1e-11, -1e-11, 1e-9, -1e-9, 3e-9, -3e-9, 1e-7, -1e-7, 1e-6, -1e-6};
    for (double rho : {1.0, 0.3, 2.5, 40.0})
    {
        const DubinsSteering dub(rho);
        auto check = [&](const Pose2 &from, const Pose2 &local, const char *kind) {
            const Pose2 to = test::fromLocal(from, local);
            const test::PosePair p{from, to, kind};
            const double tol = 1e-9 * test::scale(p, rho);
            const std::size_t n = dub.candidates(from, to, all);
            double brute = all[0].length();
            for (std::size_t i = 1; i < n; ++i)
                brute = std::min(brute, all[i].length());
            const double fast = dub.distance(from, to);
            const DubinsPath path = dub.solve(from, to);
            ASSERT_NEAR(fast, brute, tol) << kind << " rho=" << rho << " " << toString(from) << " -> " << toString(to);
            ASSERT_NEAR(path.length(), fast, tol) << kind << " rho=" << rho << " " << toString(from) << " -> "
                                                  << toString(to);
            ASSERT_LE(test::poseError(endPose(from, path.path), to, rho), tol)
                << kind << " rho=" << rho << " " << toString(from) << " -> " << toString(to);
            ++cases;
        };
        for (int i = 0; i < 300; ++i)
        {
            const Pose2 from = test::randomPose(rng, 10.0 * rho);
            const double phi = ang(rng), d = len(rng);
            for (double e : offsets)
            {
                // sin φ = 0: φ at 0 and ±π (W at the wrap boundary).
                for (double ph : {0.0, kPi, -kPi})
                    check(from, Pose2{d * std::cos(phi) * rho, d * std::sin(phi) * rho, ph + e}, "phi-boundary");
                // A_y = 0 (LSL) / A'_y = 0 (RSR): y = 1 − cos φ or −(1 − cos φ), in units of ρ.
                const double omc = 1.0 - std::cos(phi);
                for (double side : {1.0, -1.0})
                    check(from, Pose2{(d - 6.0) * rho, (side * omc + e) * rho, phi}, "A-on-axis");
                // A ∥ e^{iφ} (A × e^{iφ} = 0): the goal's left circle centre ahead of the start's
                // along φ, i.e. straight LSL with t = 0 or t = W (and the RSR mirror).
                for (double side : {1.0, -1.0})
                {
                    const double cx = (d + e) * std::cos(phi), cy = (d + e) * std::sin(phi);
                    // A = (x − sin φ, y − 1 + cos φ) for LSL; mirrored for RSR.
                    const double x = cx + std::sin(phi), y = side * (cy + 1.0 - std::cos(phi));
                    check(from, Pose2{x * rho, y * rho, side * phi}, "A-parallel");
                }
                // LSR/RSL tangent existence: |B| = 2 (the circles touch), u = 0.
                for (double side : {1.0, -1.0})
                {
                    const double bx = (2.0 + e) * std::cos(phi), by = (2.0 + e) * std::sin(phi);
                    // B = (x + sin φ', y − 1 − cos φ') with φ' the goal heading.
                    const double ph = ang(rng);
                    check(from, Pose2{(bx - std::sin(ph)) * rho, side * (by + 1.0 + std::cos(ph)) * rho, side * ph},
                          "inner-touch");
                }
                // CCC existence: |A| = 4 (the middle circle just fits).
                for (double side : {1.0, -1.0})
                {
                    const double ax = (4.0 + e) * std::cos(phi), ay = (4.0 + e) * std::sin(phi);
                    const double ph = ang(rng);
                    check(from, Pose2{(ax + std::sin(ph)) * rho, side * (ay + 1.0 - std::cos(ph)) * rho, side * ph},
                          "ccc-limit");
                }
            }
        }
    }
    EXPECT_EQ(cases, 4u * 300u * 13u * 11u);
}

// SPDX-License-Identifier: BSD-3-Clause
// The pruned Reeds–Shepp selection (shared image quantities, sign pre-tests before the
// arctangents, exact-length bounds) against a brute-force evaluation of every formula
// image (candidates(): all 44 evaluations, which cover the 48 words), plain and weighted.

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "CarCases.h"
#include "TestSeed.h"
#include "kinosteer/steering/ReedsSheppSteering.h"

using namespace kinosteer;

TEST(ReedsSheppFastSelection, MatchesBruteForceOverAllWords)
{
    std::mt19937_64 rng(test::seed(77002));
    std::array<ReedsSheppPath, kReedsSheppMaxCandidates> all;
    std::size_t cases = 0;
    for (double rho : {1.0, 0.3, 2.5, 40.0})
    {
        const ReedsSheppSteering rs(rho);
        const ReedsSheppSteering weighted(rho, ReedsSheppCost{2.5, 0.7 * rho});
        auto pairs = test::randomPairs(rng, test::scaled(20000), 12.0 * rho);
        const auto structured = test::structuredPairs(rng, test::scaled(800), rho);
        pairs.insert(pairs.end(), structured.begin(), structured.end());
        std::size_t k = 0;
        for (const auto &p : pairs)
        {
            const double tol = 1e-9 * test::scale(p, rho);
            const std::size_t n = rs.candidates(p.from, p.to, all);
            ASSERT_GE(n, 1u);
            const double fast = rs.distance(p.from, p.to);
            ASSERT_TRUE(std::isfinite(fast)) << p.kind << " " << toString(p.from) << " -> " << toString(p.to);
            ASSERT_NEAR(fast, all[0].cost, tol) << p.kind << " " << toString(p.from) << " -> " << toString(p.to);
            if (++k % 8 == 0)  // the weighted cost through the same pruning
            {
                const std::size_t nw = weighted.candidates(p.from, p.to, all);
                ASSERT_GE(nw, 1u);
                ASSERT_NEAR(weighted.distance(p.from, p.to), all[0].cost, tol)
                    << "weighted " << p.kind << " " << toString(p.from) << " -> " << toString(p.to);
            }
            ++cases;
        }
    }
    EXPECT_GE(cases, test::scaled(100000));
}

TEST(ReedsSheppFastSelection, CostOnlyDistanceAtSignTestBoundaries)
{
    // distance() keeps no candidate and takes the L+S+L+ (8.1) cost from sign tests when
    // t, v ∈ (0, π) surely (sines beyond 1e-8), and the L+R−(π/2)S−R− (8.10) plain cost when
    // t ∈ (0, π), v ∈ (−π, 0) surely, falling back to arctangents otherwise. Goals on and
    // around the switches of those tests (8.1: A on the image's x axis, t ∈ {0, π}; A
    // parallel to e^{iφ}, v ∈ {0, π}; 8.10: B_x = 0, t ∈ {0, π}; B parallel to e^{iφ},
    // v ∈ {0, −π}), in all four images (as is, time-flip, reflect, both), at several radii,
    // plain and weighted: distance() must equal the brute force and solve().
    std::mt19937_64 rng(test::seed(77003));
    std::uniform_real_distribution<double> ang(-kPi, kPi), len(0.0, 14.0);
    std::array<ReedsSheppPath, kReedsSheppMaxCandidates> all;
    std::size_t cases = 0;
    const double offsets[] = {0.0, 1e-13, -1e-13, 1e-10, -1e-10, 1e-9, -1e-9, 1e-8, -1e-8, 3e-8, -3e-8, 1e-6, -1e-6};
    for (double rho : {1.0, 0.3, 2.5, 40.0})
    {
        const ReedsSheppSteering costs[] = {ReedsSheppSteering(rho), ReedsSheppSteering(rho, ReedsSheppCost{2.5, 0.7 * rho}),
                                            ReedsSheppSteering(rho, ReedsSheppCost{0.5, 0.0}),
                                            ReedsSheppSteering(rho, ReedsSheppCost{1.0, 3.0 * rho})};
        for (int i = 0; i < 120; ++i)
        {
            const Pose2 from = test::randomPose(rng, 10.0 * rho);
            const double phi = ang(rng), d = len(rng), dir = ang(rng);
            for (double e : offsets)
                for (int kind = 0; kind < 5; ++kind)
                    for (int image = 0; image < 4; ++image)
                    {
                        // The goal (x, y, φ') of the image, in units of ρ.
                        double x, y, ph = phi;
                        const double s = std::sin(ph), m = 1.0 - std::cos(ph);
                        if (kind == 0)  // A = (x − s, y − m) on the x axis (±e)
                            x = (d - 7.0) + s, y = m + e;
                        else if (kind == 1)  // A ∥ e^{iφ'} (offset e across)
                            x = d * std::cos(ph) - e * std::sin(ph) + s, y = d * std::sin(ph) + e * std::cos(ph) + m;
                        else if (kind == 3)  // B = (x + s, y + m − 2) with B_x = ±e
                            x = -s + e, y = (d - 7.0) - m + 2.0;
                        else if (kind == 4)  // B ∥ e^{iφ'} (offset e across)
                            x = d * std::cos(ph) - e * std::sin(ph) - s, y = d * std::sin(ph) + e * std::cos(ph) - m + 2.0;
                        else  // A at a random direction, φ' near 0 or π (sin φ' ≈ 0)
                        {
                            ph = (i % 2 ? kPi : 0.0) + e;
                            const double s2 = std::sin(ph), m2 = 1.0 - std::cos(ph);
                            x = d * std::cos(dir) + s2, y = d * std::sin(dir) + m2;
                        }
                        // Back from the image: time-flip (−x, y, −φ), reflect (x, −y, −φ).
                        if (image & 1)
                            x = -x, ph = -ph;
                        if (image & 2)
                            y = -y, ph = -ph;
                        const Pose2 to = test::fromLocal(from, Pose2{x * rho, y * rho, wrapPi(ph)});
                        const test::PosePair p{from, to, "lsl-sign-boundary"};
                        const double tol = 1e-9 * test::scale(p, rho);
                        for (const ReedsSheppSteering &rs : costs)
                        {
                            const std::size_t n = rs.candidates(from, to, all);
                            ASSERT_GE(n, 1u);
                            const double fast = rs.distance(from, to);
                            ASSERT_NEAR(fast, all[0].cost, tol)
                                << "kind " << kind << " image " << image << " e=" << e << " rho=" << rho << " w="
                                << rs.costWeights().reverseWeight << " " << toString(from) << " -> " << toString(to);
                            ASSERT_NEAR(fast, rs.solve(from, to).cost, 1e-13 * (1.0 + fast));
                            ++cases;
                        }
                    }
        }
    }
    EXPECT_EQ(cases, 4u * 120u * 13u * 5u * 4u * 4u);
}

TEST(ReedsSheppFastSelection, DistanceEqualsSolveCost)
{
    // distance() (cost only) and solve().cost agree to rounding on random and hard pairs.
    std::mt19937_64 rng(test::seed(77004));
    for (double rho : {1.0, 0.3, 40.0})
    {
        const ReedsSheppSteering plain(rho), weighted(rho, ReedsSheppCost{2.5, 0.7 * rho});
        auto pairs = test::randomPairs(rng, test::scaled(20000), 12.0 * rho);
        const auto structured = test::structuredPairs(rng, test::scaled(800), rho);
        pairs.insert(pairs.end(), structured.begin(), structured.end());
        for (const auto &p : pairs)
            for (const ReedsSheppSteering *rs : {&plain, &weighted})
            {
                const double d = rs->distance(p.from, p.to);
                ASSERT_NEAR(d, rs->solve(p.from, p.to).cost, 1e-13 * (rho + d))
                    << p.kind << " " << toString(p.from) << " -> " << toString(p.to);
            }
    }
}

TEST(ReedsSheppFastSelection, NearGoalsWhereCccAndCcccCompete)
{
    // The C|C|C, CC|C and CCCC formulas exist only for near goals (|A| ≤ 4, |B| ≤ 2,
    // |B|² ≤ 20); their heading bounds (t + v ≡ φ + u for 8.3, v ≡ t − 2u − φ for 8.7,
    // v ≡ t − φ for 8.8) and the whole-family skips for far goals are checked against the
    // brute force on goals in [−5ρ, 5ρ]² (all headings), plain and weighted.
    std::mt19937_64 rng(test::seed(77005));
    std::uniform_real_distribution<double> u(-5.0, 5.0), ang(-kPi, kPi);
    std::array<ReedsSheppPath, kReedsSheppMaxCandidates> all;
    for (double rho : {1.0, 0.3, 2.5, 40.0})
    {
        const ReedsSheppSteering costs[] = {ReedsSheppSteering(rho), ReedsSheppSteering(rho, ReedsSheppCost{2.5, 0.7 * rho}),
                                            ReedsSheppSteering(rho, ReedsSheppCost{0.5, 0.0}),
                                            ReedsSheppSteering(rho, ReedsSheppCost{1.0, 3.0 * rho})};
        for (std::size_t i = 0; i < test::scaled(20000); ++i)
        {
            const Pose2 from = test::randomPose(rng, 10.0 * rho);
            const Pose2 to = test::fromLocal(from, Pose2{u(rng) * rho, u(rng) * rho, ang(rng)});
            const test::PosePair p{from, to, "near-ccc"};
            const double tol = 1e-9 * test::scale(p, rho);
            for (const ReedsSheppSteering &rs : costs)
            {
                rs.candidates(from, to, all);
                ASSERT_NEAR(rs.distance(from, to), all[0].cost, tol)
                    << "rho=" << rho << " w=" << rs.costWeights().reverseWeight << " " << toString(from) << " -> "
                    << toString(to);
                ASSERT_NEAR(rs.solve(from, to).cost, all[0].cost, tol)
                    << "solve rho=" << rho << " " << toString(from) << " -> " << toString(to);
            }
        }
    }
}

TEST(ReedsSheppFastSelection, GoalsReachedByCcscc)
{
    // Goals at the end of L+ R−(π/2) S− L−(π/2) R+ paths (8.11, C|C[π/2]SC[π/2]|C) and of
    // their time-flipped, reflected and reversed forms, with t, v ∈ [0, π/2] and |u| ∈
    // [0, 2]: the region where 8.11 can be optimal, so its bounds before the arctangent
    // (u, |wrapPi φ| and π/2 per negative x-component of the angle vectors) are checked
    // against the brute force, plain and weighted.
    std::mt19937_64 rng(test::seed(77006));
    std::uniform_real_distribution<double> arc(0.0, kHalfPi), straight(0.0, 2.0), unit(0.0, 1.0);
    std::array<ReedsSheppPath, kReedsSheppMaxCandidates> all;
    for (double rho : {1.0, 0.3, 2.5, 40.0})
    {
        const ReedsSheppSteering costs[] = {ReedsSheppSteering(rho), ReedsSheppSteering(rho, ReedsSheppCost{2.5, 0.7 * rho}),
                                            ReedsSheppSteering(rho, ReedsSheppCost{0.5, 0.0})};
        for (std::size_t i = 0; i < test::scaled(20000); ++i)
        {
            const double sign = unit(rng) < 0.5 ? 1.0 : -1.0;
            const bool reflect = unit(rng) < 0.5;
            const SegmentType l = reflect ? SegmentType::Right : SegmentType::Left;
            const SegmentType r = reflect ? SegmentType::Left : SegmentType::Right;
            CarPath path;
            path.radius = rho;
            path.count = 5;
            path.segments = {CarSegment{l, sign * arc(rng) * rho}, CarSegment{r, -sign * kHalfPi * rho},
                             CarSegment{SegmentType::Straight, -sign * straight(rng) * rho},
                             CarSegment{l, -sign * kHalfPi * rho}, CarSegment{r, sign * arc(rng) * rho}};
            const Pose2 from = test::randomPose(rng, 10.0 * rho);
            Pose2 to = endPose(from, path);
            const test::PosePair p = unit(rng) < 0.5 ? test::PosePair{from, to, "ccscc"} : test::PosePair{to, from, "ccscc"};
            const double tol = 1e-9 * test::scale(p, rho);
            for (const ReedsSheppSteering &rs : costs)
            {
                rs.candidates(p.from, p.to, all);
                ASSERT_NEAR(rs.distance(p.from, p.to), all[0].cost, tol)
                    << "rho=" << rho << " w=" << rs.costWeights().reverseWeight << " " << toString(p.from) << " -> "
                    << toString(p.to);
                ASSERT_NEAR(rs.solve(p.from, p.to).cost, all[0].cost, tol)
                    << "solve rho=" << rho << " " << toString(p.from) << " -> " << toString(p.to);
            }
        }
    }
}

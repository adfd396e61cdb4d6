// The fast word selection of DubinsSteering (bound-ordered pruning, LSL/RSR lengths from
// sign tests in distance(), snap penalty) against a brute-force evaluation of all six words
// (candidates()), and the near pair whose split identity the kArcSnap slack used to break.

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "CarCases.h"
#include "TestSeed.h"
#include "kinosteer/dubins/DubinsSteering.h"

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

// SPDX-License-Identifier: BSD-3-Clause
// The defects of OMPL's own car spaces that Kinosteer's replace, measured against whichever
// OMPL this build uses (Debian's 1.5.2 or OMPL 2.0.x): each test asserts that Kinosteer is
// right on every case and records how often OMPL is not, as a test property
// (`ctest --output-on-failure -V -R OmplDefects` prints it; the README keeps the figures of
// both versions).
//
// - Reeds–Shepp, short straight-ahead moves: OMPL 1.5.2 rejects the straight candidate on a
//   rounding-level negative segment and returns a path ≈ 2.414·L.
// - Dubins, near pairs: OMPL snaps nearly equal headings and lands beside the goal; Debian's
//   build (assertions on) also aborts the process on some of them, which OmplIsolation
//   records instead of dying.

#include <gtest/gtest.h>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <string>

#include "CarCases.h"
#include "OmplIsolation.h"
#include "TestSeed.h"
#include "kinosteer/Version.h"
#include "kinosteer/steering/DubinsSteering.h"
#include "kinosteer/steering/ReedsSheppSteering.h"

using namespace kinosteer;

namespace
{
    const std::string kOmpl = std::string("OMPL ") + KINOSTEER_OMPL_VERSION;

    void record(const std::string &key, const std::string &text)
    {
        ::testing::Test::RecordProperty(key, text);
        std::cout << "[ " << kOmpl << " ] " << key << ": " << text << "\n";
    }
}  // namespace

TEST(OmplDefects, ReedsSheppShortStraightMoves)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::mt19937_64 rng(test::seed(3));
    const ReedsSheppSteering rs(1.0);
    const ompl::base::ReedsSheppStateSpace ompl(1.0);
    const std::size_t n = test::scaled(4000);
    std::size_t totalDetours = 0;
    for (double l : {0.003, 0.01, 0.05})
    {
        std::size_t detours = 0;
        double worst = 1.0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const Pose2 s = test::randomPose(rng, 50.0);
            const Pose2 g = test::fromLocal(s, Pose2{l, 0.0, 0.0});
            ASSERT_NEAR(rs.distance(s, g), l, 1e-12) << toString(s) << " L=" << l;
            const double theirs = test::omplReedsSheppPath(ompl, s, g, 1.0).length();
            worst = std::max(worst, theirs / l);
            if (theirs > 2.0 * l)
                ++detours;
        }
        totalDetours += detours;
        record("rs_short_straight_L" + std::to_string(l).substr(0, 5),
               std::to_string(detours) + " of " + std::to_string(n) + " paths longer than 2L (worst " +
                   std::to_string(worst) + "×L); Kinosteer: all exactly L");
    }
    record("rs_short_straight_total", std::to_string(totalDetours) + " of " + std::to_string(3 * n));
}

TEST(OmplDefects, DubinsNearPairs)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::mt19937_64 rng(test::seed(11));
    const double rho = 1.0;
    const DubinsSteering dub(rho);
    const ompl::base::DubinsStateSpace ompl(rho);
    // Goals 1e-9 … 1e-4 m ahead-ish, headings within the same spread: where OMPL's angle
    // snapping acts.
    std::uniform_real_distribution<double> expo(-9.0, -4.0), sign(-1.0, 1.0);
    const std::size_t n = test::scaled(20000);
    std::vector<test::PosePair> pairs;
    pairs.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const Pose2 s = test::randomPose(rng, 20.0);
        const double d = std::pow(10.0, expo(rng));
        pairs.push_back({s, test::fromLocal(s, Pose2{d * sign(rng), d * sign(rng), d * sign(rng)}), "near"});
    }
    const auto refs = test::isolatedReference(
        n, [&](std::size_t i) { return test::omplDubinsPath(ompl, pairs[i].from, pairs[i].to, rho); });
    std::size_t aborts = 0, misses = 0;
    double worstMiss = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto &p = pairs[i];
        const DubinsPath ours = dub.solve(p.from, p.to);
        ASSERT_LE(test::poseError(endPose(p.from, ours.path), p.to, rho), 1e-9 * test::scale(p, rho))
            << toString(p.from) << " -> " << toString(p.to);
        if (refs[i].aborted)
        {
            ++aborts;
            continue;
        }
        const double miss = test::poseError(endPose(p.from, refs[i].path), p.to, rho);
        worstMiss = std::max(worstMiss, miss);
        if (miss > 1e-9 * test::scale(p, rho))
            ++misses;
    }
    record("dubins_near_pairs", std::to_string(misses) + " of " + std::to_string(n) +
                                    " paths end beyond 1e-9 of the goal (worst " + std::to_string(worstMiss) +
                                    " m), " + std::to_string(aborts) +
                                    " calls aborted the process; Kinosteer: all within 1e-9");
}

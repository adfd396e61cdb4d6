// SPDX-License-Identifier: BSD-3-Clause
// State checks against an exact 2-D reference: validity on ≥ 10⁵ seeded random poses with 0
// mismatches, the clearance never above the exact signed distance and close to it, the
// FCL 0.7 axis-aligned-box case, concurrency, and the OMPL StateValidityChecker.

#include <gtest/gtest.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/ScopedState.h>

#include <cmath>
#include <random>
#include <thread>

#include "TestSeed.h"
#include "WorldFixtures.h"
#include "kinosteer/collision/CollisionChecker.h"
#include "kinosteer/collision/CollisionStateValidityChecker.h"

using namespace kinosteer;
using namespace kinosteer::collision;
namespace ob = ompl::base;

namespace
{
    /// Allowed underestimate of the clearance: the documented margin plus rounding (1e-12
    /// relative to the 25 m world).
    double allowedGap(double) { return kDistanceMargin + 25.0 * 1e-12; }

    Footprint pentagon()
    {
        std::vector<Vec2> v;
        for (int k = 0; k < 5; ++k)
            v.push_back({0.5 + 0.9 * std::cos(kTwoPi * k / 5.0), 0.7 * std::sin(kTwoPi * k / 5.0)});
        return Footprint::polygon(v);
    }

    void compareOnRandomPoses(const Footprint &footprint, std::uint64_t seedValue, std::size_t n)
    {
        std::mt19937_64 rng(test::seed(seedValue));
        const test::RefWorld w = test::randomWorld(rng, 20, 12, 12.0);
        const CollisionChecker checker(w.world, footprint);
        std::uniform_real_distribution<double> pos(-12.5, 12.5), ang(-kPi, kPi);
        std::size_t mismatches = 0, invalid = 0, over = 0, far = 0;
        double worstGap = 0.0, closest = INFINITY;
        for (std::size_t i = 0; i < n; ++i)
        {
            const Pose2 p{pos(rng), pos(rng), ang(rng)};
            const double exact = test::refClearance(w, footprint, p);
            const bool valid = exact > 0.0;
            closest = std::min(closest, std::fabs(exact));
            invalid += valid ? 0 : 1;
            if (checker.isValid(p) != valid)
            {
                ++mismatches;
                ADD_FAILURE() << "validity mismatch at " << toString(p) << ": exact clearance " << exact;
            }
            const double c = checker.clearance(p);
            if (c > exact)
            {
                ++over;
                ADD_FAILURE() << "clearance overestimates at " << toString(p) << ": " << c << " > exact " << exact;
            }
            const double gap = exact - c;
            worstGap = std::max(worstGap, gap / allowedGap(exact));
            if (gap > allowedGap(exact))
            {
                ++far;
                ADD_FAILURE() << "clearance too low at " << toString(p) << ": " << c << " vs exact " << exact;
            }
        }
        std::cout << "[ states   ] " << n << " poses, " << invalid << " invalid, " << mismatches << " mismatches, "
                  << over << " overestimates, worst gap " << worstGap << " of the allowed, closest |d| " << closest
                  << " m\n";
        EXPECT_EQ(mismatches, 0u);
        EXPECT_EQ(over, 0u);
        EXPECT_EQ(far, 0u);
        // both outcomes are well represented
        EXPECT_GT(invalid, n / 10);
        EXPECT_LT(invalid, n - n / 10);
    }
}  // namespace

TEST(StateCheck, BoxRobotAgreesWithExactReference)
{
    compareOnRandomPoses(Footprint::box(2.0, 1.0, 0.6), 5101, test::scaled(100000));
}

TEST(StateCheck, PolygonRobotAgreesWithExactReference)
{
    compareOnRandomPoses(pentagon(), 5102, test::scaled(30000));
}

TEST(StateCheck, FclIndependentGjkModeForComparison)
{
    // FCL's GST_INDEP distances are close but were measured to overestimate now and then
    // (premature GJK termination on box pairs); the exact mode never does (tests above).
    std::mt19937_64 rng(test::seed(5105));
    const test::RefWorld w = test::randomWorld(rng, 20, 12, 12.0);
    const Footprint f = Footprint::box(2.0, 1.0, 0.6);
    const CollisionChecker gjk(w.world, f, w.world.bounds(), NarrowPhase::FclIndep);
    EXPECT_EQ(gjk.narrowPhase(), NarrowPhase::FclIndep);
    std::uniform_real_distribution<double> pos(-12.5, 12.5), ang(-kPi, kPi);
    const std::size_t n = test::scaled(20000);
    std::size_t close = 0, over = 0, mismatches = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Pose2 p{pos(rng), pos(rng), ang(rng)};
        const double exact = test::refClearance(w, f, p);
        const double c = gjk.clearance(p);
        close += std::fabs(c - exact) < 1e-4 ? 1 : 0;
        over += c > exact ? 1 : 0;
        mismatches += gjk.isValid(p) != (exact > 0.0) ? 1 : 0;
    }
    std::cout << "[ fcl gjk  ] " << n << " poses: " << over << " overestimates, " << n - close
              << " off by more than 0.1 mm, " << mismatches << " validity mismatches\n";
    EXPECT_GT(close, n - n / 1000);
    EXPECT_EQ(mismatches, 0u);
}

TEST(StateCheck, AxisAlignedBoxesOffsetAlongY)
{
    // libccd's GJK returns 3.162 here instead of 3 (DESIGN.md): unit squares 4 apart.
    World w;
    w.addBox(0.0, 0.0, 1.0, 1.0);
    const CollisionChecker checker(w, Footprint::box(1.0, 1.0));
    for (double gap : {3.0, 1.0, 0.25, 1e-3})
    {
        const double d = checker.clearance(Pose2{0.0, 1.0 + gap, 0.0});
        EXPECT_LE(d, gap);
        EXPECT_GE(d, gap - allowedGap(gap)) << "gap " << gap;
        const double dx = checker.clearance(Pose2{1.0 + gap, 0.0, 0.0});
        EXPECT_LE(dx, gap);
        EXPECT_GE(dx, gap - allowedGap(gap));
    }
    // overlapping by 0.25 along y: the exact penetration depth
    EXPECT_NEAR(checker.clearance(Pose2{0.0, 0.75, 0.0}), -0.25, 1e-12 + kDistanceMargin);
    EXPECT_FALSE(checker.isValid(Pose2{0.0, 0.75, 0.0}));
}

TEST(StateCheck, BoundsContainTheWholeFootprint)
{
    World w;
    w.setBounds({0.0, 0.0, 10.0, 10.0});
    const CollisionChecker checker(w, Footprint::box(2.0, 1.0, 0.5));  // x ∈ [−0.5, 1.5] ahead of the reference
    EXPECT_TRUE(checker.isValid(Pose2{5.0, 5.0, 0.0}));
    EXPECT_DOUBLE_EQ(checker.clearance(Pose2{5.0, 5.0, 0.0}), 3.5);  // the front edge at x = 6.5
    EXPECT_FALSE(checker.isValid(Pose2{9.0, 5.0, 0.0}));             // the front sticks out, the reference is inside
    EXPECT_NEAR(checker.clearance(Pose2{9.0, 5.0, 0.0}), -0.5, 1e-15);
    EXPECT_TRUE(checker.isValid(Pose2{9.0, 5.0, kPi}));  // turned around it fits
    EXPECT_NEAR(checker.clearance(Pose2{9.0, 5.0, kPi}), 0.5, 1e-12);
    EXPECT_FALSE(checker.isValid(Pose2{NAN, 5.0, 0.0}));
    EXPECT_EQ(checker.clearance(Pose2{5.0, INFINITY, 0.0}), -INFINITY);
    EXPECT_THROW(CollisionChecker(w, Footprint::box(1, 1), Bounds2{0, 0, 0, 1}), GeometryError);
    // an empty unbounded world: everything valid, infinite clearance
    const CollisionChecker free(World(), Footprint::box(1, 1));
    EXPECT_TRUE(free.isValid(Pose2{1e6, -1e6, 2.0}));
    EXPECT_EQ(free.clearance(Pose2{0, 0, 0}), INFINITY);
}

TEST(StateCheck, ConcurrentQueriesGiveTheSerialAnswers)
{
    std::mt19937_64 rng(test::seed(5103));
    const test::RefWorld w = test::randomWorld(rng, 20, 10, 12.0);
    const CollisionChecker checker(w.world, Footprint::box(2.0, 1.0, 0.6));
    std::uniform_real_distribution<double> pos(-12.0, 12.0), ang(-kPi, kPi);
    const std::size_t n = test::scaled(20000);
    std::vector<Pose2> poses(n);
    for (auto &p : poses)
        p = {pos(rng), pos(rng), ang(rng)};
    std::vector<double> serial(n);
    std::vector<char> serialValid(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        serial[i] = checker.clearance(poses[i]);
        serialValid[i] = checker.isValid(poses[i]);
    }
    constexpr int kThreads = 4;
    std::vector<std::size_t> wrong(kThreads, 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back([&, t] {
            for (std::size_t k = 0; k < n; ++k)
            {
                const std::size_t i = (k * (t + 1) + t) % n;  // different orders per thread
                if (checker.clearance(poses[i]) != serial[i] || checker.isValid(poses[i]) != (serialValid[i] != 0))
                    ++wrong[t];
            }
        });
    for (auto &th : threads)
        th.join();
    for (int t = 0; t < kThreads; ++t)
        EXPECT_EQ(wrong[t], 0u) << "thread " << t;
}

TEST(StateCheck, OmplStateValidityChecker)
{
    std::mt19937_64 rng(test::seed(5104));
    const test::RefWorld w = test::randomWorld(rng, 15, 8, 10.0);
    auto checker = std::make_shared<CollisionChecker>(w.world, Footprint::box(1.5, 0.8, 0.4));
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds b(2);
    b.setLow(-10.0);
    b.setHigh(10.0);
    space->setBounds(b);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto svc = std::make_shared<CollisionStateValidityChecker>(si, checker);
    si->setStateValidityChecker(svc);
    si->setup();
    EXPECT_EQ(svc->getSpecs().clearanceComputationType, ob::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE);
    ob::ScopedState<ob::SE2StateSpace> s(space);
    std::uniform_real_distribution<double> pos(-10.0, 10.0), ang(-kPi, kPi);
    for (int i = 0; i < 2000; ++i)
    {
        const Pose2 p{pos(rng), pos(rng), ang(rng)};
        s->setXY(p.x, p.y);
        s->setYaw(p.theta);
        ASSERT_EQ(si->isValid(s.get()), test::refValid(w, checker->footprint(), p));
        double dist = 0.0;
        EXPECT_EQ(svc->isValid(s.get(), dist), checker->isValid(p));
        EXPECT_EQ(dist, checker->clearance(p));
        EXPECT_EQ(svc->clearance(s.get()), dist);
    }
    EXPECT_THROW(CollisionStateValidityChecker(si, nullptr), std::invalid_argument);
}

// SPDX-License-Identifier: BSD-3-Clause
// The OMPL state space of sinusoidal unicycle steering: honest flags, OMPL's sanity checks,
// distance = maneuver cost, exact interpolation, and a geometric RRT with exact arrival.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <memory>
#include <random>

#include "TestSeed.h"
#include "kinosteer/steering/Angle.h"
#include "kinosteer/ompl/UnicycleSinusoidStateSpace.h"

using namespace kinosteer;
namespace ob = ompl::base;
namespace og = ompl::geometric;

/// OMPL 1.5.2's StateSpace::sanityChecks leaks its three scratch states when a check throws
/// (it allocates them and throws before freeing). Two tests below make it throw on purpose;
/// these sanitizer hooks (only called in -DKINOSTEER_SANITIZE=ON builds) ignore exactly that
/// leak. Debian's libompl has no frame pointers, so the allocation stacks are unwound the slow
/// way to reach the sanityChecks frame.
extern "C" const char *__lsan_default_suppressions() { return "leak:ompl::base::StateSpace::sanityChecks\n"; }
extern "C" const char *__asan_default_options() { return "fast_unwind_on_malloc=0"; }

namespace
{
    std::shared_ptr<UnicycleSinusoidStateSpace> makeSpace(double vMax = 1.0, double wMax = 1.0)
    {
        auto space = std::make_shared<UnicycleSinusoidStateSpace>(vMax, wMax);
        ob::RealVectorBounds b(2);
        b.setLow(-10);
        b.setHigh(10);
        space->setBounds(b);
        space->setup();
        return space;
    }

    double poseError(const Pose2 &a, const Pose2 &b)
    {
        return std::hypot(a.x - b.x, a.y - b.y) + std::fabs(angleDiff(a.theta, b.theta));
    }
}  // namespace

/// OMPL's generator must be seeded before any sampler exists: once, for the whole program.
class OmplSeed : public ::testing::Environment
{
public:
    void SetUp() override { ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(test::seed(401))); }
};
const auto *const kOmplSeed = ::testing::AddGlobalTestEnvironment(new OmplSeed);

TEST(UnicycleSinusoidStateSpace, SaysItIsNeitherMetricNorSymmetric)
{
    auto space = makeSpace();
    EXPECT_FALSE(space->isMetricSpace());
    EXPECT_FALSE(space->hasSymmetricDistance());
    EXPECT_FALSE(space->hasSymmetricInterpolate());
    // Type-id rule (SE2SteeringStateSpace.h): SE(2) to OMPL exactly when the cost T (s) is at
    // least the Euclidean distance (m), i.e. when v_max ≤ 1 m/s, so that OMPL's Euclidean
    // informed sampler is admissible; a Kinosteer id (OMPL refuses) above that speed.
    EXPECT_EQ(space->getType(), ob::STATE_SPACE_SE2);
    EXPECT_EQ(makeSpace(0.5, 2.0)->getType(), ob::STATE_SPACE_SE2);
    EXPECT_EQ(makeSpace(1.5, 1.0)->getType(), STATE_SPACE_KINOSTEER_UNICYCLE_SINUSOID);
    EXPECT_NE(space->getName().find("UnicycleSinusoid"), std::string::npos);
    // And it really is asymmetric: a pair whose two directions cost differently.
    ob::ScopedState<> a(space), b(space);
    setPose(a.get(), Pose2{0, 0, 0});
    setPose(b.get(), Pose2{1, 1, 1});
    EXPECT_GT(std::fabs(space->distance(a.get(), b.get()) - space->distance(b.get(), a.get())), 1e-3);
}

TEST(UnicycleSinusoidStateSpace, PassesOmplSanityChecksAtTightTolerance)
{
    auto space = makeSpace(0.7, 1.9);
    EXPECT_NO_THROW(space->sanityChecks());
    // The full set of OMPL checks includes symmetry and the midpoint equality, which do not
    // hold for this steering: the strict check must fail, not silently pass.
    EXPECT_THROW(space->sanityChecks(1e-12, 1e-9, ~0u), ompl::Exception);
    // The generic adapter keeps OMPL's STATESPACE_INTERPOLATION, whose "continued
    // interpolation" part needs geodesic steering: that is why this space overrides it.
    try
    {
        space->SE2SteeringStateSpace<UnicycleSinusoidSteering>::sanityChecks();
        FAIL() << "the generic adapter's checks passed on a non-geodesic steering";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("Continued interpolation"), std::string::npos) << e.what();
    }
}

TEST(UnicycleSinusoidStateSpace, DistanceIsTheCostAndInterpolationFollowsTheManeuver)
{
    auto space = makeSpace(1.2, 0.8);
    const UnicycleSinusoidSteering &st = space->steering();
    std::mt19937_64 rng(test::seed(402));
    std::uniform_real_distribution<double> p(-10, 10), a(-kPi, kPi), u(0, 1);
    ob::ScopedState<> s1(space), s2(space), s3(space);
    const double extent = space->getMaximumExtent();
    for (int i = 0; i < 5000; ++i)
    {
        const Pose2 A{p(rng), p(rng), a(rng)};
        const Pose2 B{p(rng), p(rng), a(rng)};
        setPose(s1.get(), A);
        setPose(s2.get(), B);
        const SinusoidManeuver m = st.solve(poseOf(s1.get()), poseOf(s2.get()));
        ASSERT_EQ(space->distance(s1.get(), s2.get()), m.duration());
        ASSERT_EQ(space->distance(s1.get(), s1.get()), 0.0);
        ASSERT_LE(space->distance(s1.get(), s2.get()), extent);
        const double t = u(rng);
        space->interpolate(s1.get(), s2.get(), t, s3.get());
        const Pose2 expected = st.poseAt(poseOf(s1.get()), m, t * m.duration());
        ASSERT_LE(poseError(poseOf(s3.get()), expected), 1e-12);
        ASSERT_GE(poseOf(s3.get()).theta, -kPi);
        ASSERT_LT(poseOf(s3.get()).theta, kPi);
        // End points are exact copies.
        space->interpolate(s1.get(), s2.get(), 1.0, s3.get());
        ASSERT_TRUE(space->equalStates(s3.get(), s2.get()));
        space->interpolate(s1.get(), s2.get(), 0.0, s3.get());
        ASSERT_TRUE(space->equalStates(s3.get(), s1.get()));
        // The solved path reaches the goal when sampled at t = 1.
        space->interpolate(s1.get(), m, 1.0, s3.get());
        ASSERT_LE(poseError(poseOf(s3.get()), B), 1e-9);
        ASSERT_GT(space->validSegmentCount(s1.get(), s2.get()), 0u);
    }
}

TEST(UnicycleSinusoidStateSpace, GeometricRrtSolvesFreeSpaceWithExactArrival)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto space = makeSpace();
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State *) { return true; });
    const Pose2 start{-5, -5, 0};
    const Pose2 goal{5, 4, kHalfPi};
    ob::ScopedState<> s(space), g(space);
    setPose(s.get(), start);
    setPose(g.get(), goal);
    ss.setStartAndGoalStates(s, g, 1e-9);
    auto rrt = std::make_shared<og::RRT>(ss.getSpaceInformation());
    rrt->setGoalBias(0.2);
    rrt->setRange(3.0);  // seconds of maneuver per extension: the tree needs several edges
    ss.setPlanner(rrt);
    const ob::PlannerStatus status = ss.solve(10.0);
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric &path = ss.getSolutionPath();
    ASSERT_GE(path.getStateCount(), 3u);  // 3 s extensions cannot reach the goal in one
    EXPECT_LE(poseError(poseOf(path.getState(0)), start), 1e-12);
    EXPECT_LE(poseError(poseOf(path.getState(path.getStateCount() - 1)), goal), 1e-9);
    // Every edge is a maneuver that ends exactly at the next state.
    const UnicycleSinusoidSteering &st = space->steering();
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const Pose2 a = poseOf(path.getState(i));
        const Pose2 b = poseOf(path.getState(i + 1));
        const SinusoidManeuver m = st.solve(a, b);
        EXPECT_LE(poseError(st.poseAt(a, m, m.duration()), b), 1e-9);
    }
}

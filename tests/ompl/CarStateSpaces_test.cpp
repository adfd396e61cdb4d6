// SPDX-License-Identifier: BSD-3-Clause
// The Dubins and Reeds–Shepp OMPL adapters: OMPL's own sanityChecks() at 1e-9, flags,
// drop-in agreement with OMPL's classes, interpolation details, the exact-path motion
// validator, and real OMPL planners (geometric and steered control) on both spaces.

#include <gtest/gtest.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <random>

#include "CarCases.h"
#include "TestSeed.h"
#include "kinosteer/ompl/DubinsPropagator.h"
#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/ReedsSheppPropagator.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;
using namespace kinosteer;

/// OMPL 1.5.2's geometric::SST::monteCarloProp leaks the states it discards (OMPL's bug, not
/// Kinosteer's). In -DKINOSTEER_SANITIZE=ON builds these hooks make LeakSanitizer ignore
/// exactly that leak; Debian's libompl has no frame pointers, so allocation stacks are
/// unwound the slow way to reach the monteCarloProp frame (this program only).
extern "C" const char *__lsan_default_suppressions() { return "leak:ompl::geometric::SST::monteCarloProp\n"; }
extern "C" const char *__asan_default_options() { return "fast_unwind_on_malloc=0"; }

namespace
{
    ob::RealVectorBounds box(double lo, double hi)
    {
        ob::RealVectorBounds b(2);
        b.setLow(lo);
        b.setHigh(hi);
        return b;
    }

    /// Two walls with offset gaps in a 20 × 20 m box: x ∈ [−4, −3] open for y > 4, x ∈ [3, 4] open for y < −4.
    bool walledWorldValid(const ob::State *s)
    {
        const Pose2 p = poseOf(s);
        if (p.x >= -4.0 && p.x <= -3.0 && p.y < 4.0)
            return false;
        if (p.x >= 3.0 && p.x <= 4.0 && p.y > -4.0)
            return false;
        return true;
    }

    template <class Space>
    std::shared_ptr<Space> makeSpace(double rho)
    {
        auto space = std::make_shared<Space>(rho);
        space->setBounds(box(-10.0, 10.0));
        return space;
    }
}  // namespace

TEST(CarStateSpaces, OmplSanityChecksAtOneNanometre)
{
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(test::seed(17)));
    for (double rho : {0.5, 1.0, 3.0})
    {
        auto dub = makeSpace<DubinsStateSpace>(rho);
        auto rs = makeSpace<ReedsSheppStateSpace>(rho);
        dub->setup();
        rs->setup();
        for (int k = 0; k < 20; ++k)  // each call checks magic::TEST_STATE_COUNT random triples
        {
            EXPECT_NO_THROW(dub->sanityChecks()) << "rho " << rho;
            EXPECT_NO_THROW(rs->sanityChecks()) << "rho " << rho;
        }
    }
    EXPECT_EQ(DubinsStateSpace::kSanityEps, 1e-9);
}

TEST(CarStateSpaces, FlagsSayWhatHolds)
{
    DubinsStateSpace dub(1.0);
    ReedsSheppStateSpace rs(1.0);
    ReedsSheppStateSpace rsRev(1.0, ReedsSheppCost{2.0, 0.0});
    ReedsSheppStateSpace rsCusp(1.0, ReedsSheppCost{1.0, 0.5});
    EXPECT_FALSE(dub.isMetricSpace());
    EXPECT_FALSE(dub.hasSymmetricDistance());
    EXPECT_TRUE(rs.isMetricSpace());
    EXPECT_TRUE(rs.hasSymmetricDistance());
    EXPECT_FALSE(rsRev.hasSymmetricDistance());
    EXPECT_FALSE(rsRev.isMetricSpace());
    EXPECT_TRUE(rsCusp.hasSymmetricDistance());
    EXPECT_FALSE(rsCusp.isMetricSpace());
    EXPECT_THROW(DubinsStateSpace(0.0), std::invalid_argument);
    EXPECT_THROW(ReedsSheppStateSpace(-1.0), std::invalid_argument);
    // They are SE(2) spaces to OMPL: the default projection and sampler come with them.
    auto s = makeSpace<ReedsSheppStateSpace>(1.0);
    s->setup();
    EXPECT_TRUE(s->hasDefaultProjection());
    // The type-id rule (SE2SteeringStateSpace.h): SE(2) where every connection costs at least
    // the Euclidean distance (OMPL's informed ellipse is then admissible), else Kinosteer's own.
    EXPECT_EQ(s->getType(), ob::STATE_SPACE_SE2);
    EXPECT_EQ(makeSpace<DubinsStateSpace>(1.0)->getType(), ob::STATE_SPACE_SE2);
    EXPECT_GT(std::make_shared<ReedsSheppStateSpace>(1.0, ReedsSheppCost{0.5, 0.0})->getType(),
              ob::STATE_SPACE_TYPE_COUNT);
}

TEST(CarStateSpaces, DropInForOmplClasses)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::mt19937_64 rng(test::seed(31));
    auto ours = makeSpace<ReedsSheppStateSpace>(1.7);
    auto theirs = std::make_shared<ob::ReedsSheppStateSpace>(1.7);
    auto dub = makeSpace<DubinsStateSpace>(1.7);
    auto theirDub = std::make_shared<ob::DubinsStateSpace>(1.7);
    ob::ScopedState<ob::SE2StateSpace> a(ours), b(ours), m(ours), mo(theirs);
    std::size_t equalRs = 0, equalDub = 0, samePoint = 0;
    for (const auto &p : test::randomPairs(rng, 5000, 10.0))
    {
        setPose(a.get(), p.from);
        setPose(b.get(), p.to);
        const double d = ours->distance(a.get(), b.get());
        const double dOmpl = theirs->distance(a.get(), b.get());
        ASSERT_LE(d, dOmpl + 1e-9);
        equalRs += std::fabs(d - dOmpl) <= 1e-9;
        const double dd = dub->distance(a.get(), b.get());
        const double ddOmpl = theirDub->distance(a.get(), b.get());
        ASSERT_NEAR(dd, ddOmpl, 1e-9);
        equalDub += 1;
        // interpolate() lands on an optimal path, as OMPL's does (where several optimal
        // paths tie, the two may pick different ones).
        ours->interpolate(a.get(), b.get(), 0.5, m.get());
        theirs->interpolate(a.get(), b.get(), 0.5, mo.get());
        ASSERT_NEAR(ours->distance(a.get(), m.get()) + ours->distance(m.get(), b.get()), d, 1e-9);
        ASSERT_NEAR(ours->distance(a.get(), m.get()), 0.5 * d, 1e-9);
        samePoint += test::poseError(poseOf(m.get()), poseOf(mo.get()), 1.7) <= 1e-9;
        // validSegmentCount follows the path length and its turning, never below OMPL's
        // compound rule (ValidSegmentCount_test checks that on 10⁵ pairs).
        EXPECT_GE(ours->validSegmentCount(a.get(), b.get()), theirs->validSegmentCount(a.get(), b.get()));
    }
    EXPECT_GT(equalRs, 4900u);
    EXPECT_GT(samePoint, 4900u) << "outside ties, the same path as OMPL's";
    EXPECT_EQ(equalDub, 5000u);
}

TEST(CarStateSpaces, InterpolateInPlaceAndAtTheEnds)
{
    auto rs = makeSpace<ReedsSheppStateSpace>(1.0);
    ob::ScopedState<ob::SE2StateSpace> a(rs), b(rs), s(rs);
    setPose(a.get(), {1, 2, 0.3});
    setPose(b.get(), {-2, 5, -2.0});
    rs->interpolate(a.get(), b.get(), 0.0, s.get());
    EXPECT_TRUE(rs->equalStates(s.get(), a.get()));
    rs->interpolate(a.get(), b.get(), 1.0, s.get());
    EXPECT_TRUE(rs->equalStates(s.get(), b.get()));
    // Overlapping memory: interpolate into the source state.
    ob::ScopedState<ob::SE2StateSpace> c(rs);
    rs->interpolate(a.get(), b.get(), 0.4, c.get());
    ob::ScopedState<ob::SE2StateSpace> a2 = a;
    rs->interpolate(a2.get(), b.get(), 0.4, a2.get());
    EXPECT_TRUE(rs->equalStates(a2.get(), c.get()));
    // The maximum extent bounds every distance in the box.
    std::mt19937_64 rng(test::seed(2));
    const double ext = rs->getMaximumExtent();
    auto dub = makeSpace<DubinsStateSpace>(1.0);
    for (const auto &p : test::randomPairs(rng, 20000, 10.0))
    {
        setPose(a.get(), p.from);
        setPose(b.get(), p.to);
        ASSERT_LE(dub->distance(a.get(), b.get()), dub->getMaximumExtent());
        ASSERT_LE(rs->distance(a.get(), b.get()), ext);
    }
    // Non-finite states raise, never return NaN.
    setPose(b.get(), {std::nan(""), 0, 0});
    EXPECT_THROW(rs->distance(a.get(), b.get()), std::invalid_argument);
}

TEST(CarStateSpaces, MotionValidatorFollowsTheExactPath)
{
    std::mt19937_64 rng(test::seed(41));
    auto space = makeSpace<ReedsSheppStateSpace>(1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(walledWorldValid);
    si->setStateValidityCheckingResolution(0.01);
    si->setup();
    ReedsSheppMotionValidator exact(si);
    ob::DiscreteMotionValidator discrete(si);
    ob::ScopedState<ob::SE2StateSpace> a(space), b(space), last(space);
    std::size_t invalid = 0;
    for (int i = 0; i < 3000; ++i)
    {
        Pose2 p = test::randomPose(rng, 9.5), q = test::randomPose(rng, 9.5);
        setPose(a.get(), p);
        setPose(b.get(), q);
        if (!si->isValid(a.get()))
            continue;
        // Both sample the same exact path at the same resolution: identical answers.
        const bool e = exact.checkMotion(a.get(), b.get());
        ASSERT_EQ(e, discrete.checkMotion(a.get(), b.get()));
        std::pair<ob::State *, double> lv{last.get(), 0.0};
        ASSERT_EQ(exact.checkMotion(a.get(), b.get(), lv), e);
        if (!e)
        {
            ++invalid;
            ASSERT_GE(lv.second, 0.0);
            ASSERT_LT(lv.second, 1.0);
            ASSERT_TRUE(si->isValid(last.get()));
        }
    }
    EXPECT_GT(invalid, 300u) << "the walls must block a good share of random motions";
}

namespace
{
    template <class Space>
    void solveGeometric(const std::string &name, ob::PlannerPtr (*make)(const ob::SpaceInformationPtr &), bool walls)
    {
        auto space = makeSpace<Space>(1.0);
        og::SimpleSetup ss(space);
        if (walls)
            ss.setStateValidityChecker(walledWorldValid);
        else
            ss.setStateValidityChecker([](const ob::State *) { return true; });
        ss.getSpaceInformation()->setMotionValidator(
            std::make_shared<SteeringMotionValidator<Space>>(ss.getSpaceInformation()));
        ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
        setPose(start.get(), {-8, -8, 0});
        setPose(goal.get(), {8, 8, kHalfPi});
        ss.setStartAndGoalStates(start, goal, 0.05);
        // Stop at the first solution: this test is about connecting, not optimizing.
        auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(ss.getSpaceInformation());
        objective->setCostThreshold(ob::Cost(1e9));
        ss.setOptimizationObjective(objective);
        ss.setPlanner(make(ss.getSpaceInformation()));
        const auto t0 = std::chrono::steady_clock::now();
        ss.setup();
        const auto status = ss.solve(ob::plannerOrTerminationCondition(
            ob::timedPlannerTerminationCondition(20.0), ob::exactSolnPlannerTerminationCondition(ss.getProblemDefinition())));
        std::cout << "[ planner  ] " << name << (walls ? " walls " : " free ")
                  << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << name << (walls ? " walls" : " free");
        og::PathGeometric path = ss.getSolutionPath();
        ASSERT_TRUE(path.check()) << name;
        // The path is a chain of exact steering paths: its length is a sum of distances.
        const Space &sp = static_cast<const Space &>(*space);
        double len = 0.0;
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
            len += sp.distance(path.getState(i - 1), path.getState(i));
        EXPECT_NEAR(path.length(), len, 1e-9);
        EXPECT_GE(len, sp.distance(start.get(), goal.get()) - 1e-9);
    }

    ob::PlannerPtr rrtStar(const ob::SpaceInformationPtr &si)
    {
        auto p = std::make_shared<og::RRTstar>(si);
        return p;
    }
    ob::PlannerPtr kpiece(const ob::SpaceInformationPtr &si) { return std::make_shared<og::KPIECE1>(si); }
    /// SST with its pruning radius below half the goal tolerance (0.05). With OMPL's default
    /// (0.1) a witness near the goal can hold a representative just outside the tolerance,
    /// and SST prunes every costlier node that would arrive: about 1 run in 8 never solved
    /// (OMPL 1.5.2 and 2.0.2 alike).
    ob::PlannerPtr sst(const ob::SpaceInformationPtr &si)
    {
        auto p = std::make_shared<og::SST>(si);
        p->setPruningRadius(0.02);
        return p;
    }
}  // namespace

TEST(CarStateSpaces, GeometricPlannersConnectAnalytically)
{
    test::seed(5);  // OMPL's RNG is seeded once, by the first test
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    for (bool walls : {false, true})
    {
        solveGeometric<DubinsStateSpace>("RRT* Dubins", rrtStar, walls);
        solveGeometric<ReedsSheppStateSpace>("RRT* Reeds-Shepp", rrtStar, walls);
        solveGeometric<DubinsStateSpace>("KPIECE1 Dubins", kpiece, walls);
        solveGeometric<ReedsSheppStateSpace>("KPIECE1 Reeds-Shepp", kpiece, walls);
        solveGeometric<DubinsStateSpace>("SST Dubins", sst, walls);
        solveGeometric<ReedsSheppStateSpace>("SST Reeds-Shepp", sst, walls);
    }
}

namespace
{
    template <class Space, class Propagator>
    void solveSteered(const std::string &name, bool reverse, int plannerKind)
    {
        auto space = makeSpace<Space>(1.0);
        auto cspace = std::make_shared<CarControlSpace>(space, 1.0, 1.0, reverse);
        oc::SimpleSetup ss(cspace);
        auto si = ss.getSpaceInformation();
        si->setPropagationStepSize(0.1);
        si->setMinMaxControlDuration(1, 100);
        ss.setStatePropagator(std::make_shared<Propagator>(si, 1.0));
        ss.setStateValidityChecker([](const ob::State *) { return true; });
        ASSERT_TRUE(si->getStatePropagator()->canSteer());
        ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
        setPose(start.get(), {-5, -3, 0.2});
        setPose(goal.get(), {4, 5, -2.0});
        // PDST grows toward random samples, never steers to the goal itself: it is held
        // to a 0.3 m goal region; RRT and EST steer to the goal and must arrive within 1e-6.
        const double threshold = plannerKind == 2 ? 0.3 : 1e-6;
        ss.setStartAndGoalStates(start, goal, threshold);
        ob::PlannerPtr planner;
        if (plannerKind == 0)
        {
            auto rrt = std::make_shared<oc::RRT>(si);
            rrt->setGoalBias(0.3);
            planner = rrt;
        }
        else if (plannerKind == 1)
        {
            auto est = std::make_shared<oc::EST>(si);
            est->setGoalBias(0.3);
            planner = est;
        }
        else
            planner = std::make_shared<oc::PDST>(si);
        ss.setPlanner(planner);
        const auto status = ss.solve(20.0);
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << name;
        oc::PathControl &path = ss.getSolutionPath();
        const Pose2 end = poseOf(path.getStates().back());
        EXPECT_LE(ss.getProblemDefinition()->getGoal()->as<ob::GoalRegion>()->distanceGoal(path.getStates().back()),
                  threshold)
            << name;
        // Every control respects its bounds and the recorded path replays exactly.
        for (std::size_t i = 0; i < path.getControlCount(); ++i)
        {
            const double *u = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
            ASSERT_LE(std::fabs(u[0]), 1.0 + 1e-12);
            ASSERT_LE(std::fabs(u[1]), 1.0 + 1e-12);
            if (!reverse)
            {
                ASSERT_GE(u[0], 0.0);
            }
        }
        ob::ScopedState<ob::SE2StateSpace> replay(space);
        space->copyState(replay.get(), path.getState(0));
        for (std::size_t i = 0; i < path.getControlCount(); ++i)
        {
            const unsigned int steps =
                static_cast<unsigned int>(std::lround(path.getControlDuration(i) / si->getPropagationStepSize()));
            for (unsigned int k = 0; k < steps; ++k)
                si->getStatePropagator()->propagate(replay.get(), path.getControl(i), si->getPropagationStepSize(),
                                                    replay.get());
        }
        EXPECT_LE(test::poseError(poseOf(replay.get()), end, 1.0), 1e-9) << name << ": replay of the controls";
    }
}  // namespace

TEST(CarStateSpaces, SteeredControlPlannersReachTheGoalExactly)
{
    test::seed(9);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    solveSteered<DubinsStateSpace, DubinsPropagator>("control::RRT Dubins", false, 0);
    solveSteered<ReedsSheppStateSpace, ReedsSheppPropagator>("control::RRT Reeds-Shepp", true, 0);
    solveSteered<DubinsStateSpace, DubinsPropagator>("control::EST Dubins", false, 1);
    solveSteered<ReedsSheppStateSpace, ReedsSheppPropagator>("control::EST Reeds-Shepp", true, 1);
    solveSteered<ReedsSheppStateSpace, ReedsSheppPropagator>("control::PDST Reeds-Shepp", true, 2);
}

TEST(CarStateSpaces, PropagationIsClosedForm)
{
    auto space = makeSpace<ReedsSheppStateSpace>(2.0);
    auto cspace = ReedsSheppPropagator::controlSpace(space, 2.0, 1.5);
    auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
    ReedsSheppPropagator prop(si, 2.0);
    ob::ScopedState<ob::SE2StateSpace> s(space), r(space);
    setPose(s.get(), {0, 0, 0});
    oc::Control *c = cspace->allocControl();
    double *u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
    u[0] = 1.5;
    u[1] = 0.5;  // left turn on the 2 m circle
    prop.propagate(s.get(), c, kPi / 1.5 * 2.0, r.get());  // half circle: arc 2π
    const Pose2 e = poseOf(r.get());
    EXPECT_NEAR(e.x, 0.0, 1e-12);
    EXPECT_NEAR(e.y, 4.0, 1e-12);
    EXPECT_NEAR(std::fabs(e.theta), kPi, 1e-12);
    u[0] = -1.5;
    u[1] = 0.0;
    prop.propagate(s.get(), c, 2.0, r.get());
    EXPECT_NEAR(poseOf(r.get()).x, -3.0, 1e-15);
    cspace->freeControl(c);
    EXPECT_THROW(CarControlSpace(space, 0.0, 1.0, true), std::invalid_argument);
    EXPECT_THROW(CarControlSpace(space, 1.0, std::nan(""), true), std::invalid_argument);
}

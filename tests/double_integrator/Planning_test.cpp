// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <cstdlib>
#include <limits>

#include "../analysis/MatrixAssert.h"
#include "TestSeed.h"
#include "kinosteer/ompl/DoubleIntegratorPropagator.h"
#include "kinosteer/ompl/DoubleIntegratorStateSpace.h"
#include "kinosteer/ompl/LqrDoubleIntegratorStateSpace.h"

using namespace kinosteer;
namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;

namespace
{
    /// OMPL's samplers take their seeds from one global seed, effective only before the first
    /// RNG is created: set at static initialisation, recorded by kinosteer::test::seed(100).
    const std::uint64_t kOmplSeed = [] {
        std::uint64_t s = 100;
        if (const char *env = std::getenv("KINOSTEER_TEST_SEED"))
            s = std::strtoull(env, nullptr, 10);
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(s == 0 ? 1 : s));
        return s;
    }();

    /// Wall-clock budget of one planning query, s. The problems are solved in well under a
    /// second in Release; the budget covers sanitizer builds, and the assertion is on an
    /// exact solution, not on time.
    constexpr double kPlanningBudget = 60.0;

    /// Axis-aligned walls of a 10 m × 10 m room: an S-shaped corridor.
    struct Box
    {
        double x0, x1, y0, y1;
    };
    const Box kWalls[] = {{3.0, 3.5, 0.0, 7.0}, {6.5, 7.0, 3.0, 10.0}};

    /// True when (x, y) is at least @p margin (m) away from every wall (box test).
    bool clear(double x, double y, double margin = 0.0)
    {
        for (const auto &w : kWalls)
            if (x >= w.x0 - margin && x <= w.x1 + margin && y >= w.y0 - margin && y <= w.y1 + margin)
                return false;
        return true;
    }

    /// Planning checks states against walls inflated by this (m): with motion checks every
    /// 2.8 cm of path (0.002 of the 14.1 m diagonal; at most 1.5× that between equally timed
    /// samples, since the speed peaks at 1.5× its mean on rest-to-rest moves) a trajectory
    /// can cut a corner by at most ~2.1 cm between checks, so the real walls stay clear.
    constexpr double kCheckMargin = 0.05;

    DoubleIntegratorLimits<2> roomLimits()
    {
        return DoubleIntegratorLimits<2>::box(0.0, 10.0, 2.0, 1.5);
    }

    DoubleIntegratorVector<2> rest(double x, double y)
    {
        DoubleIntegratorVector<2> s;
        s << x, y, 0.0, 0.0;
        return s;
    }
}  // namespace

TEST(DoubleIntegratorPlanning, GeometricRrtStarConnectsExactlyAmongWalls)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    EXPECT_EQ(kinosteer::test::seed(100), kOmplSeed);
    auto space = std::make_shared<DoubleIntegratorStateSpace<2>>(roomLimits(), 1.0);
    space->setLongestValidSegmentFraction(0.002);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([&](const ob::State *s) {
        const auto x = DoubleIntegratorStateSpace<2>::vectorOf(s);
        return si->satisfiesBounds(s) && clear(x(0), x(1), kCheckMargin);
    });
    si->setMotionValidator(std::make_shared<DoubleIntegratorMotionValidator<2>>(si.get()));
    si->setup();

    ob::ScopedState<> start(space), goal(space);
    DoubleIntegratorStateSpace<2>::setVector(start.get(), rest(1.0, 1.0));
    DoubleIntegratorStateSpace<2>::setVector(goal.get(), rest(9.0, 9.0));
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal, 1e-6);
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    // Any solution satisfies the objective: RRT* returns its first exact solution (it only
    // publishes solutions when solve() returns, so an exact-solution condition never fires).
    objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
    pdef->setOptimizationObjective(objective);

    auto planner = std::make_shared<og::RRTstar>(si);
    planner->setProblemDefinition(pdef);
    planner->setup();
    const auto status = planner->solve(ob::timedPlannerTerminationCondition(kPlanningBudget));
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);

    const auto &path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    ASSERT_GE(path.getStateCount(), 3u);  // the straight connection is blocked
    EXPECT_TRUE(space->equalStates(path.getState(0), start.get()));
    EXPECT_LE(space->distance(path.getState(path.getStateCount() - 1), goal.get()), 1e-6);
    // Every connection is the exact optimal trajectory: within the bounds, clear of the
    // walls at 1 cm resolution, and its cost is what the objective summed.
    double total = 0.0;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const auto p = space->path(path.getState(i), path.getState(i + 1));
        ASSERT_TRUE(p.withinLimits) << "segment " << i;
        const int samples = 1 + static_cast<int>(space->steering().length(p) / 0.01);
        for (int k = 0; k <= samples; ++k)
        {
            const auto x = p.stateAt(p.duration * k / samples);
            ASSERT_TRUE(clear(x(0), x(1))) << "segment " << i << " at " << x.transpose();
        }
        ASSERT_TRUE(kinosteer::test::matricesNear(p.stateAt(p.duration),
                                                  DoubleIntegratorStateSpace<2>::vectorOf(path.getState(i + 1)), 1e-9));
        total += p.cost;
    }
    EXPECT_NEAR(path.length(), total, 1e-9 * total);
}

TEST(DoubleIntegratorPlanning, SteeredControlRrtSolvesAmongWalls)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    EXPECT_EQ(kinosteer::test::seed(100), kOmplSeed);
    const auto steering = LqrSteering<2>::withWeights(roomLimits());
    auto space = std::make_shared<LqrDoubleIntegratorStateSpace<2>>(steering);
    auto si = std::make_shared<oc::SpaceInformation>(space, doubleIntegratorControlSpace<2>(space, 1.5));
    auto prop = std::make_shared<DoubleIntegratorPropagator<2>>(si, steering, 10);
    si->setStatePropagator(prop);
    si->setPropagationStepSize(0.1);
    si->setMinMaxControlDuration(1, 10);
    si->setStateValidityChecker([&](const ob::State *s) {
        const auto x = LqrDoubleIntegratorStateSpace<2>::vectorOf(s);
        return si->satisfiesBounds(s) && clear(x(0), x(1));
    });
    si->setup();

    ob::ScopedState<> start(space), goal(space);
    for (int i = 0; i < 4; ++i)
    {
        start[i] = rest(1.0, 1.0)(i);
        goal[i] = rest(9.0, 9.0)(i);
    }
    // Goal region: cost-to-go (x − g)ᵀP(x − g) ≤ 0.05 (≈ 15 cm, 15 cm/s).
    constexpr double kGoalCost = 0.05;
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal, kGoalCost);

    auto planner = std::make_shared<oc::RRT>(si);
    planner->setGoalBias(0.1);
    planner->setProblemDefinition(pdef);
    planner->setup();
    const auto status = planner->solve(ob::plannerOrTerminationCondition(
        ob::exactSolnPlannerTerminationCondition(pdef), ob::timedPlannerTerminationCondition(kPlanningBudget)));
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);

    auto path = *pdef->getSolutionPath()->as<oc::PathControl>();
    ASSERT_GE(path.getControlCount(), 2u);
    // Re-propagate every control exactly: the states chain up, and each lies in the room.
    ob::State *x = si->allocState();
    for (std::size_t i = 0; i < path.getControlCount(); ++i)
    {
        const double duration = path.getControlDuration(i);
        const double steps = duration / si->getPropagationStepSize();
        ASSERT_NEAR(steps, std::round(steps), 1e-9);
        const auto *a = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>();
        ASSERT_LE(std::fabs(a->values[0]), 1.5);
        ASSERT_LE(std::fabs(a->values[1]), 1.5);
        for (int k = 1; k <= std::lround(steps); ++k)
        {
            prop->propagate(path.getState(i), path.getControl(i), k * si->getPropagationStepSize(), x);
            ASSERT_TRUE(si->isValid(x)) << "control " << i << " step " << k;
        }
        ASSERT_TRUE(kinosteer::test::matricesNear(LqrDoubleIntegratorStateSpace<2>::vectorOf(x),
                                                  LqrDoubleIntegratorStateSpace<2>::vectorOf(path.getState(i + 1)),
                                                  1e-9));
    }
    si->freeState(x);
    EXPECT_LE(space->distance(path.getState(path.getStateCount() - 1), goal.get()), kGoalCost);
    // The walls force a detour: the path passes x = 3.25 above the first wall (y > 7) and
    // x = 6.75 below the second (y < 3).
    path.interpolate();
    bool aboveFirst = false, belowSecond = false;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const auto p = LqrDoubleIntegratorStateSpace<2>::vectorOf(path.getState(i));
        const auto q = LqrDoubleIntegratorStateSpace<2>::vectorOf(path.getState(i + 1));
        if ((p(0) - 3.25) * (q(0) - 3.25) <= 0.0)
            aboveFirst = aboveFirst || std::min(p(1), q(1)) > 7.0 - 1e-9;
        if ((p(0) - 6.75) * (q(0) - 6.75) <= 0.0)
            belowSecond = belowSecond || std::max(p(1), q(1)) < 3.0 + 1e-9;
    }
    EXPECT_TRUE(aboveFirst);
    EXPECT_TRUE(belowSecond);
}

// SPDX-License-Identifier: BSD-3-Clause
// Uses the installed package the way a downstream planner would: Kinosteer's spaces in
// an OMPL SimpleSetup, plus the raw steering functions.
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "kinosteer/Version.h"
#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"

int main()
{
    namespace ob = ompl::base;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::printf("kinosteer %s, OMPL %s\n", KINOSTEER_VERSION, KINOSTEER_OMPL_VERSION);
    const kinosteer::ReedsSheppSteering rs(1.0);
    const double d = rs.distance({0, 0, 0}, {0.01, 0, 0});
    if (std::fabs(d - 0.01) > 1e-12)
    {
        std::printf("unexpected Reeds-Shepp distance %.17g\n", d);
        return 1;
    }
    auto space = std::make_shared<kinosteer::DubinsStateSpace>(1.0);
    ob::RealVectorBounds b(2);
    b.setLow(-5);
    b.setHigh(5);
    space->setBounds(b);
    ompl::geometric::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State *) { return true; });
    ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
    kinosteer::setPose(start.get(), {-3, -3, 0});
    kinosteer::setPose(goal.get(), {3, 3, 1.0});
    ss.setStartAndGoalStates(start, goal, 1e-6);
    ss.setPlanner(std::make_shared<ompl::geometric::RRT>(ss.getSpaceInformation()));
    if (ss.solve(10.0) != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::printf("no exact solution\n");
        return 1;
    }
    std::printf("Dubins RRT path length %.6f\n", ss.getSolutionPath().length());
    return 0;
}

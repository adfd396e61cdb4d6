// SPDX-License-Identifier: BSD-3-Clause
// Dubins car in OMPL's geometric RRT*: Kinosteer's DubinsStateSpace replaces OMPL's, so every
// connection the planner makes is the exact shortest forward path (radius 1 m), and OMPL's own
// DiscreteMotionValidator checks it along its length and turning.
//
// OMPL's RRT* warns that the space's distance is not symmetric: a forward-only car's shortest
// path from a to b is not that from b to a. RRT* still costs every edge from parent to child,
// so its paths are exact and drivable; only its neighbour sets use distance() both ways.
// (`DubinsStateSpace(1.0, /*symmetric=*/true)` is OMPL's symmetric variant.)
//
// Links only kinosteer::ompl (no FCL, no harness). Exit status 0 when RRT* found a path to the
// goal that is no shorter than the Dubins distance between start and goal.
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include <kinosteer/ompl/DubinsStateSpace.h>

int main()
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    auto space = std::make_shared<kinosteer::DubinsStateSpace>(/*turningRadius=*/1.0);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-6.0);
    bounds.setHigh(6.0);
    space->setBounds(bounds);

    og::SimpleSetup ss(space);
    // One round pillar of radius 1.5 m at the origin, between start and goal.
    ss.setStateValidityChecker([&ss](const ob::State *s) {
        const kinosteer::Pose2 p = kinosteer::poseOf(s);
        return ss.getSpaceInformation()->satisfiesBounds(s) && std::hypot(p.x, p.y) > 1.5;
    });
    ob::ScopedState<> start(space), goal(space);
    kinosteer::setPose(start.get(), {-4.0, 0.0, 0.0});
    kinosteer::setPose(goal.get(), {4.0, 0.0, 0.0});
    ss.setStartAndGoalStates(start, goal, 1e-6);
    ss.setPlanner(std::make_shared<og::RRTstar>(ss.getSpaceInformation()));

    if (ss.solve(1.0) != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::fprintf(stderr, "dubins_rrtstar: no exact solution in 1 s\n");
        return 1;
    }
    const double length = ss.getSolutionPath().length();
    const double direct = space->distance(start.get(), goal.get());
    std::printf("RRT* path %.4f m around the pillar (Dubins distance without it: %.4f m)\n", length, direct);
    return length >= direct - 1e-9 ? 0 : 1;
}

// SPDX-License-Identifier: BSD-3-Clause
// Reeds–Shepp car in a world: obstacles and the car's box footprint go to Kinosteer's FCL
// checker, and the continuous motion validator proves every exact Reeds–Shepp connection free
// (not only sampled states along it). The car parks between two others.
//
// Links kinosteer::collision. Exit status 0 when the planner found a path and every motion of
// it passes the continuous check again.
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <cstdio>
#include <memory>

#include <kinosteer/collision/CollisionChecker.h>
#include <kinosteer/collision/CollisionStateValidityChecker.h>
#include <kinosteer/collision/ContinuousMotionValidator.h>
#include <kinosteer/ompl/ReedsSheppStateSpace.h>

int main()
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    namespace kc = kinosteer::collision;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    // Two parked cars (4.4 m × 1.8 m) with a 6.6 m gap between them, in a 24 m × 14 m lot.
    kc::World world;
    world.setBounds({-12.0, -7.0, 12.0, 7.0});
    world.addBox(-5.5, -4.0, 4.4, 1.8, 0.0);
    world.addBox(5.5, -4.0, 4.4, 1.8, 0.0);
    auto checker = std::make_shared<const kc::CollisionChecker>(
        world, kc::Footprint::box(/*length=*/4.4, /*width=*/1.8, /*centerOffset=*/1.3));

    auto space = std::make_shared<kinosteer::ReedsSheppStateSpace>(/*turningRadius=*/2.5);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, -12.0);
    bounds.setHigh(0, 12.0);
    bounds.setLow(1, -7.0);
    bounds.setHigh(1, 7.0);
    space->setBounds(bounds);

    og::SimpleSetup ss(space);
    auto si = ss.getSpaceInformation();
    ss.setStateValidityChecker(std::make_shared<kc::CollisionStateValidityChecker>(si, checker));
    auto validator = std::make_shared<kc::ContinuousMotionValidator>(si, checker);
    si->setMotionValidator(validator);

    ob::ScopedState<> start(space), goal(space);
    kinosteer::setPose(start.get(), {-8.0, 2.0, 0.0});
    kinosteer::setPose(goal.get(), {-1.3, -4.0, 0.0});  // rear axle in the gap, parallel parked
    ss.setStartAndGoalStates(start, goal, 1e-6);
    ss.setPlanner(std::make_shared<og::RRTConnect>(si));

    if (ss.solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::fprintf(stderr, "reeds_shepp_world: no exact solution in 5 s\n");
        return 1;
    }
    const auto &path = ss.getSolutionPath();
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        if (!validator->checkMotion(path.getState(i), path.getState(i + 1)))
        {
            std::fprintf(stderr, "reeds_shepp_world: motion %zu of the solution collides\n", i);
            return 1;
        }
    std::printf("parked along %zu exact Reeds-Shepp motions, %.3f m, %zu swept-region queries\n",
                path.getStateCount() - 1, path.length(), validator->sweepQueries());
    return 0;
}

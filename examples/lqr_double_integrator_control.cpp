// SPDX-License-Identifier: BSD-3-Clause
// A planar double integrator (position, velocity; bounded acceleration) in OMPL's control
// RRT, steered by LQR: each extension drives toward the sampled state along the closed-loop
// LQR trajectory (continuous Riccati equation), re-timed to whole propagation steps, and
// distance() is the LQR cost-to-go. The robot crosses a room past a wall.
//
// Links kinosteer::ompl. Exit status 0 when RRT reaches the goal region and every control of
// the solution, propagated again, stays clear of the wall and within the acceleration bound.
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include <kinosteer/ompl/DoubleIntegratorPropagator.h>
#include <kinosteer/ompl/LqrDoubleIntegratorStateSpace.h>

int main()
{
    namespace ob = ompl::base;
    namespace oc = ompl::control;
    using Space = kinosteer::LqrDoubleIntegratorStateSpace<2>;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    // A 10 m room, speeds up to 2 m/s, accelerations up to 1.5 m/s².
    const auto steering = kinosteer::LqrSteering<2>::withWeights(kinosteer::DoubleIntegratorLimits<2>::box(0.0, 10.0, 2.0, 1.5));
    auto space = std::make_shared<Space>(steering);
    auto si = std::make_shared<oc::SpaceInformation>(space, kinosteer::doubleIntegratorControlSpace<2>(space, 1.5));
    auto propagator = std::make_shared<kinosteer::DoubleIntegratorPropagator<2>>(si, steering, /*steerSteps=*/10);
    si->setStatePropagator(propagator);
    si->setPropagationStepSize(0.1);
    si->setMinMaxControlDuration(1, 10);
    // A wall x ∈ [4.5, 5.5], y ∈ [0, 7]: the robot must go around its top.
    const auto clear = [](const Eigen::Vector4d &x) { return !(x(0) >= 4.5 && x(0) <= 5.5 && x(1) <= 7.0); };
    si->setStateValidityChecker([&si, &clear](const ob::State *s) { return si->satisfiesBounds(s) && clear(Space::vectorOf(s)); });
    si->setup();

    ob::ScopedState<> start(space), goal(space);
    const double from[4] = {1.0, 1.0, 0.0, 0.0}, to[4] = {9.0, 1.0, 0.0, 0.0};
    for (int i = 0; i < 4; ++i)
    {
        start[i] = from[i];
        goal[i] = to[i];
    }
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal, /*LQR cost-to-go threshold=*/0.05);
    auto planner = std::make_shared<oc::RRT>(si);
    planner->setGoalBias(0.1);
    planner->setProblemDefinition(pdef);
    planner->setup();
    const auto status = planner->solve(ob::plannerOrTerminationCondition(
        ob::exactSolnPlannerTerminationCondition(pdef), ob::timedPlannerTerminationCondition(30.0)));
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::fprintf(stderr, "lqr_double_integrator_control: no exact solution in 30 s\n");
        return 1;
    }

    const auto &path = *pdef->getSolutionPath()->as<oc::PathControl>();
    ob::State *x = si->allocState();
    double duration = 0.0;
    for (std::size_t i = 0; i < path.getControlCount(); ++i)
    {
        const auto *u = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>();
        if (std::fabs(u->values[0]) > 1.5 || std::fabs(u->values[1]) > 1.5)
            return 1;
        const int steps = static_cast<int>(std::lround(path.getControlDuration(i) / si->getPropagationStepSize()));
        for (int k = 1; k <= steps; ++k)
        {
            propagator->propagate(path.getState(i), path.getControl(i), k * si->getPropagationStepSize(), x);
            if (!si->isValid(x))
            {
                std::fprintf(stderr, "lqr_double_integrator_control: control %zu step %d is in the wall\n", i, k);
                return 1;
            }
        }
        duration += path.getControlDuration(i);
    }
    si->freeState(x);
    std::printf("reached the goal around the wall: %zu controls, %.1f s\n", path.getControlCount(), duration);
    return 0;
}

// SPDX-License-Identifier: BSD-3-Clause
// The drop-in recipe: an RRT* program written for OMPL's ReedsSheppStateSpace with its own
// validity checker (a car covered by three discs, boxes as obstacles, a safety margin).
// Two lines swap in Kinosteer's exact Reeds–Shepp space and the footprint motion validator;
// the program then re-checks its solution densely and exits non-zero if there is none or it
// touches an obstacle.
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

#include "kinosteer/ompl/MakeSteeringMotionValidator.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Box
    {
        double xmin, ymin, xmax, ymax;
    };
    // A wall across the room with a 3.4 m gap, and a parked car beside the goal.
    const std::vector<Box> kObstacles{{-1.0, -10.0, 0.0, 1.0}, {-1.0, 4.4, 0.0, 10.0}, {5.0, -6.0, 7.0, -1.5}};
    // The car: three discs along its axis (x forward from the rear axle), radius 1 m.
    constexpr std::array<double, 3> kDiscX{0.0, 1.4, 2.8};
    constexpr double kDiscRadius = 1.0;
    constexpr double kFootprintRadius = 2.8 + kDiscRadius;  // farthest footprint point from the rear axle
    constexpr double kMargin = 0.1;                         // the program keeps 10 cm from obstacles
    constexpr double kRoom = 10.0;

    /// Clearance of the car at (x, y, θ): the least distance from a disc to a box or the walls.
    double carClearance(double x, double y, double theta)
    {
        double least = std::numeric_limits<double>::infinity();
        for (double dx : kDiscX)
        {
            const double cx = x + dx * std::cos(theta), cy = y + dx * std::sin(theta);
            least = std::min(least, kRoom - std::max(std::fabs(cx), std::fabs(cy)) - kDiscRadius);
            for (const Box &b : kObstacles)
            {
                const double ex = std::max({b.xmin - cx, 0.0, cx - b.xmax});
                const double ey = std::max({b.ymin - cy, 0.0, cy - b.ymax});
                const double inside = std::min({cx - b.xmin, b.xmax - cx, cy - b.ymin, b.ymax - cy});
                const double d = (ex > 0.0 || ey > 0.0) ? std::hypot(ex, ey) : -inside;
                least = std::min(least, d - kDiscRadius);
            }
        }
        return least;
    }

    class CarChecker : public ob::StateValidityChecker
    {
    public:
        using ob::StateValidityChecker::StateValidityChecker;
        bool isValid(const ob::State *s) const override
        {
            const auto *p = s->as<ob::SE2StateSpace::StateType>();
            return carClearance(p->getX(), p->getY(), p->getYaw()) >= kMargin;
        }
    };
}  // namespace

int main()
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(11);
    const double rho = 2.0;
    // was: auto space = std::make_shared<ob::ReedsSheppStateSpace>(rho);
    auto space = std::make_shared<kinosteer::ReedsSheppStateSpace>(rho);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-kRoom);
    bounds.setHigh(kRoom);
    space->setBounds(bounds);
    og::SimpleSetup ss(space);
    const ob::SpaceInformationPtr &si = ss.getSpaceInformation();
    ss.setStateValidityChecker(std::make_shared<CarChecker>(si));
    // added: every footprint point moves at most kMargin between two checked states.
    si->setMotionValidator(kinosteer::makeSteeringMotionValidator(si, kFootprintRadius, kMargin));

    ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
    start->setXY(-6.0, 0.0);
    start->setYaw(0.0);
    goal->setXY(3.6, 1.5);
    goal->setYaw(-M_PI / 2);
    ss.setStartAndGoalStates(start, goal, 0.05);
    auto planner = std::make_shared<og::RRTstar>(si);
    ss.setPlanner(planner);
    ss.setup();
    const ob::PlannerStatus status =
        ss.solve(ob::PlannerTerminationCondition([&] { return planner->numIterations() >= 3000; }));
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::printf("drop-in: no exact solution (%s)\n", status.asString().c_str());
        return 1;
    }
    // Dense re-check along the exact paths: steps of at most 0.5 mm of footprint displacement
    // ((1 + r/ρ)·L per unit fraction), longer only where the clearance allows.
    const og::PathGeometric &path = ss.getSolutionPath();
    ob::ScopedState<ob::SE2StateSpace> probe(space);
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
    {
        const auto p = space->path(path.getState(i - 1), path.getState(i));
        const double speed = (1.0 + kFootprintRadius / rho) * p.length();
        for (double t = 0.0;;)
        {
            space->interpolate(path.getState(i - 1), p, t, probe.get());
            const double c = carClearance(probe->getX(), probe->getY(), probe->getYaw());
            least = std::min(least, c);
            if (t >= 1.0 || !(speed > 0.0))
                break;
            t = std::min(1.0, t + std::max(5e-4, c) / speed);
        }
    }
    std::printf("drop-in: RRT* path of %.2f m in %u iterations, least clearance %.4f m\n", path.length(),
                planner->numIterations(), least);
    if (!(least >= 0.0))
    {
        std::printf("drop-in: the solution collides\n");
        return 1;
    }
    return 0;
}

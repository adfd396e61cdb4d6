// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_demo: plans a car path with Kinosteer's Dubins and Reeds–Shepp spaces and
// prints what it found — the main job until the benchmark harness lands.
//   kinosteer_demo [--time SECONDS] [--seed N] [--help] [--version]

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "kinosteer/Version.h"
#include "detail/Parse.h"
#include "CommandLine.h"
#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /// A parking lot: a 30 × 20 m yard with two rows of parked cars (boxes) and an open lane.
    bool parkingLotValid(const ob::State *s)
    {
        const kinosteer::Pose2 p = kinosteer::poseOf(s);
        for (double cx = -12.0; cx <= 12.0; cx += 3.0)
        {
            if (std::fabs(cx - 6.0) < 1.0)
                continue;  // the free bay, the goal
            for (double cy : {-7.0, 7.0})
                if (std::fabs(p.x - cx) < 1.4 && std::fabs(p.y - cy) < 2.9)
                    return false;
        }
        return true;
    }

    /// Plans from the lane into the free bay. The Dubins car drives forward only, so it
    /// parks nose-in (heading −π/2); the Reeds–Shepp car backs in and stands nose-out (+π/2).
    /// RRT* needs a symmetric distance (OMPL says so): it plans for Reeds–Shepp; SST, which
    /// does not, plans for Dubins.
    template <class Space>
    int plan(const char *name, const std::shared_ptr<Space> &space, double goalHeading, double seconds)
    {
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0, -15.0);
        bounds.setHigh(0, 15.0);
        bounds.setLow(1, -10.0);
        bounds.setHigh(1, 10.0);
        space->setBounds(bounds);
        og::SimpleSetup ss(space);
        ss.setStateValidityChecker(parkingLotValid);
        ss.getSpaceInformation()->setMotionValidator(
            std::make_shared<kinosteer::SteeringMotionValidator<Space>>(ss.getSpaceInformation()));
        ss.getSpaceInformation()->setStateValidityCheckingResolution(0.005);
        ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
        kinosteer::setPose(start.get(), {-12.0, 0.0, 0.0});
        kinosteer::setPose(goal.get(), {6.0, -7.0, goalHeading});
        ss.setStartAndGoalStates(start, goal, 1e-6);
        ss.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(ss.getSpaceInformation()));
        ob::PlannerPtr planner;
        if (space->hasSymmetricDistance())
            planner = std::make_shared<og::RRTstar>(ss.getSpaceInformation());
        else
            planner = std::make_shared<og::SST>(ss.getSpaceInformation());
        ss.setPlanner(planner);
        const ob::PlannerStatus status = ss.solve(seconds);
        const double direct = space->distance(start.get(), goal.get());
        if (!ss.haveExactSolutionPath())
        {
            std::printf("%-12s no exact solution in %.1f s (%s)\n", name, seconds, status.asString().c_str());
            return 1;
        }
        og::PathGeometric &path = ss.getSolutionPath();
        std::printf("%-12s %s found a path of %zu states, length %.3f m (unobstructed optimum %.3f m)\n", name,
                    planner->getName().c_str(), path.getStateCount(), path.length(), direct);
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const auto p = space->path(path.getState(i), path.getState(i + 1));
            const kinosteer::Pose2 a = kinosteer::poseOf(path.getState(i));
            std::printf("    (%7.3f, %7.3f, %6.3f)  %-12s %7.3f m\n", a.x, a.y, a.theta, p.path.word().c_str(),
                        p.length());
        }
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    const char *const usage = "usage: kinosteer_demo [--time SECONDS] [--seed N] [--help] [--version]\n";
    kinosteer::tools::CommandLine line("kinosteer_demo");
    line.option("time", "SECONDS", "planning time per car (> 0, default 5)")
        .option("seed", "N", "OMPL's random seed (default 1)");
    double seconds = 5.0;
    unsigned long seed = 1;
    try
    {
        const kinosteer::tools::ParsedCommandLine args = line.parse(argc, argv);
        if (args.helpWanted())
        {
            std::printf("%s\n%s", usage, line.optionTable().c_str());
            return 0;
        }
        if (args.versionWanted())
        {
            std::printf("%s", kinosteer::tools::versionText("kinosteer_demo").c_str());
            return 0;
        }
        if (args.has("time") &&
            (kinosteer::parseDouble(args.require("time"), seconds) != kinosteer::ParsedNumber::Ok || !(seconds > 0.0)))
            throw kinosteer::tools::UsageError("--time must be a number > 0, got '" + args.require("time") + "'");
        if (args.has("seed") && !kinosteer::parseInteger(args.require("seed"), seed))
            throw kinosteer::tools::UsageError("--seed must be a whole number >= 0, got '" + args.require("seed") + "'");
    }
    catch (const kinosteer::tools::UsageError &e)
    {
        std::fprintf(stderr, "kinosteer_demo: %s\n\n%s", e.what(), usage);
        return kinosteer::tools::kUsageExitCode;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
    std::printf("Kinosteer %s on OMPL %s: parking a car (turning radius 2 m) into a bay, seed %lu\n",
                KINOSTEER_VERSION, KINOSTEER_OMPL_VERSION, seed);
    int rc = plan("Dubins", std::make_shared<kinosteer::DubinsStateSpace>(2.0), -kinosteer::kHalfPi, seconds);
    rc |= plan("Reeds-Shepp", std::make_shared<kinosteer::ReedsSheppStateSpace>(2.0), kinosteer::kHalfPi, seconds);
    return rc;
}

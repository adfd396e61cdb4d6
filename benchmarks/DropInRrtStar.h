// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file DropInRrtStar.h
/// The RRT* swap of issue 11, shared by drop_in_benchmark and tests/ompl/DropInRrtStar_test:
/// an RRT* program with its own StateValidityChecker plans on the parking lot of
/// configs/default.cfg with OMPL's DubinsStateSpace / ReedsSheppStateSpace, then with
/// Kinosteer's in their place — under OMPL's DiscreteMotionValidator, the footprint-mode
/// SteeringMotionValidator and collision::ContinuousMotionValidator — and every solution
/// path is re-checked densely against the exact geometry.
///
/// The re-check walks each motion of the path with steps of at most kDenseStep of footprint
/// displacement, lengthened to the clearance c where c > kDenseStep: every footprint point
/// of the states skipped stays within c of where it was at a sampled state of clearance c,
/// so no collision is skipped and the deepest penetration is measured to kDenseStep.

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "kinosteer/collision/CollisionChecker.h"
#include "kinosteer/collision/ContinuousMotionValidator.h"
#include "kinosteer/collision/PlanarProblem.h"
#include "harness/ProblemBuilder.h"
#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/OmplCompat.h"
#include "kinosteer/ompl/MakeSteeringMotionValidator.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"

namespace kinosteer::dropin
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    /// Footprint displacement between re-checked states where the clearance is smaller, metres.
    inline constexpr double kDenseStep = 5e-4;
    /// The clearance the user's checker keeps from obstacles, metres (a parking car's safety
    /// margin), and the footprint validator's δ: δ ≤ margin makes its accepted motions
    /// collision-free.
    inline constexpr double kUserMargin = 0.1;

    /// OMPL's spaces with their path-based interpolate() made public for the re-check (no
    /// behaviour changes).
    class OmplDubins : public ob::DubinsStateSpace
    {
    public:
        using ob::DubinsStateSpace::DubinsStateSpace;
        using ob::DubinsStateSpace::interpolate;
    };
    class OmplReedsShepp : public ob::ReedsSheppStateSpace
    {
    public:
        using ob::ReedsSheppStateSpace::ReedsSheppStateSpace;
        using ob::ReedsSheppStateSpace::interpolate;
    };

    enum class Car
    {
        Dubins,
        ReedsShepp
    };
    /// Which space and motion validator a run uses.
    enum class Variant
    {
        OmplDiscrete,     ///< OMPL's space + OMPL's DiscreteMotionValidator (the program before the swap)
        OursDiscrete,     ///< Kinosteer's space + OMPL's DiscreteMotionValidator (the space swapped)
        OursFootprint,    ///< Kinosteer's space + makeSteeringMotionValidator(si, r, kUserMargin)
        OursContinuous    ///< Kinosteer's space + collision::ContinuousMotionValidator
    };

    inline const char *name(Car c) { return c == Car::Dubins ? "Dubins" : "Reeds-Shepp"; }
    inline const char *name(Variant v)
    {
        switch (v)
        {
            case Variant::OmplDiscrete:
                return "OMPL space + DiscreteMotionValidator";
            case Variant::OursDiscrete:
                return "ours + DiscreteMotionValidator";
            case Variant::OursFootprint:
                return "ours + makeSteeringMotionValidator";
            case Variant::OursContinuous:
                return "ours + ContinuousMotionValidator";
        }
        return "?";
    }

    /// The problem, loaded the way the harness loads it.
    struct ParkingLot
    {
        collision::PlanarProblem problem;
        std::shared_ptr<collision::CollisionChecker> checker;
        double turningRadius{1.0};
        double footprintRadius{0.0};
        double goalTolerance{0.05};
    };

    /// Reads @p configPath ([problem]: world, robot, start, goal, volume, turningradius,
    /// goal_tolerance). @throws what the loaders throw; std::invalid_argument without bounds.
    inline ParkingLot loadParkingLot(const std::string &configPath)
    {
        ParkingLot lot;
        lot.problem = harness::readPlanarProblem(configPath);
        if (!lot.problem.bounds)
            throw std::invalid_argument(configPath + ": the problem has no volume");
        const auto resolver = lot.problem.resolver();
        const collision::Footprint robot = collision::loadFootprint(lot.problem, resolver);
        lot.checker = std::make_shared<collision::CollisionChecker>(collision::loadWorld(lot.problem, resolver), robot,
                                                                    lot.problem.bounds);
        lot.footprintRadius = robot.radius();
        auto number = [&](const char *key, double fallback) {
            const auto it = lot.problem.keys.find(key);
            return it == lot.problem.keys.end() ? fallback : std::stod(it->second);
        };
        lot.turningRadius = number("turningradius", 1.0);
        lot.goalTolerance = number("goal_tolerance", 0.05);
        return lot;
    }

    /// The goal of the Dubins runs: a forward-only car cannot back into the bay, so it parks
    /// front-in — the config's goal turned by π, moved along the bay so that the footprint
    /// ([−rear overhang, front] along the heading) covers the same stretch of it.
    inline Pose2 dubinsGoal(const ParkingLot &lot)
    {
        const Pose2 &g = lot.problem.goal;
        const auto &part = lot.checker->footprint().parts().front();
        const double front = part.boxCenter.x + part.halfLength, rear = part.halfLength - part.boxCenter.x;
        const double shift = front - rear;  // rear axle of the turned car, ahead along the old heading
        return Pose2{g.x + shift * std::cos(g.theta), g.y + shift * std::sin(g.theta), wrapPi(g.theta + kPi)};
    }

    /// The program's own validity checker: what a user writes around their collision code.
    class UserValidityChecker : public ob::StateValidityChecker
    {
    public:
        /// Valid when the footprint keeps clearance ≥ @p margin (0: no overlap).
        UserValidityChecker(const ob::SpaceInformationPtr &si, std::shared_ptr<const collision::CollisionChecker> c,
                            double margin = kUserMargin)
          : ob::StateValidityChecker(si), checker_(std::move(c)), margin_(margin)
        {
        }
        bool isValid(const ob::State *s) const override
        {
            const auto *se2 = s->as<ob::SE2StateSpace::StateType>();
            return checker_->clearance(Pose2{se2->getX(), se2->getY(), se2->getYaw()}) >= margin_;
        }

    private:
        std::shared_ptr<const collision::CollisionChecker> checker_;
        double margin_;
    };

    /// How long a run plans: an iteration count (deterministic) or seconds.
    struct Budget
    {
        unsigned int iterations{0};
        double seconds{0.0};
    };

    /// One run's result.
    struct Outcome
    {
        bool solved{false};                                            ///< exact solution (within the goal tolerance)
        double cost{std::numeric_limits<double>::quiet_NaN()};         ///< path length, metres
        unsigned int iterations{0};                                    ///< RRT* iterations
        double leastClearance{std::numeric_limits<double>::infinity()};  ///< over the dense re-check, metres
        std::size_t motionChecks{0};                                   ///< motions checked by the validator

        bool collides() const { return solved && leastClearance < 0.0; }
        double depth() const { return collides() ? -leastClearance : 0.0; }
    };

    /// The smallest clearance along a motion: @p pathOf(a, b) solves it, @p speedOf(path) is
    /// its footprint speed bound S (metres per unit fraction), @p at(a, path, t, out) samples it.
    template <class PathOf, class SpeedOf, class At>
    double recheckMotion(const collision::CollisionChecker &checker, const ob::State *a, const ob::State *b,
                         ob::State *scratch, PathOf pathOf, SpeedOf speedOf, At at)
    {
        const auto path = pathOf(a, b);
        const double speed = speedOf(path);
        double least = std::numeric_limits<double>::infinity();
        double t = 0.0;
        while (true)
        {
            at(a, path, t, scratch);
            const auto *se2 = scratch->as<ob::SE2StateSpace::StateType>();
            const double c = checker.clearance(Pose2{se2->getX(), se2->getY(), se2->getYaw()});
            least = std::min(least, c);
            if (t >= 1.0 || !(speed > 0.0))
                break;
            t = std::min(1.0, t + std::max(kDenseStep, c) / speed);
        }
        return least;
    }

    /// The smallest clearance along the whole path (its motions re-solved by @p space).
    inline double recheckPath(const ob::StateSpace &space, const og::PathGeometric &path, const ParkingLot &lot)
    {
        const double r = lot.footprintRadius, rho = lot.turningRadius;
        ob::State *scratch = space.allocState();
        double least = std::numeric_limits<double>::infinity();
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
        {
            const ob::State *a = path.getState(i - 1), *b = path.getState(i);
            double c;
            if (const auto *od = dynamic_cast<const OmplDubins *>(&space))
                c = recheckMotion(
                    *lot.checker, a, b, scratch, [&](auto x, auto y) { return compat::omplDubins(*od, x, y); },
                    [&](const auto &p) { return (1.0 + r / rho) * rho * p.length(); },
                    [&](auto x, const auto &p, double t, ob::State *o) {
                        auto q = p;
                        bool first = false;  // q is the path from x to b: sample it, do not re-solve
                        od->interpolate(x, b, t, first, q, o);
                    });
            else if (const auto *ors = dynamic_cast<const OmplReedsShepp *>(&space))
                c = recheckMotion(
                    *lot.checker, a, b, scratch, [&](auto x, auto y) { return compat::omplReedsShepp(*ors, x, y); },
                    [&](const auto &p) { return (1.0 + r / rho) * rho * p.length(); },
                    [&](auto x, const auto &p, double t, ob::State *o) {
                        auto q = p;
                        bool first = false;
                        ors->interpolate(x, b, t, first, q, o);
                    });
            else if (const auto *d = dynamic_cast<const DubinsStateSpace *>(&space))
                c = recheckMotion(
                    *lot.checker, a, b, scratch, [&](auto x, auto y) { return d->path(x, y); },
                    [&](const auto &p) { return footprintSpeedBound(d->steering(), p, r); },
                    [&](auto x, const auto &p, double t, ob::State *o) { d->interpolate(x, p, t, o); });
            else if (const auto *rs = dynamic_cast<const ReedsSheppStateSpace *>(&space))
                c = recheckMotion(
                    *lot.checker, a, b, scratch, [&](auto x, auto y) { return rs->path(x, y); },
                    [&](const auto &p) { return footprintSpeedBound(rs->steering(), p, r); },
                    [&](auto x, const auto &p, double t, ob::State *o) { rs->interpolate(x, p, t, o); });
            else
                throw std::invalid_argument("recheckPath: unexpected space " + space.getName());
            least = std::min(least, c);
        }
        space.freeState(scratch);
        return least;
    }

    /// The car's state space on the lot's bounds: Kinosteer's (@p ours) or OMPL's.
    inline ob::StateSpacePtr makeCarSpace(const ParkingLot &lot, Car car, bool ours)
    {
        ob::StateSpacePtr space;
        if (car == Car::Dubins)
            space = ours ? ob::StateSpacePtr(std::make_shared<DubinsStateSpace>(lot.turningRadius))
                         : ob::StateSpacePtr(std::make_shared<OmplDubins>(lot.turningRadius));
        else
            space = ours ? ob::StateSpacePtr(std::make_shared<ReedsSheppStateSpace>(lot.turningRadius))
                         : ob::StateSpacePtr(std::make_shared<OmplReedsShepp>(lot.turningRadius));
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0, lot.problem.bounds->xmin);
        bounds.setLow(1, lot.problem.bounds->ymin);
        bounds.setHigh(0, lot.problem.bounds->xmax);
        bounds.setHigh(1, lot.problem.bounds->ymax);
        space->as<ob::SE2StateSpace>()->setBounds(bounds);
        return space;
    }

    /// One seeded RRT* run of @p variant on @p car; the user's checker keeps @p margin, the
    /// footprint validator uses δ = @p delta.
    inline Outcome plan(const ParkingLot &lot, Car car, Variant variant, std::uint32_t seed, Budget budget,
                        double margin = kUserMargin, double delta = kUserMargin)
    {
        const auto level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // reseeding after the first run logs an error
        ompl::RNG::setSeed(seed);
        ompl::msg::setLogLevel(level);

        const ob::StateSpacePtr space = makeCarSpace(lot, car, variant != Variant::OmplDiscrete);

        og::SimpleSetup ss(space);
        const ob::SpaceInformationPtr &si = ss.getSpaceInformation();
        ss.setStateValidityChecker(std::make_shared<UserValidityChecker>(si, lot.checker, margin));
        ob::MotionValidatorPtr validator;
        switch (variant)
        {
            case Variant::OmplDiscrete:
            case Variant::OursDiscrete:
                validator = std::make_shared<ob::DiscreteMotionValidator>(si);
                break;
            case Variant::OursFootprint:
                validator = makeSteeringMotionValidator(si, lot.footprintRadius, delta);
                break;
            case Variant::OursContinuous:
                validator = std::make_shared<collision::ContinuousMotionValidator>(si, lot.checker);
                break;
        }
        si->setMotionValidator(validator);
        ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
        start->setXY(lot.problem.start.x, lot.problem.start.y);
        start->setYaw(lot.problem.start.theta);
        const Pose2 g = car == Car::Dubins ? dubinsGoal(lot) : lot.problem.goal;
        goal->setXY(g.x, g.y);
        goal->setYaw(g.theta);
        ss.setStartAndGoalStates(start, goal, lot.goalTolerance);
        auto rrt = std::make_shared<og::RRTstar>(si);
        ss.setPlanner(rrt);
        ss.setup();

        ob::PlannerTerminationCondition ptc =
            budget.iterations > 0
                ? ob::PlannerTerminationCondition([&] { return rrt->numIterations() >= budget.iterations; })
                : ob::timedPlannerTerminationCondition(budget.seconds);
        const ob::PlannerStatus status = ss.solve(ptc);

        Outcome out;
        out.iterations = rrt->numIterations();
        out.motionChecks = validator->getValidMotionCount() + validator->getInvalidMotionCount();
        if (auto *cont = dynamic_cast<const collision::ContinuousMotionValidator *>(validator.get()))
            out.motionChecks = cont->validMotions() + cont->invalidMotions();
        out.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
        if (out.solved)
        {
            const og::PathGeometric &path = ss.getSolutionPath();
            out.cost = path.length();
            out.leastClearance = recheckPath(*space, path, lot);
        }
        return out;
    }
}  // namespace kinosteer::dropin

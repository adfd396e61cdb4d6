// SPDX-License-Identifier: BSD-3-Clause
// Continuous checking of propagated control segments (ContinuousControlPropagator): the
// step that OMPL's propagateWhileValid would accept although it cuts through a thin wall is
// rejected; random car steps through cluttered worlds agree with dense 1 mm sampling (0
// missed collisions, 0 false ones beyond the margin); in-place and backward propagation;
// a real control planner whose solution never cuts an obstacle; bad input.

#include <gtest/gtest.h>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/SpaceInformation.h>

#include <cmath>
#include <random>
#include <thread>

#include "CarCases.h"
#include "TestSeed.h"
#include "WorldFixtures.h"
#include "kinosteer/ompl/OmplCompat.h"
#include "kinosteer/collision/CarConnector.h"
#include "kinosteer/collision/CollisionStateValidityChecker.h"
#include "kinosteer/collision/ContinuousControlPropagator.h"
#include "kinosteer/ompl/DubinsPropagator.h"
#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/ReedsSheppPropagator.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"

using namespace kinosteer;
using namespace kinosteer::collision;
namespace ob = ompl::base;
namespace oc = ompl::control;

namespace
{
    /// A Reeds–Shepp car (ρ, speed ±v) among @p world's obstacles, its propagation checked
    /// continuously when @p continuous.
    struct CarRig
    {
        std::shared_ptr<ReedsSheppStateSpace> space;
        oc::SpaceInformationPtr si;
        std::shared_ptr<const CollisionChecker> checker;
        std::shared_ptr<ContinuousControlPropagator> continuous;

        CarRig(const World &world, const Footprint &footprint, const Bounds2 &b, double rho, double speed,
               bool checkSteps, double step = 0.1, unsigned int maxSteps = 10)
        {
            space = std::make_shared<ReedsSheppStateSpace>(rho);
            ob::RealVectorBounds bounds(2);
            bounds.setLow(0, b.xmin);
            bounds.setLow(1, b.ymin);
            bounds.setHigh(0, b.xmax);
            bounds.setHigh(1, b.ymax);
            space->setBounds(bounds);
            si = std::make_shared<oc::SpaceInformation>(space,
                                                        ReedsSheppPropagator::controlSpace(space, rho, speed));
            checker = std::make_shared<CollisionChecker>(world, footprint, b);
            oc::StatePropagatorPtr p = std::make_shared<ReedsSheppPropagator>(si, rho);
            if (checkSteps)
            {
                continuous = std::make_shared<ContinuousControlPropagator>(
                    si.get(), p, checker,
                    [](const ob::State *s, const oc::Control *c, double d) -> std::unique_ptr<PathTraversal> {
                        const double *u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
                        return std::make_unique<TwistTraversal>(poseOf(s), u[0], u[0] * u[1], d);
                    },
                    [](ob::State *s) { setPose(s, Pose2{NAN, NAN, NAN}); });
                p = continuous;
            }
            si->setStatePropagator(p);
            si->setPropagationStepSize(step);
            si->setMinMaxControlDuration(1, maxSteps);
            si->setStateValidityChecker(std::make_shared<CollisionStateValidityChecker>(si, checker));
            si->setup();
        }
    };

    World thinWall()
    {
        World w;
        w.setBounds({-10, -10, 10, 10});
        w.addBox(0.0, -1.0, 0.05, 16.0);  // x ∈ [−0.025, 0.025], y ∈ [−9, 7]
        return w;
    }
}  // namespace

TEST(ControlPropagation, StepThroughAThinWallIsRejected)
{
    const World w = thinWall();
    const Footprint f = Footprint::box(0.4, 0.2);
    for (bool checkSteps : {false, true})
    {
        CarRig rig(w, f, {-10, -10, 10, 10}, 1.0, 5.0, checkSteps, 0.2);  // 1 m a step: the wall is 5 cm thick
        ob::ScopedState<> start(rig.space), end(rig.space);
        setPose(start.get(), Pose2{-0.5, 0.0, 0.0});
        oc::Control *c = rig.si->allocControl();
        double *u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
        u[0] = 5.0;
        u[1] = 0.0;
        const unsigned int steps = rig.si->propagateWhileValid(start.get(), c, 1, end.get());
        if (!checkSteps)
        {
            // OMPL's own check only sees the end state (0.5, 0), which is free.
            EXPECT_EQ(steps, 1u);
            EXPECT_NEAR(poseOf(end.get()).x, 0.5, 1e-12);
        }
        else
        {
            EXPECT_EQ(steps, 0u);
            EXPECT_EQ(poseOf(end.get()).x, -0.5);  // propagateWhileValid keeps the start
            EXPECT_EQ(rig.continuous->checkedSteps(), 1u);
            EXPECT_EQ(rig.continuous->collidingSteps(), 1u);
            EXPECT_GT(rig.continuous->queries(), 0u);
        }
        // Parallel to the wall, 0.3 m from it: valid in both.
        setPose(start.get(), Pose2{-0.5, -5.0, kPi / 2});
        EXPECT_EQ(rig.si->propagateWhileValid(start.get(), c, 3, end.get()), 3u);
        rig.si->freeControl(c);
    }
}

TEST(ControlPropagation, RandomCarStepsAgainstDenseSampling)
{
    std::mt19937_64 rng(test::seed(5301));
    const std::size_t n = test::scaled(3000);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::size_t made = 0, colliding = 0, missed = 0, falseBeyond = 0, withinMargin = 0, inPlaceMismatch = 0,
                backwardMismatch = 0;
    for (int worldIndex = 0; made < n; ++worldIndex)
    {
        const test::RefWorld w = test::randomWorld(rng, 22, 12, 12.0);
        const Footprint f = worldIndex % 2 == 0 ? Footprint::box(2.0, 1.0, 0.6) : Footprint::box(1.2, 0.6);
        const double rho = 0.5 + 4.5 * unit(rng);
        CarRig rig(w.world, f, w.bounds, rho, 3.0, true);
        ob::ScopedState<> start(rig.space), end(rig.space), inPlace(rig.space), back(rig.space);
        oc::Control *c = rig.si->allocControl();
        double *u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
        for (int k = 0; k < 500 && made < n; ++k, ++made)
        {
            const Pose2 p = test::randomValidPose(rng, w, f, 11.0);
            setPose(start.get(), p);
            const double a = unit(rng);
            u[0] = (unit(rng) < 0.7 ? 1.0 : -1.0) * (0.5 + 2.5 * unit(rng));
            u[1] = a < 1.0 / 3 ? 0.0 : (a < 2.0 / 3 ? (unit(rng) < 0.5 ? 1 : -1) / rho : (2 * unit(rng) - 1) / rho);
            const double d = 0.05 + 1.95 * unit(rng);
            rig.si->getStatePropagator()->propagate(start.get(), c, d, end.get());
            const bool flagged = !isFinite(poseOf(end.get()));
            const TwistTraversal truthMotion(p, u[0], u[0] * u[1], d);
            const test::Truth truth = test::denseTruth(w, f, truthMotion, false);
            colliding += truth.collides;
            if (truth.collides && !flagged)
            {
                ++missed;
                ADD_FAILURE() << "step " << made << " from " << toString(p) << " u = (" << u[0] << ", " << u[1]
                              << ") d = " << d << ": missed collision at t = " << truth.firstCollision;
            }
            if (flagged && !truth.collides)
            {
                const test::Truth full = test::denseTruth(w, f, truthMotion, true);
                const double allowed = kDefaultContactMargin + 0.5 * test::kTruthStep + 1e-6;
                if (full.minClearance > allowed)
                {
                    ++falseBeyond;
                    ADD_FAILURE() << "step " << made << ": rejected with exact clearance " << full.minClearance;
                }
                else
                    ++withinMargin;
            }
            // In place (state == result, as PDST propagates) gives the same answer.
            rig.space->copyState(inPlace.get(), start.get());
            rig.si->getStatePropagator()->propagate(inPlace.get(), c, d, inPlace.get());
            const bool inPlaceFlagged = !isFinite(poseOf(inPlace.get()));
            inPlaceMismatch += inPlaceFlagged != flagged;
            if (!flagged && inPlaceFlagged == flagged)
            {
                EXPECT_LT(rig.space->distance(inPlace.get(), end.get()), 1e-12);
            }
            // Backward from the free end: the same motion, so the same answer.
            if (!flagged)
            {
                rig.si->getStatePropagator()->propagate(end.get(), c, -d, back.get());
                const bool backFlagged = !isFinite(poseOf(back.get()));
                backwardMismatch += backFlagged;
                if (!backFlagged)
                {
                    EXPECT_LT(std::hypot(poseOf(back.get()).x - p.x, poseOf(back.get()).y - p.y), 1e-9);
                }
            }
        }
        rig.si->freeControl(c);
    }
    std::cout << "[ steps    ] " << made << " car steps, " << colliding << " colliding, " << missed << " missed, "
              << falseBeyond << " false beyond margin, " << withinMargin << " rejected within margin\n";
    EXPECT_EQ(missed, 0u);
    EXPECT_EQ(falseBeyond, 0u);
    EXPECT_EQ(inPlaceMismatch, 0u);
    EXPECT_EQ(backwardMismatch, 0u);
    EXPECT_GT(colliding, n / 10) << "the worlds should be cluttered enough to test anything";
}

TEST(ControlPropagation, ControlRrtSolutionNeverCutsAWall)
{
    // Three thin walls with gaps; a step drives up to 1.5 m, thirty wall thicknesses.
    test::RefWorld ref;
    ref.bounds = {-10, -6, 10, 6};
    ref.world.setBounds(ref.bounds);
    for (double x : {-4.0, 0.0, 4.0})
        test::addRect(ref, test::ref::Rect{x, x == 0.0 ? 1.5 : -1.5, 0.025, 4.5, 0.0});
    const World &w = ref.world;
    const Footprint f = Footprint::box(0.6, 0.3);
    for (int attempt = 0; attempt < 3; ++attempt)
    {
        CarRig rig(w, f, ref.bounds, 1.0, 3.0, true, 0.5, 10);
        auto pdef = std::make_shared<ob::ProblemDefinition>(rig.si);
        ob::ScopedState<> start(rig.space), goal(rig.space);
        setPose(start.get(), Pose2{-8, 0, 0});
        setPose(goal.get(), Pose2{8, 0, 0});
        pdef->setStartAndGoalStates(start, goal, 1.0);
        oc::RRT rrt(rig.si);
        rrt.setProblemDefinition(pdef);
        rrt.setup();
        const ob::PlannerStatus status = rrt.solve(ob::timedPlannerTerminationCondition(20.0));
        ASSERT_TRUE(pdef->hasSolution()) << "attempt " << attempt;
        (void)status;
        const oc::PathControl &path = *pdef->getSolutionPath()->as<oc::PathControl>();
        std::size_t segments = 0;
        for (std::size_t i = 0; i < path.getControlCount(); ++i)
        {
            const double *u = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
            const TwistTraversal motion(poseOf(path.getState(i)), u[0], u[0] * u[1], path.getControlDuration(i));
            const test::Truth truth = test::denseTruth(ref, f, motion, false);
            EXPECT_FALSE(truth.collides) << "attempt " << attempt << " segment " << i << " from "
                                         << toString(poseOf(path.getState(i))) << " collides at t = "
                                         << truth.firstCollision;
            ++segments;
        }
        EXPECT_GT(segments, 0u);
        EXPECT_GT(rig.continuous->collidingSteps(), 0u) << "the walls should have stopped some steps";
    }
}

TEST(ControlPropagation, SteeringAlongTheCheapestFreeWord)
{
    // Where the shortest Dubins word collides, a car propagator whose path chooser is
    // connectAvoiding steers along a longer free word: chaining steer() + propagate() from
    // the start reaches the goal, and every piece driven is collision-free.
    std::mt19937_64 rng(test::seed(5302));
    const test::RefWorld w = test::randomWorld(rng, 25, 12, 12.0);
    const Footprint f = Footprint::box(1.6, 0.8, 0.5);
    auto checker = std::make_shared<CollisionChecker>(w.world, f);
    const double rho = 1.5;
    auto space = std::make_shared<DubinsStateSpace>(rho);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-12);
    bounds.setHigh(12);
    space->setBounds(bounds);
    auto si = std::make_shared<oc::SpaceInformation>(space, DubinsPropagator::controlSpace(space, rho, 1.0));
    auto prop = std::make_shared<DubinsPropagator>(si, rho);
    const DubinsSteering steering = prop->steering();
    prop->setPathChooser([&](const Pose2 &a, const Pose2 &b) -> std::optional<CarPath> {
        const auto p = connectAvoiding(steering, *checker, a, b);
        return p ? std::optional<CarPath>(p->path) : std::nullopt;
    });
    si->setStatePropagator(prop);
    si->setPropagationStepSize(0.05);
    si->setup();
    ob::ScopedState<> from(space), to(space), cur(space), next(space);
    oc::Control *c = si->allocControl();
    std::size_t rescued = 0, stalled = 0;
    for (int i = 0; i < 400 && rescued < 25; ++i)
    {
        const Pose2 a = test::randomValidPose(rng, w, f, 11.0), b = test::randomValidPose(rng, w, f, 11.0);
        if (checkTraversal(*checker, CarPathTraversal(a, steering.solve(a, b).path)).valid)
            continue;  // the shortest word is free: nothing to avoid
        const auto alt = connectAvoiding(steering, *checker, a, b);
        if (!alt)
            continue;
        ++rescued;
        setPose(from.get(), a);
        setPose(to.get(), b);
        space->copyState(cur.get(), from.get());
        bool reached = false;
        for (int piece = 0; piece < 8 && !reached; ++piece)
        {
            double duration = 0.0;
            ASSERT_TRUE(kinosteer::compat::steer(*prop, cur.get(), to.get(), c, duration)) << "pair " << i << " piece " << piece;
            const double *u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
            const TwistTraversal driven(poseOf(cur.get()), u[0], u[0] * u[1], duration);
            EXPECT_FALSE(test::denseTruth(w, f, driven, false).collides)
                << "pair " << i << " piece " << piece << " from " << toString(poseOf(cur.get()));
            prop->propagate(cur.get(), c, duration, next.get());
            space->copyState(cur.get(), next.get());
            reached = test::poseError(poseOf(cur.get()), b, rho) < 1e-6;
        }
        // Re-solving at every piece can stall where the chosen word has a straight of ~1e-8 m
        // (its direction is rounding noise, so each solve starts with a new noise arc): the
        // collision-free property above holds regardless; the stalls are counted.
        stalled += reached ? 0 : 1;
    }
    std::cout << "[ avoid    ] " << rescued << " pairs whose shortest word collides steered along a free word, "
              << stalled << " stalled short of the goal within 8 pieces\n";
    EXPECT_GT(rescued, 5u);
    EXPECT_LE(stalled * 5, rescued) << "most chains reach the goal";
    si->freeControl(c);
}

TEST(ControlPropagation, ConcurrentPropagationMatchesSerial)
{
    // Planners may propagate from several threads: the same steps checked from 4 threads at
    // once give the serial answers, and the counters add up.
    std::mt19937_64 rng(test::seed(5303));
    const test::RefWorld w = test::randomWorld(rng, 22, 12, 12.0);
    const Footprint f = Footprint::box(1.2, 0.6);
    CarRig rig(w.world, f, w.bounds, 1.0, 3.0, true);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const std::size_t n = 2000;
    std::vector<Pose2> starts(n);
    std::vector<std::array<double, 3>> steps(n);  // v, κ, duration
    for (std::size_t i = 0; i < n; ++i)
    {
        starts[i] = test::randomValidPose(rng, w, f, 11.0);
        steps[i] = {(unit(rng) < 0.5 ? -1.0 : 1.0) * 3.0, 2 * unit(rng) - 1, 0.1 + 1.4 * unit(rng)};
    }
    auto run = [&](std::size_t begin, std::size_t stride, std::vector<char> &flagged) {
        ob::ScopedState<> a(rig.space), b(rig.space);
        oc::Control *c = rig.si->allocControl();
        double *u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
        for (std::size_t i = begin; i < n; i += stride)
        {
            setPose(a.get(), starts[i]);
            u[0] = steps[i][0];
            u[1] = steps[i][1];
            rig.si->getStatePropagator()->propagate(a.get(), c, steps[i][2], b.get());
            flagged[i] = !isFinite(poseOf(b.get()));
        }
        rig.si->freeControl(c);
    };
    std::vector<char> serial(n), parallel(n);
    run(0, 1, serial);
    const std::size_t serialQueries = rig.continuous->queries();
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < 4; ++t)
        threads.emplace_back(run, t, 4, std::ref(parallel));
    for (auto &t : threads)
        t.join();
    EXPECT_EQ(serial, parallel);
    EXPECT_EQ(rig.continuous->queries(), 2 * serialQueries);
    EXPECT_EQ(rig.continuous->checkedSteps(), 2 * n);
    EXPECT_GT(std::count(serial.begin(), serial.end(), 1), 0);
}

TEST(ControlPropagation, BadInput)
{
    const World w = thinWall();
    CarRig rig(w, Footprint::box(0.4, 0.2), {-10, -10, 10, 10}, 1.0, 1.0, false);
    auto inner = rig.si->getStatePropagator();
    auto factory = [](const ob::State *, const oc::Control *, double) -> std::unique_ptr<PathTraversal> {
        return nullptr;
    };
    auto invalidate = [](ob::State *) {};
    EXPECT_THROW(ContinuousControlPropagator(rig.si.get(), nullptr, rig.checker, factory, invalidate),
                 std::invalid_argument);
    EXPECT_THROW(ContinuousControlPropagator(rig.si.get(), inner, nullptr, factory, invalidate), std::invalid_argument);
    EXPECT_THROW(ContinuousControlPropagator(rig.si.get(), inner, rig.checker, nullptr, invalidate),
                 std::invalid_argument);
    EXPECT_THROW(ContinuousControlPropagator(rig.si.get(), inner, rig.checker, factory, invalidate, 0.0),
                 std::invalid_argument);
    EXPECT_THROW(ContinuousControlPropagator(rig.si.get(), inner, rig.checker, factory, invalidate, NAN),
                 std::invalid_argument);
}

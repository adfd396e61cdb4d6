// SPDX-License-Identifier: BSD-3-Clause
// The unicycle propagator and control space: closed-form arcs, steered maneuvers that end at
// their target, re-propagation from intermediate states, and control planners (RRT, EST,
// PDST) that extend along the sinusoidal maneuver with exact goal arrival.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <vector>

#include "TestSeed.h"
#include "kinosteer/ompl/OmplCompat.h"
#include "kinosteer/steering/Angle.h"
#include "kinosteer/ompl/UnicycleControlSpace.h"
#include "kinosteer/ompl/UnicycleSinusoidPropagator.h"
#include "kinosteer/ompl/UnicycleSinusoidStateSpace.h"

using namespace kinosteer;
namespace ob = ompl::base;
namespace oc = ompl::control;

namespace
{
    /// OMPL's control planners accept an extension within 1e-6 of its target; the closed form
    /// gets it to rounding, so the tests hold it to 1e-9.
    constexpr double kArrivalTol = 1e-9;

    double poseError(const Pose2 &a, const Pose2 &b)
    {
        return std::hypot(a.x - b.x, a.y - b.y) + std::fabs(angleDiff(a.theta, b.theta));
    }

    struct Rig
    {
        std::shared_ptr<UnicycleSinusoidStateSpace> space;
        std::shared_ptr<UnicycleControlSpace> controls;
        std::unique_ptr<oc::SimpleSetup> ss;
        std::shared_ptr<UnicycleSinusoidPropagator> propagator;

        explicit Rig(double vMax = 1.0, double wMax = 1.0, double step = 0.1)
        {
            space = std::make_shared<UnicycleSinusoidStateSpace>(vMax, wMax);
            ob::RealVectorBounds b(2);
            b.setLow(-10);
            b.setHigh(10);
            space->setBounds(b);
            controls = std::make_shared<UnicycleControlSpace>(space);
            ss = std::make_unique<oc::SimpleSetup>(controls);
            propagator = std::make_shared<UnicycleSinusoidPropagator>(ss->getSpaceInformation());
            ss->setStatePropagator(propagator);
            ss->setStateValidityChecker([](const ob::State *) { return true; });
            ss->getSpaceInformation()->setPropagationStepSize(step);
            ss->getSpaceInformation()->setMinMaxControlDuration(1, 50);
            ss->getSpaceInformation()->setup();  // SimpleSetup::setup() needs a goal
        }
        oc::SpaceInformationPtr si() const { return ss->getSpaceInformation(); }
    };

    Pose2 rk4Constant(Pose2 p, double v, double w, double duration, int n)
    {
        auto f = [&](const Pose2 &q) { return Pose2{v * std::cos(q.theta), v * std::sin(q.theta), w}; };
        const double h = duration / n;
        for (int i = 0; i < n; ++i)
        {
            const Pose2 k1 = f(p);
            const Pose2 k2 = f(Pose2{p.x + 0.5 * h * k1.x, p.y + 0.5 * h * k1.y, p.theta + 0.5 * h * k1.theta});
            const Pose2 k3 = f(Pose2{p.x + 0.5 * h * k2.x, p.y + 0.5 * h * k2.y, p.theta + 0.5 * h * k2.theta});
            const Pose2 k4 = f(Pose2{p.x + h * k3.x, p.y + h * k3.y, p.theta + h * k3.theta});
            p = Pose2{p.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x), p.y + h / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
                      p.theta + h / 6 * (k1.theta + 2 * k2.theta + 2 * k3.theta + k4.theta)};
        }
        return p;
    }

    /// Re-propagates a control path from its first state and returns the end pose.
    Pose2 replay(const Rig &s, const oc::PathControl &path)
    {
        ob::ScopedState<> cur(s.space), next(s.space);
        s.space->copyState(cur.get(), path.getState(0));
        const double step = s.si()->getPropagationStepSize();
        for (std::size_t i = 0; i < path.getControlCount(); ++i)
        {
            const auto steps = static_cast<unsigned>(std::lround(path.getControlDuration(i) / step));
            for (unsigned k = 0; k < steps; ++k)
            {
                s.propagator->propagate(cur.get(), path.getControl(i), step, next.get());
                s.space->copyState(cur.get(), next.get());
            }
        }
        return poseOf(cur.get());
    }
}  // namespace

TEST(UnicycleSinusoidPropagator, RefusesForeignSpaces)
{
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    auto rv = std::make_shared<oc::RealVectorControlSpace>(se2, 2);
    auto si = std::make_shared<oc::SpaceInformation>(se2, rv);
    try
    {
        UnicycleSinusoidPropagator p(si);
        FAIL() << "no exception";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("is not a UnicycleSinusoidStateSpace"), std::string::npos) << e.what();
    }
    auto space = std::make_shared<UnicycleSinusoidStateSpace>();
    auto rv2 = std::make_shared<oc::RealVectorControlSpace>(space, 2);
    auto si2 = std::make_shared<oc::SpaceInformation>(space, rv2);
    try
    {
        UnicycleSinusoidPropagator p(si2);
        FAIL() << "no exception";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("is not a UnicycleControlSpace"), std::string::npos) << e.what();
    }
}

TEST(UnicycleSinusoidPropagator, ConstantControlsDriveExactArcs)
{
    Rig s;
    std::mt19937_64 rng(test::seed(501));
    std::uniform_real_distribution<double> p(-5, 5), a(-kPi, kPi), c(-1, 1), d(0.01, 3);
    auto control = s.controls->allocControl();
    for (int i = 0; i < 2000; ++i)
    {
        const Pose2 start{p(rng), p(rng), a(rng)};
        double v = c(rng);
        double w = c(rng);
        if (i % 10 == 0)
            v = 0.0;  // turn in place
        if (i % 10 == 1)
            w = 0.0;  // straight line
        const double dt = d(rng);
        UnicycleControlSpace::setConstant(control, v, w);
        const Pose2 got = s.propagator->propagatePose(start, *control->as<UnicycleControlSpace::ControlType>(), dt);
        ASSERT_LE(poseError(got, rk4Constant(start, v, w, dt, 200)), 1e-9);
        // Backwards by the same time returns to the start.
        const Pose2 back = s.propagator->propagatePose(got, *control->as<UnicycleControlSpace::ControlType>(), -dt);
        ASSERT_LE(poseError(back, start), 1e-12);
    }
    s.controls->freeControl(control);
}

TEST(UnicycleSinusoidPropagator, SteeredExtensionEndsAtItsTarget)
{
    Rig s(1.0, 1.0, 0.05);
    std::mt19937_64 rng(test::seed(502));
    std::uniform_real_distribution<double> p(-10, 10), a(-kPi, kPi);
    oc::Control *control = s.controls->allocControl();
    auto sampler = s.si()->allocDirectedControlSampler();
    ob::ScopedState<> from(s.space), to(s.space), cur(s.space), next(s.space), dest(s.space);
    const double step = s.si()->getPropagationStepSize();
    const UnicycleSinusoidSteering &st = s.space->steering();
    double worst = 0.0;
    for (int i = 0; i < 300; ++i)
    {
        setPose(from.get(), Pose2{p(rng), p(rng), a(rng)});
        setPose(to.get(), Pose2{p(rng), p(rng), a(rng)});
        double duration = 0.0;
        ASSERT_TRUE(kinosteer::compat::steer(*s.propagator, from.get(), to.get(), control, duration));
        const auto steps = std::lround(duration / step);
        ASSERT_NEAR(duration, steps * step, 1e-9 * step);
        const auto *c = control->as<UnicycleControlSpace::ControlType>();
        ASSERT_TRUE(c->steered);
        ASSERT_NEAR(c->maneuver.duration(), duration, 1e-12 * duration);
        // Step by step along the re-timed closed form, ending at the target.
        s.space->copyState(cur.get(), from.get());
        for (long k = 1; k <= steps; ++k)
        {
            s.propagator->propagate(cur.get(), control, step, next.get());
            s.space->copyState(cur.get(), next.get());
            if (k % 7 == 0 || k == steps)
            {
                ASSERT_LE(poseError(poseOf(cur.get()), st.poseAt(c->origin, c->maneuver, k * step)), kArrivalTol)
                    << "step " << k << " of " << steps;
            }
        }
        const double err = poseError(poseOf(cur.get()), poseOf(to.get()));
        worst = std::max(worst, err);
        ASSERT_LE(err, kArrivalTol);
        // Re-timing only slows down: the inputs stay within the bounds.
        for (int k = 0; k <= 100; ++k)
        {
            const UnicycleInput in = st.inputsAt(c->maneuver, duration * k / 100);
            ASSERT_LE(std::fabs(in.v), 1.0 + 1e-9);
            ASSERT_LE(std::fabs(in.omega), 1.0 + 1e-9);
        }
        // Re-applying the control from an intermediate state (what RRT with intermediate
        // states, PDST and PathControl do) continues the same maneuver.
        const long half = steps / 2;
        setPose(cur.get(), st.poseAt(c->origin, c->maneuver, half * step));
        for (long k = half; k < steps + 3; ++k)  // three extra steps: it stays at the goal
        {
            s.propagator->propagate(cur.get(), control, step, next.get());
            s.space->copyState(cur.get(), next.get());
        }
        ASSERT_LE(poseError(poseOf(cur.get()), poseOf(to.get())), kArrivalTol);
        // OMPL's steered sampler (what control::RRT/EST/PDST call) lands on the target.
        s.space->copyState(dest.get(), to.get());
        const unsigned n = sampler->sampleTo(control, from.get(), dest.get());
        ASSERT_EQ(static_cast<long>(n), steps);
        ASSERT_LE(poseError(poseOf(dest.get()), poseOf(to.get())), kArrivalTol);
    }
    std::cout << "[ info     ] worst steered arrival error: " << worst << "\n";
    // Nothing to steer between identical or non-finite states.
    double duration = -1.0;
    EXPECT_FALSE(kinosteer::compat::steer(*s.propagator, from.get(), from.get(), control, duration));
    setPose(to.get(), Pose2{std::nan(""), 0, 0});
    EXPECT_FALSE(kinosteer::compat::steer(*s.propagator, from.get(), to.get(), control, duration));
    s.controls->freeControl(control);
}

TEST(UnicycleSinusoidPropagator, ShortManeuversAreSlowedToOneStep)
{
    Rig s(1.0, 1.0, 0.5);
    ob::ScopedState<> from(s.space), to(s.space), out(s.space);
    setPose(from.get(), Pose2{0, 0, 0});
    setPose(to.get(), Pose2{0.01, 0.002, 0.01});
    oc::Control *control = s.controls->allocControl();
    double duration = 0.0;
    ASSERT_TRUE(kinosteer::compat::steer(*s.propagator, from.get(), to.get(), control, duration));
    EXPECT_DOUBLE_EQ(duration, 0.5);
    s.propagator->propagate(from.get(), control, duration, out.get());
    EXPECT_LE(poseError(poseOf(out.get()), poseOf(to.get())), kArrivalTol);
    s.controls->freeControl(control);
}

TEST(UnicycleControlSpace, CopiesComparesSerializesAndSamplesConstants)
{
    Rig s(2.0, 0.5);
    oc::Control *a = s.controls->allocControl();
    oc::Control *b = s.controls->allocControl();
    const UnicycleSinusoidSteering &st = s.space->steering();
    const Pose2 origin{1, 2, 0.3};
    s.controls->setManeuver(a, origin, st.solve(origin, Pose2{3, -1, 2}));
    EXPECT_FALSE(s.controls->equalControls(a, b));
    s.controls->copyControl(b, a);
    EXPECT_TRUE(s.controls->equalControls(a, b));
    std::vector<unsigned char> buf(s.controls->getSerializationLength());
    s.controls->serialize(buf.data(), a);
    s.controls->nullControl(b);
    EXPECT_FALSE(b->as<UnicycleControlSpace::ControlType>()->steered);
    EXPECT_EQ(b->as<UnicycleControlSpace::ControlType>()->v(), 0.0);
    s.controls->deserialize(b, buf.data());
    EXPECT_TRUE(s.controls->equalControls(a, b));
    std::ostringstream os;
    s.controls->printControl(a, os);
    EXPECT_NE(os.str().find("sinusoid maneuver"), std::string::npos);
    // The sampler draws constant controls within the bounds and clears a reused maneuver.
    auto sampler = s.controls->allocControlSampler();
    for (int i = 0; i < 1000; ++i)
    {
        sampler->sample(a);
        const auto *c = a->as<UnicycleControlSpace::ControlType>();
        ASSERT_FALSE(c->steered);
        ASSERT_LE(std::fabs(c->v()), 2.0);
        ASSERT_LE(std::fabs(c->omega()), 0.5);
    }
    s.controls->freeControl(a);
    s.controls->freeControl(b);
}

namespace
{
    void solveWith(const std::string &which)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        Rig s(1.0, 1.0, 0.1);
        const Pose2 start{-4, -3, 0.5};
        const Pose2 goal{3, 4, -2.0};
        ob::ScopedState<> a(s.space), g(s.space);
        setPose(a.get(), start);
        setPose(g.get(), goal);
        s.ss->setStartAndGoalStates(a, g, 1e-6);
        ob::PlannerPtr planner;
        if (which == "RRT")
        {
            auto rrt = std::make_shared<oc::RRT>(s.si());
            rrt->setGoalBias(0.2);
            planner = rrt;
        }
        else if (which == "EST")
        {
            auto est = std::make_shared<oc::EST>(s.si());
            est->setGoalBias(0.2);
            planner = est;
        }
        else
        {
            auto pdst = std::make_shared<oc::PDST>(s.si());
            pdst->setGoalBias(0.2);
            planner = pdst;
        }
        s.ss->setPlanner(planner);
        const ob::PlannerStatus status = s.ss->solve(10.0);
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << which;
        const oc::PathControl &path = s.ss->getSolutionPath();
        const Pose2 end = poseOf(path.getState(path.getStateCount() - 1));
        EXPECT_LE(poseError(end, goal), kArrivalTol) << which;
        // Replaying the controls from the start reproduces the arrival.
        EXPECT_LE(poseError(replay(s, path), goal), 1e-6) << which;
    }
}  // namespace

/// OMPL's generator must be seeded before any sampler exists: once, for the whole program.
class OmplSeed : public ::testing::Environment
{
public:
    void SetUp() override { ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(test::seed(503))); }
};
const auto *const kOmplSeed = ::testing::AddGlobalTestEnvironment(new OmplSeed);

TEST(UnicycleSinusoidPropagator, ControlRrtSolvesWithExactArrival) { solveWith("RRT"); }
TEST(UnicycleSinusoidPropagator, ControlEstSolvesWithExactArrival) { solveWith("EST"); }
TEST(UnicycleSinusoidPropagator, ControlPdstSolvesWithExactArrival) { solveWith("PDST"); }

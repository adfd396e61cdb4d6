// SPDX-License-Identifier: BSD-3-Clause
// Degenerate system parameters are refused before any planning, with the key and its usable
// range: lengths 1e-6 to 1e6 times the workspace's diagonal L, speeds 1e-6 to 1e6 times L per
// second, propagation steps 1e-6 to 1e6 times L / speed, the unicycle's turning radius
// v_max/omega_max 1e-6 to 1e6 times L, LQR weights in [1e-5, 1e5]. At the ends of each range
// the system still connects states exactly (interpolate() and its traversal reach the goal)
// and propagates one control step to a finite state.

#include <gtest/gtest.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/control/SpaceInformation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/PluginLoader.h"
#include "NumberKeys.h"
#include "kinosteer/ompl/OmplCompat.h"
#include "kinosteer/steering/Angle.h"

using namespace kinosteer;
namespace ob = ompl::base;
namespace oc = ompl::control;

namespace
{
    using test::NumberKeys;

    /// The workspace of every case: [-10, 10]², diagonal L = 20√2 ≈ 28.28 m.
    ob::RealVectorBounds workspace()
    {
        ob::RealVectorBounds b(2);
        b.setLow(-10);
        b.setHigh(10);
        return b;
    }
    const double kL = std::hypot(20.0, 20.0);

    /// The message create() fails with for @p values ("" when it succeeds).
    std::string refusal(const std::string &system, const std::map<std::string, double> &values,
                        const ob::RealVectorBounds &bounds = workspace())
    {
        harness::PluginLoader loader;
        const auto loaded = loader.load(system);
        try
        {
            loaded->system().create(NumberKeys(values), bounds);
        }
        catch (const std::runtime_error &e)
        {
            return e.what();
        }
        return "";
    }

    /// Whether every coordinate of @p x (a state of @p space) is finite. (Not pose(): the
    /// double integrator's pose of a state beyond its speed bound is NaN by design.)
    bool finiteState(const ob::StateSpacePtr &space, const ob::State *x)
    {
        std::vector<double> reals;
        space->copyToReals(reals, x);
        return std::all_of(reals.begin(), reals.end(), [](double v) { return std::isfinite(v); });
    }

    double poseGap(const Pose2 &a, const Pose2 &b)
    {
        return std::hypot(a.x - b.x, a.y - b.y) + std::fabs(angleDiff(a.theta, b.theta));
    }

    /// Creates @p system with @p values and checks one analytical connection and one control
    /// step between two poses of the workspace.
    void checkConnects(const std::string &system, const std::map<std::string, double> &values)
    {
        std::string what = system;
        for (const auto &[k, v] : values)
            what += " " + k + " = " + std::to_string(v);
        SCOPED_TRACE(what);
        harness::PluginLoader loader;
        const auto loaded = loader.load(system);
        plugin::SystemSetup s;
        ASSERT_NO_THROW(s = loaded->system().create(NumberKeys(values), workspace()));
        const Pose2 start{-3.0, -2.0, 0.3}, goal{4.0, 2.5, -1.2};

        auto si = std::make_shared<ob::SpaceInformation>(s.steeringSpace);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        ob::State *a = si->allocState(), *b = si->allocState(), *m = si->allocState();
        s.setPose(a, start);
        s.setPose(b, goal);
        // The poses of the states (the double integrator keeps heading 0).
        const Pose2 from = s.pose(a), to = s.pose(b);
        const double d = s.steeringSpace->distance(a, b);
        EXPECT_TRUE(std::isfinite(d) && d > 0.0) << "distance " << d;
        s.steeringSpace->interpolate(a, b, 1.0, m);
        const Pose2 end = s.pose(m);
        // Position and heading within rounding of the path's length (a 1e6·L turning radius
        // makes paths of about 2π·1e6·L).
        const double tolerance = 1e-9 + 1e-12 * d;
        EXPECT_LT(poseGap(end, to), tolerance) << "interpolate(a, b, 1) misses b";
        s.steeringSpace->interpolate(a, b, 0.5, m);
        EXPECT_TRUE(finiteState(s.steeringSpace, m)) << "interpolate(a, b, 0.5)";
        if (s.traversal)
        {
            const auto tr = s.traversal(a, b);
            ASSERT_TRUE(tr);
            EXPECT_TRUE(std::isfinite(tr->duration()) && tr->duration() > 0.0) << "traversal " << tr->duration();
            if (isFinite(tr->pose(0.0)))  // the double integrator marks infeasible connections
            {
                EXPECT_LT(poseGap(tr->pose(0.0), from), tolerance);
                EXPECT_LT(poseGap(tr->pose(tr->duration()), to), tolerance);
            }
        }
        si->freeState(a);
        si->freeState(b);
        si->freeState(m);

        if (!s.controlSpace)
            return;
        auto csi = std::make_shared<oc::SpaceInformation>(s.controlStateSpace, s.controlSpace);
        csi->setStateValidityChecker([](const ob::State *) { return true; });
        oc::StatePropagatorPtr prop = s.propagator(csi.get(), true);
        csi->setStatePropagator(prop);
        csi->setPropagationStepSize(s.propagationStep);
        csi->setup();
        ob::State *x = csi->allocState(), *y = csi->allocState(), *r = csi->allocState();
        oc::Control *c = csi->allocControl();
        s.setPose(x, start);
        s.setPose(y, goal);
        csi->allocControlSampler()->sample(c);
        prop->propagate(x, c, s.propagationStep, r);
        EXPECT_TRUE(finiteState(s.controlStateSpace, r)) << "one propagation step";
        if (s.controlTraversal && isFinite(s.pose(r)))
        {
            const auto tr = s.controlTraversal(x, c, s.propagationStep);
            // The traversal and propagate() agree to the rounding of the step's length and
            // turning: a step of 2.8e7 s at the top of the range turns ~1e8 rad, whose last bit
            // is ~1.5e-8 rad (the control is sampled, so any step of the range can come).
            const collision::SpeedBound sb = tr->speedBound(0.0);
            const double motion = (sb.linear + sb.angular) * s.propagationStep;
            EXPECT_TRUE(std::isfinite(motion)) << "speed bound " << sb.linear << ", " << sb.angular;
            EXPECT_LT(poseGap(tr->pose(s.propagationStep), s.pose(r)),
                      1e-9 * (1.0 + std::hypot(s.pose(r).x, s.pose(r).y)) +
                          4.0 * std::numeric_limits<double>::epsilon() * motion)
                << "control traversal";
        }
        if (prop->canSteer())
        {
            double duration = 0.0;
            if (compat::steer(*prop, x, y, c, duration))
            {
                EXPECT_TRUE(std::isfinite(duration) && duration >= 0.0) << "steer duration " << duration;
                prop->propagate(x, c, duration, r);
                EXPECT_TRUE(finiteState(s.controlStateSpace, r)) << "steered state";
            }
        }
        csi->freeControl(c);
        csi->freeState(x);
        csi->freeState(y);
        csi->freeState(r);
    }

    /// The range a message names: "[LO, HI] UNITS".
    std::string range(double lo, double hi, const std::string &units)
    {
        return "usable range [" + plugin::formatKeyNumber(lo, 3) + ", " + plugin::formatKeyNumber(hi, 3) + "] " + units;
    }
}  // namespace

TEST(ParameterRange, ReproducersAreRefusedWithKeyAndRange)
{
    // turningradius = 1e-200: κ = 1e200, one propagation step's continuous check never ended.
    for (const char *car : {"dubins", "reeds_shepp"})
    {
        const std::string m = refusal(car, {{"turningradius", 1e-200}});
        EXPECT_NE(m.find("key turningradius: = 1e-200 is outside the " + range(1e-6 * kL, 1e6 * kL, "m")),
                  std::string::npos)
            << m;
        EXPECT_NE(m.find("1e-6 to 1e6 times the workspace's diagonal, 28.3 m"), std::string::npos) << m;
        const std::string speed = refusal(car, {{"speed", 1e300}});
        EXPECT_NE(speed.find("key speed: = 1e+300 is outside the " + range(1e-6 * kL, 1e6 * kL, "m/s")),
                  std::string::npos)
            << speed;
        const std::string step = refusal(car, {{"propagation_step", 1e-300}});
        EXPECT_NE(step.find("key propagation_step: = 1e-300 is outside the " + range(1e-6 * kL, 1e6 * kL, "s")),
                  std::string::npos)
            << step;
        EXPECT_NE(refusal(car, {{"turningradius", std::nan("")}}).find("key turningradius: = nan is outside"),
                  std::string::npos);
        const std::string negative = refusal(car, {{"turningradius", -1.0}});
        EXPECT_NE(negative.find("key turningradius: must be a finite number > 0, got -1 (the " +
                                range(1e-6 * kL, 1e6 * kL, "m") + " (1e-6 to 1e6 times"),
                  std::string::npos)
            << negative;
        EXPECT_NE(refusal(car, {{"turningradius", INFINITY}}).find("key turningradius: = inf is outside"),
                  std::string::npos);
    }
    {
        // omega_max = 1e-300 with v_max = 1: a turning radius of 1e300 m.
        const std::string m = refusal("unicycle_sinusoid", {{"omega_max", 1e-300}});
        EXPECT_NE(m.find("key omega_max: = 1e-300 is outside the " + range(1e-6 / kL, 1e6 / kL, "rad/s") +
                         " (given v_max = 1 m/s: the turning radius v_max/omega_max must be 1e-6 to 1e6 times the "
                         "workspace's diagonal, 28.3 m)"),
                  std::string::npos)
            << m;
        // The range follows v_max.
        const std::string m2 = refusal("unicycle_sinusoid", {{"v_max", 4.0}, {"omega_max", 1e9}});
        EXPECT_NE(m2.find(range(4e-6 / kL, 4e6 / kL, "rad/s") + " (given v_max = 4 m/s"), std::string::npos) << m2;
        const std::string v = refusal("unicycle_sinusoid", {{"v_max", 1e300}});
        EXPECT_NE(v.find("key v_max: = 1e+300 is outside the " + range(1e-6 * kL, 1e6 * kL, "m/s")), std::string::npos)
            << v;
    }
    {
        const std::string v = refusal("lqr_double_integrator", {{"v_max", 1e300}});
        EXPECT_NE(v.find("key v_max: = 1e+300 is outside the " + range(1e-6 * kL, 1e6 * kL, "m/s")), std::string::npos)
            << v;
        const std::string a = refusal("lqr_double_integrator", {{"a_max", 1e-300}});
        EXPECT_NE(a.find("key a_max: = 1e-300 is outside the " + range(1e-6 * kL, 1e6 * kL, "m/s^2")),
                  std::string::npos)
            << a;
        // LQR weights the Riccati solver refuses (from ratios of about 1e12) are refused by key.
        for (const char *k : {"lqr.q_position", "lqr.q_velocity", "lqr.r"})
            for (double w : {1e-300, 1e-6, 2e5, 1e300})
            {
                const std::string m = refusal("lqr_double_integrator", {{k, w}});
                EXPECT_NE(m.find(std::string("key ") + k + ": = " + plugin::formatKeyNumber(w) +
                                 " is outside the usable range [1e-05, 1e+05] (the LQR weights are relative"),
                          std::string::npos)
                    << m;
            }
        const std::string step = refusal("lqr_double_integrator", {{"propagation_step", 1e300}});
        EXPECT_NE(step.find("key propagation_step: = 1e+300 is outside the " + range(0.5e-6 * kL, 0.5e6 * kL, "s") +
                            " (1e-6 to 1e6 times the time to cross the workspace's diagonal at the system's speed"),
                  std::string::npos)
            << step;
    }
}

TEST(ParameterRange, DegenerateWorkspaceIsRefused)
{
    ob::RealVectorBounds flat(2);
    flat.setLow(0);
    flat.setHigh(0);
    for (const char *system : {"dubins", "reeds_shepp", "unicycle_sinusoid", "lqr_double_integrator"})
    {
        const std::string m = refusal(system, {}, flat);
        EXPECT_NE(m.find("key volume.max.x: gives a workspace diagonal of 0 m: systems need a finite diagonal > 0"),
                  std::string::npos)
            << system << ": " << m;
    }
}

TEST(ParameterRange, RangeEndsStillConnectAndJustOutsideIsRefused)
{
    const double lo = plugin::kUsableScaleLow * kL, hi = plugin::kUsableScaleHigh * kL;
    const double in = 1.0 - 1e-9, out = 1.0 + 1e-9;
    for (const char *car : {"dubins", "reeds_shepp"})
    {
        for (double rho : {lo, hi})
            checkConnects(car, {{"turningradius", rho}});
        // Speeds at the ends, each with a propagation step inside its range (L / speed).
        checkConnects(car, {{"speed", lo}, {"propagation_step", 2.0}});
        checkConnects(car, {{"speed", hi}, {"propagation_step", 1e-6}});
        checkConnects(car, {{"propagation_step", lo / 1.0}});
        checkConnects(car, {{"propagation_step", hi / 1.0}});
        EXPECT_NE(refusal(car, {{"turningradius", lo * in}}), "");
        EXPECT_NE(refusal(car, {{"turningradius", hi * out}}), "");
        EXPECT_NE(refusal(car, {{"speed", lo * in}, {"propagation_step", 2.0}}), "");
        EXPECT_NE(refusal(car, {{"speed", hi * out}, {"propagation_step", 1e-6}}), "");
        EXPECT_NE(refusal(car, {{"propagation_step", lo * in}}), "");
        EXPECT_NE(refusal(car, {{"propagation_step", hi * out}}), "");
        EXPECT_EQ(refusal(car, {{"turningradius", lo}}), "");
        EXPECT_EQ(refusal(car, {{"turningradius", hi}}), "");
    }
    // The unicycle: turning radius v_max/omega_max at both ends, v_max at both ends.
    checkConnects("unicycle_sinusoid", {{"omega_max", 1.0 / lo}});
    checkConnects("unicycle_sinusoid", {{"omega_max", 1.0 / hi}});
    checkConnects("unicycle_sinusoid", {{"v_max", lo}, {"omega_max", 0.5}, {"propagation_step", 2.0}});
    checkConnects("unicycle_sinusoid", {{"v_max", hi}, {"omega_max", 2.0}, {"propagation_step", 1e-6}});
    EXPECT_EQ(refusal("unicycle_sinusoid", {{"omega_max", 1.0 / lo}}), "");
    EXPECT_NE(refusal("unicycle_sinusoid", {{"omega_max", out / lo}}), "");
    EXPECT_NE(refusal("unicycle_sinusoid", {{"omega_max", in / hi}}), "");
    EXPECT_NE(refusal("unicycle_sinusoid", {{"v_max", lo * in}, {"omega_max", 0.5}, {"propagation_step", 2.0}}),
              "");
    EXPECT_NE(refusal("unicycle_sinusoid", {{"v_max", hi * out}, {"omega_max", 2.0}, {"propagation_step", 1e-6}}),
              "");
    // The double integrator: speed and acceleration bounds at the ends, LQR weights at the
    // corners of their box (every ratio up to 1e10).
    checkConnects("lqr_double_integrator", {{"v_max", lo}, {"propagation_step", 2.0}});
    checkConnects("lqr_double_integrator", {{"v_max", hi}, {"propagation_step", 1e-6}});
    checkConnects("lqr_double_integrator", {{"a_max", lo}});
    checkConnects("lqr_double_integrator", {{"a_max", hi}});
    for (double qp : {1e-5, 1e5})
        for (double qv : {1e-5, 1e5})
            for (double r : {1e-5, 1e5})
                checkConnects("lqr_double_integrator", {{"lqr.q_position", qp}, {"lqr.q_velocity", qv}, {"lqr.r", r}});
    EXPECT_NE(refusal("lqr_double_integrator", {{"a_max", lo * in}}), "");
    EXPECT_NE(refusal("lqr_double_integrator", {{"a_max", hi * out}}), "");
    EXPECT_NE(refusal("lqr_double_integrator", {{"v_max", hi * out}, {"propagation_step", 1e-6}}), "");
}

// SPDX-License-Identifier: BSD-3-Clause
// The plugin contract, for every system plugin the loader finds:
// - SystemSetup::traversal(a, b) is the motion interpolate() draws: its pose at t equals
//   the steering space's interpolate(a, b, t / T), it starts at a and ends where
//   interpolate(a, b, 1) does, and it never moves faster than its speed bounds say
//   (finite differences over a fine grid);
// - SystemSetup::controlTraversal(s, c, d) is the motion propagate() makes: its pose at t
//   equals propagate(s, c, t), for sampled controls and for steered ones, within its bounds;
// - pose() and setPose() round-trip.
// The continuous collision checks are only as exact as these motions and bounds.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/control/SpaceInformation.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "TestSeed.h"
#include "kinosteer/ompl/OmplCompat.h"
#include "kinosteer/steering/Angle.h"
#include "harness/PluginLoader.h"
#include "NumberKeys.h"

using namespace kinosteer;
namespace ob = ompl::base;
namespace oc = ompl::control;

namespace
{
    using test::NumberKeys;

    /// No keys set: every plugin's defaults.
    class DefaultKeys : public plugin::Keys
    {
    public:
        bool has(const std::string &) const override { return false; }
        double number(const std::string &, double fallback) const override { return fallback; }
        std::string string(const std::string &, const std::string &fallback) const override { return fallback; }
        [[noreturn]] void fail(const std::string &key, const std::string &message) const override
        {
            throw std::runtime_error("key " + key + ": " + message);
        }
    };

    double poseGap(const Pose2 &a, const Pose2 &b)
    {
        return std::hypot(a.x - b.x, a.y - b.y) + std::fabs(angleDiff(a.theta, b.theta));
    }

    /// Finite-difference speeds over [0, T] stay within the traversal's bounds.
    void checkSpeeds(const collision::PathTraversal &tr, double footprintScale, const std::string &what)
    {
        const double T = tr.duration();
        if (!(T > 0.0))
            return;
        const int n = 400;
        const double h = T / n;
        for (int i = 0; i < n; ++i)
        {
            const double t0 = i * h, t1 = t0 + h;
            const Pose2 a = tr.pose(t0), b = tr.pose(t1);
            const collision::SpeedBound sb = tr.speedBound(t0);
            // The bound holds on [t0, sb.end]; check the chord only where it is covered.
            if (sb.end < t1 - 1e-12 * T)
                continue;
            const double lin = std::hypot(b.x - a.x, b.y - a.y) / h;
            const double ang = std::fabs(angleDiff(a.theta, b.theta)) / h;
            ASSERT_LE(lin, sb.linear * (1 + 1e-6) + 1e-9 * footprintScale) << what << " at t = " << t0;
            ASSERT_LE(ang, sb.angular * (1 + 1e-6) + 1e-9) << what << " at t = " << t0;
        }
    }

    struct Counts
    {
        std::size_t traversals{0}, infeasible{0}, controlSteps{0}, steeredSteps{0};
    };

    /// The contract for one system's setup (@p name for the messages).
    void checkContract(const std::string &name, const plugin::SystemSetup &s, std::mt19937_64 &rng,
                       std::size_t pairs)
    {
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        ASSERT_TRUE(s.steeringSpace) << name;
        ASSERT_TRUE(s.pose && s.setPose) << name;
        Counts counts;

        // Analytical connections.
        if (s.traversal)
        {
            auto si = std::make_shared<ob::SpaceInformation>(s.steeringSpace);
            si->setStateValidityChecker([](const ob::State *) { return true; });
            si->setup();
            ob::StateSamplerPtr sampler = si->allocStateSampler();
            ob::State *a = si->allocState(), *b = si->allocState(), *m = si->allocState();
            for (std::size_t k = 0; k < pairs; ++k)
            {
                sampler->sampleUniform(a);
                sampler->sampleUniform(b);
                if (k % 5 == 0)  // near pairs too
                {
                    si->copyState(b, a);
                    const Pose2 p = s.pose(a);
                    s.setPose(b, Pose2{p.x + 0.3 * (unit(rng) - 0.5), p.y + 0.3 * (unit(rng) - 0.5),
                                       wrapPi(p.theta + unit(rng) - 0.5)});
                }
                if (!isFinite(s.pose(a)) || !isFinite(s.pose(b)))
                    continue;  // a state the system itself declares invalid (e.g. too fast)
                const auto tr = s.traversal(a, b);
                ASSERT_TRUE(tr);
                if (!isFinite(tr->pose(0.0)))
                {
                    // The system declares the connection infeasible (e.g. the double
                    // integrator's beyond its speed or acceleration bound): the continuous
                    // check rejects any motion with a non-finite pose.
                    ++counts.infeasible;
                    continue;
                }
                const double T = tr->duration();
                ASSERT_TRUE(std::isfinite(T) && T >= 0.0) << name << " pair " << k;
                const double scale = 1.0 + std::hypot(s.pose(a).x, s.pose(a).y);
                EXPECT_LT(poseGap(tr->pose(0.0), s.pose(a)), 1e-9 * scale) << name << " pair " << k;
                for (double f : {0.1, 0.25, 0.5, 0.75, 0.9, 1.0})
                {
                    s.steeringSpace->interpolate(a, b, f, m);
                    EXPECT_LT(poseGap(tr->pose(f * T), s.pose(m)), 1e-8 * scale)
                        << name << " pair " << k << " fraction " << f;
                }
                checkSpeeds(*tr, scale, name + " traversal " + std::to_string(k));
                ++counts.traversals;
            }
            si->freeState(a);
            si->freeState(b);
            si->freeState(m);
        }

        // Propagated controls, sampled and (when the propagator steers) steered.
        if (s.controlSpace)
        {
            ASSERT_TRUE(s.controlStateSpace && s.propagator) << name;
            EXPECT_TRUE(s.controlTraversal) << name << " has controls but no control traversal";
            auto csi = std::make_shared<oc::SpaceInformation>(s.controlStateSpace, s.controlSpace);
            csi->setStateValidityChecker([](const ob::State *) { return true; });
            oc::StatePropagatorPtr prop = s.propagator(csi.get(), true);
            csi->setStatePropagator(prop);
            csi->setPropagationStepSize(s.propagationStep);
            csi->setup();
            ob::StateSamplerPtr sampler = csi->allocStateSampler();
            oc::ControlSamplerPtr csampler = csi->allocControlSampler();
            ob::State *st = csi->allocState(), *target = csi->allocState(), *r = csi->allocState();
            oc::Control *c = csi->allocControl();
            for (std::size_t k = 0; s.controlTraversal && k < pairs; ++k)
            {
                sampler->sampleUniform(st);
                bool steered = false;
                double d = 0.05 + 1.5 * unit(rng);
                if (k % 2 == 1 && prop->canSteer())
                {
                    sampler->sampleUniform(target);
                    double full = 0.0;
                    if (kinosteer::compat::steer(*prop, st, target, c, full) && full > 0.0)
                    {
                        steered = true;
                        d = full * (0.2 + 0.8 * unit(rng));
                    }
                }
                if (!steered)
                    csampler->sample(c);
                if (!isFinite(s.pose(st)))
                    continue;
                const auto tr = s.controlTraversal(st, c, d);
                ASSERT_TRUE(tr);
                EXPECT_NEAR(tr->duration(), d, 1e-12 * d) << name;
                const double scale = 1.0 + std::hypot(s.pose(st).x, s.pose(st).y);
                for (double f : {0.0, 0.2, 0.5, 0.8, 1.0})
                {
                    prop->propagate(st, c, f * d, r);
                    if (!isFinite(s.pose(r)))
                        continue;  // a state the system declares invalid (the validity check rejects it)
                    EXPECT_LT(poseGap(tr->pose(f * d), s.pose(r)), 1e-8 * scale)
                        << name << (steered ? " steered" : " sampled") << " step " << k << " at " << f * d;
                }
                checkSpeeds(*tr, scale, name + (steered ? " steered step " : " step ") + std::to_string(k));
                if (steered)
                    ++counts.steeredSteps;
                else
                    ++counts.controlSteps;
            }
            csi->freeControl(c);
            csi->freeState(st);
            csi->freeState(target);
            csi->freeState(r);
            if (prop->canSteer())
            {
                EXPECT_GT(counts.steeredSteps, 0u) << name << " steers but no steered control was checked";
            }
        }

        // pose/setPose round trip.
        {
            ob::State *x = s.steeringSpace->allocState();
            const Pose2 p{1.25, -3.5, 0.75};
            s.setPose(x, p);
            const Pose2 q = s.pose(x);
            EXPECT_NEAR(q.x, p.x, 1e-15);
            EXPECT_NEAR(q.y, p.y, 1e-15);
            s.steeringSpace->freeState(x);
        }
        EXPECT_GT(counts.traversals, pairs / 20) << name << ": too few feasible connections to test";
        std::cout << "[ contract ] " << name << ": " << counts.traversals << " traversals (" << counts.infeasible
                  << " declared infeasible), " << counts.controlSteps
                  << " sampled control steps, " << counts.steeredSteps << " steered control steps\n";
    }
}  // namespace

TEST(PluginContract, EveryPluginKeepsIt)
{
    harness::PluginLoader loader;
    const std::vector<std::string> names = loader.available();
    std::cout << "[ plugins  ]";
    for (const auto &n : names)
        std::cout << " " << n;
    std::cout << "\n";
    for (const char *expected : {"dubins", "reeds_shepp", "unicycle_sinusoid", "se2"})
        EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected << " not found";

    std::mt19937_64 rng(test::seed(5401));
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-10);
    bounds.setHigh(10);
    const std::size_t pairs = test::scaled(300);
    for (const auto &name : names)
    {
        SCOPED_TRACE(name);
        const auto loaded = loader.load(name);
        checkContract(name, loaded->system().create(DefaultKeys(), bounds), rng, pairs);
    }
}


TEST(PluginContract, SymmetricDubinsKeepsIt)
{
    // dubins with symmetric = 1 (OMPL.app's dubinssymmetric): the traversal is the symmetric
    // space's path — some connections driven backwards — and the control planners keep the
    // forward car (its forward Dubins space).
    harness::PluginLoader loader;
    const auto loaded = loader.load("dubins");
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-10);
    bounds.setHigh(10);
    const plugin::SystemSetup s = loaded->system().create(NumberKeys({{"symmetric", 1.0}}), bounds);
    ASSERT_TRUE(s.steeringSpace && s.controlStateSpace);
    EXPECT_TRUE(s.symmetric);
    EXPECT_TRUE(s.steeringSpace->hasSymmetricDistance());
    EXPECT_FALSE(s.steeringSpace->isMetricSpace());
    EXPECT_FALSE(s.controlStateSpace->hasSymmetricDistance());
    EXPECT_NE(s.steeringSpace, s.controlStateSpace);
    EXPECT_NO_THROW(s.steeringSpace->sanityChecks());

    const plugin::SystemSetup plain = loaded->system().create(DefaultKeys(), bounds);
    EXPECT_FALSE(plain.symmetric);
    EXPECT_EQ(plain.steeringSpace, plain.controlStateSpace);
    EXPECT_THROW(loaded->system().create(NumberKeys({{"symmetric", 2.0}}), bounds), std::runtime_error);
    const auto keys = loaded->system().keys();
    EXPECT_TRUE(std::any_of(keys.begin(), keys.end(), [](const plugin::KeyDoc &k) { return k.key == "symmetric"; }));

    // Some traversals drive backwards (a traversal's pose moves against its heading).
    auto si = std::make_shared<ob::SpaceInformation>(s.steeringSpace);
    si->setup();
    ob::StateSamplerPtr sampler = si->allocStateSampler();
    ob::State *a = si->allocState(), *b = si->allocState();
    std::size_t backwards = 0;
    for (int k = 0; k < 200; ++k)
    {
        sampler->sampleUniform(a);
        sampler->sampleUniform(b);
        const auto tr = s.traversal(a, b);
        const double h = 1e-3 * tr->duration();
        const Pose2 p0 = tr->pose(0.0), p1 = tr->pose(h);
        if ((p1.x - p0.x) * std::cos(p0.theta) + (p1.y - p0.y) * std::sin(p0.theta) < 0.0)
            ++backwards;
    }
    si->freeState(a);
    si->freeState(b);
    EXPECT_GT(backwards, 0u);

    std::mt19937_64 rng(test::seed(5402));
    checkContract("dubins symmetric=1", s, rng, test::scaled(300));
}

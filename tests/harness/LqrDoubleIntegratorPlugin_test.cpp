// SPDX-License-Identifier: BSD-3-Clause
// The lqr_double_integrator plugin loaded through the harness's PluginLoader: its keys are
// validated, its steering space is the exact fixed-final-state connection, and both
// traversals (analytical connections and propagated steps) follow the exact motion with
// speed bounds that hold.

#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <cmath>
#include <map>
#include <random>

#include "TestSeed.h"
#include "harness/PluginLoader.h"

using namespace kinosteer;
using namespace kinosteer::harness;
namespace ob = ompl::base;
namespace oc = ompl::control;

namespace
{
    class MapKeys : public plugin::Keys
    {
    public:
        std::map<std::string, double> values;
        std::map<std::string, std::string> strings;
        bool has(const std::string &k) const override { return values.count(k) || strings.count(k); }
        double number(const std::string &k, double fallback) const override
        {
            auto it = values.find(k);
            return it == values.end() ? fallback : it->second;
        }
        std::string string(const std::string &k, const std::string &fallback) const override
        {
            auto it = strings.find(k);
            return it == strings.end() ? fallback : it->second;
        }
        [[noreturn]] void fail(const std::string &k, const std::string &m) const override
        {
            throw std::runtime_error("key '" + k + "' " + m);
        }
    };

    ob::RealVectorBounds box()
    {
        ob::RealVectorBounds b(2);
        b.setLow(-10);
        b.setHigh(10);
        return b;
    }

    /// Tolerance of closed-form comparisons (m, s): a few ulps of values of order 10.
    constexpr double kExact = 1e-12;
    /// Finite-difference step of the speed checks, s; speeds compare at √step.
    constexpr double kStep = 1e-6;

    void setState(ob::State *s, double px, double py, double vx, double vy)
    {
        double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        v[0] = px;
        v[1] = py;
        v[2] = vx;
        v[3] = vy;
    }

    struct LqrDoubleIntegratorPlugin : ::testing::Test
    {
        void SetUp() override
        {
            system = PluginLoader().load("lqr_double_integrator");
            keys.values["a_max"] = 1.0;
            keys.values["v_max"] = 2.0;
        }
        std::shared_ptr<LoadedSystem> system;
        MapKeys keys;
    };

    /// The traversal's largest finite-difference speed stays below its bound, and θ is 0.
    void expectSpeedWithinBound(const collision::PathTraversal &tr, int samples)
    {
        const double T = tr.duration();
        const double bound = tr.speedBound(0.0).linear;
        EXPECT_EQ(tr.speedBound(0.0).angular, 0.0);
        for (int k = 0; k < samples; ++k)
        {
            const double t = std::min(T - kStep, T * k / samples);
            if (t < 0.0)
                break;
            const Pose2 a = tr.pose(t), b = tr.pose(t + kStep);
            EXPECT_EQ(a.theta, 0.0);
            EXPECT_LE(std::hypot(b.x - a.x, b.y - a.y) / kStep, bound + std::sqrt(kStep)) << "t = " << t;
        }
    }
}  // namespace

TEST_F(LqrDoubleIntegratorPlugin, DescribesItselfAndValidatesItsKeys)
{
    EXPECT_EQ(system->system().name(), "lqr_double_integrator");
    const auto docs = system->system().keys();
    for (const char *k : {"a_max", "v_max", "lqr.q_position", "lqr.r", "control_distance", "propagation_step"})
        EXPECT_TRUE(std::any_of(docs.begin(), docs.end(), [&](const plugin::KeyDoc &d) { return d.key == k; })) << k;
    const std::vector<std::pair<std::string, double>> bad = {
        {"a_max", -1.0}, {"v_max", 0.0}, {"lqr.r", -2.0}, {"energy_weight", 0.0}, {"lqr.piece_steps", 2.5},
        {"min_control_steps", 0.0}, {"propagation_step", -0.1}};
    for (const auto &[k, v] : bad)
    {
        MapKeys b = keys;
        b.values[k] = v;
        try
        {
            system->system().create(b, box());
            ADD_FAILURE() << k << " = " << v << " accepted";
        }
        catch (const std::exception &e)
        {
            EXPECT_NE(std::string(e.what()).find("key '" + k + "'"), std::string::npos) << e.what();
        }
    }
    MapKeys b = keys;
    b.values["min_control_steps"] = 20;
    b.values["max_control_steps"] = 10;
    EXPECT_THROW(system->system().create(b, box()), std::runtime_error);
    MapKeys c = keys;
    c.strings["control_distance"] = "euclid";
    try
    {
        system->system().create(c, box());
        ADD_FAILURE() << "control_distance = euclid accepted";
    }
    catch (const std::exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("'euclid'"), std::string::npos) << e.what();
    }
}

TEST_F(LqrDoubleIntegratorPlugin, SteeringSpaceIsTheFixedFinalStateConnection)
{
    keys.values["a_max"] = 10.0;  // loose bounds: the textbook connection is within them
    const plugin::SystemSetup s = system->system().create(keys, box());
    ASSERT_TRUE(s.steeringSpace && s.controlStateSpace && s.controlSpace && s.traversal && s.controlTraversal);
    EXPECT_FALSE(s.symmetric);
    ob::State *a = s.steeringSpace->allocState(), *b = s.steeringSpace->allocState();
    s.setPose(a, {0, 0, 1.0});
    s.setPose(b, {1, 0, -2.0});
    // Start and goal are at rest; (0,0) → (1,0), r = 1: c* = 8/√6 (Webb & van den Berg).
    EXPECT_NEAR(s.steeringSpace->distance(a, b), 8.0 / std::sqrt(6.0), kExact);
    const Pose2 pa = s.pose(a);
    EXPECT_EQ(pa.x, 0.0);
    EXPECT_EQ(pa.theta, 0.0);
    // The traversal runs over τ* = √6 and ends at the goal.
    const auto tr = s.traversal(a, b);
    EXPECT_NEAR(tr->duration(), std::sqrt(6.0), kExact);
    EXPECT_NEAR(tr->pose(tr->duration()).x, 1.0, kExact);
    EXPECT_NEAR(tr->pose(0.5 * tr->duration()).x, 0.5, kExact);  // the cubic is symmetric in time
    // v(t) = 6t(τ − t)/τ³ peaks at t = τ/2 with 1.5/τ: the bound is exact.
    EXPECT_NEAR(tr->speedBound(0.0).linear, 1.5 / std::sqrt(6.0), kExact);
    expectSpeedWithinBound(*tr, 200);
    // Random moving states: the end is the target state's position, the bound holds.
    std::mt19937_64 rng(test::seed(11));
    std::uniform_real_distribution<double> p(-5, 5), v(-1, 1);
    int feasible = 0;
    for (int i = 0; i < 200; ++i)
    {
        setState(a, p(rng), p(rng), v(rng), v(rng));
        setState(b, p(rng), p(rng), v(rng), v(rng));
        const auto t = s.traversal(a, b);
        const Pose2 end = t->pose(t->duration());
        if (!std::isfinite(end.x))
            continue;  // a connection that breaks the bounds (checked below)
        ++feasible;
        EXPECT_NEAR(end.x, b->as<ob::RealVectorStateSpace::StateType>()->values[0], 1e-9);
        EXPECT_NEAR(end.y, b->as<ob::RealVectorStateSpace::StateType>()->values[1], 1e-9);
        expectSpeedWithinBound(*t, 50);
    }
    EXPECT_GT(feasible, 100) << "too few connections within the bounds to test";
    s.steeringSpace->freeState(a);
    s.steeringSpace->freeState(b);
}

TEST_F(LqrDoubleIntegratorPlugin, ConnectionsAndStatesOutsideTheBoundsHaveNoPose)
{
    const plugin::SystemSetup s = system->system().create(keys, box());
    ob::State *a = s.steeringSpace->allocState(), *b = s.steeringSpace->allocState();
    // 18 m at rest to rest: the optimal cubic peaks at 1.5·18/τ* = 3.9 m/s > v_max = 2.
    setState(a, -9, 0, 0, 0);
    setState(b, 9, 0, 0, 0);
    EXPECT_FALSE(std::isfinite(s.traversal(a, b)->pose(0.0).x));
    // A short hop is within every bound.
    setState(b, -8, 0, 0, 0);
    EXPECT_TRUE(std::isfinite(s.traversal(a, b)->pose(0.0).x));
    // A state moving faster than v_max lies outside the state space: no pose.
    setState(a, 0, 0, 2.5, 0);
    EXPECT_FALSE(std::isfinite(s.pose(a).x));
    setState(a, 0, 0, 2.0, -2.0);  // exactly on the bound: valid
    EXPECT_TRUE(std::isfinite(s.pose(a).x));
    s.steeringSpace->freeState(a);
    s.steeringSpace->freeState(b);
}

TEST_F(LqrDoubleIntegratorPlugin, ControlTraversalIsTheExactPropagatedStep)
{
    for (const char *distance : {"lqr", "fixed_final_state"})
    {
        keys.strings["control_distance"] = distance;
        const plugin::SystemSetup s = system->system().create(keys, box());
        auto si = std::make_shared<oc::SpaceInformation>(s.controlStateSpace, s.controlSpace);
        const auto steered = s.propagator(si.get(), true), plain = s.propagator(si.get(), false);
        EXPECT_TRUE(steered->canSteer());
        EXPECT_FALSE(plain->canSteer());
        ob::State *x = si->allocState(), *y = si->allocState();
        oc::Control *c = si->allocControl();
        std::mt19937_64 rng(test::seed(12));
        std::uniform_real_distribution<double> p(-5, 5), v(-2, 2), acc(-1, 1), dur(0.1, 3.0);
        for (int i = 0; i < 100; ++i)
        {
            setState(x, p(rng), p(rng), v(rng), v(rng));
            double *u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
            u[0] = acc(rng);
            u[1] = acc(rng);
            const double T = dur(rng);
            const auto tr = s.controlTraversal(x, c, T);
            ASSERT_NEAR(tr->duration(), T, 0.0);
            for (double f : {0.0, 0.3, 0.7, 1.0})
            {
                plain->propagate(x, c, f * T, y);
                const double *q = y->as<ob::RealVectorStateSpace::StateType>()->values;
                const Pose2 pose = tr->pose(f * T);
                EXPECT_NEAR(pose.x, q[0], kExact);
                EXPECT_NEAR(pose.y, q[1], kExact);
            }
            expectSpeedWithinBound(*tr, 50);
        }
        si->freeState(x);
        si->freeState(y);
        si->freeControl(c);
    }
}

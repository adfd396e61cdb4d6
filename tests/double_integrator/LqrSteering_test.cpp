// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <ompl/control/SpaceInformation.h>

#include <cmath>
#include <random>

#include "../analysis/MatrixAssert.h"
#include "TestSeed.h"
#include "kinosteer/ompl/OmplCompat.h"
#include "kinosteer/analysis/Riccati.h"
#include "kinosteer/ompl/DoubleIntegratorPropagator.h"
#include "kinosteer/ompl/LqrDoubleIntegratorStateSpace.h"
#include "kinosteer/steering/LqrSteering.h"

using namespace kinosteer;
using kinosteer::test::matricesNear;
namespace ob = ompl::base;
namespace oc = ompl::control;

namespace
{
    template <int D>
    DoubleIntegratorLimits<D> limits(double aMax = 1.0)
    {
        return DoubleIntegratorLimits<D>::box(-10.0, 10.0, 3.0, aMax);
    }
}  // namespace

TEST(LqrSteering, GainsAreTheRiccatiSolution)
{
    const auto s = LqrSteering<2>::withWeights(limits<2>());
    const double r3 = std::sqrt(3.0);
    // Decoupled axes, each the 1-D CARE: P = [√3 1; 1 √3], K = [1 √3] in (p, v) blocks.
    Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
    P(0, 0) = P(1, 1) = P(2, 2) = P(3, 3) = r3;
    P(0, 2) = P(2, 0) = P(1, 3) = P(3, 1) = 1.0;
    Eigen::Matrix<double, 2, 4> K = Eigen::Matrix<double, 2, 4>::Zero();
    K(0, 0) = K(1, 1) = 1.0;
    K(0, 2) = K(1, 3) = r3;
    EXPECT_TRUE(matricesNear(s.P(), P, 1e-10));
    EXPECT_TRUE(matricesNear(s.K(), K, 1e-10));
    // Weighted: general Q, R go through solveCare unchanged.
    Eigen::Matrix2d Q;
    Q << 4.0, 0.0, 0.0, 1.0;
    const LqrSteering<1> w(limits<1>(), Q, Eigen::Matrix<double, 1, 1>::Constant(0.25));
    const auto sol = analysis::solveCare(doubleIntegratorA(1), doubleIntegratorB(1), Q, Eigen::MatrixXd::Constant(1, 1, 0.25));
    EXPECT_TRUE(matricesNear(w.P(), sol.P, 0.0));
    EXPECT_TRUE(matricesNear(w.K(), sol.K, 0.0));
    // Bad weights name the problem.
    try
    {
        LqrSteering<1>(limits<1>(), Q, Eigen::Matrix<double, 1, 1>::Constant(-1.0));
        FAIL() << "no exception";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("R must be positive definite"), std::string::npos) << e.what();
    }
}

TEST(LqrSteering, ControlSaturatesAndCostToGoIsQuadratic)
{
    const auto s = LqrSteering<2>::withWeights(limits<2>(0.5));
    DoubleIntegratorVector<2> x, target = DoubleIntegratorVector<2>::Zero();
    x << 0.1, -0.2, 0.0, 0.05;
    const Eigen::Vector2d unsat = -(s.K() * x);
    EXPECT_TRUE(matricesNear(s.control(x, target), unsat, 0.0));  // small error: inside the bound
    x << 5.0, -7.0, 0.0, 0.0;
    EXPECT_TRUE(matricesNear(s.control(x, target), Eigen::Vector2d(-0.5, 0.5), 0.0));
    EXPECT_NEAR(s.costToGo(x, target), x.dot(s.P() * x), 1e-12);
    EXPECT_DOUBLE_EQ(s.costToGo(x, target), s.costToGo(target, x));
}

TEST(LqrSteering, RolloutReachesEquilibriumTargetsWithTheLqrCost)
{
    // Unsaturated (large aMax) with a fine zero-order hold: the cost tends to e₀ᵀPe₀.
    const auto s = LqrSteering<2>::withWeights(limits<2>(100.0));
    std::mt19937_64 rng(kinosteer::test::seed(91));
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int k = 0; k < 50; ++k)
    {
        DoubleIntegratorVector<2> from, target;
        from << u(rng), u(rng), u(rng), u(rng);
        target << u(rng), u(rng), 0.0, 0.0;
        const double step = 1e-3;
        const auto r = s.rollout(from, target, step, 60.0, 1e-6);
        ASSERT_TRUE(r.reached) << k;
        ASSERT_LE(r.endError, 1e-6);
        const double exact = s.costToGo(from, target);
        // Zero-order hold of a continuous optimal law loses O(step) relative.
        ASSERT_NEAR(r.cost, exact, 2.0 * step * exact) << k;
        ASSERT_NEAR(r.duration, r.steps * step, 1e-12);
    }
    // Saturated loop still converges (the double integrator with saturated linear feedback
    // is globally asymptotically stable) but pays more than the unconstrained cost.
    const auto sat = LqrSteering<1>::withWeights(limits<1>(0.2));
    const auto r = sat.rollout(DoubleIntegratorVector<1>(5.0, 0.0), DoubleIntegratorVector<1>(0.0, 0.0), 0.01, 100.0, 1e-4);
    EXPECT_TRUE(r.reached);
    EXPECT_GT(r.cost, sat.costToGo(DoubleIntegratorVector<1>(5.0, 0.0), DoubleIntegratorVector<1>(0.0, 0.0)));
    // A moving target is not an equilibrium: the rollout stops at its closest approach.
    const auto moving = sat.rollout(DoubleIntegratorVector<1>(0.0, 0.0), DoubleIntegratorVector<1>(1.0, 1.0), 0.01, 20.0, 1e-4);
    EXPECT_FALSE(moving.reached);
    EXPECT_LT(moving.endCostToGo, sat.costToGo(DoubleIntegratorVector<1>(0.0, 0.0), DoubleIntegratorVector<1>(1.0, 1.0)));
    EXPECT_THROW(sat.rollout(DoubleIntegratorVector<1>(0.0, 0.0), DoubleIntegratorVector<1>(1.0, 0.0), 0.0, 1.0, 1e-3),
                 std::invalid_argument);
}

TEST(DoubleIntegratorPropagator, ExactPropagationMatchesRk4)
{
    const auto steering = LqrSteering<3>::withWeights(limits<3>());
    auto space = std::make_shared<LqrDoubleIntegratorStateSpace<3>>(steering);
    auto cspace = doubleIntegratorControlSpace<3>(space, 1.0);
    auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
    auto prop = std::make_shared<DoubleIntegratorPropagator<3>>(si, steering);
    si->setStatePropagator(prop);
    si->setPropagationStepSize(0.1);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    std::mt19937_64 rng(kinosteer::test::seed(92));
    std::uniform_real_distribution<double> u(-1.0, 1.0), dur(0.01, 5.0);
    ob::State *x = si->allocState(), *y = si->allocState();
    oc::Control *c = si->allocControl();
    auto *cv = c->as<oc::RealVectorControlSpace::ControlType>();
    for (int k = 0; k < 1000; ++k)
    {
        DoubleIntegratorVector<3> x0;
        for (int i = 0; i < 6; ++i)
            x0(i) = 3.0 * u(rng);
        Eigen::Vector3d a(u(rng), u(rng), u(rng));
        for (int i = 0; i < 3; ++i)
            cv->values[i] = a(i);
        const double t = dur(rng);
        Eigen::Map<DoubleIntegratorVector<3>>(x->as<ob::RealVectorStateSpace::StateType>()->values) = x0;
        prop->propagate(x, c, t, y);
        // RK4 is exact for ẋ = Ax + Ba with constant a (the solution is quadratic in t).
        auto f = [&](const DoubleIntegratorVector<3> &s) {
            DoubleIntegratorVector<3> d;
            d << s.tail<3>(), a;
            return d;
        };
        const int n = 10;
        const double h = t / n;
        DoubleIntegratorVector<3> z = x0;
        for (int i = 0; i < n; ++i)
        {
            const auto k1 = f(z), k2 = f(z + 0.5 * h * k1), k3 = f(z + 0.5 * h * k2), k4 = f(z + h * k3);
            z += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        ASSERT_TRUE(matricesNear(DoubleIntegratorPropagator<3>::vectorOf(y), z, 1e-12 * (1.0 + z.norm())));
        // In place (result aliases state).
        prop->propagate(x, c, t, x);
        ASSERT_TRUE(matricesNear(DoubleIntegratorPropagator<3>::vectorOf(x), DoubleIntegratorPropagator<3>::vectorOf(y), 0.0));
    }
    si->freeState(x);
    si->freeState(y);
    si->freeControl(c);
}

TEST(DoubleIntegratorPropagator, SteerReturnsWholeStepsThatReduceTheCostToGo)
{
    const auto steering = LqrSteering<2>::withWeights(limits<2>());
    auto space = std::make_shared<LqrDoubleIntegratorStateSpace<2>>(steering);
    auto si = std::make_shared<oc::SpaceInformation>(space, doubleIntegratorControlSpace<2>(space, 1.0));
    auto prop = std::make_shared<DoubleIntegratorPropagator<2>>(si, steering, 20);
    si->setStatePropagator(prop);
    si->setPropagationStepSize(0.05);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    EXPECT_TRUE(prop->canSteer());
    const auto dcs = si->allocDirectedControlSampler();
    EXPECT_NO_THROW(space->sanityChecks());
    std::mt19937_64 rng(kinosteer::test::seed(93));
    ob::State *a = si->allocState(), *b = si->allocState(), *end = si->allocState();
    oc::Control *c = si->allocControl();
    auto sampler = space->allocStateSampler();
    for (int k = 0; k < 500; ++k)
    {
        sampler->sampleUniform(a);
        sampler->sampleUniform(b);
        double duration = 0.0;
        ASSERT_TRUE(kinosteer::compat::steer(*prop, a, b, c, duration));
        const double steps = duration / 0.05;
        ASSERT_NEAR(steps, std::round(steps), 1e-9) << duration;
        ASSERT_GE(std::round(steps), 1.0);
        ASSERT_LE(std::round(steps), 20.0);
        const auto *cv = c->as<oc::RealVectorControlSpace::ControlType>();
        ASSERT_LE(std::fabs(cv->values[0]), 1.0);
        ASSERT_LE(std::fabs(cv->values[1]), 1.0);
        // The piece's length is the whole number of steps with the least cost-to-go.
        prop->propagate(a, c, duration, end);
        const double chosen = space->distance(end, b);
        for (int q = 1; q <= 20; ++q)
        {
            prop->propagate(a, c, q * 0.05, end);
            ASSERT_LE(chosen, space->distance(end, b)) << k << " q " << q;
        }
        // OMPL's SteeredControlSampler: round(duration/step) steps of that control, landing
        // exactly where the piece ends (the validity checker accepts everything here).
        prop->propagate(a, c, duration, end);
        const auto expectEnd = DoubleIntegratorPropagator<2>::vectorOf(end);
        si->copyState(end, b);
        ASSERT_EQ(dcs->sampleTo(c, a, end), static_cast<unsigned>(std::lround(steps)));
        ASSERT_TRUE(matricesNear(DoubleIntegratorPropagator<2>::vectorOf(end), expectEnd, 1e-12 * (1.0 + expectEnd.norm())));
    }
    // Toward a state at rest without saturation the LQR piece always lowers eᵀPe
    // (d/dt eᵀPe = −eᵀ(Q + KᵀRK)e < 0 at the start of the piece).
    const auto strong = LqrSteering<2>::withWeights(limits<2>(100.0));
    auto si3 = std::make_shared<oc::SpaceInformation>(space, doubleIntegratorControlSpace<2>(space, 100.0));
    auto prop3 = std::make_shared<DoubleIntegratorPropagator<2>>(si3, strong, 20);
    si3->setStatePropagator(prop3);
    si3->setPropagationStepSize(0.05);
    si3->setup();
    for (int k = 0; k < 500; ++k)
    {
        sampler->sampleUniform(a);
        sampler->sampleUniform(b);
        b->as<ob::RealVectorStateSpace::StateType>()->values[2] = 0.0;
        b->as<ob::RealVectorStateSpace::StateType>()->values[3] = 0.0;
        double duration = 0.0;
        ASSERT_TRUE(kinosteer::compat::steer(*prop3, a, b, c, duration));
        prop3->propagate(a, c, duration, end);
        ASSERT_LT(space->distance(end, b), space->distance(a, b)) << k;
    }
    // Nothing to steer between identical states.
    double d = 0.0;
    EXPECT_FALSE(kinosteer::compat::steer(*prop, a, a, c, d));
    si->freeState(a);
    si->freeState(b);
    si->freeState(end);
    si->freeControl(c);
}

TEST(LqrDoubleIntegratorStateSpace, DistanceIsTheCostToGo)
{
    const auto steering = LqrSteering<2>::withWeights(limits<2>(), 2.0, 0.5, 3.0);
    LqrDoubleIntegratorStateSpace<2> space(steering);
    space.setup();
    EXPECT_FALSE(space.isMetricSpace());
    EXPECT_TRUE(space.hasSymmetricDistance());
    EXPECT_NO_THROW(space.sanityChecks());
    ob::State *a = space.allocState(), *b = space.allocState();
    auto sampler = space.allocStateSampler();
    for (int k = 0; k < 200; ++k)
    {
        sampler->sampleUniform(a);
        sampler->sampleUniform(b);
        const auto xa = LqrDoubleIntegratorStateSpace<2>::vectorOf(a), xb = LqrDoubleIntegratorStateSpace<2>::vectorOf(b);
        ASSERT_NEAR(space.distance(a, b), steering.costToGo(xa, xb), 1e-12 * (1.0 + space.distance(a, b)));
        ASSERT_LE(space.distance(a, b), space.getMaximumExtent());
    }
    space.freeState(a);
    space.freeState(b);
}

// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "../analysis/MatrixAssert.h"
#include "TestSeed.h"
#include "kinosteer/ompl/DoubleIntegratorStateSpace.h"

using namespace kinosteer;
namespace ob = ompl::base;

namespace
{
    /// OMPL derives every sampler's seed from one global seed, which only takes effect
    /// before the first RNG exists: set it at static initialisation (same value as
    /// kinosteer::test::seed(80), which records and prints it in the tests).
    const std::uint64_t kOmplSeed = [] {
        std::uint64_t s = 80;
        if (const char *env = std::getenv("KINOSTEER_TEST_SEED"))
            s = std::strtoull(env, nullptr, 10);
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(s == 0 ? 1 : s));
        return s;
    }();

    template <int D>
    DoubleIntegratorLimits<D> limits()
    {
        return DoubleIntegratorLimits<D>::box(-5.0, 5.0, 2.0, 1.5);
    }

    template <int D>
    struct Fixture
    {
        std::shared_ptr<DoubleIntegratorStateSpace<D>> space{std::make_shared<DoubleIntegratorStateSpace<D>>(limits<D>(), 0.8)};
        ob::State *a{nullptr}, *b{nullptr}, *c{nullptr};
        Fixture()
        {
            space->setup();
            a = space->allocState();
            b = space->allocState();
            c = space->allocState();
        }
        ~Fixture()
        {
            space->freeState(a);
            space->freeState(b);
            space->freeState(c);
        }
    };

    /// The property harness of every steering space (STYLE.md), at the 1e-9 the steering is tested to.
    template <int D>
    void propertyHarness()
    {
        Fixture<D> f;
        auto &space = *f.space;
        EXPECT_FALSE(space.isMetricSpace());
        EXPECT_FALSE(space.hasSymmetricDistance());
        EXPECT_FALSE(space.hasSymmetricInterpolate());
        // Type-id rule (SE2SteeringStateSpace.h): no Euclidean lower bound of the cost, so the
        // space keeps its Kinosteer id and OMPL's Euclidean informed sampler refuses it.
        EXPECT_EQ(space.getType(), STATE_SPACE_KINOSTEER_DOUBLE_INTEGRATOR);
        EXPECT_NE(space.getType(), ob::STATE_SPACE_REAL_VECTOR);
        EXPECT_EQ(space.getDimension(), 2u * D);
        EXPECT_NO_THROW(space.sanityChecks());

        EXPECT_EQ(kinosteer::test::seed(80), kOmplSeed);  // records the seed of the OMPL samplers
        auto sampler = space.allocStateSampler();
        const double extent = space.getMaximumExtent();
        int asymmetric = 0;
        for (std::size_t k = 0; k < kinosteer::test::scaled(2000); ++k)
        {
            sampler->sampleUniform(f.a);
            sampler->sampleUniform(f.b);
            ASSERT_EQ(space.distance(f.a, f.a), 0.0);
            const double dab = space.distance(f.a, f.b), dba = space.distance(f.b, f.a);
            ASSERT_GT(dab, 0.0);
            ASSERT_LE(dab, extent);
            if (std::fabs(dab - dba) > 1e-6 * dab)
                ++asymmetric;
            // Optimal sub-paths: d(a, s(t)) + d(s(t), b) = d(a, b).
            for (double t : {0.1, 0.37, 0.5, 0.9})
            {
                space.interpolate(f.a, f.b, t, f.c);
                const double sum = space.distance(f.a, f.c) + space.distance(f.c, f.b);
                ASSERT_NEAR(sum, dab, 1e-9 * dab) << "t " << t;
            }
            // Endpoints, and aliasing of the output with either input.
            space.interpolate(f.a, f.b, 0.0, f.c);
            ASSERT_TRUE(space.equalStates(f.c, f.a));
            space.interpolate(f.a, f.b, 1.0, f.c);
            ASSERT_TRUE(space.equalStates(f.c, f.b));
            space.interpolate(f.a, f.b, 0.3, f.c);
            const auto expect = DoubleIntegratorStateSpace<D>::vectorOf(f.c);
            space.copyState(f.c, f.a);
            space.interpolate(f.c, f.b, 0.3, f.c);
            ASSERT_TRUE(kinosteer::test::matricesNear(DoubleIntegratorStateSpace<D>::vectorOf(f.c), expect, 0.0));
            // distance() is the steering cost of the exact connection.
            const auto path = space.path(f.a, f.b);
            ASSERT_EQ(path.cost, dab);
            ASSERT_GE(space.validSegmentCount(f.a, f.b), 1u);
        }
        // Random moving states: the cost is direction-dependent almost always.
        EXPECT_GT(asymmetric, static_cast<int>(kinosteer::test::scaled(2000)) * 9 / 10);
    }
}  // namespace

TEST(DoubleIntegratorStateSpace, PropertyHarness1D) { propertyHarness<1>(); }
TEST(DoubleIntegratorStateSpace, PropertyHarness2D) { propertyHarness<2>(); }
TEST(DoubleIntegratorStateSpace, PropertyHarness3D) { propertyHarness<3>(); }

TEST(DoubleIntegratorStateSpace, AsymmetricExample)
{
    Fixture<1> f;
    // From rest to a moving state ahead vs back: (0,0) → (1,1) and (1,1) → (0,0).
    DoubleIntegratorStateSpace<1>::setVector(f.a, DoubleIntegratorVector<1>(0.0, 0.0));
    DoubleIntegratorStateSpace<1>::setVector(f.b, DoubleIntegratorVector<1>(1.0, 1.0));
    const double forward = f.space->distance(f.a, f.b), backward = f.space->distance(f.b, f.a);
    // Hand computation, r = 0.8: forward α = 3.2, β = 9.6, γ = 9.6; backward α = 3.2, β = −9.6.
    EXPECT_LT(forward, backward);
    const auto &s = f.space->steering();
    EXPECT_NEAR(forward, s.costForDuration(DoubleIntegratorVector<1>(0.0, 0.0), DoubleIntegratorVector<1>(1.0, 1.0),
                                           s.solve(DoubleIntegratorVector<1>(0.0, 0.0), DoubleIntegratorVector<1>(1.0, 1.0)).duration),
                1e-15);
}

TEST(DoubleIntegratorStateSpace, SegmentCountFollowsLength)
{
    Fixture<2> f;
    f.space->setLongestValidSegmentFraction(0.01);
    f.space->setup();
    DoubleIntegratorVector<2> x0 = DoubleIntegratorVector<2>::Zero(), x1 = x0, x2 = x0;
    x1(0) = 0.5;
    x2(0) = 4.0;
    DoubleIntegratorStateSpace<2>::setVector(f.a, x0);
    DoubleIntegratorStateSpace<2>::setVector(f.b, x1);
    DoubleIntegratorStateSpace<2>::setVector(f.c, x2);
    // Straight rest-to-rest moves of length L: ⌈L / (0.01·diag)⌉ segments, diag = √200.
    const double seg = 0.01 * std::sqrt(200.0);
    EXPECT_EQ(f.space->validSegmentCount(f.a, f.b), static_cast<unsigned>(std::ceil(0.5 / seg - 1e-9)));
    EXPECT_EQ(f.space->validSegmentCount(f.a, f.c), static_cast<unsigned>(std::ceil(4.0 / seg - 1e-9)));
}

TEST(DoubleIntegratorStateSpace, MotionValidatorChecksBoundsAndValidity)
{
    auto space = std::make_shared<DoubleIntegratorStateSpace<1>>(limits<1>(), 0.05);  // fast, aggressive
    auto si = std::make_shared<ob::SpaceInformation>(space);
    // Invalid: the slab 1 ≤ p ≤ 2.
    si->setStateValidityChecker([&](const ob::State *s) {
        const auto x = DoubleIntegratorStateSpace<1>::vectorOf(s);
        return si->satisfiesBounds(s) && !(x(0) >= 1.0 && x(0) <= 2.0);
    });
    si->setMotionValidator(std::make_shared<DoubleIntegratorMotionValidator<1>>(si.get()));
    si->setup();
    ob::State *a = si->allocState(), *b = si->allocState();
    // Rest to rest over 0.5 m with r = 0.05: |a| = 6Δ/τ² = 6·0.5/(√6·(0.05·0.25)^{1/4})² = 3.65 > 1.5.
    DoubleIntegratorStateSpace<1>::setVector(a, DoubleIntegratorVector<1>(-2.0, 0.0));
    DoubleIntegratorStateSpace<1>::setVector(b, DoubleIntegratorVector<1>(-1.5, 0.0));
    EXPECT_FALSE(space->path(a, b).withinLimits);
    EXPECT_FALSE(si->checkMotion(a, b));
    // The same move with r = 1 is feasible (|a| = 6·0.5/(6·0.5) = 1) and clear.
    auto gentle = std::make_shared<DoubleIntegratorStateSpace<1>>(limits<1>(), 1.0);
    auto si2 = std::make_shared<ob::SpaceInformation>(gentle);
    si2->setStateValidityChecker([&](const ob::State *s) {
        const auto x = DoubleIntegratorStateSpace<1>::vectorOf(s);
        return si2->satisfiesBounds(s) && !(x(0) >= 1.0 && x(0) <= 2.0);
    });
    si2->setMotionValidator(std::make_shared<DoubleIntegratorMotionValidator<1>>(si2.get()));
    si2->setup();
    EXPECT_TRUE(gentle->path(a, b).withinLimits);
    EXPECT_TRUE(si2->checkMotion(a, b));
    // Through the slab: both end states valid, the motion not; lastValid stops before p = 1.
    DoubleIntegratorStateSpace<1>::setVector(a, DoubleIntegratorVector<1>(0.0, 0.0));
    DoubleIntegratorStateSpace<1>::setVector(b, DoubleIntegratorVector<1>(3.0, 0.0));
    ASSERT_TRUE(si2->isValid(a) && si2->isValid(b));
    std::pair<ob::State *, double> last(si2->allocState(), -1.0);
    EXPECT_FALSE(si2->checkMotion(a, b, last));
    EXPECT_GT(last.second, 0.0);
    EXPECT_LT(DoubleIntegratorStateSpace<1>::vectorOf(last.first)(0), 1.0);
    si2->freeState(last.first);
    si->freeState(a);
    si->freeState(b);
    EXPECT_THROW(DoubleIntegratorMotionValidator<2>(si.get()), std::invalid_argument);
}

// SPDX-License-Identifier: BSD-3-Clause
// The distance memo of the SE(2) steering spaces (kinosteer/ompl/DistanceMemo.h) is exact:
// with it, distance() returns bit for bit what the solver returns without it, on the first
// call and on a repeat; a state changed in place is solved again (the key is the content);
// spaces with other parameters never share an entry; -0.0 and 0.0 are different keys;
// non-finite poses still throw, every time; and threads asking the same states concurrently
// each get the exact values.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "TestSeed.h"
#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"
#include "kinosteer/ompl/UnicycleSinusoidStateSpace.h"

namespace
{
    namespace ob = ompl::base;

    /// A space with the memo (the default) and an identical one without it.
    struct Twin
    {
        std::string name;
        std::shared_ptr<ob::StateSpace> memo, plain;
    };

    template <class S, class... Args>
    Twin twin(const std::string &name, Args... args)
    {
        auto a = std::make_shared<S>(args...), b = std::make_shared<S>(args...);
        ob::RealVectorBounds bounds(2);
        bounds.setLow(-20.0);
        bounds.setHigh(20.0);
        for (const auto &s : {a, b})
        {
            s->setBounds(bounds);
            s->setup();
        }
        EXPECT_TRUE(a->distanceMemo());
        b->setDistanceMemo(false);
        EXPECT_FALSE(b->distanceMemo());
        return {name, a, b};
    }

    std::vector<Twin> twins()
    {
        using namespace kinosteer;
        return {twin<DubinsStateSpace>("dubins", 1.5), twin<DubinsStateSpace>("dubins_symmetric", 1.5, true),
                twin<ReedsSheppStateSpace>("reeds_shepp", 2.0),
                twin<ReedsSheppStateSpace>("reeds_shepp_w0.5_c1", 1.0, ReedsSheppCost{0.5, 1.0}),
                twin<UnicycleSinusoidStateSpace>("unicycle", 1.0, 1.0)};
    }

    bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

    void setPose(ob::State *s, double x, double y, double yaw)
    {
        auto *se2 = s->as<ob::SE2StateSpace::StateType>();
        se2->setXY(x, y);
        se2->setYaw(yaw);
    }
}  // namespace

TEST(DistanceMemo, ExactOnFirstCallsAndRepeats)
{
    const std::uint64_t seed = kinosteer::test::seed(20261218);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const Twin &t : twins())
    {
        SCOPED_TRACE(t.name);
        const std::size_t n = kinosteer::test::scaled(20000);
        std::vector<ob::State *> a, b;
        for (std::size_t i = 0; i < n; ++i)
        {
            a.push_back(t.memo->allocState());
            b.push_back(t.memo->allocState());
            // Far pairs, near pairs (a repeat of a neighbour's question is the common hit).
            const double scale = i % 2 == 0 ? 15.0 : 0.5;
            setPose(a.back(), 15.0 * u(rng), 15.0 * u(rng), M_PI * u(rng));
            const auto *sa = a.back()->as<ob::SE2StateSpace::StateType>();
            setPose(b.back(), sa->getX() + scale * u(rng), sa->getY() + scale * u(rng), M_PI * u(rng));
        }
        for (int pass = 0; pass < 3; ++pass)
            for (std::size_t i = 0; i < n; ++i)
            {
                const double want = t.plain->distance(a[i], b[i]);
                const double got = t.memo->distance(a[i], b[i]);
                ASSERT_TRUE(sameBits(got, want)) << "pair " << i << " pass " << pass << ": " << got << " vs " << want
                                                 << " seed " << seed;
                // The other order is another key (Dubins is asymmetric).
                ASSERT_TRUE(sameBits(t.memo->distance(b[i], a[i]), t.plain->distance(b[i], a[i]))) << "pair " << i;
                // An immediate repeat (a hit).
                ASSERT_TRUE(sameBits(t.memo->distance(a[i], b[i]), want)) << "pair " << i;
            }
        for (std::size_t i = 0; i < n; ++i)
        {
            t.memo->freeState(a[i]);
            t.memo->freeState(b[i]);
        }
    }
}

TEST(DistanceMemo, KeysOnContentSpaceAndBits)
{
    auto twinA = twin<kinosteer::ReedsSheppStateSpace>("rs1", 1.0);
    auto twinB = twin<kinosteer::ReedsSheppStateSpace>("rs3", 3.0);
    ob::State *a = twinA.memo->allocState(), *b = twinA.memo->allocState();
    setPose(a, 0.0, 0.0, 0.0);
    setPose(b, 1.0, 2.0, 0.5);
    const double d1 = twinA.memo->distance(a, b);
    EXPECT_TRUE(sameBits(d1, twinA.plain->distance(a, b)));
    // The same state objects, changed in place: solved again.
    setPose(b, -3.0, 0.25, -2.0);
    EXPECT_TRUE(sameBits(twinA.memo->distance(a, b), twinA.plain->distance(a, b)));
    EXPECT_NE(twinA.memo->distance(a, b), d1);
    // Another space (ρ = 3) on the same poses: its own value, not the ρ = 1 entry.
    EXPECT_TRUE(sameBits(twinB.memo->distance(a, b), twinB.plain->distance(a, b)));
    EXPECT_NE(twinB.memo->distance(a, b), twinA.memo->distance(a, b));
    // -0.0 and 0.0: different keys, each the solver's value.
    setPose(a, -0.0, 0.0, -0.0);
    setPose(b, 0.0, -0.0, 0.0);
    EXPECT_TRUE(sameBits(twinA.memo->distance(a, b), twinA.plain->distance(a, b)));
    setPose(a, 0.0, 0.0, 0.0);
    EXPECT_TRUE(sameBits(twinA.memo->distance(a, b), twinA.plain->distance(a, b)));
    // A non-finite pose throws on every call, and no value is kept for it.
    setPose(b, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    EXPECT_THROW(twinA.memo->distance(a, b), std::invalid_argument);
    EXPECT_THROW(twinA.memo->distance(a, b), std::invalid_argument);
    setPose(b, 1.0, 2.0, 0.5);
    EXPECT_TRUE(sameBits(twinA.memo->distance(a, b), d1));
    twinA.memo->freeState(a);
    twinA.memo->freeState(b);
}

TEST(DistanceMemo, ThreadsEachGetExactValues)
{
    auto t = twin<kinosteer::DubinsStateSpace>("dubins", 1.0);
    const std::uint64_t seed = kinosteer::test::seed(99);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    const std::size_t n = kinosteer::test::scaled(2000);
    std::vector<ob::State *> states;
    std::vector<double> want;
    for (std::size_t i = 0; i < n; ++i)
    {
        states.push_back(t.memo->allocState());
        setPose(states.back(), u(rng), u(rng), u(rng) * 0.6);
    }
    for (std::size_t i = 0; i < n; ++i)
        want.push_back(t.plain->distance(states[i], states[(i * 7 + 1) % n]));
    std::vector<int> wrong(4, 0);
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k)
        threads.emplace_back([&, k] {
            for (int pass = 0; pass < 5; ++pass)
                for (std::size_t j = 0; j < n; ++j)
                {
                    const std::size_t i = (j * (k + 1) + static_cast<std::size_t>(pass)) % n;
                    if (!sameBits(t.memo->distance(states[i], states[(i * 7 + 1) % n]), want[i]))
                        ++wrong[static_cast<std::size_t>(k)];
                }
        });
    for (auto &th : threads)
        th.join();
    for (int k = 0; k < 4; ++k)
        EXPECT_EQ(wrong[static_cast<std::size_t>(k)], 0) << "thread " << k;
    for (ob::State *s : states)
        t.memo->freeState(s);
}

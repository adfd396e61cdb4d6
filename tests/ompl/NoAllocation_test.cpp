// SPDX-License-Identifier: BSD-3-Clause
// distance(), interpolate() and the raw solvers must not allocate: this program replaces
// the global operator new (plain and aligned) with counting ones and checks the count stays
// put. The distance memo allocates its table once per thread, on the first distance() call
// (DistanceMemo.h); that call is made before counting, and is itself checked to allocate once
// at most.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "CarCases.h"
#include "TestSeed.h"
#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"

namespace
{
    std::atomic<long> g_allocations{0};
}

void *operator new(std::size_t n)
{
    ++g_allocations;
    if (void *p = std::malloc(n ? n : 1))
        return p;
    throw std::bad_alloc();
}
void operator delete(void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }
void *operator new(std::size_t n, std::align_val_t a)
{
    ++g_allocations;
    const std::size_t align = static_cast<std::size_t>(a);
    if (void *p = std::aligned_alloc(align, (n + align - 1) / align * align))
        return p;
    throw std::bad_alloc();
}
void operator delete(void *p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void *p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace kinosteer;
namespace ob = ompl::base;

template <class Space>
void checkNoAllocation()
{
    auto space = std::make_shared<Space>(1.3);
    ob::RealVectorBounds b(2);
    b.setLow(-10);
    b.setHigh(10);
    space->setBounds(b);
    ob::ScopedState<ob::SE2StateSpace> s1(space), s2(space), out(space);
    std::mt19937_64 rng(test::seed(77));
    const auto pairs = test::structuredPairs(rng, 200, 1.3);
    const auto random = test::randomPairs(rng, 2000, 10.0);
    // The first distance() of this thread may allocate the memo's table, once.
    setPose(s1.get(), pairs.front().from);
    setPose(s2.get(), pairs.front().to);
    const long first = g_allocations.load();
    double sink = space->distance(s1.get(), s2.get());
    EXPECT_LE(g_allocations.load() - first, 1) << "the first distance() of a thread";
    const long before = g_allocations.load();
    for (const auto *set : {&pairs, &random})
        for (const auto &p : *set)
        {
            setPose(s1.get(), p.from);
            setPose(s2.get(), p.to);
            sink += space->distance(s1.get(), s2.get());
            space->interpolate(s1.get(), s2.get(), 0.3, out.get());
            sink += space->validSegmentCount(s1.get(), s2.get());
            const auto path = space->steering().solve(p.from, p.to);
            sink += space->steering().sample(p.from, path, 0.7).x;
        }
    EXPECT_EQ(g_allocations.load() - before, 0) << "heap allocations on the distance / interpolate paths";
    EXPECT_TRUE(std::isfinite(sink));
}

TEST(NoAllocation, Dubins) { checkNoAllocation<DubinsStateSpace>(); }
TEST(NoAllocation, ReedsShepp) { checkNoAllocation<ReedsSheppStateSpace>(); }

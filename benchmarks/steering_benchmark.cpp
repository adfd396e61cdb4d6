// SPDX-License-Identifier: BSD-3-Clause
// Dubins and Reeds–Shepp distance and interpolate, Kinosteer beside OMPL 1.5.2's own
// state spaces, on the same random pairs, in one binary. Prints the speed-up ratios after
// the Google Benchmark table.
//   ./steering_benchmark [--benchmark_out=steering.json --benchmark_out_format=json]

#include <benchmark/benchmark.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"

namespace ob = ompl::base;

namespace
{
    constexpr std::size_t kPairs = 4096;
    constexpr double kHalfWidth = 10.0;  // poses uniform in [−10, 10]² × [−π, π), ρ = 1

    /// The same pairs for every benchmark, as states of the given space.
    struct Pairs
    {
        std::vector<ob::State *> a, b;
        ob::StateSpacePtr space;

        explicit Pairs(const ob::StateSpacePtr &s) : space(s)
        {
            std::mt19937_64 rng(20261212);
            std::uniform_real_distribution<double> u(-kHalfWidth, kHalfWidth), th(-M_PI, M_PI);
            for (std::size_t i = 0; i < kPairs; ++i)
            {
                a.push_back(space->allocState());
                b.push_back(space->allocState());
                for (ob::State *st : {a.back(), b.back()})
                {
                    auto *se2 = st->as<ob::SE2StateSpace::StateType>();
                    se2->setXY(u(rng), u(rng));
                    se2->setYaw(th(rng));
                }
            }
        }
        ~Pairs()
        {
            for (std::size_t i = 0; i < kPairs; ++i)
            {
                space->freeState(a[i]);
                space->freeState(b[i]);
            }
        }
    };

    /// @p memo: keep Kinosteer's distance memo on. The rows time the solver, and their pairs
    /// repeat every 4096 calls, so the memo is off except in the `memo_miss` rows.
    template <class Space>
    ob::StateSpacePtr makeSpace(bool memo = false)
    {
        auto s = std::make_shared<Space>(1.0);
        ob::RealVectorBounds bounds(2);
        bounds.setLow(-kHalfWidth);
        bounds.setHigh(kHalfWidth);
        s->setBounds(bounds);
        if constexpr (std::is_base_of_v<kinosteer::DubinsStateSpace, Space> ||
                      std::is_base_of_v<kinosteer::ReedsSheppStateSpace, Space>)
            s->setDistanceMemo(memo);
        return s;
    }

    template <class Space>
    void Distance(benchmark::State &state)
    {
        Pairs pairs(makeSpace<Space>());
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(pairs.space->distance(pairs.a[i], pairs.b[i]));
            i = (i + 1) & (kPairs - 1);
        }
        state.SetItemsProcessed(state.iterations());
    }

    /// distance() with the memo on and a key it has never seen (one coordinate nudged by
    /// 1e-9 m each call): the memo's cost on a miss, beside the `kinosteer` row.
    template <class Space>
    void DistanceMemoMiss(benchmark::State &state)
    {
        Pairs pairs(makeSpace<Space>(true));
        std::size_t i = 0;
        double nudge = 1e-9;
        for (auto _ : state)
        {
            auto *se2 = pairs.a[i]->template as<ob::SE2StateSpace::StateType>();
            se2->setX(se2->getX() + nudge);
            benchmark::DoNotOptimize(pairs.space->distance(pairs.a[i], pairs.b[i]));
            i = (i + 1) & (kPairs - 1);
            if (i == 0)
                nudge = -nudge;
        }
        state.SetItemsProcessed(state.iterations());
    }

    /// distance() with the memo on, asked again the pair it was just asked (what RRT* does
    /// for each of its k neighbours): the memo's cost on a hit.
    template <class Space>
    void DistanceMemoHit(benchmark::State &state)
    {
        Pairs pairs(makeSpace<Space>(true));
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(pairs.space->distance(pairs.a[i], pairs.b[i]));
            i = (i + 1) & 63;  // 64 pairs: always in the memo after the first pass
        }
        state.SetItemsProcessed(state.iterations());
    }

    template <class Space>
    void Interpolate(benchmark::State &state)
    {
        Pairs pairs(makeSpace<Space>());
        ob::State *out = pairs.space->allocState();
        std::size_t i = 0;
        for (auto _ : state)
        {
            pairs.space->interpolate(pairs.a[i], pairs.b[i], 0.37, out);
            benchmark::DoNotOptimize(out);
            i = (i + 1) & (kPairs - 1);
        }
        pairs.space->freeState(out);
        state.SetItemsProcessed(state.iterations());
    }

    /// The raw solver, without OMPL's state types: what Kinosteer's math costs.
    template <class Steering>
    void Solve(benchmark::State &state)
    {
        const Steering steer(1.0);
        std::mt19937_64 rng(20261212);
        std::uniform_real_distribution<double> u(-kHalfWidth, kHalfWidth), th(-M_PI, M_PI);
        std::vector<kinosteer::Pose2> a(kPairs), b(kPairs);
        for (std::size_t k = 0; k < kPairs; ++k)
        {
            a[k] = {u(rng), u(rng), th(rng)};
            b[k] = {u(rng), u(rng), th(rng)};
        }
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(steer.distance(a[i], b[i]));
            i = (i + 1) & (kPairs - 1);
        }
        state.SetItemsProcessed(state.iterations());
    }

    /// Remembers each benchmark's time per iteration for the ratio table.
    class RatioReporter : public benchmark::ConsoleReporter
    {
    public:
        std::map<std::string, double> ns;
        void ReportRuns(const std::vector<Run> &runs) override
        {
            // CPU time: on this shared VM wall time includes other tenants' steal.
            // With --benchmark_repetitions the median aggregate is used.
            for (const Run &r : runs)
            {
                const bool single = r.run_type == Run::RT_Iteration && r.repetitions <= 1;
                const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
                if ((single || median) && r.iterations > 0)
                    ns[r.run_name.function_name] =
                        r.GetAdjustedCPUTime() * (r.time_unit == benchmark::kMicrosecond ? 1e3 : 1.0);
            }
            ConsoleReporter::ReportRuns(runs);
        }
    };
}  // namespace

BENCHMARK_TEMPLATE(Distance, ob::DubinsStateSpace)->Name("distance/dubins/ompl");
BENCHMARK_TEMPLATE(Distance, kinosteer::DubinsStateSpace)->Name("distance/dubins/kinosteer");
BENCHMARK_TEMPLATE(Distance, ob::ReedsSheppStateSpace)->Name("distance/reeds_shepp/ompl");
BENCHMARK_TEMPLATE(Distance, kinosteer::ReedsSheppStateSpace)->Name("distance/reeds_shepp/kinosteer");
BENCHMARK_TEMPLATE(DistanceMemoMiss, kinosteer::DubinsStateSpace)->Name("distance/dubins/kinosteer_memo_miss");
BENCHMARK_TEMPLATE(DistanceMemoMiss, kinosteer::ReedsSheppStateSpace)->Name("distance/reeds_shepp/kinosteer_memo_miss");
BENCHMARK_TEMPLATE(DistanceMemoHit, kinosteer::DubinsStateSpace)->Name("distance/dubins/kinosteer_memo_hit");
BENCHMARK_TEMPLATE(DistanceMemoHit, kinosteer::ReedsSheppStateSpace)->Name("distance/reeds_shepp/kinosteer_memo_hit");
BENCHMARK_TEMPLATE(Interpolate, ob::DubinsStateSpace)->Name("interpolate/dubins/ompl");
BENCHMARK_TEMPLATE(Interpolate, kinosteer::DubinsStateSpace)->Name("interpolate/dubins/kinosteer");
BENCHMARK_TEMPLATE(Interpolate, ob::ReedsSheppStateSpace)->Name("interpolate/reeds_shepp/ompl");
BENCHMARK_TEMPLATE(Interpolate, kinosteer::ReedsSheppStateSpace)->Name("interpolate/reeds_shepp/kinosteer");
BENCHMARK_TEMPLATE(Solve, kinosteer::DubinsSteering)->Name("solve/dubins/kinosteer_raw");
BENCHMARK_TEMPLATE(Solve, kinosteer::ReedsSheppSteering)->Name("solve/reeds_shepp/kinosteer_raw");

int main(int argc, char **argv)
{
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    std::printf("\nspeed-up of Kinosteer over OMPL 1.5.2 (same %zu random pairs, rho = 1):\n", kPairs);
    for (const char *what : {"distance/dubins", "distance/reeds_shepp", "interpolate/dubins", "interpolate/reeds_shepp"})
    {
        const std::string base(what);
        auto o = reporter.ns.find(base + "/ompl"), k = reporter.ns.find(base + "/kinosteer");
        if (o != reporter.ns.end() && k != reporter.ns.end())
            std::printf("  %-24s OMPL %8.1f ns   Kinosteer %7.1f ns (CPU)   ratio %5.1fx\n", what, o->second, k->second,
                        o->second / k->second);
    }
    benchmark::Shutdown();
    return 0;
}

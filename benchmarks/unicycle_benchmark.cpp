// SPDX-License-Identifier: BSD-3-Clause
// Sinusoidal unicycle steering: solve, closed-form trajectory sampling, arc length, phase
// recovery, OMPL adapter calls, and the LARC of the unicycle. OMPL's Dubins distance runs in
// the same binary as a yardstick for "one steering call".
//   unicycle_benchmark --benchmark_format=json

#include <benchmark/benchmark.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/control/SimpleSetup.h>

#include <memory>
#include <random>
#include <type_traits>
#include <vector>

#include "kinosteer/steering/Angle.h"
#include "kinosteer/analysis/ControlSystems.h"
#include "kinosteer/analysis/LieBracket.h"
#include "kinosteer/ompl/UnicycleControlSpace.h"
#include "kinosteer/ompl/UnicycleSinusoidPropagator.h"
#include "kinosteer/ompl/UnicycleSinusoidStateSpace.h"
#include "kinosteer/steering/UnicycleSinusoidSteering.h"

using namespace kinosteer;

namespace
{
    constexpr std::size_t kPairs = 4096;  // power of two: index with a mask

    struct Pairs
    {
        std::vector<Pose2> from, to;
        std::vector<double> fraction;
        Pairs()
        {
            std::mt19937_64 rng(20261212);
            std::uniform_real_distribution<double> p(-10, 10), a(-kPi, kPi), u(0, 1);
            for (std::size_t i = 0; i < kPairs; ++i)
            {
                from.push_back(Pose2{p(rng), p(rng), a(rng)});
                to.push_back(Pose2{p(rng), p(rng), a(rng)});
                fraction.push_back(u(rng));
            }
        }
    };

    const Pairs &pairs()
    {
        static const Pairs p;
        return p;
    }

    const UnicycleSinusoidSteering kSteering(1.0, 1.0);

    std::vector<SinusoidManeuver> maneuvers()
    {
        std::vector<SinusoidManeuver> m;
        for (std::size_t i = 0; i < kPairs; ++i)
            m.push_back(kSteering.solve(pairs().from[i], pairs().to[i]));
        return m;
    }

    void BM_SinusoidSolve(benchmark::State &state)
    {
        const Pairs &p = pairs();
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(kSteering.solve(p.from[i], p.to[i]));
            i = (i + 1) & (kPairs - 1);
        }
    }
    BENCHMARK(BM_SinusoidSolve);

    void BM_SinusoidPoseAt(benchmark::State &state)
    {
        const Pairs &p = pairs();
        const auto m = maneuvers();
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(kSteering.poseAt(p.from[i], m[i], p.fraction[i] * m[i].duration()));
            i = (i + 1) & (kPairs - 1);
        }
    }
    BENCHMARK(BM_SinusoidPoseAt);

    void BM_SinusoidInputsAt(benchmark::State &state)
    {
        const Pairs &p = pairs();
        const auto m = maneuvers();
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(kSteering.inputsAt(m[i], p.fraction[i] * m[i].duration()));
            i = (i + 1) & (kPairs - 1);
        }
    }
    BENCHMARK(BM_SinusoidInputsAt);

    /// A whole trajectory of 100 poses (what a motion validator or a plot needs).
    void BM_SinusoidSample100(benchmark::State &state)
    {
        const Pairs &p = pairs();
        const auto m = maneuvers();
        std::size_t i = 0;
        for (auto _ : state)
        {
            for (int k = 0; k < 100; ++k)
                benchmark::DoNotOptimize(kSteering.sample(p.from[i], m[i], k / 99.0));
            i = (i + 1) & (kPairs - 1);
        }
    }
    BENCHMARK(BM_SinusoidSample100);

    void BM_SinusoidLength(benchmark::State &state)
    {
        const auto m = maneuvers();
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(kSteering.length(m[i]));
            i = (i + 1) & (kPairs - 1);
        }
    }
    BENCHMARK(BM_SinusoidLength);

    void BM_SinusoidTimeOf(benchmark::State &state)
    {
        const Pairs &p = pairs();
        const auto m = maneuvers();
        std::vector<Pose2> on;
        for (std::size_t i = 0; i < kPairs; ++i)
            on.push_back(kSteering.poseAt(p.from[i], m[i], p.fraction[i] * m[i].duration()));
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(kSteering.timeOf(p.from[i], m[i], on[i]));
            i = (i + 1) & (kPairs - 1);
        }
    }
    BENCHMARK(BM_SinusoidTimeOf);

    template <class Space>
    void distanceLoop(benchmark::State &state, const std::shared_ptr<Space> &space)
    {
        // The solver's time: the pairs repeat, so the distance memo would answer them.
        if constexpr (std::is_base_of_v<kinosteer::SE2SteeringStateSpace<kinosteer::UnicycleSinusoidSteering>, Space>)
            space->setDistanceMemo(false);
        const Pairs &p = pairs();
        std::vector<ompl::base::State *> a, b;
        for (std::size_t i = 0; i < kPairs; ++i)
        {
            a.push_back(space->allocState());
            b.push_back(space->allocState());
            setPose(a.back(), p.from[i]);
            setPose(b.back(), p.to[i]);
        }
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(space->distance(a[i], b[i]));
            i = (i + 1) & (kPairs - 1);
        }
        for (std::size_t k = 0; k < kPairs; ++k)
        {
            space->freeState(a[k]);
            space->freeState(b[k]);
        }
    }

    void BM_StateSpaceDistance(benchmark::State &state)
    {
        distanceLoop(state, std::make_shared<UnicycleSinusoidStateSpace>(1.0, 1.0));
    }
    BENCHMARK(BM_StateSpaceDistance);

    void BM_OmplDubinsDistance(benchmark::State &state)
    {
        distanceLoop(state, std::make_shared<ompl::base::DubinsStateSpace>(1.0));
    }
    BENCHMARK(BM_OmplDubinsDistance);

    void BM_StateSpaceInterpolate(benchmark::State &state)
    {
        auto space = std::make_shared<UnicycleSinusoidStateSpace>(1.0, 1.0);
        const Pairs &p = pairs();
        ompl::base::ScopedState<> a(space), b(space), out(space);
        std::size_t i = 0;
        for (auto _ : state)
        {
            setPose(a.get(), p.from[i]);
            setPose(b.get(), p.to[i]);
            space->interpolate(a.get(), b.get(), p.fraction[i], out.get());
            benchmark::DoNotOptimize(out.get());
            i = (i + 1) & (kPairs - 1);
        }
    }
    BENCHMARK(BM_StateSpaceInterpolate);

    /// One propagation step of a steered control (phase recovery + closed form).
    void BM_PropagateSteeredStep(benchmark::State &state)
    {
        auto space = std::make_shared<UnicycleSinusoidStateSpace>(1.0, 1.0);
        ompl::base::RealVectorBounds bounds(2);
        bounds.setLow(-10);
        bounds.setHigh(10);
        space->setBounds(bounds);
        auto controls = std::make_shared<UnicycleControlSpace>(space);
        auto si = std::make_shared<ompl::control::SpaceInformation>(space, controls);
        UnicycleSinusoidPropagator prop(si);
        const Pairs &p = pairs();
        const auto m = maneuvers();
        std::vector<ompl::control::Control *> c;
        for (std::size_t i = 0; i < kPairs; ++i)
        {
            c.push_back(controls->allocControl());
            controls->setManeuver(c.back(), p.from[i], m[i]);
        }
        ompl::base::ScopedState<> s(space), out(space);
        std::size_t i = 0;
        for (auto _ : state)
        {
            setPose(s.get(), kSteering.poseAt(p.from[i], m[i], p.fraction[i] * m[i].duration()));
            prop.propagate(s.get(), c[i], 0.05, out.get());
            benchmark::DoNotOptimize(out.get());
            i = (i + 1) & (kPairs - 1);
        }
        for (auto *x : c)
            controls->freeControl(x);
    }
    BENCHMARK(BM_PropagateSteeredStep);

    /// The LARC of the unicycle at one state, depth 3 (basis built once).
    void BM_LarcUnicycle(benchmark::State &state)
    {
        const lie::ControlSystem sys = lie::controlSystem("unicycle");
        const auto basis = lie::bracketBasis(sys.fields, 3);
        Eigen::VectorXd x(3);
        x << 1.0, 2.0, 0.5;
        for (auto _ : state)
            benchmark::DoNotOptimize(lie::analyzeLarc(basis, x).rank.rank);
    }
    BENCHMARK(BM_LarcUnicycle);

    /// The LARC of the kinematic car at one state, depth 4 (8 brackets, nested duals).
    void BM_LarcKinematicCar(benchmark::State &state)
    {
        const lie::ControlSystem sys = lie::controlSystem("kinematic_car");
        const auto basis = lie::bracketBasis(sys.fields, 4);
        Eigen::VectorXd x(4);
        x << 1.0, 2.0, 0.3, 0.4;
        for (auto _ : state)
            benchmark::DoNotOptimize(lie::analyzeLarc(basis, x).rank.rank);
    }
    BENCHMARK(BM_LarcKinematicCar);
}  // namespace

BENCHMARK_MAIN();

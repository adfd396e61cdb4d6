// SPDX-License-Identifier: BSD-3-Clause
// Double integrator: fixed-final-state connection (the quartic solve), the OMPL distance and
// interpolate built on it, and the LQR-steered extension of control planners.
//   build-*/benchmarks/double_integrator_benchmark --benchmark_format=json

#include <benchmark/benchmark.h>

#include <ompl/control/SpaceInformation.h>

#include <array>
#include <random>
#include <vector>

#include "kinosteer/ompl/DoubleIntegratorPropagator.h"
#include "kinosteer/ompl/DoubleIntegratorStateSpace.h"
#include "kinosteer/steering/FixedFinalStateSteering.h"
#include "kinosteer/ompl/LqrDoubleIntegratorStateSpace.h"

using namespace kinosteer;

namespace
{
    constexpr std::size_t kPairs = 4096;

    template <int D>
    DoubleIntegratorLimits<D> limits()
    {
        return DoubleIntegratorLimits<D>::box(-10.0, 10.0, 2.0, 1.0);
    }

    template <int D>
    std::vector<DoubleIntegratorVector<D>> randomStates(std::size_t n, unsigned seed)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> p(-10.0, 10.0), v(-2.0, 2.0);
        std::vector<DoubleIntegratorVector<D>> out(n);
        for (auto &x : out)
            for (int i = 0; i < D; ++i)
            {
                x(i) = p(rng);
                x(D + i) = v(rng);
            }
        return out;
    }

    template <int D>
    void BM_FixedFinalStateSolve(benchmark::State &state)
    {
        const FixedFinalStateSteering<D> steering(limits<D>(), 1.0);
        const auto a = randomStates<D>(kPairs, 1), b = randomStates<D>(kPairs, 2);
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(steering.solve(a[i], b[i]));
            i = (i + 1) & (kPairs - 1);
        }
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK_TEMPLATE(BM_FixedFinalStateSolve, 1);
    BENCHMARK_TEMPLATE(BM_FixedFinalStateSolve, 2);
    BENCHMARK_TEMPLATE(BM_FixedFinalStateSolve, 3);

    /// The quartic root finder alone (the connection's kernel).
    void BM_DepressedQuartic(benchmark::State &state)
    {
        const FixedFinalStateSteering<2> steering(limits<2>(), 1.0);
        const auto a = randomStates<2>(kPairs, 1), b = randomStates<2>(kPairs, 2);
        std::vector<std::array<double, 3>> coeff(kPairs);
        for (std::size_t k = 0; k < kPairs; ++k)
            steering.costCoefficients(a[k], b[k], coeff[k][0], coeff[k][1], coeff[k][2]);
        std::size_t i = 0;
        double roots[4];
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(solveDepressedQuartic(-coeff[i][0], 2.0 * coeff[i][1], -3.0 * coeff[i][2], roots));
            benchmark::ClobberMemory();
            i = (i + 1) & (kPairs - 1);
        }
    }
    BENCHMARK(BM_DepressedQuartic);

    template <bool Interpolate>
    void BM_StateSpace2D(benchmark::State &state)
    {
        auto space = std::make_shared<DoubleIntegratorStateSpace<2>>(limits<2>(), 1.0);
        space->setup();
        const auto a = randomStates<2>(kPairs, 1), b = randomStates<2>(kPairs, 2);
        std::vector<ompl::base::State *> sa(kPairs), sb(kPairs);
        for (std::size_t k = 0; k < kPairs; ++k)
        {
            sa[k] = space->allocState();
            sb[k] = space->allocState();
            DoubleIntegratorStateSpace<2>::setVector(sa[k], a[k]);
            DoubleIntegratorStateSpace<2>::setVector(sb[k], b[k]);
        }
        ompl::base::State *out = space->allocState();
        std::size_t i = 0;
        for (auto _ : state)
        {
            if (Interpolate)
                space->interpolate(sa[i], sb[i], 0.37, out);
            else
                benchmark::DoNotOptimize(space->distance(sa[i], sb[i]));
            benchmark::ClobberMemory();
            i = (i + 1) & (kPairs - 1);
        }
        for (std::size_t k = 0; k < kPairs; ++k)
        {
            space->freeState(sa[k]);
            space->freeState(sb[k]);
        }
        space->freeState(out);
    }
    BENCHMARK_TEMPLATE(BM_StateSpace2D, false)->Name("BM_DoubleIntegratorStateSpace2D_distance");
    BENCHMARK_TEMPLATE(BM_StateSpace2D, true)->Name("BM_DoubleIntegratorStateSpace2D_interpolate");

    /// One extension of control::RRT through OMPL's SteeredControlSampler: steer() (the
    /// LQR piece, best of 10 whole steps) plus propagateWhileValid over its steps.
    void BM_SteeredExtension2D(benchmark::State &state)
    {
        namespace oc = ompl::control;
        const auto steering = LqrSteering<2>::withWeights(limits<2>());
        auto space = std::make_shared<LqrDoubleIntegratorStateSpace<2>>(steering);
        auto si = std::make_shared<oc::SpaceInformation>(space, doubleIntegratorControlSpace<2>(space, 1.0));
        auto prop = std::make_shared<DoubleIntegratorPropagator<2>>(si, steering, 10);
        si->setStatePropagator(prop);
        si->setPropagationStepSize(0.1);
        si->setMinMaxControlDuration(1, 10);
        si->setStateValidityChecker([](const ompl::base::State *) { return true; });
        si->setup();
        const auto sampler = si->allocDirectedControlSampler();
        const auto a = randomStates<2>(kPairs, 1), b = randomStates<2>(kPairs, 2);
        std::vector<ompl::base::State *> sa(kPairs), sb(kPairs);
        for (std::size_t k = 0; k < kPairs; ++k)
        {
            sa[k] = si->allocState();
            sb[k] = si->allocState();
            Eigen::Map<DoubleIntegratorVector<2>>(sa[k]->as<ompl::base::RealVectorStateSpace::StateType>()->values) = a[k];
            Eigen::Map<DoubleIntegratorVector<2>>(sb[k]->as<ompl::base::RealVectorStateSpace::StateType>()->values) = b[k];
        }
        ompl::base::State *dest = si->allocState();
        oc::Control *c = si->allocControl();
        std::size_t i = 0;
        for (auto _ : state)
        {
            si->copyState(dest, sb[i]);
            benchmark::DoNotOptimize(sampler->sampleTo(c, sa[i], dest));
            i = (i + 1) & (kPairs - 1);
        }
        for (std::size_t k = 0; k < kPairs; ++k)
        {
            si->freeState(sa[k]);
            si->freeState(sb[k]);
        }
        si->freeState(dest);
        si->freeControl(c);
    }
    BENCHMARK(BM_SteeredExtension2D);

    /// steer() alone (the LQR piece), without propagation.
    void BM_LqrSteerPiece2D(benchmark::State &state)
    {
        const auto steering = LqrSteering<2>::withWeights(limits<2>());
        const auto a = randomStates<2>(kPairs, 1), b = randomStates<2>(kPairs, 2);
        std::size_t i = 0;
        Eigen::Vector2d u;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(steering.steerPiece(a[i], b[i], 0.1, 10, u));
            benchmark::DoNotOptimize(u);
            i = (i + 1) & (kPairs - 1);
        }
    }
    BENCHMARK(BM_LqrSteerPiece2D);
}  // namespace

BENCHMARK_MAIN();

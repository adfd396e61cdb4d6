// SPDX-License-Identifier: BSD-3-Clause
// Continuous algebraic Riccati equation: the full solveCare() (checks, sign function,
// Newton–Kleinman refinement, extended-precision residual) for n = 2, 4 and 10.
//   build-*/benchmarks/riccati_benchmark --benchmark_format=json

#include <benchmark/benchmark.h>

#include <random>

#include "kinosteer/analysis/Riccati.h"

using namespace kinosteer::analysis;

namespace
{
    /// d-axis double integrator (n = 2d, m = d), Q = I, R = I.
    void BM_SolveCareDoubleIntegrator(benchmark::State &state)
    {
        const int d = static_cast<int>(state.range(0));
        const int n = 2 * d;
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, d);
        A.topRightCorner(d, d).setIdentity();
        B.bottomRows(d).setIdentity();
        const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(n, n), R = Eigen::MatrixXd::Identity(d, d);
        for (auto _ : state)
            benchmark::DoNotOptimize(solveCare(A, B, Q, R));
        state.SetLabel("n = " + std::to_string(n));
    }
    BENCHMARK(BM_SolveCareDoubleIntegrator)->Arg(1)->Arg(2)->Arg(5)->Unit(benchmark::kMicrosecond);

    /// A random well-conditioned system: A N(0, 1/n), B n×2 N(0, 1), Q = I, R = I.
    void BM_SolveCareRandom(benchmark::State &state)
    {
        const int n = static_cast<int>(state.range(0));
        std::mt19937_64 rng(7);
        std::normal_distribution<double> g(0.0, 1.0);
        Eigen::MatrixXd A(n, n), B(n, 2);
        for (int i = 0; i < n; ++i)
        {
            for (int j = 0; j < n; ++j)
                A(i, j) = g(rng) / std::sqrt(static_cast<double>(n));
            B(i, 0) = g(rng);
            B(i, 1) = g(rng);
        }
        const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(n, n), R = Eigen::MatrixXd::Identity(2, 2);
        for (auto _ : state)
            benchmark::DoNotOptimize(solveCare(A, B, Q, R));
        state.SetLabel("n = " + std::to_string(n));
    }
    BENCHMARK(BM_SolveCareRandom)->Arg(4)->Arg(10)->Unit(benchmark::kMicrosecond);

    /// The Lyapunov solve (Bartels–Stewart, complex Schur) inside each Newton step.
    void BM_SolveLyapunov(benchmark::State &state)
    {
        const int n = static_cast<int>(state.range(0));
        Eigen::MatrixXd A = -Eigen::MatrixXd::Identity(n, n);
        for (int i = 0; i + 1 < n; ++i)
            A(i, i + 1) = 1.0;
        const Eigen::MatrixXd C = Eigen::MatrixXd::Identity(n, n);
        for (auto _ : state)
            benchmark::DoNotOptimize(solveLyapunov(A, C));
    }
    BENCHMARK(BM_SolveLyapunov)->Arg(4)->Arg(10)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();

// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "TestSeed.h"
#include "kinosteer/analysis/DoubleIntegratorHjb.h"
#include "kinosteer/analysis/HjbGridSolver.h"

using namespace kinosteer::analysis;

namespace
{
    /// Mean |V_h − V| over the 41×41 lattice of [−1, 1]² (the same points at every resolution).
    template <class Exact>
    double meanError(const HjbGridSolver &s, Exact exact, double *meanExact = nullptr)
    {
        double err = 0.0, ref = 0.0;
        int n = 0;
        for (int i = 0; i <= 40; ++i)
            for (int j = 0; j <= 40; ++j)
            {
                const Eigen::Vector2d x(-1.0 + 0.05 * i, -1.0 + 0.05 * j);
                err += std::fabs(s.value(x) - exact(x));
                ref += exact(x);
                ++n;
            }
        if (meanExact)
            *meanExact = ref / n;
        return err / n;
    }

    double minTime(const Eigen::Vector2d &x) { return minimumTimeToOrigin(x(0), x(1)); }

    /// Simulates the bang-bang law exactly: u = −sign(s) until the switching curve, then
    /// the opposite control for the rest of the closed-form time T.
    Eigen::Vector2d simulateBangBang(Eigen::Vector2d z, double T)
    {
        const double s = z(0) + 0.5 * z(1) * std::fabs(z(1));
        const double u = s > 0 ? -1.0 : 1.0;
        // Along u, x − v²/(2u) is constant (= E); the curve is reached at v_s with
        // x = −v_s|v_s|/2, i.e. v_s = u·√(−u·E)... for u = −1: v_s = −√E, for u = +1: v_s = √(−E).
        const double E = z(0) - 0.5 * z(1) * z(1) / u;
        const double vSwitch = u * std::sqrt(std::max(-u * E, 0.0));
        const double t1 = (vSwitch - z(1)) / u;
        z = Eigen::Vector2d(z(0) + z(1) * t1 + 0.5 * u * t1 * t1, z(1) + u * t1);
        const double t2 = T - t1;
        return Eigen::Vector2d(z(0) + z(1) * t2 - 0.5 * u * t2 * t2, z(1) - u * t2);
    }
}  // namespace

TEST(HjbGridSolver, MinimumTimeClosedForm)
{
    EXPECT_NEAR(minimumTimeToOrigin(1.0, 0.0), 2.0, 1e-15);
    EXPECT_NEAR(minimumTimeToOrigin(0.0, 1.0), 1.0 + std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(minimumTimeToOrigin(-1.0, 0.0), 2.0, 1e-15);
    EXPECT_NEAR(minimumTimeToOrigin(0.0, -1.0), 1.0 + std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(minimumTimeToOrigin(0.5, -1.0), 1.0, 1e-15);  // on the switching curve: brake only
    EXPECT_EQ(minimumTimeToOrigin(0.0, 0.0), 0.0);
    // Scaling: T_a(x, v) = T_1(x, v/√a)·... checked through a = 4: T(1, 0) = 2·√(1/4) = 1.
    EXPECT_NEAR(minimumTimeToOrigin(1.0, 0.0, 4.0), 1.0, 1e-15);
    EXPECT_THROW(minimumTimeToOrigin(1.0, 0.0, 0.0), std::invalid_argument);

    // The bang-bang law with one switch reaches the origin exactly in the closed-form time.
    std::mt19937_64 rng(kinosteer::test::seed(61));
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int k = 0; k < 2000; ++k)
    {
        const Eigen::Vector2d z(u(rng), u(rng));
        const double T = minimumTimeToOrigin(z(0), z(1));
        const Eigen::Vector2d end = simulateBangBang(z, T);
        ASSERT_NEAR(end.norm(), 0.0, 1e-12) << z.transpose();
    }
}

TEST(HjbGridSolver, MinimumTimeErrorFallsWithRefinement)
{
    double previous = std::numeric_limits<double>::infinity();
    for (int n : {17, 33, 65, 129})
    {
        HjbOptions o;
        o.tolerance = 1e-8;
        HjbGridSolver s(minimumTimeDoubleIntegrator(), doubleIntegratorGrid(n), o);
        const HjbReport r = s.solve();
        EXPECT_TRUE(r.converged) << n;
        const double e = meanError(s, minTime);
        std::cout << "[ info     ] nodes " << n << "², sweeps " << r.sweeps << ", mean |T_h − T| on [−1,1]² " << e
                  << "\n";
        EXPECT_LT(e, previous) << "no improvement at " << n << " nodes";
        previous = e;
        if (n == 129)
        {
            // First order: ~0.009 at h = 1/32 (measured 0.0091).
            EXPECT_LT(e, 0.012);
            EXPECT_NEAR(s.value(Eigen::Vector2d(1.0, 0.0)), 2.0, 1e-3);
            EXPECT_NEAR(s.value(Eigen::Vector2d(0.0, 1.0)), 1.0 + std::sqrt(2.0), 2e-3);
            // The optimal feedback from (1, 0) reaches the origin in about T = 2.
            double t = 0.0;
            const auto path = s.trajectory(Eigen::Vector2d(1.0, 0.0), 10.0, 2.0 * s.grid().spacing(0), &t);
            EXPECT_NEAR(t, 2.0, 0.1);
            EXPECT_LE(path.back().norm(), 2.0 * s.grid().spacing(0) + 1e-12);
        }
    }
}

TEST(HjbGridSolver, LqrValueRecoveredOnTheSameGrid)
{
    const double r3 = std::sqrt(3.0);
    Eigen::Matrix2d P;
    P << r3, 1, 1, r3;  // CARE of Q = I, R = 1
    auto exact = [&](const Eigen::Vector2d &x) { return x.dot(P * x); };
    double previous = std::numeric_limits<double>::infinity();
    for (int n : {17, 33, 65})
    {
        HjbOptions o;
        o.tolerance = 1e-8;
        HjbGridSolver s(lqrDoubleIntegrator(Eigen::Matrix2d::Identity(), 1.0, 6.0), doubleIntegratorGrid(n), o);
        EXPECT_TRUE(s.solve().converged);
        double meanV = 0.0;
        const double e = meanError(s, exact, &meanV);
        std::cout << "[ info     ] nodes " << n << "², mean |V_h − xᵀPx| / mean xᵀPx = " << e / meanV << "\n";
        EXPECT_LT(e, previous);
        previous = e;
        if (n == 65)
        {
            EXPECT_LT(e / meanV, 0.03);  // measured 0.027
        }
    }
}

TEST(HjbGridSolver, WritesSvgHeatMapWithTrajectory)
{
    HjbOptions o;
    o.tolerance = 1e-8;
    HjbGridSolver s(minimumTimeDoubleIntegrator(), doubleIntegratorGrid(33), o);
    s.solve();
    const auto path = s.trajectory(Eigen::Vector2d(1.0, 0.0), 10.0, 0.25);
    ASSERT_GT(path.size(), 5u);
    const std::string file = ::testing::TempDir() + "hjb_test.svg";
    s.writeSvg(file, path, 4.0, 40);
    std::ifstream in(file);
    std::stringstream buf;
    buf << in.rdbuf();
    const std::string svg = buf.str();
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    EXPECT_NE(svg.find("<polyline"), std::string::npos);
    std::size_t rects = 0;
    for (std::size_t at = svg.find("<rect"); at != std::string::npos; at = svg.find("<rect", at + 1))
        ++rects;
    EXPECT_EQ(rects, 33u * 33u);
    std::remove(file.c_str());
    EXPECT_THROW(s.writeSvg("/nonexistent-dir/x.svg", path, 4.0), std::runtime_error);
}

TEST(HjbGridSolver, RejectsBadSetup)
{
    EXPECT_THROW(HjbGridSolver(minimumTimeDoubleIntegrator(), doubleIntegratorGrid(2)), std::invalid_argument);
    // Even node count: the origin is not a node.
    EXPECT_THROW(HjbGridSolver(minimumTimeDoubleIntegrator(), doubleIntegratorGrid(20)), std::invalid_argument);
    HjbProblem p = minimumTimeDoubleIntegrator();
    p.flow = nullptr;
    EXPECT_THROW(HjbGridSolver(p, doubleIntegratorGrid(11)), std::invalid_argument);
    EXPECT_THROW(minimumTimeDoubleIntegrator(-1.0), std::invalid_argument);
    EXPECT_THROW(lqrDoubleIntegrator(Eigen::Matrix2d::Identity(), 0.0, 1.0), std::invalid_argument);
}

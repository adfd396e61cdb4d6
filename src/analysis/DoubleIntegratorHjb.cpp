// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/analysis/DoubleIntegratorHjb.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kinosteer::analysis
{
    double minimumTimeToOrigin(double x, double v, double aMax)
    {
        if (!(aMax > 0.0) || !std::isfinite(aMax))
            throw std::invalid_argument("aMax must be positive and finite (got " + std::to_string(aMax) + ")");
        if (!std::isfinite(x) || !std::isfinite(v))
            throw std::invalid_argument("minimumTimeToOrigin: state must be finite");
        const double s = x + v * std::fabs(v) / (2.0 * aMax);
        if (s > 0.0)
            return (v + 2.0 * std::sqrt(aMax * x + 0.5 * v * v)) / aMax;
        if (s < 0.0)
            return (-v + 2.0 * std::sqrt(-aMax * x + 0.5 * v * v)) / aMax;
        return std::fabs(v) / aMax;
    }

    namespace
    {
        Eigen::Vector2d flowDoubleIntegrator(const Eigen::Vector2d &z, double u, double dt)
        {
            return Eigen::Vector2d(z(0) + z(1) * dt + 0.5 * u * dt * dt, z(1) + u * dt);
        }
        double speedDoubleIntegrator(const Eigen::Vector2d &z, double u)
        {
            return std::max(std::fabs(z(1)), std::fabs(u));
        }
    }  // namespace

    HjbProblem minimumTimeDoubleIntegrator(double aMax)
    {
        if (!(aMax > 0.0) || !std::isfinite(aMax))
            throw std::invalid_argument("aMax must be positive and finite (got " + std::to_string(aMax) + ")");
        HjbProblem p;
        p.flow = flowDoubleIntegrator;
        p.speed = speedDoubleIntegrator;
        p.runningCost = [](const Eigen::Vector2d &, double) { return 1.0; };
        p.arcCost = [](const Eigen::Vector2d &, double, double t) { return t; };
        p.uMin = -aMax;
        p.uMax = aMax;
        p.controlSamples = 2;
        p.refineControl = false;
        // Arcs long enough to cross the grid: optimal controls are bang-bang with one switch.
        p.maxArcSteps = 1 << 20;
        p.name = "minimum-time double integrator";
        return p;
    }

    HjbProblem lqrDoubleIntegrator(const Eigen::Matrix2d &Q, double r, double uMax)
    {
        if (std::fabs(Q(0, 1) - Q(1, 0)) > 1e-12 * Q.cwiseAbs().maxCoeff())
            throw std::invalid_argument("Q must be symmetric");
        if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(Q).eigenvalues()(0) < 0.0)
            throw std::invalid_argument("Q must be positive semidefinite");
        if (!(r > 0.0))
            throw std::invalid_argument("r must be positive (got " + std::to_string(r) + ")");
        if (!(uMax > 0.0))
            throw std::invalid_argument("uMax must be positive (got " + std::to_string(uMax) + ")");
        HjbProblem p;
        p.flow = flowDoubleIntegrator;
        p.speed = speedDoubleIntegrator;
        p.runningCost = [Q, r](const Eigen::Vector2d &z, double u) { return z.dot(Q * z) + r * u * u; };
        p.uMin = -uMax;
        p.uMax = uMax;
        p.controlSamples = 25;
        p.refineControl = true;
        p.name = "LQR double integrator";
        return p;
    }

    HjbGrid doubleIntegratorGrid(int nodesPerAxis)
    {
        HjbGrid g;
        g.low = Eigen::Vector2d(-2.0, -2.0);
        g.high = Eigen::Vector2d(2.0, 2.0);
        g.nodes[0] = g.nodes[1] = nodesPerAxis;
        return g;
    }
}  // namespace kinosteer::analysis

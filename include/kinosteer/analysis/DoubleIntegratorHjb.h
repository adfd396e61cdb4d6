// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file DoubleIntegratorHjb.h
/// The one-axis double integrator ẋ = v, v̇ = u as a 2-D HJB problem: minimum time with
/// |u| ≤ a_max (the validated case, with its closed-form time-to-go) and infinite-horizon
/// LQR, whose value xᵀPx the grid solver recovers.

#include <Eigen/Core>

#include "kinosteer/analysis/HjbGridSolver.h"

namespace kinosteer::analysis
{
    /// Closed-form minimum time to bring (x, v) to the origin with |u| ≤ aMax
    /// (bang-bang, one switch on the curve x = −v|v|/(2·aMax)):
    /// s = x + v|v|/(2a); s > 0: T = (v + 2√(a·x + v²/2))/a;
    /// s < 0: T = (−v + 2√(−a·x + v²/2))/a; s = 0: T = |v|/a.
    /// Units: x in m, v in m/s, aMax in m/s², T in s. T(1, 0) = 2, T(0, 1) = 1 + √2 for a = 1.
    /// @throws std::invalid_argument when aMax ≤ 0 or an argument is not finite.
    double minimumTimeToOrigin(double x, double v, double aMax = 1.0);

    /// The minimum-time problem: flow exact for constant u (x + vΔt + uΔt²/2, v + uΔt),
    /// ℓ = 1, controls {−aMax, aMax}, target the origin.
    /// @throws std::invalid_argument when aMax ≤ 0.
    HjbProblem minimumTimeDoubleIntegrator(double aMax = 1.0);

    /// The LQR problem ℓ = zᵀQz + r·u², z = (x, v), u ∈ [−uMax, uMax] (choose uMax above
    /// ‖K‖·|z| on the grid so the bound is inactive), refined continuous control, target
    /// the origin. Its value is zᵀPz with P from solveCare().
    /// @throws std::invalid_argument when Q is not symmetric PSD, r ≤ 0 or uMax ≤ 0.
    HjbProblem lqrDoubleIntegrator(const Eigen::Matrix2d &Q, double r, double uMax);

    /// The default grid of the validation: [−2, 2]², which contains every minimum-time
    /// trajectory from [−1, 1]² (they stay within |x| ≤ 1.5, |v| ≤ 1.23).
    HjbGrid doubleIntegratorGrid(int nodesPerAxis);
}  // namespace kinosteer::analysis

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Quartic.h
/// The quartic kernels of the fixed-final-state double-integrator connection, both
/// allocation-free:
///  - solveDepressedQuartic(): real roots of a general depressed quartic (Ferrari's
///    factorization with the resolvent cubic solved for s² directly, Newton-polished);
///  - minimizeFreeTimeCost(): the optimal arrival time τ* of the connection, found on
///    proven monotone brackets of the cost quartic (what FixedFinalStateSteering uses).

namespace kinosteer
{
    /// Finds the real roots of x⁴ + p·x² + q·x + r = 0 and writes them (ascending, each
    /// polished by Newton steps on the quartic) to @p roots. Inputs must be finite.
    ///
    /// Precision: a root of multiplicity one is returned with the accuracy its condition
    /// allows (a residual of a few ulps of the largest term x⁴, |p|x², |q·x|, |r|), also
    /// when q is tiny against p and r (the resolvent is solved for z = s², whose small
    /// root q²/(p² − 4r) is kept to full relative precision). Roots closer than ~√ε of the
    /// coefficient scale are ill-conditioned: such a pair may come back as a double root
    /// (reported twice), and a complex pair within rounding of the real axis may come back
    /// as a real double root; every other real root is found.
    /// @return the number of roots written (0–4).
    int solveDepressedQuartic(double p, double q, double r, double roots[4]);

    /// The minimum over τ > 0 of c(τ) = τ + α/τ − β/τ² + γ/τ³ and where it is attained.
    struct FreeTimeCostMinimum
    {
        double tau;   ///< the minimizer τ*, a root of τ⁴ − α·τ² + 2β·τ − 3γ
        double cost;  ///< c(τ*)
    };

    /// Minimizes the free-final-time cost c(τ) = τ + α/τ − β/τ² + γ/τ³ of a
    /// double-integrator connection (Webb & van den Berg 2013; see FixedFinalStateSteering.h
    /// for α, β, γ). Stationary points are the positive roots of
    /// f(τ) = τ⁴ − α·τ² + 2β·τ − 3γ = τ⁴·c′(τ).
    ///
    /// Method (no closed form, so nothing to lose to cancellation): with α, γ ≥ 0, f(0) ≤ 0
    /// and f″ = 12τ² − 2α changes sign once, at τᵢ = √(α/6). A local minimum of c is a
    /// root where f goes from − to +; there are at most two: one on the concave part
    /// (0, τᵢ] (only when β > 0) and one on the convex part beyond τᵢ. Each is reached by
    /// Newton's method from the side where Fourier's condition f·f″ > 0 holds (from 0 on
    /// the concave part, from an upper bound on the convex part), so the iterates are
    /// monotone and cannot jump to another root; they stop when a step no longer moves
    /// them forward. The two candidates are compared by cost.
    ///
    /// Precision guarantee: τ* is a root of f to rounding (the last Newton correction
    /// changed sign or vanished, so |f(τ*)| is within a few ulps of max(τ*⁴, α·τ*², |β|·τ*,
    /// γ)), and c(τ*) is the global minimum over τ > 0 up to the rounding of c itself.
    /// Inputs should be O(1)-scaled (FixedFinalStateSteering scales by a power of two).
    /// @pre α ≥ 0, γ ≥ 0, all finite, α + γ > 0 (distinct states). Never throws; for
    ///      α = β = γ = 0 it returns τ* = 0, c = 0.
    FreeTimeCostMinimum minimizeFreeTimeCost(double alpha, double beta, double gamma);
}  // namespace kinosteer

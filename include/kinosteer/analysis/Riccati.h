// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Riccati.h
/// The continuous algebraic Riccati equation (CARE) of the infinite-horizon LQR problem
///   minimise ∫₀^∞ (xᵀQx + uᵀRu) dt  subject to  ẋ = Ax + Bu,
/// whose value is x₀ᵀPx₀ with P the stabilizing solution of
/// @f[ A^T P + P A - P B R^{-1} B^T P + Q = 0, @f]
/// and whose optimal feedback is u = −Kx, K = R⁻¹BᵀP.
///
/// Method: the matrix sign function of the Hamiltonian
/// H = [A, −BR⁻¹Bᵀ; −Q, −Aᵀ] (Newton iteration with determinant scaling, Byers 1987),
/// whose stable invariant subspace [I; P] is read off sign(H) by least squares
/// (Roberts 1971), then refined by Newton–Kleinman steps (Kleinman 1968) in defect-
/// correction form: (A − GP)ᵀΔ + Δ(A − GP) = −Res(P), P ← P + Δ, with each Lyapunov
/// equation solved by Bartels–Stewart on a complex Schur form. Pure Eigen, no OMPL.

#include <Eigen/Dense>

#include <stdexcept>
#include <string>

namespace kinosteer::analysis
{
    /// Why a CARE could not be solved.
    enum class CareFailure
    {
        DimensionMismatch,         ///< A not square, or B, Q, R not sized n×m, n×n, m×m
        NonFinite,                 ///< a NaN or infinite entry
        QNotSymmetric,             ///< ‖Q − Qᵀ‖ above kSymmetryTolerance·‖Q‖
        QNotPositiveSemidefinite,  ///< Q has a negative eigenvalue
        RNotSymmetric,             ///< ‖R − Rᵀ‖ above kSymmetryTolerance·‖R‖
        RNotPositiveDefinite,      ///< R has an eigenvalue ≤ 0
        NotStabilizable,           ///< (A, B) has an uncontrollable mode with Re λ ≥ 0
        NotDetectable,             ///< (Q, A) has an unobservable mode with Re λ ≥ 0
        NoConvergence,             ///< the iterations did not reach a stabilizing solution
        Inaccurate                 ///< a stabilizing P was found, but its residual fails kCareBackwardTolerance
    };

    /// The exception solveCare() throws: an std::invalid_argument whose what() names the
    /// offending matrix or mode, and whose failure() says which check failed.
    class CareError : public std::invalid_argument
    {
    public:
        CareError(CareFailure failure, const std::string &message)
          : std::invalid_argument(message), failure_(failure)
        {
        }
        CareFailure failure() const { return failure_; }

    private:
        CareFailure failure_;
    };

    /// Relative tolerance of the symmetry checks on Q and R: entries are compared with
    /// 1e-10·max|entry|, far above the rounding of a matrix built as MᵀM (~1e-16) and far
    /// below any intentional asymmetry.
    inline constexpr double kSymmetryTolerance = 1e-10;

    /// Modes with Re λ ≥ −kImaginaryAxisMargin·max(1, ‖A‖) count as not stable in the
    /// stabilizability/detectability checks: the Hamiltonian then has eigenvalues within
    /// rounding distance of the imaginary axis and no stabilizing solution is computable.
    inline constexpr double kImaginaryAxisMargin = 1e-9;

    /// solveCare() returns only solutions whose residual, relative to the size of the terms of
    /// the equation, is at most this: ‖Res(P)‖_F ≤ 1e-8·(2‖A‖‖P‖ + ‖BR⁻¹Bᵀ‖‖P‖² + ‖Q‖). A
    /// backward-stable solver lands near 1e-15; a problem scaled beyond double precision
    /// (e.g. R = 1e-100 beside Q = I) lands near 1 and is refused with CareFailure::Inaccurate.
    inline constexpr double kCareBackwardTolerance = 1e-8;

    /// Iteration limits of solveCare().
    struct CareOptions
    {
        int maxSignIterations{100};   ///< sign-function Newton steps (typically 8–15)
        int maxNewtonIterations{20};  ///< Newton–Kleinman refinements (typically 1–3)
    };

    /// The stabilizing CARE solution.
    struct CareSolution
    {
        Eigen::MatrixXd P;          ///< symmetric positive semidefinite, n×n
        Eigen::MatrixXd K;          ///< R⁻¹BᵀP, m×n: the LQR gain, u = −Kx
        double residual{0.0};       ///< ‖AᵀP + PA − PBR⁻¹BᵀP + Q‖_F (extended precision)
        double relativeResidual{0.0};  ///< residual / ‖P‖_F (0 when P = 0)
        /// residual / (2‖A‖‖P‖ + ‖BR⁻¹Bᵀ‖‖P‖² + ‖Q‖): at most kCareBackwardTolerance.
        double backwardResidual{0.0};
        int signIterations{0};      ///< matrix-sign iterations taken
        int newtonIterations{0};    ///< Newton–Kleinman refinement steps taken
    };

    /// Solves the CARE for the stabilizing P (A − BK Hurwitz).
    /// @param A n×n state matrix (s⁻¹), @param B n×m input matrix,
    /// @param Q n×n symmetric positive semidefinite state weight,
    /// @param R m×m symmetric positive definite input weight.
    /// @param options iteration limits and tolerances.
    /// @throws CareError (an std::invalid_argument) naming the failed check: sizes
    ///         ("B must have n rows …"), non-finite input, Q not symmetric/PSD, R not
    ///         symmetric/positive definite ("R must be positive definite …"), (A, B) not
    ///         stabilizable or (Q, A) not detectable (naming the mode), no convergence, or a
    ///         residual above kCareBackwardTolerance (CareFailure::Inaccurate, with the figures).
    CareSolution solveCare(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, const Eigen::MatrixXd &Q,
                           const Eigen::MatrixXd &R, const CareOptions &options = {});

    /// The CARE residual AᵀP + PA − PBR⁻¹BᵀP + Q, evaluated in extended precision (long
    /// double) so that its rounding stays below that of P itself (no checks beyond sizes).
    /// @throws std::invalid_argument on mismatched sizes or R not invertible.
    Eigen::MatrixXd careResidual(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, const Eigen::MatrixXd &Q,
                                 const Eigen::MatrixXd &R, const Eigen::MatrixXd &P);

    /// Solves the Lyapunov equation AᵀX + XA + C = 0 (Bartels–Stewart, complex Schur).
    /// Unique when no two eigenvalues of A satisfy λᵢ + λ̄ⱼ = 0 (e.g. A Hurwitz); X is
    /// symmetric when C is.
    /// @throws std::invalid_argument on mismatched sizes or when the equation is singular
    ///         (λᵢ + λ̄ⱼ within rounding of 0).
    Eigen::MatrixXd solveLyapunov(const Eigen::MatrixXd &A, const Eigen::MatrixXd &C);
}  // namespace kinosteer::analysis

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Controllability.h
/// Controllability of a linear time-invariant system ẋ = Ax + Bu: the Kalman rank test
/// and the Popov–Belevitch–Hautus (PBH) eigenvalue test, which also names the modes that
/// cannot be steered. Pure Eigen, no OMPL.

#include <Eigen/Dense>

#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinosteer::analysis
{
    /// Relative rank tolerance: a singular value σᵢ counts as zero when
    /// σᵢ ≤ kRankTolerance · max(rows, cols) · σ_max. 1e-12 sits three orders above the
    /// ~1e-15 relative rounding of an SVD and well below the smallest σ of any
    /// deliberately ill-conditioned but controllable test system (1e-8).
    inline constexpr double kRankTolerance = 1e-12;

    /// The controllability staircase form (Rosenbrock, Van Dooren): an orthogonal Q with
    /// QᵀAQ = [[A_c, A_12], [0, A_u]], QᵀB = [[B_c], [0]], where (A_c, B_c) is controllable and
    /// in block Hessenberg form. Built from orthogonal transformations and one SVD rank
    /// decision per block, each on a block of the problem's own scale, so it stays exact
    /// where the Kalman matrix is ill-conditioned (diag(1…n) with B = ones: Vandermonde).
    struct ControllabilityStaircase
    {
        /// Dimension of the controllable subspace: rank [B AB … A^{n−1}B].
        int dimension{0};
        /// Sizes of the staircase blocks (their sum is @ref dimension).
        std::vector<int> blocks;
        /// Orthogonal n×n; its first @ref dimension columns span the controllable subspace.
        Eigen::MatrixXd Q;
        /// QᵀAQ and QᵀB (the lower-left and lower parts are zero below the tolerance).
        Eigen::MatrixXd A, B;
        /// Smallest singular value kept over all rank decisions, relative to the scale of
        /// (A, B): a perturbation of (A, B) of about this relative size can make the system
        /// uncontrollable (∞ when no block was decided, e.g. B = 0).
        double margin{0.0};
        /// Largest singular value dropped (relative), 0 when none: the decision's other side.
        double dropped{0.0};
        /// The relative threshold the decisions used: kRankTolerance · n.
        double tolerance{0.0};
        /// Every decision was clear: margin ≥ 100·tolerance and dropped ≤ tolerance/100. When
        /// false, (A, B) lies within a relative distance of about margin (or dropped) of a
        /// system with another controllable dimension, and rounding in the data can flip the
        /// answer: callers report the verdict as numerically uncertain, not as a fact.
        bool decisive{true};
        /// dimension == n.
        bool controllable{false};
    };

    /// The staircase form of (A, B). A and B are first scaled to unit norm (controllability
    /// does not change under A → cA, B → dB), so the threshold is relative.
    /// @throws std::invalid_argument on the same conditions as kalmanRank().
    ControllabilityStaircase controllabilityStaircase(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B);

    /// Result of the Kalman rank test.
    struct KalmanRank
    {
        /// The controllability matrix C = [B AB … A^{n−1}B], n × nm.
        Eigen::MatrixXd matrix;
        /// Its singular values, descending.
        Eigen::VectorXd singularValues;
        /// Absolute threshold the singular values were compared with.
        double tolerance{0.0};
        /// rank C, decided by the controllability staircase (controllabilityStaircase()), which
        /// is numerically sound also where the computed C is ill-conditioned.
        int rank{0};
        /// The numeric rank of the computed C itself (singular values above @ref tolerance).
        /// Below @ref rank when C is too ill-conditioned for its SVD to resolve: the answer is
        /// then @ref rank, and the difference is reported, never silently used.
        int matrixRank{0};
        /// σ_max / σ_min of C (∞ when σ_min = 0).
        double conditionNumber{0.0};
        /// rank == n.
        bool controllable{false};
    };

    /// The Kalman rank test: C = [B AB … A^{n−1}B], its singular values and numeric rank
    /// (threshold kRankTolerance·max(n, nm)·σ_max(C)), and rank C from the staircase form.
    /// The system is controllable iff rank C = n.
    /// @throws std::invalid_argument when A is not square, B has a different row count,
    ///         either is empty or has a non-finite entry.
    KalmanRank kalmanRank(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B);

    /// One eigenvalue λ of A examined by the PBH test.
    struct PbhMode
    {
        std::complex<double> eigenvalue;
        /// Algebraic multiplicity of λ (eigenvalues closer than the clustering tolerance
        /// are merged).
        int multiplicity{1};
        /// rank [λI − A, B] (−1: not tested, see pbhStabilizability()).
        int rank{0};
        /// Smallest singular value of [λI − A, B], relative to its largest one.
        double relativeGap{0.0};
        /// rank < n: λ is a mode no input can move.
        bool uncontrollable{false};
        /// A unit left vector w with wᴴ[λI − A, B] ≈ 0 (the uncontrollable direction), set
        /// when @ref uncontrollable.
        Eigen::VectorXcd leftVector;
    };

    /// Result of the PBH test.
    struct PbhResult
    {
        std::vector<PbhMode> modes;  ///< one per distinct eigenvalue of A
        bool controllable{true};     ///< no mode is uncontrollable
        /// Every uncontrollable mode has Re λ < −stabilityMargin (see pbhTest()).
        bool stabilizable{true};
        /// The uncontrollable modes, e.g. "λ = 2 (left vector [0, 1])"; empty if none.
        std::string describeUncontrollable() const;
    };

    /// The PBH test: (A, B) is controllable iff rank [λI − A, B] = n for every eigenvalue λ
    /// of A; stabilizable iff this holds for every λ with Re λ ≥ −@p stabilityMargin.
    /// Ranks use the same relative tolerance as kalmanRank().
    /// @param A n×n state matrix.
    /// @param B n×m input matrix.
    /// @param stabilityMargin modes with real part above −margin count as not stable (s⁻¹).
    /// @throws std::invalid_argument on the same conditions as kalmanRank().
    PbhResult pbhTest(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, double stabilityMargin = 0.0);

    /// pbhTest() restricted to the modes with Re λ ≥ −@p stabilityMargin (the others get
    /// rank −1 and are never uncontrollable): what stabilizability needs, at a fraction of
    /// the cost. `controllable` then only speaks for the tested modes.
    PbhResult pbhStabilizability(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, double stabilityMargin = 0.0);

    /// Dual PBH test of observability of (C, A): rank [λI − A; C] = n for every eigenvalue.
    /// Implemented as pbhTest(Aᵀ, Cᵀ); `stabilizable` then reads "detectable".
    PbhResult pbhObservability(const Eigen::MatrixXd &A, const Eigen::MatrixXd &C, double stabilityMargin = 0.0);

    /// Formats a matrix as "[a, b; c, d]" with full precision, for messages.
    std::string matrixToString(const Eigen::MatrixXd &M);
}  // namespace kinosteer::analysis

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

    /// Result of the Kalman rank test.
    struct KalmanRank
    {
        /// The controllability matrix C = [B AB … A^{n−1}B], n × nm.
        Eigen::MatrixXd matrix;
        /// Its singular values, descending.
        Eigen::VectorXd singularValues;
        /// Absolute threshold the singular values were compared with.
        double tolerance{0.0};
        /// Numeric rank: the number of singular values above @ref tolerance.
        int rank{0};
        /// rank == n.
        bool controllable{false};
    };

    /// The Kalman rank test: C = [B AB … A^{n−1}B] and its numeric rank from the SVD, with
    /// threshold kRankTolerance·max(n, nm)·σ_max(C) (reported in the result).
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

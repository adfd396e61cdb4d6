// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/analysis/Controllability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace kinosteer::analysis
{
    namespace
    {
        /// Eigenvalues of A closer than this (relative to max(1, ‖A‖)) are one mode: a
        /// defective eigenvalue of a k×k Jordan block splits by ~eps^{1/k}·‖A‖ (6e-6 for
        /// k = 3), and the mean of the split cluster is accurate to ~eps·‖A‖.
        constexpr double kClusterTolerance = 1e-5;

        /// Relative smallest-singular-value threshold of the PBH rank: the PBH matrix is
        /// evaluated at a computed eigenvalue (relative error ~1e-14 for simple, ~1e-13
        /// for clustered modes), so its σ_min at an uncontrollable mode is of that order.
        constexpr double kPbhTolerance = 1e-10;

        void requireSystem(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, const char *aName,
                           const char *bName)
        {
            if (A.rows() == 0 || A.rows() != A.cols())
                throw std::invalid_argument(std::string(aName) + " must be square and non-empty (got " +
                                            std::to_string(A.rows()) + "x" + std::to_string(A.cols()) + ")");
            if (B.rows() != A.rows() || B.cols() == 0)
                throw std::invalid_argument(std::string(bName) + " must have " + std::to_string(A.rows()) +
                                            " rows like " + aName + " and at least one column (got " +
                                            std::to_string(B.rows()) + "x" + std::to_string(B.cols()) + ")");
            if (!A.allFinite())
                throw std::invalid_argument(std::string(aName) + " has a non-finite entry");
            if (!B.allFinite())
                throw std::invalid_argument(std::string(bName) + " has a non-finite entry");
        }

        std::string complexToString(std::complex<double> z)
        {
            char buf[64];
            if (z.imag() == 0.0)
                std::snprintf(buf, sizeof buf, "%.10g", z.real());
            else
                std::snprintf(buf, sizeof buf, "%.10g%+.10gi", z.real(), z.imag());
            return buf;
        }
    }  // namespace

    std::string matrixToString(const Eigen::MatrixXd &M)
    {
        std::ostringstream out;
        out.precision(17);
        out << '[';
        for (Eigen::Index i = 0; i < M.rows(); ++i)
        {
            if (i > 0)
                out << "; ";
            for (Eigen::Index j = 0; j < M.cols(); ++j)
                out << (j > 0 ? ", " : "") << M(i, j);
        }
        out << ']';
        return out.str();
    }

    ControllabilityStaircase controllabilityStaircase(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B)
    {
        requireSystem(A, B, "A", "B");
        const Eigen::Index n = A.rows();
        ControllabilityStaircase st;
        st.tolerance = kRankTolerance * static_cast<double>(n);
        st.margin = std::numeric_limits<double>::infinity();
        // Unit scale: the decisions below compare singular values with a relative threshold.
        // Controllability is invariant under A → cA, B → dB for c, d ≠ 0.
        const double a = A.cwiseAbs().maxCoeff(), b = B.cwiseAbs().maxCoeff();  // no overflow
        st.A = a > 0.0 ? Eigen::MatrixXd(A / a) : A;
        st.B = b > 0.0 ? Eigen::MatrixXd(B / b) : B;
        st.Q = Eigen::MatrixXd::Identity(n, n);
        if (b == 0.0)
            return st;  // no input moves anything

        Eigen::Index k = 0;       // controllable dimension found so far
        Eigen::Index last = 0;    // first column of the last block
        Eigen::MatrixXd M = st.B; // the block that feeds the rows [k, n)
        while (k < n)
        {
            // Rank-revealing QR with column pivoting (the staircase's classic decision): |R_ii|
            // do not increase, and Q's first r columns span the directions reached.
            const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(M);
            const Eigen::Index p = std::min(M.rows(), M.cols());
            Eigen::Index r = 0;
            while (r < p && std::fabs(qr.matrixQR()(r, r)) > st.tolerance)
                ++r;
            if (r < p)
            {
                // What is dropped: the trailing block of R (its norm bounds the rest's σ_max).
                const Eigen::MatrixXd &R = qr.matrixQR();
                double tail = 0.0;
                for (Eigen::Index i = r; i < p; ++i)
                    for (Eigen::Index j = i; j < M.cols(); ++j)
                        tail += R(i, j) * R(i, j);
                st.dropped = std::max(st.dropped, std::sqrt(tail));
            }
            if (r == 0)
                break;  // rows [k, n) are not reached: the uncontrollable part
            st.margin = std::min(st.margin, std::fabs(qr.matrixQR()(r - 1, r - 1)));
            // Rotate the rows [k, n) so the reached directions come first (a similarity: the
            // same rotation on the columns of A, and on Q).
            const Eigen::MatrixXd U = qr.householderQ();
            const Eigen::Index rest = n - k;
            st.A.bottomRows(rest) = U.transpose() * st.A.bottomRows(rest);
            st.A.rightCols(rest) = st.A.rightCols(rest) * U;
            st.B.bottomRows(rest) = U.transpose() * st.B.bottomRows(rest);
            st.Q.rightCols(rest) = st.Q.rightCols(rest) * U;
            // Below the new block the feeding block is zero up to the threshold: make it so.
            if (k == 0)
                st.B.bottomRows(n - r).setZero();
            else
                st.A.block(k + r, last, n - k - r, k - last).setZero();
            st.blocks.push_back(static_cast<int>(r));
            last = k;
            k += r;
            if (k < n)
                M = st.A.block(k, last, n - k, r);
        }
        if (k < n && k > 0)
            st.A.block(k, last, n - k, k - last).setZero();
        st.dimension = static_cast<int>(k);
        st.controllable = k == n;
        st.decisive = st.margin >= 100.0 * st.tolerance && st.dropped <= 0.01 * st.tolerance;
        return st;
    }

    KalmanRank kalmanRank(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B)
    {
        requireSystem(A, B, "A", "B");
        const Eigen::Index n = A.rows();
        const Eigen::Index m = B.cols();
        KalmanRank r;
        r.matrix.resize(n, n * m);
        Eigen::MatrixXd block = B;
        for (Eigen::Index k = 0; k < n; ++k)
        {
            r.matrix.middleCols(k * m, m) = block;  // A^k B
            block = A * block;
        }
        // A^k B can overflow for large ‖A‖ and n: the matrix is then reported as is, and the
        // rank still comes from the staircase (which never forms powers of A).
        if (r.matrix.allFinite())
        {
            Eigen::JacobiSVD<Eigen::MatrixXd> svd(r.matrix);
            r.singularValues = svd.singularValues();
        }
        else
            r.singularValues = Eigen::VectorXd::Constant(std::min(n, n * m), std::numeric_limits<double>::quiet_NaN());
        const double smax = r.singularValues.size() > 0 ? r.singularValues(0) : 0.0;
        r.tolerance = kRankTolerance * static_cast<double>(std::max(n, n * m)) * smax;
        r.matrixRank = 0;
        for (Eigen::Index i = 0; i < r.singularValues.size(); ++i)
            if (r.singularValues(i) > r.tolerance)
                ++r.matrixRank;
        const double smin = r.singularValues.size() >= n ? r.singularValues(n - 1) : 0.0;
        r.conditionNumber = smin > 0.0 ? smax / smin : std::numeric_limits<double>::infinity();
        r.rank = controllabilityStaircase(A, B).dimension;
        r.controllable = r.rank == n;
        return r;
    }

    std::string PbhResult::describeUncontrollable() const
    {
        std::string s;
        for (const auto &mode : modes)
        {
            if (!mode.uncontrollable)
                continue;
            if (!s.empty())
                s += ", ";
            s += "λ = " + complexToString(mode.eigenvalue) + " (left vector [";
            for (Eigen::Index i = 0; i < mode.leftVector.size(); ++i)
                s += (i > 0 ? ", " : "") + complexToString(mode.leftVector(i));
            s += "])";
        }
        return s;
    }

    namespace
    {
        PbhResult pbhImpl(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, double stabilityMargin,
                          const char *aName, const char *bName, bool skipStable)
    {
        requireSystem(A, B, aName, bName);
        const Eigen::Index n = A.rows();
        const Eigen::Index m = B.cols();
        const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
        const double scale = std::max(1.0, A.lpNorm<Eigen::Infinity>());

        // Cluster the eigenvalues: each cluster is one mode, tested at its mean.
        std::vector<bool> used(static_cast<std::size_t>(n), false);
        PbhResult result;
        for (Eigen::Index i = 0; i < n; ++i)
        {
            if (used[static_cast<std::size_t>(i)])
                continue;
            std::complex<double> sum = 0.0;
            int count = 0;
            for (Eigen::Index j = i; j < n; ++j)
                if (!used[static_cast<std::size_t>(j)] && std::abs(eig(j) - eig(i)) <= kClusterTolerance * scale)
                {
                    used[static_cast<std::size_t>(j)] = true;
                    sum += eig(j);
                    ++count;
                }
            PbhMode mode;
            mode.eigenvalue = sum / static_cast<double>(count);
            if (std::abs(mode.eigenvalue.imag()) <= kClusterTolerance * scale)
                mode.eigenvalue.imag(0.0);
            mode.multiplicity = count;

            // Conjugate modes of a real system have conjugate PBH matrices: same rank and
            // gap, conjugate left vector. Reuse the already tested partner.
            bool mirrored = false;
            if (mode.eigenvalue.imag() < 0.0)
                for (const auto &done : result.modes)
                    if (std::abs(done.eigenvalue - std::conj(mode.eigenvalue)) <= kClusterTolerance * scale)
                    {
                        mode.rank = done.rank;
                        mode.relativeGap = done.relativeGap;
                        mode.uncontrollable = done.uncontrollable;
                        mode.leftVector = done.leftVector.conjugate();
                        mirrored = true;
                        break;
                    }
            if (!mirrored && (!skipStable || mode.eigenvalue.real() >= -stabilityMargin))
            {
                // Singular values only (cheap); the left null vector only when it exists. A
                // real eigenvalue needs only the real SVD.
                Eigen::VectorXd sv;
                const bool real = mode.eigenvalue.imag() == 0.0;
                Eigen::MatrixXd Mr;
                Eigen::MatrixXcd Mc;
                if (real)
                {
                    Mr.resize(n, n + m);
                    Mr.leftCols(n) = -A;
                    Mr.leftCols(n).diagonal().array() += mode.eigenvalue.real();
                    Mr.rightCols(m) = B;
                    sv = Eigen::JacobiSVD<Eigen::MatrixXd>(Mr).singularValues();
                }
                else
                {
                    Mc.resize(n, n + m);
                    Mc.leftCols(n) = -A.cast<std::complex<double>>();
                    Mc.leftCols(n).diagonal().array() += mode.eigenvalue;
                    Mc.rightCols(m) = B.cast<std::complex<double>>();
                    sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(Mc).singularValues();
                }
                const double smax = sv(0);
                const double tol = kPbhTolerance * smax;
                mode.rank = 0;
                for (Eigen::Index k = 0; k < sv.size(); ++k)
                    if (sv(k) > tol)
                        ++mode.rank;
                mode.relativeGap = smax > 0.0 ? sv(sv.size() - 1) / smax : 0.0;
                mode.uncontrollable = mode.rank < n;
                if (mode.uncontrollable)
                {
                    // wᴴM = σ_n vᴴ: the last left singular vector spans the left null space.
                    Eigen::VectorXcd w =
                        real ? Eigen::VectorXcd(Eigen::JacobiSVD<Eigen::MatrixXd>(Mr, Eigen::ComputeFullU)
                                                    .matrixU()
                                                    .col(n - 1)
                                                    .cast<std::complex<double>>())
                             : Eigen::VectorXcd(Eigen::JacobiSVD<Eigen::MatrixXcd>(Mc, Eigen::ComputeFullU).matrixU().col(n - 1));
                    // Normalise the phase so the largest entry is real positive (readable output).
                    Eigen::Index k = 0;
                    w.cwiseAbs().maxCoeff(&k);
                    w *= std::conj(w(k)) / std::abs(w(k));
                    for (Eigen::Index q = 0; q < n; ++q)
                    {
                        if (std::abs(w(q).real()) < 1e-15)
                            w(q).real(0.0);
                        if (std::abs(w(q).imag()) < 1e-15)
                            w(q).imag(0.0);
                    }
                    mode.leftVector = w;
                }
            }
            else if (!mirrored)
                mode.rank = -1;  // stable mode, not tested (skipStable)
            if (mode.uncontrollable)
            {
                result.controllable = false;
                if (mode.eigenvalue.real() >= -stabilityMargin)
                    result.stabilizable = false;
            }
            result.modes.push_back(mode);
        }
        return result;
    }
    }  // namespace

    PbhResult pbhTest(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, double stabilityMargin)
    {
        return pbhImpl(A, B, stabilityMargin, "A", "B", false);
    }

    PbhResult pbhStabilizability(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, double stabilityMargin)
    {
        return pbhImpl(A, B, stabilityMargin, "A", "B", true);
    }

    PbhResult pbhObservability(const Eigen::MatrixXd &A, const Eigen::MatrixXd &C, double stabilityMargin)
    {
        if (C.cols() != A.cols())
            throw std::invalid_argument("C must have " + std::to_string(A.cols()) + " columns like A (got " +
                                        std::to_string(C.rows()) + "x" + std::to_string(C.cols()) + ")");
        return pbhImpl(A.transpose(), C.transpose(), stabilityMargin, "A", "C (transposed)", false);
    }
}  // namespace kinosteer::analysis

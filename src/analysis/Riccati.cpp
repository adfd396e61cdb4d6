// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/analysis/Riccati.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "kinosteer/analysis/Controllability.h"

namespace kinosteer::analysis
{
    namespace
    {
        /// The sign iteration has converged when a step changes Z by less than this
        /// (relative, 1-norm); Newton–Kleinman then removes the remaining error.
        constexpr double kSignConvergence = 1e-12;
        /// Determinant scaling is switched off once steps are this small (relative): the
        /// iteration is then in its quadratic regime and scaling would only perturb it.
        constexpr double kSignUnscaled = 1e-2;
        /// A Lyapunov pivot conj(λᵢ) + λⱼ smaller than this times max(1, ‖A‖) is singular.
        constexpr double kLyapunovPivot = 1e-14;
        /// Newton–Kleinman stops when a step fails to shrink the residual by this factor.
        constexpr double kNewtonProgress = 0.999;

        using MatrixXld = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

        /// The CARE residual in extended precision. Near a solution the terms AᵀP and PGP
        /// are ‖P‖·‖A − GP‖ larger than their sum; evaluated in double their rounding
        /// (eps·‖P‖²‖G‖) would hide the residual of ill-conditioned problems, and Newton
        /// steps could not be told apart. long double (64-bit mantissa) moves that floor
        /// 2000× lower, below the rounding of P itself.
        class ExtendedResidual
        {
        public:
            ExtendedResidual(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, const Eigen::MatrixXd &Q,
                             const Eigen::MatrixXd &R)
              : A_(A.cast<long double>()), Q_(Q.cast<long double>())
            {
                const MatrixXld Bl = B.cast<long double>();
                const MatrixXld Rl = R.cast<long double>();
                G_ = Bl * Rl.llt().solve(MatrixXld(Bl.transpose()));
                G_ = (0.5L * (G_ + G_.transpose())).eval();
                Q_ = (0.5L * (Q_ + Q_.transpose())).eval();
            }

            /// AᵀP + PA − PGP + Q, symmetrised.
            Eigen::MatrixXd operator()(const Eigen::MatrixXd &P, double *frobenius = nullptr) const
            {
                const MatrixXld Pl = P.cast<long double>();
                const MatrixXld AtP = A_.transpose() * Pl;
                MatrixXld res = AtP + AtP.transpose() - Pl * G_ * Pl + Q_;
                res = (0.5L * (res + res.transpose())).eval();
                if (frobenius)
                    *frobenius = static_cast<double>(res.norm());
                return res.cast<double>();
            }

        private:
            MatrixXld A_, G_, Q_;
        };

        std::string sizeOf(const Eigen::MatrixXd &M)
        {
            return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
        }

        double relativeAsymmetry(const Eigen::MatrixXd &M)
        {
            // Scaled first: M − Mᵀ of entries near the largest double would overflow.
            const double scale = M.cwiseAbs().maxCoeff();
            if (!(scale > 0.0))
                return 0.0;
            const Eigen::MatrixXd S = M / scale;
            return (S - S.transpose()).cwiseAbs().maxCoeff();
        }

        /// (M + Mᵀ)/2 without overflow (M + Mᵀ of entries above half the largest double is inf).
        Eigen::MatrixXd symmetrized(const Eigen::MatrixXd &M)
        {
            return 0.5 * M + 0.5 * M.transpose();
        }

        /// "NAME(i, j) = v" for the first non-finite entry of @p M (1-based), "" when none.
        std::string firstNonFinite(const Eigen::MatrixXd &M, const char *name)
        {
            for (Eigen::Index i = 0; i < M.rows(); ++i)
                for (Eigen::Index j = 0; j < M.cols(); ++j)
                    if (!std::isfinite(M(i, j)))
                        return std::string(name) + "(" + std::to_string(i + 1) + ", " + std::to_string(j + 1) +
                               ") = " + (std::isnan(M(i, j)) ? "nan" : M(i, j) > 0 ? "inf" : "-inf");
            return "";
        }

        /// "NAME(i, j) = v" for the entry of largest magnitude of @p M (1-based).
        std::string largestEntry(const Eigen::MatrixXd &M, const char *name)
        {
            Eigen::Index i = 0, j = 0;
            M.cwiseAbs().maxCoeff(&i, &j);
            char buf[64];
            std::snprintf(buf, sizeof buf, "(%ld, %ld) = %.3g", static_cast<long>(i + 1), static_cast<long>(j + 1),
                          M(i, j));
            return std::string(name) + buf;
        }

        /// Scales M to ∞-norm @p target (unchanged when M = 0): ranks are scale-invariant,
        /// and the PBH tolerance is relative to the largest block.
        Eigen::MatrixXd scaledTo(const Eigen::MatrixXd &M, double target)
        {
            const double nrm = M.lpNorm<Eigen::Infinity>();
            return nrm > 0.0 ? Eigen::MatrixXd(M * (target / nrm)) : M;
        }

        /// "; the inputs' entries range from |X(i, j)| = a to |Y(k, l)| = b (‖BR⁻¹Bᵀ‖ = …, ‖Q‖ = …,
        /// ‖A‖ = …): the problem is likely scaled beyond double precision, rescale the states or
        /// inputs" — appended to the iterations' failures, which after validate() (stabilizable,
        /// detectable, R > 0) only a problem beyond double precision causes.
        std::string scaleHint(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, const Eigen::MatrixXd &Q,
                              const Eigen::MatrixXd &R, double gNorm, double qNorm)
        {
            const std::pair<const Eigen::MatrixXd *, const char *> all[] = {{&A, "A"}, {&B, "B"}, {&Q, "Q"}, {&R, "R"}};
            double lo = 0.0, hi = 0.0;
            std::string loAt, hiAt;
            for (const auto &[M, name] : all)
                for (Eigen::Index i = 0; i < M->rows(); ++i)
                    for (Eigen::Index j = 0; j < M->cols(); ++j)
                    {
                        const double v = std::fabs((*M)(i, j));
                        if (v == 0.0)
                            continue;
                        const std::string at = std::string("|") + name + "(" + std::to_string(i + 1) + ", " +
                                               std::to_string(j + 1) + ")|";
                        if (loAt.empty() || v < lo)
                            lo = v, loAt = at;
                        if (hiAt.empty() || v > hi)
                            hi = v, hiAt = at;
                    }
            char buf[384];
            std::snprintf(buf, sizeof buf,
                          "; the inputs' nonzero entries range from %s = %.3g to %s = %.3g (‖BR⁻¹Bᵀ‖ = %.3g, ‖Q‖ = "
                          "%.3g, ‖A‖ = %.3g): the problem is likely scaled beyond double precision, rescale the "
                          "states or inputs",
                          loAt.c_str(), lo, hiAt.c_str(), hi, gNorm, qNorm, A.stableNorm());
            return buf;
        }

        void validate(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, const Eigen::MatrixXd &Q,
                      const Eigen::MatrixXd &R)
        {
            const Eigen::Index n = A.rows();
            if (n == 0 || A.cols() != n)
                throw CareError(CareFailure::DimensionMismatch, "A must be square and non-empty (got " + sizeOf(A) + ")");
            if (B.rows() != n || B.cols() == 0)
                throw CareError(CareFailure::DimensionMismatch, "B must have " + std::to_string(n) +
                                                                    " rows like A and at least one column (got " +
                                                                    sizeOf(B) + ")");
            const Eigen::Index m = B.cols();
            if (Q.rows() != n || Q.cols() != n)
                throw CareError(CareFailure::DimensionMismatch,
                                "Q must be " + std::to_string(n) + "x" + std::to_string(n) + " like A (got " +
                                    sizeOf(Q) + ")");
            if (R.rows() != m || R.cols() != m)
                throw CareError(CareFailure::DimensionMismatch,
                                "R must be " + std::to_string(m) + "x" + std::to_string(m) +
                                    " (B has " + std::to_string(m) + " columns; got " + sizeOf(R) + ")");
            const std::pair<const Eigen::MatrixXd *, const char *> all[] = {{&A, "A"}, {&B, "B"}, {&Q, "Q"}, {&R, "R"}};
            for (const auto &[M, name] : all)
                if (!M->allFinite())
                    throw CareError(CareFailure::NonFinite,
                                    std::string(name) + " has a non-finite entry: " + firstNonFinite(*M, name));
            if (relativeAsymmetry(Q) > kSymmetryTolerance)
                throw CareError(CareFailure::QNotSymmetric, "Q must be symmetric (Q = " + matrixToString(Q) + ")");
            if (relativeAsymmetry(R) > kSymmetryTolerance)
                throw CareError(CareFailure::RNotSymmetric, "R must be symmetric (R = " + matrixToString(R) + ")");

            const Eigen::MatrixXd Rs = symmetrized(R);
            const double rmin = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Rs, Eigen::EigenvaluesOnly).eigenvalues()(0);
            // Strictly positive, and not so small relative to ‖R‖ that R⁻¹ is rounding noise.
            if (!(rmin > std::numeric_limits<double>::epsilon() * Rs.lpNorm<Eigen::Infinity>() * m))
                throw CareError(CareFailure::RNotPositiveDefinite,
                                "R must be positive definite (smallest eigenvalue " + std::to_string(rmin) +
                                    ", R = " + matrixToString(R) + ")");
            const Eigen::MatrixXd Qs = symmetrized(Q);
            const double qmin = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Qs, Eigen::EigenvaluesOnly).eigenvalues()(0);
            if (qmin < -1e3 * std::numeric_limits<double>::epsilon() * std::max(1.0, Qs.lpNorm<Eigen::Infinity>()) * n)
                throw CareError(CareFailure::QNotPositiveSemidefinite,
                                "Q must be positive semidefinite (smallest eigenvalue " + std::to_string(qmin) +
                                    ", Q = " + matrixToString(Q) + ")");

            const double aScale = std::max(1.0, A.lpNorm<Eigen::Infinity>());
            const double margin = kImaginaryAxisMargin * aScale;
            // Fast path: a numerically full-rank Kalman matrix proves controllability (one real
            // SVD). Column scaling keeps its rank, so A/‖A‖ keeps the powers bounded. Only when
            // it fails are the modes tested one by one (PBH), which also names the bad mode.
            const Eigen::MatrixXd An = A / aScale;
            const bool controllable = kalmanRank(An, scaledTo(B, 1.0)).controllable;
            const PbhResult ctrb = controllable ? PbhResult{} : pbhStabilizability(A, scaledTo(B, aScale), margin);
            if (!ctrb.stabilizable)
            {
                PbhResult bad = ctrb;
                for (auto &mode : bad.modes)
                    mode.uncontrollable = mode.uncontrollable && mode.eigenvalue.real() >= -margin;
                throw CareError(CareFailure::NotStabilizable,
                                "(A, B) is not stabilizable: uncontrollable mode " + bad.describeUncontrollable() +
                                    " is not stable");
            }
            // Detectability of (Q, A) is stabilizability of the dual (Aᵀ, Q); same fast path.
            const bool observable = kalmanRank(An.transpose(), scaledTo(Qs, 1.0)).controllable;
            const PbhResult obsv =
                observable ? PbhResult{} : pbhStabilizability(A.transpose(), scaledTo(Qs, aScale), margin);
            if (!obsv.stabilizable)
            {
                PbhResult bad = obsv;
                for (auto &mode : bad.modes)
                    mode.uncontrollable = mode.uncontrollable && mode.eigenvalue.real() >= -margin;
                throw CareError(CareFailure::NotDetectable,
                                "(Q, A) is not detectable: mode " + bad.describeUncontrollable() +
                                    " is not stable and not seen by Q (its cost would be zero)");
            }
        }

        /// sign(H) by the scaled Newton iteration Z ← (Z/c + c·Z⁻¹)/2, c = |det Z|^{1/N}.
        Eigen::MatrixXd matrixSign(const Eigen::MatrixXd &H, int maxIterations, int &iterations)
        {
            const double N = static_cast<double>(H.rows());
            Eigen::MatrixXd Z = H;
            bool scale = true;
            for (iterations = 1; iterations <= maxIterations; ++iterations)
            {
                Eigen::PartialPivLU<Eigen::MatrixXd> lu(Z);
                const Eigen::MatrixXd &LU = lu.matrixLU();
                double logDet = 0.0;
                for (Eigen::Index i = 0; i < LU.rows(); ++i)
                    logDet += std::log(std::fabs(LU(i, i)));
                const Eigen::MatrixXd Zinv = lu.inverse();
                if (!std::isfinite(logDet) || !Zinv.allFinite())
                    throw CareError(CareFailure::NoConvergence,
                                    "the Hamiltonian has eigenvalues on the imaginary axis (sign iteration hit a "
                                    "singular matrix)");
                const double c = scale ? std::exp(logDet / N) : 1.0;
                Eigen::MatrixXd next = 0.5 * (Z / c + c * Zinv);
                const double change = (next - Z).lpNorm<1>();
                const double size = next.lpNorm<1>();
                Z.swap(next);
                if (change <= kSignUnscaled * size)
                    scale = false;
                if (change <= kSignConvergence * size)
                    return Z;
            }
            throw CareError(CareFailure::NoConvergence,
                            "the matrix sign iteration did not converge in " + std::to_string(maxIterations) +
                                " steps (Hamiltonian eigenvalues too close to the imaginary axis)");
        }
    }  // namespace

    Eigen::MatrixXd solveLyapunov(const Eigen::MatrixXd &A, const Eigen::MatrixXd &C)
    {
        const Eigen::Index n = A.rows();
        if (A.cols() != n || C.rows() != n || C.cols() != n)
            throw std::invalid_argument("solveLyapunov: A (" + sizeOf(A) + ") and C (" + sizeOf(C) +
                                        ") must be square of the same size");
        using Cplx = std::complex<double>;
        Eigen::ComplexSchur<Eigen::MatrixXd> schur(A);
        const Eigen::MatrixXcd &T = schur.matrixT();
        const Eigen::MatrixXcd &U = schur.matrixU();
        // A = U T Uᴴ, so AᵀX + XA + C = 0 becomes TᴴY + YT + C̃ = 0, Y = UᴴXU, C̃ = UᴴCU.
        const Eigen::MatrixXcd Ct = U.adjoint() * C.cast<Cplx>() * U;
        Eigen::MatrixXcd Y(n, n);
        const double pivotFloor = kLyapunovPivot * std::max(1.0, A.lpNorm<Eigen::Infinity>());
        for (Eigen::Index j = 0; j < n; ++j)
            for (Eigen::Index i = 0; i < n; ++i)
            {
                // (TᴴY)ᵢⱼ = Σ_{k≤i} conj(T_ki) Y_kj,  (YT)ᵢⱼ = Σ_{k≤j} Y_ik T_kj.
                Cplx rhs = -Ct(i, j);
                for (Eigen::Index k = 0; k < i; ++k)
                    rhs -= std::conj(T(k, i)) * Y(k, j);
                for (Eigen::Index k = 0; k < j; ++k)
                    rhs -= Y(i, k) * T(k, j);
                const Cplx pivot = std::conj(T(i, i)) + T(j, j);
                if (std::abs(pivot) <= pivotFloor)
                    throw std::invalid_argument(
                        "solveLyapunov: singular equation (A has eigenvalues λᵢ + conj(λⱼ) = 0, e.g. on the "
                        "imaginary axis)");
                Y(i, j) = rhs / pivot;
            }
        Eigen::MatrixXd X = (U * Y * U.adjoint()).real();
        return 0.5 * (X + X.transpose());
    }

    Eigen::MatrixXd careResidual(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, const Eigen::MatrixXd &Q,
                                 const Eigen::MatrixXd &R, const Eigen::MatrixXd &P)
    {
        const Eigen::Index n = A.rows();
        if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || P.rows() != n || P.cols() != n ||
            R.rows() != B.cols() || R.cols() != B.cols())
            throw std::invalid_argument("careResidual: mismatched sizes (A " + sizeOf(A) + ", B " + sizeOf(B) +
                                        ", Q " + sizeOf(Q) + ", R " + sizeOf(R) + ", P " + sizeOf(P) + ")");
        Eigen::LLT<Eigen::MatrixXd> llt(R);
        if (llt.info() != Eigen::Success)
            throw std::invalid_argument("careResidual: R must be positive definite");
        return ExtendedResidual(A, B, Q, R)(P);
    }

    CareSolution solveCare(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B, const Eigen::MatrixXd &Q,
                           const Eigen::MatrixXd &R, const CareOptions &options)
    {
        validate(A, B, Q, R);
        const Eigen::Index n = A.rows();
        const Eigen::MatrixXd Qs = symmetrized(Q);
        const Eigen::MatrixXd Rs = symmetrized(R);
        const Eigen::LLT<Eigen::MatrixXd> rllt(Rs);
        Eigen::MatrixXd G = B * rllt.solve(B.transpose());  // G = BR⁻¹Bᵀ
        G = symmetrized(G);

        CareSolution sol;
        // Symplectic scaling P = ρP̂: AᵀP̂ + P̂A − P̂(ρG)P̂ + Q/ρ = 0. ρ = √(‖Q‖/‖G‖) gives the
        // Hamiltonian's off-diagonal blocks equal norms, so a large Q/R ratio does not leave
        // the sign iteration on a badly balanced matrix (it stalls above its tolerance there).
        // stableNorm: the plain Frobenius norm squares the entries (inf from about 1e154).
        const double gn = G.stableNorm(), qn = Qs.stableNorm();
        const double rho = gn > 0.0 && qn > 0.0 ? std::sqrt(qn / gn) : 1.0;
        Eigen::MatrixXd H(2 * n, 2 * n);
        H << A, -(rho * G), -(Qs / rho), -A.transpose();
        if (!G.allFinite() || !H.allFinite() || !std::isfinite(rho))
        {
            // Finite inputs whose equation does not fit in double precision.
            const std::string g = firstNonFinite(G, "BR⁻¹Bᵀ");
            throw CareError(CareFailure::NonFinite,
                            "the Riccati equation overflows double precision: " +
                                (g.empty() ? "its Hamiltonian (‖BR⁻¹Bᵀ‖·‖Q‖ beyond the largest double)"
                                           : g + " (B " + largestEntry(B, "") + ", R " + largestEntry(R, "") + ")") +
                                "; largest entries " + largestEntry(A, "A") + ", " + largestEntry(B, "B") + ", " +
                                largestEntry(Q, "Q") + ", " + largestEntry(R, "R") + ": rescale the states or inputs");
        }
        Eigen::MatrixXd W;
        try
        {
            W = matrixSign(H, options.maxSignIterations, sol.signIterations);
        }
        catch (const CareError &e)
        {
            throw CareError(e.failure(), e.what() + scaleHint(A, B, Q, R, gn, qn));
        }
        // (W + I)[I; P] = 0  ⇒  [W₁₂; W₂₂ + I] P = −[W₁₁ + I; W₂₁].
        Eigen::MatrixXd M(2 * n, n), N(2 * n, n);
        M << W.topRightCorner(n, n), W.bottomRightCorner(n, n) + Eigen::MatrixXd::Identity(n, n);
        N << W.topLeftCorner(n, n) + Eigen::MatrixXd::Identity(n, n), W.bottomLeftCorner(n, n);
        Eigen::MatrixXd P = rho * M.colPivHouseholderQr().solve(-N);
        P = symmetrized(P);

        const ExtendedResidual residualOf(A, B, Qs, Rs);
        double best = 0.0;
        Eigen::MatrixXd res = residualOf(P, &best);
        for (int it = 0; it < options.maxNewtonIterations && best > 0.0; ++it)
        {
            // Newton step: (A − GP)ᵀΔ + Δ(A − GP) + Res(P) = 0.
            Eigen::MatrixXd delta;
            try
            {
                delta = solveLyapunov(A - G * P, res);
            }
            catch (const std::invalid_argument &)
            {
                break;  // closed loop on the imaginary axis: keep the best P so far
            }
            const Eigen::MatrixXd trial = P + delta;
            double r = 0.0;
            const Eigen::MatrixXd trialRes = residualOf(trial, &r);
            if (!(r < best))
                break;
            ++sol.newtonIterations;
            const bool progress = r < kNewtonProgress * best;
            P = trial;
            res = trialRes;
            best = r;
            if (!progress)
                break;
        }
        P = symmetrized(P);

        // The closed loop as a user forms it, A − BK with the returned K = R⁻¹BᵀP.
        const Eigen::MatrixXd K = rllt.solve(B.transpose() * P);
        const Eigen::VectorXcd closed = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * K, false).eigenvalues();
        for (Eigen::Index i = 0; i < closed.size(); ++i)
            if (!(closed(i).real() < 0.0))
            {
                char eig[64];
                std::snprintf(eig, sizeof eig, "%.6g%+.6gi", closed(i).real(), closed(i).imag());
                throw CareError(CareFailure::NoConvergence,
                                "the computed Riccati solution is not stabilizing (closed-loop eigenvalue " +
                                    std::string(eig) + ")" + scaleHint(A, B, Q, R, gn, qn));
            }
        sol.P = P;
        sol.K = K;
        residualOf(P, &sol.residual);
        const double pn = P.norm();
        sol.relativeResidual = pn > 0.0 ? sol.residual / pn : sol.residual;
        const double terms = 2.0 * A.norm() * pn + G.norm() * pn * pn + Qs.norm();
        sol.backwardResidual = terms > 0.0 ? sol.residual / terms : sol.residual;
        if (!(sol.backwardResidual <= kCareBackwardTolerance))
        {
            char buf[320];
            std::snprintf(buf, sizeof buf,
                          "the Riccati solution is inaccurate: residual %.3g is %.3g of the equation's terms "
                          "(allowed %.0e); the problem is scaled beyond double precision (‖BR⁻¹Bᵀ‖ = %.3g, "
                          "‖Q‖ = %.3g, ‖A‖ = %.3g): rescale the states or inputs",
                          sol.residual, sol.backwardResidual, kCareBackwardTolerance, G.norm(), Qs.norm(), A.norm());
            throw CareError(CareFailure::Inaccurate, buf);
        }
        return sol;
    }
}  // namespace kinosteer::analysis

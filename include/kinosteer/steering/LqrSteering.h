// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file LqrSteering.h
/// LQR steering of the d-axis double integrator (Perez et al. 2012, "LQR-RRT*"): gains
/// from the continuous algebraic Riccati equation of ẋ = Ax + Ba, cost ∫(eᵀQe + aᵀRa)dt
/// with e = x − x_target, and the saturated closed loop a = sat(−K e), |aᵢ| ≤ a_max.
/// The cost-to-go eᵀPe is the distance control planners use, and one constant piece of
/// the closed loop is what `steer()` returns.
///
/// Targets with non-zero velocity are not equilibria (p̈ = 0 cannot hold p fixed while
/// v ≠ 0): the closed loop then approaches them as closely as the regulator allows, and
/// rollout() stops at the closest approach in the eᵀPe sense.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "kinosteer/steering/DoubleIntegrator.h"

namespace kinosteer
{
    /// P and K of the double integrator's CARE (d axes, weights Q (2d×2d), R (d×d)).
    /// @throws analysis::CareError (std::invalid_argument) on bad weights.
    void doubleIntegratorLqrGains(int d, const Eigen::MatrixXd &Q, const Eigen::MatrixXd &R, Eigen::MatrixXd &P,
                                  Eigen::MatrixXd &K);

    /// The result of an LQR closed-loop rollout.
    template <int D>
    struct LqrRollout
    {
        DoubleIntegratorVector<D> end;  ///< state at the closest approach
        double duration{0.0};           ///< s, a whole number of steps
        double cost{0.0};               ///< ∫(eᵀQe + aᵀRa)dt up to `duration`
        double endError{0.0};           ///< ‖end − target‖ (Euclidean in R^{2d})
        double endCostToGo{0.0};        ///< (end − target)ᵀP(end − target)
        bool reached{false};            ///< endError ≤ the requested tolerance
        int steps{0};
    };

    /// LQR steering of the d-axis double integrator.
    template <int D>
    class LqrSteering
    {
    public:
        using Vector = DoubleIntegratorVector<D>;
        using Control = AxisVector<D>;
        using StateMatrix = Eigen::Matrix<double, 2 * D, 2 * D>;
        using GainMatrix = Eigen::Matrix<double, D, 2 * D>;
        using ControlMatrix = Eigen::Matrix<double, D, D>;

        /// @param limits bounds (aMax saturates the control)
        /// @param Q state weight (2d×2d, symmetric PSD, detectable), @param R control weight
        ///        (d×d, symmetric positive definite)
        /// @throws std::invalid_argument on invalid limits, or analysis::CareError naming the
        ///         failed check of Q or R.
        LqrSteering(const DoubleIntegratorLimits<D> &limits, const StateMatrix &Q, const ControlMatrix &R)
          : limits_(limits), Q_(Q), R_(R)
        {
            limits_.validate();
            Eigen::MatrixXd P, K;
            doubleIntegratorLqrGains(D, Q, R, P, K);
            P_ = P;
            K_ = K;
        }

        /// Q = qp·I (positions), qv·I (velocities), R = r·I.
        static LqrSteering withWeights(const DoubleIntegratorLimits<D> &limits, double qp = 1.0, double qv = 1.0,
                                       double r = 1.0)
        {
            StateMatrix Q = StateMatrix::Zero();
            Q.template topLeftCorner<D, D>().diagonal().setConstant(qp);
            Q.template bottomRightCorner<D, D>().diagonal().setConstant(qv);
            return LqrSteering(limits, Q, ControlMatrix::Identity() * r);
        }

        const DoubleIntegratorLimits<D> &limits() const { return limits_; }
        const StateMatrix &P() const { return P_; }
        const GainMatrix &K() const { return K_; }
        const StateMatrix &Q() const { return Q_; }
        const ControlMatrix &R() const { return R_; }

        /// The cost-to-go (x − target)ᵀP(x − target) of the unsaturated regulator.
        double costToGo(const Vector &x, const Vector &target) const
        {
            const Vector e = x - target;
            return e.dot(P_ * e);
        }

        /// The saturated feedback a = sat(−K(x − target)), |aᵢ| ≤ aMax.
        Control control(const Vector &x, const Vector &target) const
        {
            Control a = -(K_ * (x - target));
            for (int i = 0; i < D; ++i)
                a(i) = std::clamp(a(i), -limits_.aMax, limits_.aMax);
            return a;
        }

        /// One constant piece of the closed loop for OMPL's steer(): a = control(x, target)
        /// held for k·step seconds, k ∈ [1, maxSteps] the whole number of steps that minimises
        /// the cost-to-go at its end. Returns k (≥ 1). Allocation-free.
        /// @throws std::invalid_argument when step ≤ 0 or maxSteps < 1.
        int steerPiece(const Vector &x, const Vector &target, double step, int maxSteps, Control &a) const
        {
            if (!(step > 0.0) || maxSteps < 1)
                throw std::invalid_argument("LqrSteering::steerPiece: step must be positive and maxSteps ≥ 1");
            a = control(x, target);
            int best = 1;
            double bestCost = std::numeric_limits<double>::infinity();
            for (int k = 1; k <= maxSteps; ++k)
            {
                const double c = costToGo(propagateDoubleIntegrator<D>(x, a, k * step), target);
                if (c < bestCost)
                {
                    bestCost = c;
                    best = k;
                }
            }
            return best;
        }

        /// Runs the sampled-data closed loop (zero-order hold: a = control(x, target) held for
        /// each @p step, propagated exactly) until ‖x − target‖ ≤ @p tolerance or
        /// @p maxDuration, and returns the closest approach (least eᵀPe) with the exact
        /// running cost ∫(eᵀQe + aᵀRa)dt up to it (3-point Gauss–Legendre per step, exact for
        /// the quartic integrand).
        /// @throws std::invalid_argument when step, maxDuration or tolerance is not positive.
        LqrRollout<D> rollout(const Vector &from, const Vector &target, double step, double maxDuration,
                              double tolerance) const
        {
            if (!(step > 0.0) || !(maxDuration > 0.0) || !(tolerance > 0.0))
                throw std::invalid_argument("LqrSteering::rollout: step, maxDuration and tolerance must be positive");
            if (!from.allFinite() || !target.allFinite())
                throw std::invalid_argument("LqrSteering::rollout: non-finite state");
            // Gauss–Legendre nodes/weights on [0, 1].
            static constexpr double kNodes[3] = {0.5 - 0.3872983346207417, 0.5, 0.5 + 0.3872983346207417};
            static constexpr double kWeights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
            LqrRollout<D> best;
            best.end = from;
            best.endCostToGo = costToGo(from, target);
            best.endError = (from - target).norm();
            best.reached = best.endError <= tolerance;
            Vector x = from;
            double cost = 0.0;
            const int maxSteps = static_cast<int>(std::ceil(maxDuration / step - 1e-9));
            for (int k = 1; k <= maxSteps && !best.reached; ++k)
            {
                const Control a = control(x, target);
                for (int g = 0; g < 3; ++g)
                {
                    const Vector e = propagateDoubleIntegrator<D>(x, a, kNodes[g] * step) - target;
                    cost += step * kWeights[g] * (e.dot(Q_ * e) + a.dot(R_ * a));
                }
                x = propagateDoubleIntegrator<D>(x, a, step);
                const double ctg = costToGo(x, target);
                const double err = (x - target).norm();
                if (ctg < best.endCostToGo || err <= tolerance)
                {
                    best.end = x;
                    best.endCostToGo = ctg;
                    best.endError = err;
                    best.duration = k * step;
                    best.cost = cost;
                    best.steps = k;
                    best.reached = err <= tolerance;
                }
            }
            return best;
        }

    private:
        DoubleIntegratorLimits<D> limits_;
        StateMatrix Q_;
        ControlMatrix R_;
        StateMatrix P_;
        GainMatrix K_;
    };
}  // namespace kinosteer

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file DoubleIntegrator.h
/// The d-axis double integrator p̈ = a: state x = (p, v) ∈ R^{2d} (positions in m, then
/// velocities in m/s), control a ∈ R^d with |aᵢ| ≤ a_max (m/s²), positions boxed and
/// |vᵢ| ≤ v_max. In first-order form ẋ = Ax + Ba with A = [0 I; 0 0], B = [0; I].
/// Propagation under a constant control is exact (no ODE stepping):
///   p(t) = p + v·t + ½a·t²,   v(t) = v + a·t.

#include <Eigen/Core>

#include <cmath>
#include <stdexcept>
#include <string>

namespace kinosteer
{
    /// State (p, v) of the d-axis double integrator.
    template <int D>
    using DoubleIntegratorVector = Eigen::Matrix<double, 2 * D, 1>;
    /// Per-axis quantity (position, velocity or acceleration) of the d-axis double integrator.
    template <int D>
    using AxisVector = Eigen::Matrix<double, D, 1>;

    /// Bounds of a d-axis double integrator.
    template <int D>
    struct DoubleIntegratorLimits
    {
        static_assert(D >= 1 && D <= 3, "the double integrator has 1, 2 or 3 axes");
        AxisVector<D> pLow{AxisVector<D>::Constant(-10.0)};  ///< m
        AxisVector<D> pHigh{AxisVector<D>::Constant(10.0)};  ///< m
        double vMax{2.0};                                     ///< |vᵢ| ≤ vMax, m/s
        double aMax{1.0};                                     ///< |aᵢ| ≤ aMax, m/s²

        /// Limits with the position range [@p low, @p high] on every axis (not validated).
        static DoubleIntegratorLimits box(double low, double high, double vMax, double aMax)
        {
            DoubleIntegratorLimits l;
            l.pLow.setConstant(low);
            l.pHigh.setConstant(high);
            l.vMax = vMax;
            l.aMax = aMax;
            return l;
        }

        /// @throws std::invalid_argument when a bound is not finite, pLow ≥ pHigh on an axis,
        ///         or vMax / aMax is not positive.
        void validate() const
        {
            for (int i = 0; i < D; ++i)
                if (!std::isfinite(pLow(i)) || !std::isfinite(pHigh(i)) || !(pLow(i) < pHigh(i)))
                    throw std::invalid_argument("position bounds of axis " + std::to_string(i) +
                                                " must be finite with low < high (got [" + std::to_string(pLow(i)) +
                                                ", " + std::to_string(pHigh(i)) + "])");
            if (!(vMax > 0.0) || !std::isfinite(vMax))
                throw std::invalid_argument("vMax must be positive and finite (got " + std::to_string(vMax) + ")");
            if (!(aMax > 0.0) || !std::isfinite(aMax))
                throw std::invalid_argument("aMax must be positive and finite (got " + std::to_string(aMax) + ")");
        }

        /// True when @p x lies inside the position and velocity bounds.
        bool contains(const DoubleIntegratorVector<D> &x) const
        {
            for (int i = 0; i < D; ++i)
                if (!(x(i) >= pLow(i) && x(i) <= pHigh(i) && std::fabs(x(D + i)) <= vMax))
                    return false;
            return true;
        }
    };

    /// The exact state after holding acceleration @p a for @p t seconds from @p x.
    template <int D>
    inline DoubleIntegratorVector<D> propagateDoubleIntegrator(const DoubleIntegratorVector<D> &x,
                                                               const AxisVector<D> &a, double t)
    {
        DoubleIntegratorVector<D> out;
        out.template head<D>() = x.template head<D>() + t * x.template tail<D>() + (0.5 * t * t) * a;
        out.template tail<D>() = x.template tail<D>() + t * a;
        return out;
    }

    /// A = [0 I; 0 0] (2d × 2d) and B = [0; I] (2d × d) of the d-axis double integrator.
    Eigen::MatrixXd doubleIntegratorA(int d);
    Eigen::MatrixXd doubleIntegratorB(int d);
}  // namespace kinosteer

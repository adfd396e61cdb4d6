// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file FixedFinalStateSteering.h
/// Exact optimal connection of two double-integrator states with free final time
/// (Webb & van den Berg 2013, "Kinodynamic RRT*", §IV–V), cost
/// @f[ c(\tau) = \int_0^\tau (1 + r\,\|a(t)\|^2)\,dt = \tau + r\int_0^\tau \|a\|^2 dt. @f]
///
/// For a fixed arrival time τ the minimum-energy control is linear in time, so each axis
/// follows the cubic Hermite curve through (p₀, v₀) at t = 0 and (p₁, v₁) at t = τ:
///   p(t) = p₀ + v₀t + c₂t² + c₃t³,  c₂ = (3Δ − (2v₀ + v₁)τ)/τ²,  c₃ = ((v₀ + v₁)τ − 2Δ)/τ³,
/// with Δ = p₁ − p₀ (the plain position difference). Its energy gives, summed over the axes,
///   c(τ) = τ + γ/τ³ − β/τ² + α/τ,
///   α = 4r·Σ(v₀² + v₀v₁ + v₁²),  β = 12r·ΣΔ(v₀ + v₁),  γ = 12r·ΣΔ².
/// (From the Gramian form c = τ + r·[12d_p²/τ³ − 12d_p·d_v/τ² + 4d_v²/τ] with the drift-
/// corrected d_p = Δ − v₀τ, d_v = v₁ − v₀: expanding d_p in τ gives the α, β, γ above.)
/// dc/dτ = 0 is, times τ⁴, the quartic
///   τ⁴ − α·τ² + 2β·τ − 3γ = 0  ⇔  τ⁴ − 4r(v₀² + v₀v₁ + v₁²)τ² + 24rΔ(v₀ + v₁)τ − 36rΔ² = 0,
/// whose positive root of least cost is the optimal τ*. (0,0) → (1,0), r = 1: τ⁴ = 36,
/// τ* = √6, c* = √6 + 12/6^{3/2} = 8/√6.
///
/// Bounds: the optimal connection is **rejected, not retimed**, when its acceleration
/// leaves |aᵢ| ≤ a_max, its velocity |vᵢ| ≤ v_max or its position the box at any time
/// (Path::withinLimits, checked exactly: a is linear, v quadratic, p cubic in t).
/// Retiming would give up optimality, and with it the exact sub-path property
/// d(a, m) + d(m, b) = d(a, b) that planners and sanity checks rely on.
///
/// The cost is not continuous on the diagonal: c*(x, x) = 0 (the empty trajectory), but a
/// moving state x = (p, v ≠ 0) needs c*(x, x + ε) → 2√(12r)·‖v‖ as ε → 0 (it must loop back).

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "kinosteer/steering/DoubleIntegrator.h"
#include "kinosteer/steering/Quartic.h"

namespace kinosteer
{
    /// An optimal fixed-final-state connection: per-axis cubic coefficients and duration.
    template <int D>
    struct FixedFinalStatePath
    {
        DoubleIntegratorVector<D> start{DoubleIntegratorVector<D>::Zero()};
        AxisVector<D> c2{AxisVector<D>::Zero()};  ///< m/s²·½, see the file comment
        AxisVector<D> c3{AxisVector<D>::Zero()};  ///< m/s³·⅙
        double duration{0.0};                      ///< τ*, s
        double cost{0.0};                          ///< τ* + r∫‖a‖², s
        bool withinLimits{true};                   ///< acceleration, velocity and position bounds hold

        /// State at time @p t ∈ [0, duration] (clamped).
        DoubleIntegratorVector<D> stateAt(double t) const
        {
            t = std::clamp(t, 0.0, duration);
            DoubleIntegratorVector<D> x;
            const auto p0 = start.template head<D>();
            const auto v0 = start.template tail<D>();
            x.template head<D>() = p0 + t * (v0 + t * (c2 + t * c3));
            x.template tail<D>() = v0 + t * (2.0 * c2 + (3.0 * t) * c3);
            return x;
        }
        /// Control (acceleration) at time @p t ∈ [0, duration] (clamped), m/s².
        AxisVector<D> accelerationAt(double t) const
        {
            t = std::clamp(t, 0.0, duration);
            return 2.0 * c2 + (6.0 * t) * c3;
        }
    };

    /// The Steering of the double integrator's fixed-final-state connection (the concept of
    /// RealVectorSteeringStateSpace). Pure math (no OMPL); all members are const and
    /// allocation-free.
    template <int D>
    class FixedFinalStateSteering
    {
    public:
        static constexpr unsigned int kDimension = 2 * D;
        using Vector = DoubleIntegratorVector<D>;
        using Path = FixedFinalStatePath<D>;

        /// @param limits bounds the connections are checked against (validated)
        /// @param r energy weight of the cost τ + r∫‖a‖², s⁴/m² (∫‖a‖² dt is in m²/s³) (> 0)
        /// @throws std::invalid_argument when r is not positive and finite, or the limits are invalid.
        explicit FixedFinalStateSteering(const DoubleIntegratorLimits<D> &limits, double r = 1.0)
          : limits_(limits), r_(r), rootR_(std::sqrt(r)), quarterRootR_(std::sqrt(std::sqrt(r)))
        {
            limits_.validate();
            if (!(r > 0.0) || !std::isfinite(r))
                throw std::invalid_argument("r must be positive and finite (got " + std::to_string(r) + ")");
        }

        const DoubleIntegratorLimits<D> &limits() const { return limits_; }
        double energyWeight() const { return r_; }

        /// The coefficients α, β, γ of c(τ) = τ + γ/τ³ − β/τ² + α/τ for @p from → @p to.
        void costCoefficients(const Vector &from, const Vector &to, double &alpha, double &beta, double &gamma) const
        {
            alpha = beta = gamma = 0.0;
            for (int i = 0; i < D; ++i)
            {
                const double dp = to(i) - from(i), v0 = from(D + i), v1 = to(D + i);
                alpha += v0 * v0 + v0 * v1 + v1 * v1;
                beta += dp * (v0 + v1);
                gamma += dp * dp;
            }
            alpha *= 4.0 * r_;
            beta *= 12.0 * r_;
            gamma *= 12.0 * r_;
        }

        /// c(τ) for an arbitrary duration τ > 0 (the optimum over τ is solve().cost).
        double costForDuration(const Vector &from, const Vector &to, double tau) const
        {
            double a, b, g;
            costCoefficients(from, to, a, b, g);
            return tau + ((g / tau - b) / tau + a) / tau;
        }

        /// The optimal connection. Identical states give duration 0 and cost 0; any two
        /// distinct finite states (with finite differences) get the global minimum of c(τ):
        /// τ* is a root of the cost quartic to rounding (minimizeFreeTimeCost() in Quartic.h
        /// states the guarantee), so c(τ*) ≤ c(τ) for every τ > 0 up to the rounding of c.
        /// @throws std::invalid_argument when a state has a non-finite entry.
        /// @throws std::logic_error only when the scaled coefficients leave the double range
        ///         (a position difference that overflows, |Δp| > DBL_MAX), never otherwise.
        Path solve(const Vector &from, const Vector &to) const
        {
            if (!from.allFinite() || !to.allFinite())
                throw std::invalid_argument("FixedFinalStateSteering: non-finite state");
            Path path;
            path.start = from;
            // τ = 0 reaches only the start itself: c*(x, x) = 0. Any other target, however
            // close, needs τ > 0 (and, for a moving state, a cost that does not vanish with
            // the distance: the cost is discontinuous on the diagonal).
            if (from == to)
                return path;
            // τ = σ·s with σ an exact power of two near the time scale max(r^¼·√|Δ|, √r·|v|):
            // the scaled coefficients α̂ = α/σ², β̂ = β/σ³, γ̂ = γ/σ⁴ are O(1) (no overflow or
            // underflow of Δ², v² at tiny or huge scales, no rounding added) and
            // c(τ) = σ·ĉ(s) with ĉ(s) = s + α̂/s − β̂/s² + γ̂/s³.
            double scale = 0.0;
            for (int i = 0; i < D; ++i)
                scale = std::max({scale, quarterRootR_ * std::sqrt(std::fabs(to(i) - from(i))),
                                  rootR_ * std::fabs(from(D + i)), rootR_ * std::fabs(to(D + i))});
            int exponent = 0;
            std::frexp(scale, &exponent);
            const double sigma = std::ldexp(1.0, exponent), inv = std::ldexp(1.0, -exponent);
            double as = 0.0, bs = 0.0, gs = 0.0;
            for (int i = 0; i < D; ++i)
            {
                const double dp = ((to(i) - from(i)) * inv) * inv, v0 = from(D + i) * inv, v1 = to(D + i) * inv;
                as += v0 * v0 + v0 * v1 + v1 * v1;
                bs += dp * (v0 + v1);
                gs += dp * dp;
            }
            // The cheapest positive root of s⁴ − α̂s² + 2β̂s − 3γ̂ (proven brackets, no throw).
            const FreeTimeCostMinimum best = minimizeFreeTimeCost(4.0 * r_ * as, 12.0 * r_ * bs, 12.0 * r_ * gs);
            const double bestTau = sigma * best.tau, bestCost = sigma * best.cost;
            if (!(bestTau > 0.0) || !std::isfinite(bestCost))
                throw std::logic_error("FixedFinalStateSteering: no optimal duration (states out of the double range?)");
            path.duration = bestTau;
            path.cost = bestCost;
            const double it = 1.0 / bestTau;
            for (int i = 0; i < D; ++i)
            {
                const double dp = to(i) - from(i), v0 = from(D + i), v1 = to(D + i);
                path.c2(i) = (3.0 * dp - (2.0 * v0 + v1) * bestTau) * it * it;
                path.c3(i) = ((v0 + v1) * bestTau - 2.0 * dp) * it * it * it;
            }
            path.withinLimits = checkLimits(path);
            return path;
        }

        /// What OMPL's distance() returns: τ* + r∫‖a‖².
        double cost(const Path &p) const { return p.cost; }

        /// Position-space length of the trajectory (m), estimated by the chords between
        /// kLengthSamples + 1 equally timed states: what sets the motion-check resolution.
        double length(const Path &p) const
        {
            double len = 0.0;
            AxisVector<D> prev = p.start.template head<D>();
            for (int k = 1; k <= kLengthSamples; ++k)
            {
                const AxisVector<D> cur = p.stateAt(p.duration * k / kLengthSamples).template head<D>();
                len += (cur - prev).norm();
                prev = cur;
            }
            return len;
        }

        /// The state at time fraction @p fraction ∈ [0, 1] of the optimal trajectory.
        Vector sample(const Path &p, double fraction) const { return p.stateAt(fraction * p.duration); }

        /// An upper bound of the cost between any two states inside the box [@p low, @p high]
        /// (positions on the first D axes, velocities on the last D): c* ≤ min_τ U(τ) with
        /// U(τ) = τ + 12r·ΣL²/τ³ + 24r·ΣL·V/τ² + 12r·ΣV²/τ (|Δ| ≤ L, |v| ≤ V per axis).
        double costBound(const Vector &low, const Vector &high) const
        {
            double g = 0.0, b = 0.0, a = 0.0;
            for (int i = 0; i < D; ++i)
            {
                const double L = high(i) - low(i);
                const double V = std::max(std::fabs(high(D + i)), std::fabs(low(D + i)));
                g += 12.0 * r_ * L * L;
                b += 24.0 * r_ * L * V;
                a += 12.0 * r_ * V * V;
            }
            // U is convex on τ > 0; golden-section on a bracket that contains its minimum.
            auto U = [&](double t) { return t + ((g / t + b) / t + a) / t; };
            double lo = 1e-6, hi = 1.0 + std::sqrt(a) + std::cbrt(b) + std::sqrt(std::sqrt(g));
            for (int it = 0; it < 200; ++it)
            {
                const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
                if (U(m1) < U(m2))
                    hi = m2;
                else
                    lo = m1;
            }
            return U(0.5 * (lo + hi));
        }

        /// Position diagonal of the box [@p low, @p high], m: the scale of the motion-check resolution.
        double lengthBound(const Vector &low, const Vector &high) const
        {
            return (high.template head<D>() - low.template head<D>()).norm();
        }

        bool symmetric() const { return false; }
        bool metric() const { return false; }
        /// Sub-paths of optimal connections are optimal connections (Bellman).
        bool geodesic() const { return true; }

        /// Exact check of the bounds along the whole trajectory.
        bool checkLimits(const Path &p) const
        {
            // Slack for rounding in the closed forms: 1e-9 of the bound (or 1e-12 m).
            const double aTol = limits_.aMax * (1.0 + kLimitSlack);
            const double vTol = limits_.vMax * (1.0 + kLimitSlack);
            const double tau = p.duration;
            for (int i = 0; i < D; ++i)
            {
                const double c2 = p.c2(i), c3 = p.c3(i), p0 = p.start(i), v0 = p.start(D + i);
                // a(t) = 2c₂ + 6c₃t: extremes at the ends.
                if (std::fabs(2.0 * c2) > aTol || std::fabs(2.0 * c2 + 6.0 * c3 * tau) > aTol)
                    return false;
                // v(t) = v₀ + 2c₂t + 3c₃t²: ends and the vertex t = −c₂/(3c₃).
                auto vel = [&](double t) { return v0 + t * (2.0 * c2 + 3.0 * c3 * t); };
                auto pos = [&](double t) { return p0 + t * (v0 + t * (c2 + c3 * t)); };
                if (std::fabs(vel(0.0)) > vTol || std::fabs(vel(tau)) > vTol)
                    return false;
                if (c3 != 0.0)
                {
                    const double tv = -c2 / (3.0 * c3);
                    if (tv > 0.0 && tv < tau && std::fabs(vel(tv)) > vTol)
                        return false;
                }
                // p(t): ends and the roots of v(t) = 0 inside (0, τ).
                const double span = limits_.pHigh(i) - limits_.pLow(i);
                const double lo = limits_.pLow(i) - kLimitSlack * span, hi = limits_.pHigh(i) + kLimitSlack * span;
                auto posOk = [&](double t) {
                    const double x = pos(t);
                    return x >= lo && x <= hi;
                };
                if (!posOk(0.0) || !posOk(tau))
                    return false;
                const double qa = 3.0 * c3, qb = 2.0 * c2, qc = v0;
                if (qa != 0.0)
                {
                    const double disc = qb * qb - 4.0 * qa * qc;
                    if (disc >= 0.0)
                    {
                        const double s = std::sqrt(disc);
                        for (double t : {(-qb - s) / (2.0 * qa), (-qb + s) / (2.0 * qa)})
                            if (t > 0.0 && t < tau && !posOk(t))
                                return false;
                    }
                }
                else if (qb != 0.0)
                {
                    const double t = -qc / qb;
                    if (t > 0.0 && t < tau && !posOk(t))
                        return false;
                }
            }
            return true;
        }

        /// Chords per length() estimate.
        static constexpr int kLengthSamples = 8;
        /// Relative slack of checkLimits(): a connection that touches a bound exactly must
        /// not be rejected for rounding (~1e-15 relative); 1e-9 is far above that and far
        /// below any physically meaningful excess.
        static constexpr double kLimitSlack = 1e-9;

    private:
        DoubleIntegratorLimits<D> limits_;
        double r_;
        double rootR_;         ///< √r, for the time scale of solve()
        double quarterRootR_;  ///< r^¼, for the time scale of solve()
    };
}  // namespace kinosteer

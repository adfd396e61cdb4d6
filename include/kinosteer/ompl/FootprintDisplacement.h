#pragma once
/// @file FootprintDisplacement.h
/// How fast the points of a robot footprint move along a steering path, per unit of the
/// interpolation fraction: the bound that sets the resolution of SteeringMotionValidator's
/// footprint mode.
///
/// For a path sampled at fraction f ∈ [0, 1] and a footprint whose points lie within r of
/// the reference point, footprintSpeedBound(steering, path, r) returns S with
/// @f[ \|q(f_b) - q(f_a)\| \le \int_{f_a}^{f_b} \|\dot q(f)\|\,df \le S\,|f_b - f_a| @f]
/// for every footprint point q. A point at body offset b (‖b‖ ≤ r) of a pose (p, θ) is
/// q = p + R(θ)b, so ‖q̇‖ ≤ ‖ṗ‖ + r|θ̇|; n = ⌈S/δ⌉ equally spaced checks then keep every
/// footprint point within δ of where it was at the previous check.

#include <algorithm>
#include <cmath>

#include "kinosteer/steering/DubinsSteering.h"
#include "kinosteer/steering/ReedsSheppSteering.h"
#include "kinosteer/steering/UnicycleSinusoidSteering.h"

namespace kinosteer
{
    template <int D>
    class FixedFinalStateSteering;
    template <int D>
    struct FixedFinalStatePath;

    /// Relative slack on the speed bounds, for the rounding of lengths, durations and input
    /// bounds (~1e-15 relative); 1e-9 adds no check in practice.
    inline constexpr double kFootprintSpeedSlack = 1e-9;

    /// A car path is sampled uniformly in arc length s (f = s/L); the reference point moves at
    /// 1 m per metre of s and the heading at |κ| ≤ κ_max (1/ρ when the path has an arc, else 0):
    /// @f[ S = (1 + r\,\kappa_{max})\,L. @f]
    inline double carFootprintSpeedBound(const CarPath &path, double r)
    {
        double kappaMax = 0.0;
        for (std::size_t i = 0; i < path.count; ++i)
            if (path.segments[i].type != SegmentType::Straight && path.segments[i].length != 0.0)
                kappaMax = 1.0 / path.radius;
        return (1.0 + r * kappaMax) * path.length() * (1.0 + kFootprintSpeedSlack);
    }

    /// Dubins: (1 + r/ρ)·L (carFootprintSpeedBound).
    inline double footprintSpeedBound(const DubinsSteering &, const DubinsPath &p, double r)
    {
        return carFootprintSpeedBound(p.path, r);
    }

    /// Reeds–Shepp: (1 + r/ρ)·L (carFootprintSpeedBound); reversing does not change speeds.
    inline double footprintSpeedBound(const ReedsSheppSteering &, const ReedsSheppPath &p, double r)
    {
        return carFootprintSpeedBound(p.path, r);
    }

    /// Unicycle sinusoid maneuver, sampled uniformly in time (f = t/T): |v| ≤ v_max (solve()
    /// keeps both inputs within their bounds) and |ω| ≤ ω̂ = max(|Δz1|/T1, 2π|α|/T2) (phase 1
    /// turns at the constant rate Δz1/T1, phase 2 at (2π/T2)·α·sin φ):
    /// @f[ S = T\,(v_{max} + r\,\hat\omega),\quad \hat\omega \le \omega_{max}. @f]
    inline double footprintSpeedBound(const UnicycleSinusoidSteering &s, const SinusoidManeuver &p, double r)
    {
        const double w1 = p.t1 > 0.0 ? std::fabs(p.dz1) / p.t1 : 0.0;
        const double w2 = p.t2 > 0.0 ? 2.0 * kPi * std::fabs(p.alpha) / p.t2 : 0.0;
        const double omegaHat = std::min(std::max(w1, w2), s.omegaMax());
        return p.duration() * (s.vMax() + r * omegaHat) * (1.0 + kFootprintSpeedSlack);
    }

    /// Double integrator (translation only, r does not enter), sampled uniformly in time
    /// (f = t/τ): each velocity axis vᵢ(t) = v₀ᵢ + 2c₂ᵢt + 3c₃ᵢt² takes its largest |vᵢ| at an
    /// end or at its vertex t = −c₂ᵢ/(3c₃ᵢ), so
    /// @f[ S = \tau\,\sqrt{\textstyle\sum_i \max_{t\in[0,\tau]} v_i(t)^2}\;\ge\;\tau\,\max_t\|v(t)\|. @f]
    template <int D>
    double footprintSpeedBound(const FixedFinalStateSteering<D> &, const FixedFinalStatePath<D> &p, double)
    {
        const double tau = p.duration;
        double sum = 0.0;
        for (int i = 0; i < D; ++i)
        {
            const double v0 = p.start(D + i), c2 = p.c2(i), c3 = p.c3(i);
            auto vel = [&](double t) { return std::fabs(v0 + t * (2.0 * c2 + 3.0 * c3 * t)); };
            double m = std::max(vel(0.0), vel(tau));
            if (c3 != 0.0)
            {
                const double tv = -c2 / (3.0 * c3);
                if (tv > 0.0 && tv < tau)
                    m = std::max(m, vel(tv));
            }
            sum += m * m;
        }
        return tau * std::sqrt(sum) * (1.0 + kFootprintSpeedSlack);
    }
}  // namespace kinosteer

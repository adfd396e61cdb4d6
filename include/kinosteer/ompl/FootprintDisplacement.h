// SPDX-License-Identifier: BSD-3-Clause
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
///
/// This file holds what is common to the systems; each system's own overload
/// `double footprintSpeedBound(const Steering &, const Steering::Path &, double r)` lives
/// beside its state space (DubinsStateSpace.h, ReedsSheppStateSpace.h,
/// UnicycleSinusoidStateSpace.h, DoubleIntegratorStateSpace.h), where SteeringMotionValidator
/// finds it by argument-dependent lookup.

#include <algorithm>
#include <cmath>

#include "kinosteer/steering/CarPath.h"

namespace kinosteer
{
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
}  // namespace kinosteer

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file ChainedForm.h
/// The unicycle ẋ = v cosθ, ẏ = v sinθ, θ̇ = ω and its chained form (Murray & Sastry 1993,
/// "Nonholonomic motion planning: steering using sinusoids", IEEE TAC 38(5), §III).
///
/// Global chart (a diffeomorphism of R² × R, θ unwrapped):
/// @f[ z_1 = \theta,\quad z_2 = x\cos\theta + y\sin\theta,\quad z_3 = x\sin\theta - y\cos\theta @f]
/// with inputs u1 = ω and u2 = v − z3·ω. Differentiating,
/// ż1 = u1, ż2 = v − z3·ω = u2, ż3 = z2·ω = z2·u1: the chained form.
/// Pure functions, no OMPL, no allocation.

#include <cmath>

#include "kinosteer/steering/Pose2.h"

namespace kinosteer
{
    /// Chained-form coordinates of a unicycle pose: z1 in radians, z2 and z3 in metres.
    struct ChainedState
    {
        double z1{0.0};
        double z2{0.0};
        double z3{0.0};
    };

    /// Body inputs of the unicycle: forward speed v (m/s) and turn rate ω (rad/s).
    struct UnicycleInput
    {
        double v{0.0};
        double omega{0.0};
    };

    /// Chained-form inputs: u1 = ω (rad/s), u2 = v − z3·ω (m/s).
    struct ChainedInput
    {
        double u1{0.0};
        double u2{0.0};
    };

    /// z = (θ, x cosθ + y sinθ, x sinθ − y cosθ). θ is not wrapped (the chart is global on
    /// R² × R).
    inline ChainedState toChained(const Pose2 &p)
    {
        const double c = std::cos(p.theta);
        const double s = std::sin(p.theta);
        return ChainedState{p.theta, p.x * c + p.y * s, p.x * s - p.y * c};
    }

    /// Inverse chart: θ = z1, x = z2 cos z1 + z3 sin z1, y = z2 sin z1 − z3 cos z1.
    inline Pose2 fromChained(const ChainedState &z)
    {
        const double c = std::cos(z.z1);
        const double s = std::sin(z.z1);
        return Pose2{z.z2 * c + z.z3 * s, z.z2 * s - z.z3 * c, z.z1};
    }

    /// u1 = ω, u2 = v − z3·ω at chained state @p z.
    inline ChainedInput toChainedInput(const ChainedState &z, const UnicycleInput &in)
    {
        return ChainedInput{in.omega, in.v - z.z3 * in.omega};
    }

    /// v = u2 + z3·u1, ω = u1 at chained state @p z.
    inline UnicycleInput toUnicycleInput(const ChainedState &z, const ChainedInput &u)
    {
        return UnicycleInput{u.u2 + z.z3 * u.u1, u.u1};
    }
}  // namespace kinosteer

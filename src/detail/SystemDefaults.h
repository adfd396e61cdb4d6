// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file SystemDefaults.h
/// The default of every steering parameter of the built-in systems, in one table: the
/// system plugins (their [problem] keys and `--list-keys`) and `kinosteer_analyze steer`
/// (its options) both read it, so a config and the command line never disagree about what
/// an unset parameter means. Not installed.

#include <string>

#include "detail/Parse.h"

namespace kinosteer::defaults
{
    /// Dubins and Reeds–Shepp cars.
    namespace car
    {
        inline constexpr double kTurningRadius = 1.0;  ///< ρ, m (OMPL.app's `turningradius`)
        inline constexpr double kSpeed = 1.0;          ///< forward speed of control planners, m/s
    }  // namespace car

    /// Reeds–Shepp connection cost L_fwd + w_rev·L_rev + w_cusp·cusps.
    namespace reeds_shepp
    {
        inline constexpr double kReverseWeight = 1.0;  ///< w_rev
        inline constexpr double kCuspCost = 0.0;       ///< w_cusp, m
    }  // namespace reeds_shepp

    /// The unicycle steered by sinusoids.
    namespace unicycle
    {
        inline constexpr double kVMax = 1.0;      ///< |v| bound, m/s
        inline constexpr double kOmegaMax = 1.0;  ///< |ω| bound, rad/s
    }  // namespace unicycle

    /// The double integrator (fixed-final-state and LQR steering).
    namespace double_integrator
    {
        inline constexpr double kAMax = 1.0;          ///< |a_i| bound, m/s²
        inline constexpr double kVMax = 2.0;          ///< |v_i| bound, m/s
        inline constexpr double kEnergyWeight = 1.0;  ///< r of the cost τ + r∫‖a‖², s⁴/m²
        inline constexpr double kQPosition = 1.0;     ///< LQR Q on the positions
        inline constexpr double kQVelocity = 1.0;     ///< LQR Q on the velocities
        inline constexpr double kLqrR = 1.0;          ///< LQR R = r·I
    }  // namespace double_integrator

    /// "@p help (default V)": the key documentation shows the value this table holds.
    inline std::string withDefault(const std::string &help, double value)
    {
        return help + " (default " + formatDouble(value) + ")";
    }
}  // namespace kinosteer::defaults

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file ControlSystems.h
/// Built-in driftless control-affine systems ẋ = Σ uᵢ gᵢ(x) for the Lie algebra rank
/// condition (LaValle, Planning Algorithms, §15.4 and §13.1.2; Murray & Sastry 1993).
///
/// | name               | state                  | fields                                                     | growth     |
/// |--------------------|------------------------|------------------------------------------------------------|------------|
/// | `unicycle`         | (x, y, θ)              | g1 = (cosθ, sinθ, 0), g2 = (0, 0, 1)                         | (2, 3)     |
/// | `chained3`         | (z1, z2, z3)           | g1 = (1, 0, z2), g2 = (0, 1, 0)                             | (2, 3)     |
/// | `chained4`         | (z1, z2, z3, z4)       | g1 = (1, 0, z2, z3), g2 = (0, 1, 0, 0)                      | (2, 3, 4)  |
/// | `brockett`         | (x1, x2, x3)           | g1 = (1, 0, −x2), g2 = (0, 1, x1)  ([g1, g2] = (0, 0, 2))   | (2, 3)     |
/// | `kinematic_car`    | (x, y, θ, φ)           | g1 = (cosθ, sinθ, tanφ/ℓ, 0), g2 = (0, 0, 0, 1), ℓ = 1 m    | (2, 3, 4)  |
/// | `unicycle_trailer` | (x, y, θ0, θ1)         | g1 = (cosθ0, sinθ0, 0, sin(θ0−θ1)/d), g2 = (0, 0, 1, 0), d = 1 m | (2, 3, 4) |
/// | `rotation_fields`  | (x1, x2, x3)           | Lz = (−x2, x1, 0), Lx = (0, −x3, x2)                        | (2, 2, …) fails |
///
/// The rotation fields generate so(3): [Lz, Lx] = (−x3, 0, x1) is the rotation about the x2
/// axis. All three are tangent to the spheres |x| = const, so the distribution has rank 2 away
/// from the origin (0 at it) and never 3.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "kinosteer/analysis/LieBracket.h"

namespace kinosteer::lie
{
    /// A driftless control-affine system and the box its states are sampled from.
    struct ControlSystem
    {
        std::string name;
        std::string description;               ///< the equations, one line
        std::vector<std::string> coordinates;  ///< names of the state coordinates
        std::vector<VectorFieldPtr> fields;    ///< g1 … gm
        Eigen::VectorXd sampleLow;             ///< sampling box for state-free analysis
        Eigen::VectorXd sampleHigh;

        int dimension() const { return static_cast<int>(coordinates.size()); }
    };

    /// Names of the built-in systems, sorted.
    std::vector<std::string> controlSystemNames();

    /// The built-in system @p name.
    /// @throws std::invalid_argument "unknown system 'NAME' (known: …)".
    ControlSystem controlSystem(const std::string &name);
}  // namespace kinosteer::lie

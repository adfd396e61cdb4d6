// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file CarPathTurning.h
/// The total absolute turning of a car path: what the heading component of a motion check
/// has to resolve (SE2SteeringStateSpace::validSegmentCount).

#include <cmath>

#include "kinosteer/steering/CarPath.h"

namespace kinosteer
{
    /// Total absolute turning of @p path, radians:
    /// @f[ \Theta = \sum_i |\kappa_i|\,|l_i| = \frac{1}{\rho}\sum_{i\,\in\,\mathrm{arcs}} |l_i|. @f]
    /// The heading changes by the signed sum of the arcs' angles, so
    /// Θ ≥ |wrap(θ_end − θ_start)| for every path.
    inline double carPathTurning(const CarPath &path)
    {
        double arcs = 0.0;
        for (std::size_t i = 0; i < path.count; ++i)
            if (path.segments[i].type != SegmentType::Straight)
                arcs += std::fabs(path.segments[i].length);
        return arcs / path.radius;
    }
}  // namespace kinosteer

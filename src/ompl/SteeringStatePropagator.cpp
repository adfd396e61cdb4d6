// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/ompl/SteeringStatePropagator.h"

#include <algorithm>
#include <cmath>

namespace kinosteer
{
    bool SteeringStatePropagator::steerFor(const ompl::base::State *from, const ompl::base::State *to,
                                           ompl::control::Control *result, double &duration) const
    {
        double exact = 0.0;
        if (!steerPiece(from, to, result, exact) || !(exact > 0.0) || !std::isfinite(exact))
            return false;
        const double step = si_->getPropagationStepSize();
        // Round up, so a re-timed control never moves faster than its bound (a duration that
        // is a whole number of steps up to rounding may gain a step: it is then slower).
        const double steps = std::max(1.0, std::ceil(exact / step));
        const double rounded = steps * step;
        if (retime(result, exact, rounded))
            duration = rounded;
        else
            duration = exact;
        return true;
    }
}  // namespace kinosteer

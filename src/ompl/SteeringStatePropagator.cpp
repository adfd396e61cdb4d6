#include "kinosteer/ompl/SteeringStatePropagator.h"

#include <algorithm>
#include <cmath>

namespace kinosteer
{
    bool SteeringStatePropagator::steer(const ompl::base::State *from, const ompl::base::State *to,
                                        ompl::control::Control *result, double &duration) const
    {
        double exact = 0.0;
        if (!steerPiece(from, to, result, exact) || !(exact > 0.0) || !std::isfinite(exact))
            return false;
        const double step = si_->getPropagationStepSize();
        // Round up, so a re-timed control never needs to move faster than its bound. The
        // 1e-9 slack keeps a duration that is a whole number of steps from gaining one.
        const double steps = std::max(1.0, std::ceil(exact / step - 1e-9));
        const double rounded = steps * step;
        if (retime(result, exact, rounded))
            duration = rounded;
        else
            duration = exact;
        return true;
    }
}  // namespace kinosteer

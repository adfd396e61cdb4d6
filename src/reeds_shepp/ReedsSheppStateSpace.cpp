#include "kinosteer/reeds_shepp/ReedsSheppStateSpace.h"

namespace kinosteer
{
    ReedsSheppStateSpace::ReedsSheppStateSpace(double turningRadius, ReedsSheppCost cost)
      : SE2SteeringStateSpace<ReedsSheppSteering>(ReedsSheppSteering(turningRadius, cost))
    {
        setName("KinosteerReedsShepp" + getName());
        type_ = STATE_SPACE_KINOSTEER_REEDS_SHEPP;
    }
}  // namespace kinosteer

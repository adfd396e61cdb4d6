#include "kinosteer/dubins/DubinsStateSpace.h"

namespace kinosteer
{
    DubinsStateSpace::DubinsStateSpace(double turningRadius)
      : SE2SteeringStateSpace<DubinsSteering>(DubinsSteering(turningRadius))
    {
        setName("KinosteerDubins" + getName());
        type_ = STATE_SPACE_KINOSTEER_DUBINS;
    }
}  // namespace kinosteer

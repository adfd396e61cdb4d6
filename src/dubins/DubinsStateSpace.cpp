#include "kinosteer/dubins/DubinsStateSpace.h"

namespace kinosteer
{
    DubinsStateSpace::DubinsStateSpace(double turningRadius)
      : SE2SteeringStateSpace<DubinsSteering>(DubinsSteering(turningRadius))
    {
        setName("KinosteerDubins" + getName());
        type_ = ompl::base::STATE_SPACE_SE2;  // cost = length ≥ Euclidean distance (type-id rule, SE2SteeringStateSpace.h)
    }
}  // namespace kinosteer

#include "kinosteer/ompl/ReedsSheppStateSpace.h"

namespace kinosteer
{
    ReedsSheppStateSpace::ReedsSheppStateSpace(double turningRadius, ReedsSheppCost cost)
      : SE2SteeringStateSpace<ReedsSheppSteering>(ReedsSheppSteering(turningRadius, cost))
    {
        setName("KinosteerReedsShepp" + getName());
        // Type-id rule (SE2SteeringStateSpace.h): SE(2) when cost ≥ Euclidean distance, i.e. w_rev ≥ 1.
        type_ = cost.reverseWeight >= 1.0 ? ompl::base::STATE_SPACE_SE2 : STATE_SPACE_KINOSTEER_REEDS_SHEPP;
    }
}  // namespace kinosteer

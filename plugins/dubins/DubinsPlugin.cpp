// The `dubins` system: the Dubins car (forward only), analytical connections along
// Dubins paths and sampled (speed, curvature) controls.

#include "../CarPlugin.h"
#include "kinosteer/dubins/DubinsPropagator.h"
#include "kinosteer/dubins/DubinsStateSpace.h"

namespace kinosteer::plugins
{
    class DubinsSystem : public plugin::System
    {
    public:
        std::string name() const override { return "dubins"; }
        std::string description() const override
        {
            return "Dubins car: forward at constant speed, curvature |k| <= 1/rho; Dubins paths connect states";
        }
        std::vector<plugin::KeyDoc> keys() const override { return carKeys(); }
        plugin::SystemSetup create(const plugin::Keys &keys, const ompl::base::RealVectorBounds &bounds) const override
        {
            const double rho = positiveNumber(keys, "turningradius", 1.0);
            auto space = std::make_shared<DubinsStateSpace>(rho);
            return carSetup<DubinsStateSpace, DubinsPropagator>(
                keys, bounds, space, false, [rho](ompl::control::SpaceInformation *si) {
                    return std::make_shared<DubinsPropagator>(
                        plugin::borrow(si), rho);
                });
        }
    };
}  // namespace kinosteer::plugins

KINOSTEER_SYSTEM_PLUGIN(kinosteer::plugins::DubinsSystem)

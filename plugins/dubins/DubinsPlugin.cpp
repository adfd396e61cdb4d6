// SPDX-License-Identifier: BSD-3-Clause
// The `dubins` system: the Dubins car (forward only), analytical connections along
// Dubins paths (or, with symmetric = 1, OMPL's symmetric Dubins space) and sampled
// (speed, curvature) controls.

#include "../CarPlugin.h"
#include "kinosteer/ompl/DubinsPropagator.h"
#include "kinosteer/ompl/DubinsStateSpace.h"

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
        std::vector<plugin::KeyDoc> keys() const override
        {
            auto k = carKeys();
            k.push_back({"symmetric",
                         "1: OMPL's symmetric Dubins space (OMPL.app's statespace = dubinssymmetric) for analytical "
                         "connections: distance = min of the forward Dubins paths a->b and b->a, interpolate follows "
                         "the shorter one, the b->a path driven in reverse when it is the shorter (symmetric, not "
                         "metric). The control planners keep the forward-only car: its forward Dubins space, "
                         "forward controls, and steer() along forward Dubins paths (default 0: forward Dubins "
                         "everywhere)"});
            return k;
        }
        plugin::SystemSetup create(const plugin::Keys &keys, const ompl::base::RealVectorBounds &bounds) const override
        {
            const double rho = carTurningRadius(keys, bounds);
            const bool symmetric = plugin::wholeNumber(keys, "symmetric", 0, 0, 1) == 1;
            auto space = std::make_shared<DubinsStateSpace>(rho, symmetric);
            // The dynamics only drive forward: the control planners measure with the forward
            // Dubins distance whichever space the analytical connections use.
            auto controlStateSpace = symmetric ? std::make_shared<DubinsStateSpace>(rho) : nullptr;
            return carSetup<DubinsStateSpace, DubinsPropagator>(
                keys, bounds, space, false,
                [rho](ompl::control::SpaceInformation *si) {
                    return std::make_shared<DubinsPropagator>(plugin::borrow(si), rho);
                },
                controlStateSpace);
        }
    };
}  // namespace kinosteer::plugins

KINOSTEER_SYSTEM_PLUGIN(kinosteer::plugins::DubinsSystem)

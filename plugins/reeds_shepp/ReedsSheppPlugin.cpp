// SPDX-License-Identifier: BSD-3-Clause
// The `reeds_shepp` system: the Reeds–Shepp car (forward and reverse), analytical
// connections along (optionally reverse- and cusp-weighted) Reeds–Shepp paths.

#include "../CarPlugin.h"
#include "kinosteer/ompl/ReedsSheppPropagator.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"

namespace kinosteer::plugins
{
    class ReedsSheppSystem : public plugin::System
    {
    public:
        std::string name() const override { return "reeds_shepp"; }
        std::string description() const override
        {
            return "Reeds-Shepp car: forward and reverse, |k| <= 1/rho; cost L_fwd + w_rev L_rev + w_cusp cusps";
        }
        std::vector<plugin::KeyDoc> keys() const override
        {
            auto k = carKeys();
            k.push_back({"reverse_weight", defaults::withDefault("weight of reverse driving in the connection cost", defaults::reeds_shepp::kReverseWeight)});
            k.push_back({"cusp_cost", defaults::withDefault("cost added per gear switch, metres", defaults::reeds_shepp::kCuspCost)});
            return k;
        }
        plugin::SystemSetup create(const plugin::Keys &keys, const ompl::base::RealVectorBounds &bounds) const override
        {
            const double rho = carTurningRadius(keys, bounds);
            ReedsSheppCost cost;
            cost.reverseWeight = keys.number("reverse_weight", defaults::reeds_shepp::kReverseWeight);
            cost.cuspCost = keys.number("cusp_cost", defaults::reeds_shepp::kCuspCost);
            if (cost.reverseWeight < 0.0)
                keys.fail("reverse_weight", "must be >= 0");
            if (cost.cuspCost < 0.0)
                keys.fail("cusp_cost", "must be >= 0");
            auto space = std::make_shared<ReedsSheppStateSpace>(rho, cost);
            return carSetup<ReedsSheppStateSpace, ReedsSheppPropagator>(
                keys, bounds, space, true, [rho, cost](ompl::control::SpaceInformation *si) {
                    return std::make_shared<ReedsSheppPropagator>(
                        plugin::borrow(si), rho, cost);
                });
        }
    };
}  // namespace kinosteer::plugins

KINOSTEER_SYSTEM_PLUGIN(kinosteer::plugins::ReedsSheppSystem)

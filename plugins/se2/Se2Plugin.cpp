// SPDX-License-Identifier: BSD-3-Clause
// The `se2` system: a planar rigid body with no dynamics, what OMPL.app plans for a 2-D
// config without `control` (SE2RigidBodyPlanning). Connections are OMPL's SE(2)
// interpolation: x, y linear and the heading along the shorter arc. There are no controls,
// so only geometric planners run (in the analytical connection mode).

#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>

#include "kinosteer/steering/Angle.h"
#include "kinosteer/ompl/SE2SteeringStateSpace.h"
#include "kinosteer/plugin/SystemPlugin.h"

namespace kinosteer::plugins
{
    namespace
    {
        /// The heading change of OMPL's SO2StateSpace::interpolate from @p from to @p to
        /// (both in [−π, π]): the shorter way, and +diff when both ways are π.
        double so2Difference(double from, double to)
        {
            double d = to - from;
            if (std::fabs(d) > M_PI)
                d = d > 0.0 ? d - 2.0 * M_PI : d + 2.0 * M_PI;
            return d;
        }
    }  // namespace

    class Se2System : public plugin::System
    {
    public:
        std::string name() const override { return "se2"; }
        std::string description() const override
        {
            return "planar rigid body without dynamics (OMPL.app's SE2 rigid body): straight SE(2) interpolation, "
                   "geometric planners only";
        }
        std::vector<plugin::KeyDoc> keys() const override { return {}; }
        plugin::SystemSetup create(const plugin::Keys &, const ompl::base::RealVectorBounds &bounds) const override
        {
            auto space = std::make_shared<ompl::base::SE2StateSpace>();
            space->setBounds(bounds);
            plugin::SystemSetup s;
            s.steeringSpace = space;
            // Parameter f ∈ [0, 1]: the reference point moves |Δp| and turns |Δθ| per unit f.
            s.traversal = [](const ompl::base::State *a,
                             const ompl::base::State *b) -> std::unique_ptr<collision::PathTraversal> {
                const Pose2 p = poseOf(a), q = poseOf(b);
                const double dx = q.x - p.x, dy = q.y - p.y, dth = so2Difference(p.theta, q.theta);
                return std::make_unique<collision::FunctionTraversal>(
                    1.0,
                    [p, dx, dy, dth](double f) {
                        return Pose2{p.x + f * dx, p.y + f * dy, wrapPi(p.theta + f * dth)};
                    },
                    std::hypot(dx, dy), std::fabs(dth));
            };
            s.pose = [](const ompl::base::State *st) { return poseOf(st); };
            s.setPose = [](ompl::base::State *st, const Pose2 &p) { kinosteer::setPose(st, p); };
            s.symmetric = true;
            s.drivesAlongHeading = false;
            return s;
        }
    };
}  // namespace kinosteer::plugins

KINOSTEER_SYSTEM_PLUGIN(kinosteer::plugins::Se2System)

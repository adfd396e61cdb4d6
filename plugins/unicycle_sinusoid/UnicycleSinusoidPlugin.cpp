// SPDX-License-Identifier: BSD-3-Clause
// The `unicycle_sinusoid` system: a unicycle with bounded (v, ω), connected analytically
// by Murray–Sastry sinusoidal steering in chained form.

#include <ompl/control/SpaceInformation.h>

#include "kinosteer/collision/ContinuousMotionValidator.h"
#include "kinosteer/ompl/SteeringMotionValidator.h"
#include "kinosteer/plugin/SystemPlugin.h"
#include "detail/SystemDefaults.h"
#include "kinosteer/ompl/UnicycleControlSpace.h"
#include "kinosteer/ompl/UnicycleSinusoidPropagator.h"
#include "kinosteer/ompl/UnicycleSinusoidStateSpace.h"

namespace kinosteer::plugins
{
    class UnicycleSinusoidSystem : public plugin::System
    {
    public:
        std::string name() const override { return "unicycle_sinusoid"; }
        std::string description() const override
        {
            return "unicycle |v| <= v_max, |w| <= omega_max; Murray-Sastry sinusoidal steering connects states";
        }
        std::vector<plugin::KeyDoc> keys() const override
        {
            using defaults::withDefault;
            return {{"v_max", withDefault("forward speed bound, m/s; usable range 1e-6 to 1e6 times the workspace's "
                                          "diagonal L per second",
                                          defaults::unicycle::kVMax)},
                    {"omega_max", withDefault("turn rate bound, rad/s; usable range: the turning radius "
                                              "v_max/omega_max is 1e-6 to 1e6 times L",
                                              defaults::unicycle::kOmegaMax)},
                    {"propagation_step", "control propagation step in seconds (default 0.1); usable range 1e-6 to "
                                         "1e6 times L / v_max"},
                    {"min_control_steps", "minimum control duration in steps (default 1)"},
                    {"max_control_steps", "maximum control duration in steps (default 50)"}};
        }
        plugin::SystemSetup create(const plugin::Keys &keys, const ompl::base::RealVectorBounds &bounds) const override
        {
            // Ranges at the workspace's scale L: v_max in [1e-6, 1e6]·L/s and the turning
            // radius v_max/omega_max in [1e-6, 1e6]·L, so omega_max ∈ v_max/L·[1e-6, 1e6].
            const double diagonal = plugin::workspaceDiagonal(keys, bounds);
            const double vMax = plugin::scaledNumber(keys, "v_max", defaults::unicycle::kVMax, diagonal, "m/s",
                                                     "the workspace's diagonal per second");
            const double omegaMax = plugin::rangedNumber(
                keys, "omega_max", defaults::unicycle::kOmegaMax, vMax / (plugin::kUsableScaleHigh * diagonal),
                vMax / (plugin::kUsableScaleLow * diagonal), "rad/s",
                "given v_max = " + plugin::formatKeyNumber(vMax) +
                    " m/s: the turning radius v_max/omega_max must be 1e-6 to 1e6 times the workspace's diagonal, " +
                    plugin::formatKeyNumber(diagonal, 3) + " m");
            auto space = std::make_shared<UnicycleSinusoidStateSpace>(vMax, omegaMax);
            space->setBounds(bounds);
            plugin::SystemSetup s;
            s.steeringSpace = space;
            s.steeringValidator = [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::MotionValidatorPtr {
                return std::make_shared<SteeringMotionValidator<UnicycleSinusoidStateSpace>>(si);
            };
            // The maneuver is parameterized by its fraction f ∈ [0, 1]: over a maneuver of
            // duration T the reference point moves at most v_max·T and turns at most ω_max·T per unit f.
            const UnicycleSinusoidStateSpace *raw = space.get();
            s.traversal = collision::steeringTraversalFactory(raw, [raw, vMax, omegaMax](const auto &path) {
                const double t = raw->steering().cost(path);
                return std::pair<double, double>(vMax * t, omegaMax * t);
            });
            s.controlStateSpace = space;
            s.controlSpace = std::make_shared<UnicycleControlSpace>(space);
            s.propagator = [](ompl::control::SpaceInformation *si, bool steer) -> ompl::control::StatePropagatorPtr {
                ompl::control::StatePropagatorPtr p = std::make_shared<UnicycleSinusoidPropagator>(plugin::borrow(si));
                return steer ? p : plugin::withoutSteering(si, p);
            };
            // One propagation step: a constant (v, ω) is an exact twist; a maneuver step is the
            // propagator's closed form over [0, duration], within the input bounds throughout
            // (re-timed maneuvers only slow down). The propagator has no mutable state, so one
            // instance on a private space information serves every planner thread.
            auto stepSi = std::make_shared<ompl::control::SpaceInformation>(space, s.controlSpace);
            auto stepPropagator = std::make_shared<UnicycleSinusoidPropagator>(stepSi);
            s.controlTraversal = [stepSi, stepPropagator, vMax, omegaMax](
                                     const ompl::base::State *st, const ompl::control::Control *c,
                                     double duration) -> std::unique_ptr<collision::PathTraversal> {
                const auto *u = c->as<UnicycleControlSpace::ControlType>();
                const Pose2 start = poseOf(st);
                if (!u->steered)
                    return std::make_unique<collision::TwistTraversal>(start, u->v(), u->omega(), duration);
                const UnicycleSinusoidPropagator *p = stepPropagator.get();
                return std::make_unique<collision::FunctionTraversal>(
                    duration, [p, u, start](double t) { return p->propagatePose(start, *u, t); }, vMax, omegaMax);
            };
            plugin::readPropagationKeys(keys, s, diagonal / vMax);
            s.pose = [](const ompl::base::State *st) { return poseOf(st); };
            s.setPose = [](ompl::base::State *st, const Pose2 &p) { kinosteer::setPose(st, p); };
            s.symmetric = false;
            return s;
        }
    };
}  // namespace kinosteer::plugins

KINOSTEER_SYSTEM_PLUGIN(kinosteer::plugins::UnicycleSinusoidSystem)

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared by the Dubins and Reeds–Shepp plugins: the car keys and the OMPL objects built from them.

#include <ompl/control/SpaceInformation.h>

#include <cmath>
#include <memory>

#include "kinosteer/collision/CarConnector.h"
#include "kinosteer/ompl/CarPropagator.h"
#include "kinosteer/ompl/SteeringMotionValidator.h"
#include "kinosteer/collision/PathTraversal.h"
#include "kinosteer/plugin/SystemPlugin.h"
#include "detail/SystemDefaults.h"

namespace kinosteer::plugins
{
    inline std::vector<plugin::KeyDoc> carKeys()
    {
        using defaults::withDefault;
        return {{"turningradius", withDefault("turning radius ρ in metres, OMPL.app's key; usable range 1e-6 to 1e6 "
                                              "times the workspace's diagonal L",
                                              defaults::car::kTurningRadius)},
                {"speed", withDefault("forward speed of the car in m/s; usable range 1e-6 to 1e6 times L per second",
                                      defaults::car::kSpeed)},
                {"propagation_step", "control propagation step in seconds (default 0.1); usable range 1e-6 to 1e6 "
                                     "times L / speed"},
                {"alternative_words", "steered control planners try up to this many longer words when the "
                                      "shortest collides (default 0: shortest only)"},
                {"min_control_steps", "minimum control duration in steps (default 1)"},
                {"max_control_steps", "maximum control duration in steps (default 50)"}};
    }

    using plugin::positiveNumber;

    /// The car's turning radius: turningradius, 1e-6 to 1e6 times the workspace's diagonal.
    inline double carTurningRadius(const plugin::Keys &keys, const ompl::base::RealVectorBounds &bounds)
    {
        return plugin::scaledNumber(keys, "turningradius", defaults::car::kTurningRadius,
                                    plugin::workspaceDiagonal(keys, bounds), "m", "the workspace's diagonal");
    }

    /// Fills the parts of a car setup that do not depend on Dubins vs Reeds–Shepp.
    /// @param controlStateSpace the state space of the control planners (their nearest
    ///        neighbours and goal distance); null: @p space itself.
    template <class Space, class Propagator>
    plugin::SystemSetup carSetup(const plugin::Keys &keys, const ompl::base::RealVectorBounds &bounds,
                                 std::shared_ptr<Space> space, bool reverse,
                                 std::function<std::shared_ptr<Propagator>(ompl::control::SpaceInformation *)> prop,
                                 std::shared_ptr<Space> controlStateSpace = nullptr)
    {
        const double rho = space->turningRadius();
        const double diagonal = plugin::workspaceDiagonal(keys, bounds);
        const double speed =
            plugin::scaledNumber(keys, "speed", defaults::car::kSpeed, diagonal, "m/s", "the workspace's diagonal per second");
        space->setBounds(bounds);
        if (!controlStateSpace)
            controlStateSpace = space;
        else
            controlStateSpace->setBounds(bounds);
        plugin::SystemSetup s;
        s.steeringSpace = space;
        s.steeringValidator = [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::MotionValidatorPtr {
            return std::make_shared<SteeringMotionValidator<Space>>(si);
        };
        const Space *raw = space.get();
        s.traversal = [raw](const ompl::base::State *a,
                            const ompl::base::State *b) -> std::unique_ptr<collision::PathTraversal> {
            return std::make_unique<collision::CarPathTraversal>(poseOf(a), raw->path(a, b).path);
        };
        s.controlStateSpace = controlStateSpace;
        s.controlSpace = std::make_shared<CarControlSpace>(controlStateSpace, speed, 1.0 / rho, reverse);
        s.propagator = [prop](ompl::control::SpaceInformation *si, bool steer) -> ompl::control::StatePropagatorPtr {
            ompl::control::StatePropagatorPtr p = prop(si);
            return steer ? p : plugin::withoutSteering(si, p);
        };
        // One propagation step under control (v, κ) is the twist (v, v·κ): an exact arc.
        s.controlTraversal = [](const ompl::base::State *st, const ompl::control::Control *c,
                                double duration) -> std::unique_ptr<collision::PathTraversal> {
            const double *u = c->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
            return std::make_unique<collision::TwistTraversal>(poseOf(st), u[0], u[0] * u[1], duration);
        };
        const unsigned int alternatives = plugin::wholeNumber(keys, "alternative_words", 0, 0, 1000);
        if (alternatives > 0)
        {
            const std::size_t words = alternatives + 1;
            s.avoidingPropagator = [prop, words](ompl::control::SpaceInformation *si,
                                                 std::shared_ptr<const collision::CollisionChecker> checker,
                                                 std::shared_ptr<std::atomic<std::size_t>> queries)
                -> ompl::control::StatePropagatorPtr {
                std::shared_ptr<Propagator> p = prop(si);
                auto steering = p->steering();  // a copy: the chooser must not own p
                p->setPathChooser([steering, checker, queries, words](const Pose2 &a,
                                                                      const Pose2 &b) -> std::optional<CarPath> {
                    collision::ConnectOptions options;
                    options.maxWords = words;
                    collision::ConnectStats stats;
                    const auto found = collision::connectAvoiding(steering, *checker, a, b, options, &stats);
                    if (queries)
                        *queries += stats.queries;
                    if (!found)
                        return std::nullopt;
                    return found->path;
                });
                return p;
            };
        }
        plugin::readPropagationKeys(keys, s, diagonal / speed);
        s.pose = [](const ompl::base::State *st) { return poseOf(st); };
        s.setPose = [](ompl::base::State *st, const Pose2 &p) { kinosteer::setPose(st, p); };
        s.symmetric = space->hasSymmetricDistance();
        return s;
    }
}  // namespace kinosteer::plugins

// SPDX-License-Identifier: BSD-3-Clause
// A system plugin written outside the project, built against the installed package: a
// Dubins car whose turning radius doubles with `wide = 1`. The harness loads it by name.
#include <kinosteer/collision/PathTraversal.h>
#include <kinosteer/ompl/DubinsPropagator.h>
#include <kinosteer/ompl/DubinsStateSpace.h>
#include <kinosteer/plugin/SystemPlugin.h>

class ExternalCar : public kinosteer::plugin::System
{
public:
    std::string name() const override { return "external_car"; }
    std::string description() const override { return "a Dubins car from outside the project"; }
    std::vector<kinosteer::plugin::KeyDoc> keys() const override { return {{"wide", "1 doubles the radius"}}; }
    kinosteer::plugin::SystemSetup create(const kinosteer::plugin::Keys &keys,
                                          const ompl::base::RealVectorBounds &bounds) const override
    {
        const double rho = keys.number("wide", 0.0) == 1.0 ? 2.0 : 1.0;
        auto space = std::make_shared<kinosteer::DubinsStateSpace>(rho);
        space->setBounds(bounds);
        kinosteer::plugin::SystemSetup s;
        s.steeringSpace = space;
        const kinosteer::DubinsStateSpace *raw = space.get();
        s.traversal = [raw](const ompl::base::State *a, const ompl::base::State *b) {
            return std::unique_ptr<kinosteer::collision::PathTraversal>(
                new kinosteer::collision::CarPathTraversal(kinosteer::poseOf(a), raw->path(a, b).path));
        };
        s.controlStateSpace = space;
        s.controlSpace = kinosteer::DubinsPropagator::controlSpace(space, rho);
        s.propagator = [rho](ompl::control::SpaceInformation *si, bool steer) -> ompl::control::StatePropagatorPtr {
            auto p = std::make_shared<kinosteer::DubinsPropagator>(kinosteer::plugin::borrow(si), rho);
            return steer ? ompl::control::StatePropagatorPtr(p) : kinosteer::plugin::withoutSteering(si, p);
        };
        s.pose = [](const ompl::base::State *st) { return kinosteer::poseOf(st); };
        s.setPose = [](ompl::base::State *st, const kinosteer::Pose2 &p) { kinosteer::setPose(st, p); };
        s.symmetric = false;
        return s;
    }
};

KINOSTEER_SYSTEM_PLUGIN(ExternalCar)

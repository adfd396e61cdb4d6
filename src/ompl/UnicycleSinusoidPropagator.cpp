// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/ompl/UnicycleSinusoidPropagator.h"

#include <cmath>
#include <stdexcept>

#include "kinosteer/steering/ChainedForm.h"
#include "kinosteer/ompl/UnicycleSinusoidStateSpace.h"
#include "detail/Pose2Fast.h"

namespace kinosteer
{
    namespace
    {
        const UnicycleSinusoidSteering &steeringOf(const ompl::control::SpaceInformationPtr &si)
        {
            if (!si)
                throw std::invalid_argument("UnicycleSinusoidPropagator: null SpaceInformation");
            const auto *space = dynamic_cast<const UnicycleSinusoidStateSpace *>(si->getStateSpace().get());
            if (!space)
                throw std::invalid_argument("UnicycleSinusoidPropagator: the state space '" +
                                            si->getStateSpace()->getName() + "' is not a UnicycleSinusoidStateSpace");
            return space->steering();
        }

        const UnicycleControlSpace *controlSpaceOf(const ompl::control::SpaceInformationPtr &si)
        {
            const auto *cs = dynamic_cast<const UnicycleControlSpace *>(si->getControlSpace().get());
            if (!cs)
                throw std::invalid_argument("UnicycleSinusoidPropagator: the control space '" +
                                            si->getControlSpace()->getName() + "' is not a UnicycleControlSpace");
            return cs;
        }
    }  // namespace

    UnicycleSinusoidPropagator::UnicycleSinusoidPropagator(const ompl::control::SpaceInformationPtr &si)
      : SteeringStatePropagator(si), steering_(steeringOf(si)), controlSpace_(controlSpaceOf(si))
    {
    }

    Pose2 UnicycleSinusoidPropagator::propagatePose(const Pose2 &pose, const UnicycleControlSpace::ControlType &c,
                                                    double duration) const
    {
        if (!c.steered)
        {
            // The constant twist (v, ω): exact for any duration, a turn in place for v = 0.
            return detail::advanceTwist(pose, c.values[0] * duration, 0.0, c.values[1] * duration);
        }
        const SinusoidManeuver &m = c.maneuver;
        const double total = m.duration();
        const double t0 = steering_.timeOf(c.origin, m, pose);
        double t1 = t0 + duration;
        t1 = t1 < 0.0 ? 0.0 : (t1 > total ? total : t1);
        // Left invariance: q · P(t0)⁻¹ · P(t1).
        const Pose2 a = steering_.poseAt(c.origin, m, t0);
        const Pose2 b = steering_.poseAt(c.origin, m, t1);
        return fromLocalFrame(pose, detail::toLocalFrame(a, b));
    }

    void UnicycleSinusoidPropagator::propagate(const ompl::base::State *state, const ompl::control::Control *control,
                                               double duration, ompl::base::State *result) const
    {
        setPose(result, propagatePose(poseOf(state), *control->as<UnicycleControlSpace::ControlType>(), duration));
    }

    bool UnicycleSinusoidPropagator::steerPiece(const ompl::base::State *from, const ompl::base::State *to,
                                                ompl::control::Control *result, double &duration) const
    {
        const Pose2 a = poseOf(from);
        const Pose2 b = poseOf(to);
        if (!isFinite(a) || !isFinite(b))
            return false;
        const SinusoidManeuver m = steering_.solve(a, b);
        if (!(m.duration() > 0.0))
            return false;
        controlSpace_->setManeuver(result, a, m);
        duration = m.duration();
        return true;
    }

    bool UnicycleSinusoidPropagator::retime(ompl::control::Control *control, double duration, double newDuration) const
    {
        if (!(duration > 0.0) || !(newDuration > 0.0) || !std::isfinite(newDuration))
            return false;
        auto *c = control->as<UnicycleControlSpace::ControlType>();
        if (c->steered)
            controlSpace_->setManeuver(control, c->origin, steering_.retimed(c->maneuver, newDuration));
        else
        {
            const double k = duration / newDuration;
            c->values[0] *= k;
            c->values[1] *= k;
        }
        return true;
    }
}  // namespace kinosteer

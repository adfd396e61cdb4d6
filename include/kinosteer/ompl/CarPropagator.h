// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file CarPropagator.h
/// Control-side adapter shared by the Dubins and Reeds–Shepp cars: a (speed, curvature)
/// control space and a state propagator that moves along arcs in closed form and steers
/// along the first segment of the exact optimal path.

#include <ompl/control/ControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "kinosteer/steering/CarPath.h"
#include "kinosteer/ompl/SE2SteeringStateSpace.h"
#include "kinosteer/ompl/SteeringStatePropagator.h"

namespace kinosteer
{
    /// Controls of a car: [0] speed v in m/s (negative = reverse), [1] curvature κ in 1/m.
    /// Bounds: v ∈ [−v_max or 0, v_max], κ ∈ [−1/ρ, 1/ρ]. The default sampler draws the
    /// set speed (+v_max, or ±v_max when reversing is allowed) and a uniform curvature —
    /// the sampled controls of a car driven at constant speed. Steered controls may use a
    /// lower speed (see CarPropagator::retime).
    class CarControlSpace : public ompl::control::RealVectorControlSpace
    {
    public:
        /// @throws std::invalid_argument if a bound is not finite and positive.
        CarControlSpace(const ompl::base::StateSpacePtr &stateSpace, double maxSpeed, double maxCurvature,
                        bool allowReverse);

        double maxSpeed() const { return maxSpeed_; }
        double maxCurvature() const { return maxCurvature_; }
        bool allowReverse() const { return allowReverse_; }

        ompl::control::ControlSamplerPtr allocDefaultControlSampler() const override;

    private:
        double maxSpeed_, maxCurvature_;
        bool allowReverse_;
    };

    /// Closed-form car propagation and steering along a car steering function's path (the
    /// optimal one, or the one a PathChooser picks).
    /// @tparam Steering DubinsSteering or ReedsSheppSteering (solve() returns a type with
    ///         a `path` member of type CarPath).
    template <class Steering>
    class CarPropagator : public SteeringStatePropagator
    {
    public:
        /// @param si control space information on an SE(2) space with a CarControlSpace.
        /// @param steering the steering function whose paths steer() follows.
        CarPropagator(const ompl::control::SpaceInformationPtr &si, Steering steering)
          : SteeringStatePropagator(si), steering_(std::move(steering))
        {
            control_ = dynamic_cast<const CarControlSpace *>(si->getControlSpace().get());
            if (!control_)
                throw std::invalid_argument("CarPropagator needs a kinosteer::CarControlSpace");
        }

        /// Drives v·t metres at curvature κ: Δθ = κ·v·t, exact arc (no ODE stepping).
        void propagate(const ompl::base::State *state, const ompl::control::Control *control, double duration,
                       ompl::base::State *result) const override
        {
            const double *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
            setPose(result, advanceArc(poseOf(state), u[1], u[0] * duration));
        }

        const Steering &steering() const { return steering_; }

        /// Chooses the path steer() follows from one pose to another instead of the optimal
        /// one (e.g. the cheapest collision-free word, collision::connectAvoiding); nullopt
        /// falls back to the optimal path. Must be thread-safe. Empty: always optimal.
        using PathChooser = std::function<std::optional<CarPath>(const Pose2 &, const Pose2 &)>;
        void setPathChooser(PathChooser chooser) { chooser_ = std::move(chooser); }

    protected:
        /// The first non-empty segment of the optimal path, at full speed.
        bool steerPiece(const ompl::base::State *from, const ompl::base::State *to, ompl::control::Control *result,
                        double &duration) const override
        {
            const Pose2 a = poseOf(from), b = poseOf(to);
            if (!isFinite(a) || !isFinite(b))
                return false;
            std::optional<CarPath> chosen = chooser_ ? chooser_(a, b) : std::nullopt;
            const CarPath path = chosen ? *chosen : steering_.solve(a, b).path;
            const double empty = kEmptySegment * path.radius;
            for (std::size_t i = 0; i < path.count; ++i)
            {
                const double l = path.segments[i].length;
                if (std::fabs(l) <= empty)
                    continue;
                double *u = result->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
                const double v = control_->maxSpeed();
                u[0] = l > 0.0 ? v : -v;
                u[1] = path.curvature(i);
                duration = std::fabs(l) / v;
                return true;
            }
            return false;
        }

        /// Same arc in a longer time: the speed scales by duration/newDuration (≤ 1).
        bool retime(ompl::control::Control *control, double duration, double newDuration) const override
        {
            control->as<ompl::control::RealVectorControlSpace::ControlType>()->values[0] *= duration / newDuration;
            return true;
        }

    private:
        Steering steering_;
        const CarControlSpace *control_{nullptr};
        PathChooser chooser_;
    };
}  // namespace kinosteer

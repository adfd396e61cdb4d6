// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file UnicycleSinusoidPropagator.h
/// Closed-form state propagation of the bounded unicycle for OMPL's control planners, and
/// its steering hook (sinusoidal maneuvers) for `control::RRT`, `EST`, `PDST`, `SyclopRRT`.
///
/// * A constant control (v, ω) drives a circular arc (or a straight line, or a turn in
///   place): the constant twist (v·Δt, 0, ω·Δt) in closed form (the library's one arc form,
///   the one kinosteer::advanceArc uses); exact for any Δt.
/// * A steered control (UnicycleControlSpace.h) follows its maneuver. From state q the
///   propagator recovers the maneuver time t of q (UnicycleSinusoidSteering::timeOf), and
///   applies the maneuver's inputs over [t, t + Δt] to q. The unicycle is left-invariant on
///   SE(2) (the same inputs from g·q give g·(trajectory from q)), so the result is
///   q · P(t)⁻¹ · P(t + Δt) with P the closed-form maneuver pose: exact physics for those
///   inputs even off the maneuver, and P(t + Δt) on it. Past the end of the maneuver the
///   inputs are zero (the state stays at the goal), before its start likewise.
///
/// `steer(from, to, …)` (implemented once in SteeringStatePropagator) gets the whole
/// maneuver as one control; it is re-timed to a whole number of propagation steps by slowing
/// it down uniformly (retime), so an unobstructed extension ends at its target up to
/// rounding (~1e-13 m, far inside OMPL's 1e-6).

#include "kinosteer/ompl/SteeringStatePropagator.h"
#include "kinosteer/ompl/UnicycleControlSpace.h"
#include "kinosteer/steering/UnicycleSinusoidSteering.h"

namespace kinosteer
{
    /// State propagator of the unicycle on a UnicycleSinusoidStateSpace with a
    /// UnicycleControlSpace.
    class UnicycleSinusoidPropagator : public SteeringStatePropagator
    {
    public:
        /// @throws std::invalid_argument when @p si's state space is not a
        ///         UnicycleSinusoidStateSpace or its control space is not a UnicycleControlSpace.
        explicit UnicycleSinusoidPropagator(const ompl::control::SpaceInformationPtr &si);

        /// Closed-form propagation by @p duration seconds (negative: backwards).
        void propagate(const ompl::base::State *state, const ompl::control::Control *control, double duration,
                       ompl::base::State *result) const override;

        /// Both control kinds can be applied for negative durations (closed form).
        bool canPropagateBackward() const override { return true; }

        /// The pure-math version of propagate(): pose after applying @p control for
        /// @p duration seconds from @p pose.
        Pose2 propagatePose(const Pose2 &pose, const UnicycleControlSpace::ControlType &control,
                            double duration) const;

        /// The steering taken from the state space.
        const UnicycleSinusoidSteering &steering() const { return steering_; }

    protected:
        /// The whole maneuver from @p from to @p to, as one steered control and its duration.
        bool steerPiece(const ompl::base::State *from, const ompl::base::State *to, ompl::control::Control *result,
                        double &duration) const override;

        /// Slows a maneuver (or a constant control) down uniformly to take @p newDuration.
        bool retime(ompl::control::Control *control, double duration, double newDuration) const override;

    private:
        UnicycleSinusoidSteering steering_;
        const UnicycleControlSpace *controlSpace_;
    };
}  // namespace kinosteer

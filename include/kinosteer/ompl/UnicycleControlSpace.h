// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file UnicycleControlSpace.h
/// Controls of the bounded unicycle for OMPL's control planners: a constant (v, ω), or a
/// whole sinusoidal steering maneuver.
///
/// **Why a control carries a maneuver.** OMPL 1.5.2's steering hook returns *one* control
/// and a duration, and every planner then applies that control step by step through
/// `StatePropagator::propagate(state, control, step, result)`. The sinusoidal inputs vary
/// with time, so the control cannot be a constant (v, ω). It carries the maneuver instead:
/// its start pose (world frame) and the SinusoidManeuver parameters (chart frame, T1, T2, Δz1,
/// Δz2, α, β, …).
/// It deliberately does *not* carry a clock: OMPL re-applies the same control from
/// intermediate states — `control::RRT` with intermediate states, `PDST` when it splits a
/// motion at a cell boundary, `PathControl::interpolate` — and a stored phase would then be
/// stale. The propagator recovers the phase from the state instead
/// (UnicycleSinusoidSteering::timeOf: closed-form inverse of each phase), which is exact on
/// the maneuver and needs no mutable state, so it is thread-safe and survives copying.
///
/// The two real values of the control are (v, ω), bounded by ±v_max and ±ω_max: for a
/// maneuver they hold its initial inputs, for display. The default sampler draws constant
/// controls only.

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "kinosteer/steering/Pose2.h"
#include "kinosteer/steering/UnicycleSinusoidSteering.h"

namespace kinosteer
{
    class UnicycleSinusoidStateSpace;

    /// (v, ω) ∈ [−v_max, v_max] × [−ω_max, ω_max], optionally carrying a steering maneuver.
    class UnicycleControlSpace : public ompl::control::RealVectorControlSpace
    {
    public:
        /// A control: values[0] = v (m/s), values[1] = ω (rad/s), and, when `steered`, the
        /// maneuver that the propagator follows instead of the constant (v, ω).
        class ControlType : public ompl::control::RealVectorControlSpace::ControlType
        {
        public:
            /// Forward speed v, m/s (a maneuver's initial speed when steered).
            double v() const { return values[0]; }
            /// Turn rate ω, rad/s (a maneuver's initial turn rate when steered).
            double omega() const { return values[1]; }

            bool steered{false};         ///< true: follow `maneuver` started at `origin`
            Pose2 origin{};              ///< world pose where the maneuver starts
            SinusoidManeuver maneuver{}; ///< the maneuver (start-frame quantities)
        };

        /// Bounds from the steering of @p space.
        explicit UnicycleControlSpace(const std::shared_ptr<UnicycleSinusoidStateSpace> &space);

        /// Makes @p control the constant input (v, ω) (not steered).
        static void setConstant(ompl::control::Control *control, double v, double omega);
        /// Makes @p control follow @p maneuver from @p origin; (v, ω) get its initial inputs.
        void setManeuver(ompl::control::Control *control, const Pose2 &origin, const SinusoidManeuver &maneuver) const;

        ompl::control::Control *allocControl() const override;
        void freeControl(ompl::control::Control *control) const override;
        void copyControl(ompl::control::Control *destination, const ompl::control::Control *source) const override;
        bool equalControls(const ompl::control::Control *a, const ompl::control::Control *b) const override;
        /// (0, 0), not steered.
        void nullControl(ompl::control::Control *control) const override;
        void printControl(const ompl::control::Control *control, std::ostream &out) const override;
        /// Uniform constant controls within the bounds (never steered).
        ompl::control::ControlSamplerPtr allocDefaultControlSampler() const override;

        /// 20 doubles: v, ω, steered flag, origin (3), maneuver (14).
        unsigned int getSerializationLength() const override;
        void serialize(void *serialization, const ompl::control::Control *ctrl) const override;
        void deserialize(ompl::control::Control *ctrl, const void *serialization) const override;

        /// The steering (and its bounds) the controls were built from.
        const UnicycleSinusoidSteering &steering() const { return steering_; }

        /// OMPL's copy/equal/alloc/free/null/print/sampler/serialize overrides are documented
        /// on ompl::control::ControlSpace; these handle the maneuver part as well.
    private:
        UnicycleSinusoidSteering steering_;
    };
}  // namespace kinosteer

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file SteeringStatePropagator.h
/// The one place that implements OMPL's `StatePropagator::steer()` signature.
///
/// OMPL 1.5.2: `bool steer(from, to, Control *result, double &duration)` returns one
/// control and a duration, and `SteeredControlSampler` then propagates
/// round(duration / step) steps of that control (no clamping). A duration that is not a
/// multiple of the step would overshoot or stop short of the steering path. This adapter
/// asks the system for the exact first piece of its steering path, rounds the step count
/// up, and lets the system re-time the control so that the rounded duration traces the
/// same geometric piece (for cars: a lower speed). Systems that cannot re-time exactly
/// say so and keep OMPL's rounding. OMPL 2.0 returns the duration instead of taking it by
/// reference; compat::StatePropagatorBase (OmplCompat.h) maps either signature to steerFor().

#include "kinosteer/ompl/OmplCompat.h"

namespace kinosteer
{
    class SteeringStatePropagator : public compat::StatePropagatorBase
    {
    public:
        explicit SteeringStatePropagator(ompl::control::SpaceInformation *si) : StatePropagatorBase(si) {}
        explicit SteeringStatePropagator(const ompl::control::SpaceInformationPtr &si) : StatePropagatorBase(si) {}

        bool canSteer() const override { return true; }

        /// The steering of OMPL's `steer()` (either version's signature): the first piece of
        /// the exact steering path from @p from toward @p to, as one control and a duration
        /// that is a whole number of propagation steps (≥ 1). Returns false when no piece
        /// can be produced (e.g. the states coincide or a pose is not finite).
        bool steerFor(const ompl::base::State *from, const ompl::base::State *to, ompl::control::Control *result,
                      double &duration) const override;

    protected:
        /// The first piece of the steering path: a control applied for @p duration seconds
        /// (> 0). Return false when there is nothing to steer.
        virtual bool steerPiece(const ompl::base::State *from, const ompl::base::State *to,
                                ompl::control::Control *result, double &duration) const = 0;

        /// Changes @p control so that applying it for @p newDuration ≥ @p duration traces
        /// exactly the motion the original traced in @p duration. Return false when the
        /// system cannot (the control is then left as it was and OMPL rounds the duration).
        virtual bool retime(ompl::control::Control *control, double duration, double newDuration) const = 0;
    };
}  // namespace kinosteer

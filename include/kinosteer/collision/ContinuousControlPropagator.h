// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file ContinuousControlPropagator.h
/// Continuous collision checking of propagated control segments.
///
/// OMPL 1.5.2's control planners extend a motion through
/// `SpaceInformation::propagateWhileValid`, which calls `StatePropagator::propagate` for one
/// step and then `isValid` on the step's end state: the motion *between* the states is never
/// checked, so a fast or long step can cut through a thin obstacle. This propagator wraps the
/// system's own one and checks every step continuously (conservative advancement along the
/// step's exact motion, see ContinuousMotionValidator.h). A step that collides gets a
/// non-finite end state, which the collision state validity checker rejects, so
/// propagateWhileValid stops at the previous state exactly as it does for an invalid end
/// state: no planner needs to change.
///
/// The marking only reaches callers that check the result (propagateWhileValid, and every
/// OMPL control planner goes through it); a caller of plain propagate() on a colliding step
/// sees the non-finite state, which is the honest answer for a motion that collides.
///
/// Thread safety: propagate() may run concurrently; the counters are atomics.

#include <ompl/control/StatePropagator.h>

#include <atomic>
#include <functional>
#include <memory>

#include "kinosteer/collision/CollisionChecker.h"
#include "kinosteer/collision/ContinuousMotionValidator.h"
#include "kinosteer/collision/PathTraversal.h"
#include "kinosteer/ompl/OmplCompat.h"

namespace kinosteer::collision
{
    /// The exact motion of one propagation step: from @p state under @p control for
    /// @p duration ≥ 0 seconds.
    using ControlTraversalFactory = std::function<std::unique_ptr<PathTraversal>(
        const ompl::base::State *state, const ompl::control::Control *control, double duration)>;

    class ContinuousControlPropagator : public compat::StatePropagatorBase
    {
    public:
        /// @param si the control space information the planners use.
        /// @param inner the system's propagator (its steering, if any, is forwarded).
        /// @param checker the state checker (shared with the state validity checker).
        /// @param factory the exact motion of a step.
        /// @param invalidate marks a state as invalid for @p checker (e.g. writes a NaN pose).
        /// @param margin contact margin in metres.
        /// @throws std::invalid_argument on an empty argument or a non-positive margin.
        ContinuousControlPropagator(ompl::control::SpaceInformation *si, ompl::control::StatePropagatorPtr inner,
                                    std::shared_ptr<const CollisionChecker> checker, ControlTraversalFactory factory,
                                    std::function<void(ompl::base::State *)> invalidate,
                                    double margin = kDefaultContactMargin);

        /// The inner propagation; when the step's motion collides, @p result is invalidated.
        void propagate(const ompl::base::State *state, const ompl::control::Control *control, double duration,
                       ompl::base::State *result) const override;
        bool canPropagateBackward() const override { return inner_->canPropagateBackward(); }
        bool canSteer() const override { return inner_->canSteer(); }
        /// The inner propagator's steering, unchanged.
        bool steerFor(const ompl::base::State *from, const ompl::base::State *to, ompl::control::Control *result,
                      double &duration) const override
        {
            return compat::steer(*inner_, from, to, result, duration);
        }

        /// Steps checked, steps that collided, queries made (swept-region and distance
        /// queries together; thread-safe).
        std::size_t checkedSteps() const { return steps_.load(); }
        std::size_t collidingSteps() const { return collisions_.load(); }
        std::size_t queries() const { return queries_.load(); }
        const ompl::control::StatePropagatorPtr &inner() const { return inner_; }

    private:
        ompl::control::StatePropagatorPtr inner_;
        std::shared_ptr<const CollisionChecker> checker_;
        ControlTraversalFactory factory_;
        std::function<void(ompl::base::State *)> invalidate_;
        double margin_;
        mutable std::atomic<std::size_t> steps_{0}, collisions_{0}, queries_{0};
    };
}  // namespace kinosteer::collision

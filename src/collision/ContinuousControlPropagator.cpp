// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/collision/ContinuousControlPropagator.h"

#include <cmath>
#include <stdexcept>

namespace kinosteer::collision
{
    ContinuousControlPropagator::ContinuousControlPropagator(ompl::control::SpaceInformation *si,
                                                             ompl::control::StatePropagatorPtr inner,
                                                             std::shared_ptr<const CollisionChecker> checker,
                                                             ControlTraversalFactory factory,
                                                             std::function<void(ompl::base::State *)> invalidate,
                                                             double margin)
      : StatePropagatorBase(si)
      , inner_(std::move(inner))
      , checker_(std::move(checker))
      , factory_(std::move(factory))
      , invalidate_(std::move(invalidate))
      , margin_(margin)
    {
        if (!inner_ || !checker_ || !factory_ || !invalidate_)
            throw std::invalid_argument("ContinuousControlPropagator: propagator, checker, traversal factory and "
                                        "invalidate function are required");
        if (!(margin_ > 0.0) || !std::isfinite(margin_))
            throw std::invalid_argument("ContinuousControlPropagator: the margin must be finite and > 0");
    }

    void ContinuousControlPropagator::propagate(const ompl::base::State *state, const ompl::control::Control *control,
                                                double duration, ompl::base::State *result) const
    {
        if (duration == 0.0 || !std::isfinite(duration))
        {
            inner_->propagate(state, control, duration, result);
            return;
        }
        // The motion is built before propagating: OMPL propagates in place (state == result,
        // e.g. PDST), and the factory reads the start from the state. A backward step is the
        // forward motion from its end back to its start.
        std::unique_ptr<PathTraversal> motion;
        if (duration > 0.0)
            motion = factory_(state, control, duration);
        inner_->propagate(state, control, duration, result);
        if (duration < 0.0)
            motion = factory_(result, control, -duration);
        const ContinuousCheckResult r = checkTraversal(*checker_, *motion, margin_, CheckOrder::Bisection);
        ++steps_;
        queries_ += r.queries;
        if (!r.valid)
        {
            ++collisions_;
            invalidate_(result);
        }
    }
}  // namespace kinosteer::collision

// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/collision/CollisionStateValidityChecker.h"

#include <stdexcept>

namespace kinosteer::collision
{
    CollisionStateValidityChecker::CollisionStateValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                                 std::shared_ptr<const CollisionChecker> checker,
                                                                 StatePoseFunction pose)
      : ompl::base::StateValidityChecker(si), checker_(std::move(checker)), pose_(std::move(pose))
    {
        if (!checker_)
            throw std::invalid_argument("CollisionStateValidityChecker: no collision checker");
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE;
    }

    bool CollisionStateValidityChecker::isValid(const ompl::base::State *state) const
    {
        return checker_->isValid(pose(state));
    }

    bool CollisionStateValidityChecker::isValid(const ompl::base::State *state, double &dist) const
    {
        const Pose2 p = pose(state);
        dist = checker_->clearance(p);
        return checker_->isValid(p);
    }

    double CollisionStateValidityChecker::clearance(const ompl::base::State *state) const
    {
        return checker_->clearance(pose(state));
    }
}  // namespace kinosteer::collision

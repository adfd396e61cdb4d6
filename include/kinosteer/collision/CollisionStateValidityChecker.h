// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file CollisionStateValidityChecker.h
/// OMPL state validity checker backed by a CollisionChecker.

#include <ompl/base/StateValidityChecker.h>

#include <functional>
#include <memory>

#include "kinosteer/collision/CollisionChecker.h"
#include "kinosteer/ompl/SE2SteeringStateSpace.h"

namespace kinosteer::collision
{
    /// Reads the planar pose of the footprint from a state (default: the SE(2) pose).
    using StatePoseFunction = std::function<Pose2(const ompl::base::State *)>;

    /// isValid(): the whole footprint inside the bounds and no overlap with an obstacle.
    /// clearance(): the conservative signed clearance (never above the exact value, see
    /// CollisionChecker), so clearanceComputationType is BOUNDED_APPROXIMATE.
    /// Thread-safe: every member may be called from several threads at once.
    class CollisionStateValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /// @param si the space information whose states are checked.
        /// @param checker the FCL checker of the world and footprint (shared, not copied).
        /// @param pose extracts the pose (default: poseOf for SE(2) states; a double
        ///        integrator passes (x, y, 0)).
        /// @throws std::invalid_argument if @p checker is empty.
        CollisionStateValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                      std::shared_ptr<const CollisionChecker> checker,
                                      StatePoseFunction pose = StatePoseFunction());

        /// CollisionChecker::isValid of the state's pose.
        bool isValid(const ompl::base::State *state) const override;
        /// Also reports the clearance in @p dist (metres).
        bool isValid(const ompl::base::State *state, double &dist) const override;
        /// CollisionChecker::clearance of the state's pose, metres.
        double clearance(const ompl::base::State *state) const override;

        /// The checker queried.
        const std::shared_ptr<const CollisionChecker> &checker() const { return checker_; }

    private:
        Pose2 pose(const ompl::base::State *s) const { return pose_ ? pose_(s) : poseOf(s); }
        std::shared_ptr<const CollisionChecker> checker_;
        StatePoseFunction pose_;
    };
}  // namespace kinosteer::collision

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file CollisionChecker.h
/// Exact state checks of a planar robot footprint against a World: overlap tests and a
/// conservative signed distance (clearance). Built on FCL 0.7's dynamic AABB tree
/// broadphase; FCL itself stays inside CollisionChecker.cpp.
///
/// ## How the FCL 0.7 bugs are avoided
/// - The broadphase is FCL's DynamicAABBTreeCollisionManager; the query object's AABB is
///   recomputed after every setTransform() (FCL 0.7 does not).
/// - FCL's libccd GJK overestimates distances between axis-aligned boxes, and its
///   independent GJK (GST_INDEP) was measured here to overestimate too: on 10⁵ random poses
///   among boxes, 3 by up to 2.3 cm at tolerance 1e-8, 2 at 1e-10 (premature termination). A
///   clearance that may overestimate makes conservative advancement unsafe, so the default
///   narrow phase (NarrowPhase::Exact) runs inside FCL's broadphase callbacks but computes
///   the planar pair distances exactly (separating axes for overlap and depth, vertex–edge
///   minima for distance; discs in closed form). NarrowPhase::FclIndep (FCL's independent
///   GJK with the margin below) is kept for comparison.
/// - FCL's continuous collision (ScrewMotion, mesh conservative advancement) is not used:
///   ContinuousMotionValidator advances on clearances.
/// - Everything is extruded in z for FCL: obstacles are boxes, cylinders or convex prisms of
///   height 2·kObstacleHalfHeight (FCL 0.7 has no distance function for TriangleP), robot
///   parts boxes or prisms of height 2·kRobotHalfHeight inside that range.
///
/// ## Swept-region queries
/// sweep() checks a whole rigid motion piece (a constant body twist: a straight or an arc)
/// in one broadphase traversal: the query box is the bounding box of the parts' swept-hull
/// points (sweptPoints), inflated by the margin; each candidate obstacle is tested against
/// each part's swept hull (sweptHull: exact for translations), and, for an arc whose hull
/// comes within the margin, by the exact arc tests of sweptVerdict(). The bounds are checked
/// on the same points and, near the bounds, on the exact box of the vertex paths (sweptBox).
/// Always the exact planar geometry (also in FclIndep mode).
///
/// ## The clearance guarantee
/// Exact mode: clearance = exact planar signed distance − kDistanceMargin (the margin covers
/// the rounding of placing the footprint). FclIndep mode: (1 − kGjkRelativeTolerance)·d_FCL −
/// kGjkMargin when apart, which is usually but not always below the exact distance.
/// Overlapping states get minus the largest exact penetration depth in both modes.
///
/// ## Thread safety
/// All const member functions may be called concurrently from any number of threads (the
/// broadphase is only read; each query takes its own robot objects from a mutex-guarded pool).

#include <memory>
#include <optional>

#include "kinosteer/collision/Footprint.h"
#include "kinosteer/collision/World.h"
#include "kinosteer/steering/Pose2.h"

namespace kinosteer::collision
{
    /// Absolute margin subtracted from every exact distance, metres: covers the rounding of
    /// placing the footprint (~1e-13 m for coordinates up to 10³ m) with room to spare.
    inline constexpr double kDistanceMargin = 1e-9;
    /// FclIndep mode: the relative stopping tolerance given to FCL's GJK
    /// (DistanceRequest::distance_tolerance, FCL's default) and the absolute margin subtracted.
    inline constexpr double kGjkRelativeTolerance = 1e-6;
    inline constexpr double kGjkMargin = 1e-6;

    /// How pair distances are computed inside FCL's broadphase.
    enum class NarrowPhase
    {
        Exact,    ///< exact planar geometry (default; never overestimates)
        FclIndep  ///< FCL's independent GJK solver (GST_INDEP), for comparison
    };
    /// Half height of extruded obstacles and of the robot prism, metres (any values with the
    /// robot inside the obstacles' z range give the planar answer).
    inline constexpr double kObstacleHalfHeight = 1.0;
    inline constexpr double kRobotHalfHeight = 0.5;

    /// How sweep() decides an arc piece whose swept hull comes within the margin of an obstacle.
    enum class SweepTest
    {
        Exact,    ///< the exact arc tests (default): the answer is Clear or Blocked
        HullOnly  ///< only the hull: such arcs are Unknown (for comparison)
    };

    /// State checks of one footprint in one world.
    class CollisionChecker
    {
    public:
        /// @param world obstacles (copied).
        /// @param footprint the robot shape (copied).
        /// @param bounds the region the whole footprint (and the reference point) must stay
        ///        in; defaults to the world's bounds; nullopt = unbounded.
        /// @param narrowPhase how pair distances are computed (Exact by default).
        /// @throws GeometryError if the bounds are invalid.
        CollisionChecker(World world, Footprint footprint, std::optional<Bounds2> bounds,
                         NarrowPhase narrowPhase = NarrowPhase::Exact);
        /// Uses the world's own bounds (if any).
        CollisionChecker(World world, Footprint footprint);
        /// Releases the FCL objects.
        ~CollisionChecker();
        CollisionChecker(const CollisionChecker &) = delete;
        CollisionChecker &operator=(const CollisionChecker &) = delete;

        /// True when the footprint at @p pose lies inside the bounds and overlaps no obstacle
        /// (exact separating-axis tests on the broadphase's candidates; touching is valid).
        /// Non-finite poses are invalid.
        bool isValid(const Pose2 &pose) const;

        /// Conservative signed clearance at @p pose, metres: the smaller of boundsClearance()
        /// and obstacleDistance(). Never larger than the exact planar value; −∞ for non-finite poses.
        double clearance(const Pose2 &pose) const;

        /// Signed distance from the footprint to the nearest obstacle, metres, minus
        /// kDistanceMargin: min over obstacles of the pair's signed distance (positive apart,
        /// minus the penetration depth when overlapping); +∞ in an empty world.
        double obstacleDistance(const Pose2 &pose) const;

        /// Exact signed distance of the footprint (and the reference point) to the bounds'
        /// boundary, metres: min over vertices of the distance to the four sides, negative
        /// when outside; +∞ without bounds.
        double boundsClearance(const Pose2 &pose) const;

        /// One swept-region query: does the footprint keep clearance ≥ @p margin over the whole
        /// rigid piece @p motion (every pose motion.poseAt(τ), τ ∈ [0, duration])?
        /// - Clear: for every τ the footprint and the reference point stay ≥ margin inside the
        ///   bounds and every obstacle is ≥ margin + kDistanceMargin away, so clearance() ≥ margin
        ///   at every pose of the piece.
        /// - Blocked: some pose of the piece has exact clearance below margin + kDistanceMargin
        ///   (plus rounding, ~1e-14 of the coordinates); non-finite motions are Blocked.
        /// - Unknown: not decided (HullOnly and an arc in contact, or an arc of radius above
        ///   kMaxArcRadius in contact).
        /// @throws std::invalid_argument if @p margin is negative or not finite, or the duration is negative.
        SweepVerdict sweep(const RigidSweep2 &motion, double margin, SweepTest test = SweepTest::Exact) const;

        /// The obstacles checked against.
        const World &world() const;
        /// The robot shape.
        const Footprint &footprint() const;
        /// The region the footprint must stay in (nullopt: unbounded).
        const std::optional<Bounds2> &bounds() const;

        /// How pair distances are computed.
        NarrowPhase narrowPhase() const;

        /// Number of FCL collision objects in the broadphase (boxes, cylinders, prisms).
        std::size_t objectCount() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace kinosteer::collision

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file ContinuousMotionValidator.h
/// Exact continuous collision checking along steering curves, by swept-region queries on the
/// rigid pieces of a motion and conservative advancement elsewhere, and the OMPL
/// MotionValidator built on it.
///
/// ## Swept-region queries (PieceTest::Sweep, the default)
/// Where the traversal reports a constant body twist (PathTraversal::twistPiece: every
/// straight and arc of a Dubins / Reeds–Shepp path, every constant control) the piece is
/// checked by one CollisionChecker::sweep() query instead of a chain of distance queries:
/// - a straight piece (translation by Δ) sweeps exactly conv(P ∪ (P + Δ)) for each convex
///   footprint part P, so one exact polygon distance per nearby obstacle decides it;
/// - an arc piece (rotation by ψ about a fixed centre C) sweeps a region inside the hull of
///   the vertices' end points and tangent intersections (sweptHull, sub-arcs ≤ π/2); an
///   obstacle that comes within the margin of that hull is decided exactly by the vertex–arc
///   against edge distances of sweptVerdict().
/// The answer agrees with the clearance semantics below: Clear means clearance ≥ margin at
/// every pose of the piece; Blocked means some pose of the piece comes closer than the
/// margin (+ kDistanceMargin), which the margin allows to reject. Each sweep counts as one
/// query (ContinuousCheckResult::sweepQueries). Spans without structure (FunctionTraversal)
/// use conservative advancement on distance queries, as do the alternatives kept for
/// comparison (PieceTest::HullThenAdvancement, HullSplit, Advancement).
///
/// ## Conservative advancement (distance queries)
/// The clearance c(t) of the footprint (CollisionChecker::clearance, never above the exact
/// value) is 1-Lipschitz in the distance D the fastest footprint point travels, and
/// D(a, b) ≤ ∫ₐᵇ (v + ω·r_max) dt from the traversal's speed bounds. A sample with c ≥ margin
/// therefore clears every parameter its footprint reaches within travel c.
/// - Forward order (CheckOrder::Forward; the lastValid overload): rigid spans in order, each
///   cleared by one sweep; a span whose sweep is not Clear, and every span without structure,
///   is advanced on (to find the first sample below the margin): from its start query c(t); if
///   c < margin report a collision, else advance t until the travel bound, summed piece by
///   piece, reaches c (conservative advancement); finish after checking t = T.
/// - Bisection order (CheckOrder::Bisection; checkMotion(s1, s2)): the rigid spans' sweeps
///   first, the longest sweep first (a Blocked sweep rejects the motion at once); then for
///   every span without structure (or undecided sweep) query both ends, then
///   intervals [a, b] breadth first: the interval is free when c(a) + c(b) ≥ v_max·(b − a)
///   (every t is cleared from one end); otherwise sample the middle of the part neither end
///   clears. Collisions are met early, and free motions need about half the queries.
/// No collision between samples can be missed in either order. A motion whose exact
/// clearance stays ≥ margin is never rejected; one that comes closer than the margin may be
/// (the documented margin). On distance queries, passing parallel to a wall at clearance g
/// costs ≈ length/g queries (the price of a bound that only knows distances); a sweep of a
/// straight or an arc costs one query at any clearance.
///
/// ## Thread safety
/// checkTraversal() and both checkMotion() overloads may run concurrently (the counters are
/// atomics). OMPL's own counters getValidMotionCount()/getInvalidMotionCount() are plain
/// integers in ompl::base::MotionValidator, so this class does not update them: use
/// validMotions() / invalidMotions() instead.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <atomic>
#include <functional>
#include <memory>
#include <utility>

#include "kinosteer/collision/CollisionChecker.h"
#include "kinosteer/collision/PathTraversal.h"
#include "kinosteer/ompl/SE2SteeringStateSpace.h"

namespace kinosteer::collision
{
    /// Default contact margin of the continuous check, metres: motions are rejected where
    /// the conservative clearance drops below it. 0.1 mm: far below any robot or obstacle
    /// tolerance, and it bounds the number of steps of a grazing motion.
    inline constexpr double kDefaultContactMargin = 1e-4;

    /// The outcome of a continuous check of one traversal.
    struct ContinuousCheckResult
    {
        bool valid{true};               ///< no clearance below the margin anywhere on [0, T]
        double lastValid{0.0};          ///< the last checked parameter with clearance ≥ margin
        double collision{0.0};          ///< parameter where the clearance fell below the margin (if !valid)
        std::size_t queries{0};         ///< all queries: distanceQueries + sweepQueries
        std::size_t distanceQueries{0}; ///< clearance (distance) queries made
        std::size_t sweepQueries{0};    ///< swept-region queries (CollisionChecker::sweep) made
    };

    /// How the rigid pieces of a traversal are checked (spans without structure always use
    /// conservative advancement on distance queries).
    enum class PieceTest
    {
        Sweep,                ///< one exact swept-region query per piece (default)
        HullThenAdvancement,  ///< the swept hull only; an arc in contact falls back to advancement
        HullSplit,            ///< the swept hull only; an arc in contact is halved and its halves'
                              ///< hulls retried, to depth kHullSplitDepth, then advancement
        Advancement           ///< distance queries only (the algorithm before swept queries)
    };

    /// Depth of the halving of PieceTest::HullSplit (at most 2^depth hulls per piece).
    inline constexpr int kHullSplitDepth = 2;

    /// The order in which a traversal is sampled.
    enum class CheckOrder
    {
        Forward,   ///< conservative advancement from t = 0 (gives the first collision)
        Bisection  ///< ends first, then gaps breadth first (fewer queries; no first collision)
    };

    /// Continuous check of @p traversal (see the file comment). With Bisection order, an
    /// invalid result has lastValid 0 and collision = the sample that failed, or the start of
    /// the piece whose sweep was Blocked. Thread-safe (for a thread-safe traversal).
    /// @throws std::invalid_argument if @p margin is not finite and positive.
    ContinuousCheckResult checkTraversal(const CollisionChecker &checker, const PathTraversal &traversal,
                                         double margin = kDefaultContactMargin,
                                         CheckOrder order = CheckOrder::Forward, PieceTest test = PieceTest::Sweep);

    /// Builds the traversal of the motion between two states; its parameter must be
    /// proportional to the state space's interpolate() fraction (t/T = fraction).
    using TraversalFactory =
        std::function<std::unique_ptr<PathTraversal>(const ompl::base::State *, const ompl::base::State *)>;

    /// Traversals of the exact Dubins / Reeds–Shepp paths of kinosteer::DubinsStateSpace,
    /// kinosteer::ReedsSheppStateSpace or any SE2SteeringStateSpace whose Steering::Path has
    /// a CarPath member `path` (parameter = arc length).
    template <class Steering>
    TraversalFactory carTraversalFactory(const SE2SteeringStateSpace<Steering> *space)
    {
        return [space](const ompl::base::State *a, const ompl::base::State *b) -> std::unique_ptr<PathTraversal> {
            return std::make_unique<CarPathTraversal>(poseOf(a), space->path(a, b).path);
        };
    }

    /// Traversals of any SE2SteeringStateSpace: the parameter is the interpolation fraction
    /// f ∈ [0, 1] and @p bounds(path) returns {sup |dp/df|, sup |dθ/df|} for the path (for a
    /// path of length L driven at bounded curvature κ: {L, κ_max·L}).
    template <class Steering, class Bounds>
    TraversalFactory steeringTraversalFactory(const SE2SteeringStateSpace<Steering> *space, Bounds bounds)
    {
        return [space, bounds](const ompl::base::State *a,
                               const ompl::base::State *b) -> std::unique_ptr<PathTraversal> {
            const Pose2 from = poseOf(a);
            const auto path = space->path(a, b);
            const std::pair<double, double> vw = bounds(path);
            const auto &steering = space->steering();
            return std::make_unique<FunctionTraversal>(
                1.0, [&steering, from, path](double f) { return steering.sample(from, path, f); }, vw.first,
                vw.second);
        };
    }

    /// An OMPL motion validator that checks the exact motion continuously.
    class ContinuousMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /// @param si the space information (its state space's interpolate() must follow the
        ///        traversals the factory builds).
        /// @param checker the state checker (shared with the state validity checker).
        /// @param factory builds the traversal of a motion.
        /// @param margin contact margin in metres (kDefaultContactMargin).
        /// @param test how rigid pieces are checked (PieceTest::Sweep).
        /// @throws std::invalid_argument if checker or factory is empty or margin not positive.
        ContinuousMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                  std::shared_ptr<const CollisionChecker> checker, TraversalFactory factory,
                                  double margin = kDefaultContactMargin, PieceTest test = PieceTest::Sweep);

        /// For state spaces with car paths (kinosteer::CarPathSpace, which every car space
        /// implements in its own file: kinosteer::DubinsStateSpace, kinosteer::ReedsSheppStateSpace):
        /// the exact CarPathTraversal of CarPathSpace::carPath().
        /// @throws std::invalid_argument naming the state space if it has no car paths.
        ContinuousMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                  std::shared_ptr<const CollisionChecker> checker,
                                  double margin = kDefaultContactMargin, PieceTest test = PieceTest::Sweep);

        /// True when the whole motion keeps clearance ≥ margin (s1 included); bisection order.
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /// As above in forward order; on failure lastValid.second is the fraction of the
        /// motion of the last checked safe state (0 when s1 itself is rejected) and
        /// lastValid.first (if not null) receives that state.
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /// The contact margin, metres.
        double margin() const { return margin_; }
        /// The state checker queried.
        const CollisionChecker &checker() const { return *checker_; }

        /// How rigid pieces are checked.
        PieceTest pieceTest() const { return test_; }

        /// Counters (thread-safe): motions found valid / invalid, distance queries and
        /// swept-region queries made, and all queries (their sum).
        std::size_t validMotions() const { return validCount_.load(); }
        std::size_t invalidMotions() const { return invalidCount_.load(); }
        std::size_t distanceQueries() const { return distanceQueries_.load(); }
        std::size_t sweepQueries() const { return sweepQueries_.load(); }
        std::size_t queries() const { return distanceQueries() + sweepQueries(); }
        /// Sets the counters to 0 (not atomically together).
        void resetCounters();

    private:
        ContinuousCheckResult run(const ompl::base::State *s1, const ompl::base::State *s2) const;
        void count(const ContinuousCheckResult &r) const;

        std::shared_ptr<const CollisionChecker> checker_;
        TraversalFactory factory_;
        double margin_;
        PieceTest test_;
        mutable std::atomic<std::size_t> validCount_{0}, invalidCount_{0}, distanceQueries_{0}, sweepQueries_{0};
    };

    /// Continuous check of a propagated constant control: a car control (speed v m/s,
    /// curvature κ 1/m) is the twist (v, v·κ); a unicycle control (v, ω) is used as is.
    inline ContinuousCheckResult checkTwist(const CollisionChecker &checker, const Pose2 &start, double v,
                                            double omega, double duration, double margin = kDefaultContactMargin,
                                            PieceTest test = PieceTest::Sweep)
    {
        return checkTraversal(checker, TwistTraversal(start, v, omega, duration), margin, CheckOrder::Forward, test);
    }
}  // namespace kinosteer::collision

#pragma once
/// @file ContinuousMotionValidator.h
/// Exact continuous collision checking along steering curves by conservative advancement,
/// and the OMPL MotionValidator built on it.
///
/// ## Algorithm
/// The clearance c(t) of the footprint (CollisionChecker::clearance, never above the exact
/// value) is 1-Lipschitz in the distance D the fastest footprint point travels, and
/// D(a, b) ≤ ∫ₐᵇ (v + ω·r_max) dt from the traversal's speed bounds. A sample with c ≥ margin
/// therefore clears every parameter its footprint reaches within travel c.
/// - Forward order (CheckOrder::Forward; the lastValid overload): from t = 0 query c(t); if
///   c < margin report a collision, else advance t until the travel bound, summed piece by
///   piece, reaches c (conservative advancement); finish after checking t = T.
/// - Bisection order (CheckOrder::Bisection; checkMotion(s1, s2)): query both ends, then
///   intervals [a, b] breadth first: the interval is free when c(a) + c(b) ≥ v_max·(b − a)
///   (every t is cleared from one end); otherwise sample the middle of the part neither end
///   clears. Collisions are met early, and free motions need about half the queries.
/// No collision between samples can be missed in either order. A motion whose exact
/// clearance stays ≥ margin is never rejected; one that comes closer than the margin may be
/// (the documented margin). Passing parallel to a wall at clearance g costs ≈ length/g
/// queries (the price of a bound that only knows distances).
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
        bool valid{true};           ///< no clearance below the margin anywhere on [0, T]
        double lastValid{0.0};      ///< the last checked parameter with clearance ≥ margin
        double collision{0.0};      ///< parameter where the clearance fell below the margin (if !valid)
        std::size_t queries{0};     ///< distance queries made
    };

    /// The order in which a traversal is sampled.
    enum class CheckOrder
    {
        Forward,   ///< conservative advancement from t = 0 (gives the first collision)
        Bisection  ///< ends first, then gaps breadth first (fewer queries; no first collision)
    };

    /// Continuous check of @p traversal (see the file comment). With Bisection order,
    /// lastValid and collision of an invalid result are the sample that failed and 0.
    /// @throws std::invalid_argument if @p margin is not finite and positive.
    ContinuousCheckResult checkTraversal(const CollisionChecker &checker, const PathTraversal &traversal,
                                         double margin = kDefaultContactMargin,
                                         CheckOrder order = CheckOrder::Forward);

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
        /// @throws std::invalid_argument if checker or factory is empty or margin not positive.
        ContinuousMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                  std::shared_ptr<const CollisionChecker> checker, TraversalFactory factory,
                                  double margin = kDefaultContactMargin);

        /// For kinosteer::DubinsStateSpace and kinosteer::ReedsSheppStateSpace (or any
        /// SE2SteeringStateSpace over DubinsSteering / ReedsSheppSteering).
        /// @throws std::invalid_argument if the state space is none of those.
        ContinuousMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                  std::shared_ptr<const CollisionChecker> checker,
                                  double margin = kDefaultContactMargin);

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

        /// Counters (thread-safe): motions found valid / invalid, distance queries made.
        std::size_t validMotions() const { return validCount_.load(); }
        std::size_t invalidMotions() const { return invalidCount_.load(); }
        std::size_t distanceQueries() const { return queries_.load(); }
        /// Sets the three counters to 0 (not atomically together).
        void resetCounters();

    private:
        ContinuousCheckResult run(const ompl::base::State *s1, const ompl::base::State *s2) const;

        std::shared_ptr<const CollisionChecker> checker_;
        TraversalFactory factory_;
        double margin_;
        mutable std::atomic<std::size_t> validCount_{0}, invalidCount_{0}, queries_{0};
    };

    /// Continuous check of a propagated constant control: a car control (speed v m/s,
    /// curvature κ 1/m) is the twist (v, v·κ); a unicycle control (v, ω) is used as is.
    inline ContinuousCheckResult checkTwist(const CollisionChecker &checker, const Pose2 &start, double v,
                                            double omega, double duration, double margin = kDefaultContactMargin)
    {
        return checkTraversal(checker, TwistTraversal(start, v, omega, duration), margin);
    }
}  // namespace kinosteer::collision

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file SteeringNearestNeighbors.h
/// Exact nearest neighbours for Kinosteer's steering spaces: an ompl::NearestNeighbors<T>
/// that returns exactly what a brute-force scan (ompl::NearestNeighborsLinear) returns, but
/// solves the steering problem only for the few elements that a cheap, proven lower bound of
/// the steering cost cannot rule out.
///
/// **How it finds the states.** OMPL's planners store their own element type (RRT*'s
/// `Motion *`) and set the distance function themselves. The container keeps the planner's
/// distance function for every exact value it returns (so results are exact whatever that
/// function computes, as long as the bound below is a lower bound of it) and reads each
/// element's state through a state function: by default `e->state` for pointer-like
/// elements with a `state` member (the Motion of RRT, RRT*, RRT#, RRTXstatic, LazyRRT,
/// TRRT) or a `state_` member (SST, LBT-RRT) and the element itself for `ompl::base::State` pointers; other element types
/// (PRM's graph vertices) need setStateFunction(), and without one the container scans all
/// elements (exact, no pruning).
///
/// **How it finds the space.** OMPL's `planner->setNearestNeighbors<NN>()` default-constructs
/// the container, so the space comes from the constructor, from setStateSpace(), or — for
/// default construction — from the innermost SteeringNearestNeighborsScope of the calling
/// thread; useSteeringNearestNeighbors(planner) is the one line that does it for a planner.
/// Without a space (or on a space without a bound: the LQR double integrator, Reeds–Shepp
/// with reverse_weight 0, OMPL's own spaces) the container is an exact linear scan.
///
/// **The bounds** (SteeringNeighborBound::of; each a lower bound of every connection's cost):
/// - Dubins (both modes) and Reeds–Shepp: a path of length L from p to q with curvature at
///   most 1/ρ has L ≥ ‖q − p‖ (a curve is no shorter than its chord) and L ≥ ρ·|wrap(θ_q − θ_p)|
///   (the heading changes by ∫κ ds ≤ L/ρ, and the net change is at least the wrapped one).
///   Lateral offset: with y_a the offset of q from p across a's heading (y_a = −sin θ_a·Δx +
///   cos θ_a·Δy), driving at unit speed in either gear gives |dy/ds| = |sin(θ(s) − θ_a)| ≤
///   min(1, s/ρ) (the heading has turned at most s/ρ after s metres), so
///   |y_a| ≤ ∫₀ᴸ min(1, s/ρ) ds = L²/(2ρ) for L ≤ ρ and L − ρ/2 beyond: L ≥ √(2ρ|y_a|) when
///   |y_a| ≤ ρ/2, else L ≥ |y_a| + ρ/2. Running the path backwards from b gives the same in
///   b's frame (y_b), so the bound is max(‖Δp‖, ρ|Δθ|, f(|y_a|), f(|y_b|)) and symmetric.
///   Symmetric Dubins is the minimum of two such lengths, so the same bound holds for it; the
///   bound is symmetric, so it serves both argument orders of the asymmetric Dubins cost.
///   Forward-only Dubins a → b also has the direction-aware point-reach bound
///   (SteeringNeighborBound::directed): the path reaches b's position from a, and run
///   backwards it reaches a's position from b turned by π; each is at least the shortest
///   forward path of curvature ≤ 1/ρ from a pose to a point, an arc and a tangent outside the
///   turning discs (Bui et al. 1994). It is about πρ for points behind. The container uses it
///   once exact values have shown that the distance function is d(element → query) (a value
///   below the reversed bound), and never for other orders.
///   Weighted Reeds–Shepp, L_f + w_rev·L_r + w_cusp·n ≥ min(1, w_rev)·(L_f + L_r): the same
///   bounds times min(1, w_rev) (a cusp cost only adds; the minimum over the candidate words
///   is the minimum of costs that each satisfy the bound).
/// - Every other space with SteeringSpaceHooks::informedBound(): its model's lower bound of
///   every chain of connections (hence of one connection), through the model's coordinates q:
///   ‖q(a) − q(b)‖ ≤ σ·lb(a, b), so cost ≥ ‖Δq‖/σ, and |Δθ|/ω_max where the model bounds the
///   heading rate (the sinusoidal unicycle: ‖Δp‖/v_max and |Δθ|/ω_max of its duration cost;
///   the fixed-final-state double integrator: ‖Δv‖·2√r). SteeringInformedSampler.h derives
///   these per space.
/// Every bound is shrunk by a relative 1e-9 and an absolute 1e-12 of the problem's length
/// scale, the coincidence level of the solvers, so that rounding in a solver can never make
/// a pruned element cheaper than its bound.
///
/// **The index.** A uniform grid over the first two bound coordinates (the position for SE(2),
/// the velocity for the double integrator), rebuilt when the element count doubles or an
/// element falls outside it. A query visits cells in rings of growing Chebyshev distance
/// around its own cell; a ring whose nearest point is farther than the current k-th best
/// (or the radius) divided by the bound's coordinate scale ends the search, and an element
/// is solved only when its full bound (position, heading, lateral offsets; the directed
/// bound for forward-only Dubins) does not exceed the k-th best. nearest and nearestK solve
/// in close to increasing order of the bound (search() has the steps), so few elements are
/// solved beyond those whose bound is below the final k-th distance; every element returned
/// is solved, so a query costs at least k solves. Results are sorted by distance
/// (reportsSortedResults() is true).
///
/// **Safety net.** Every exact value is compared with its bound: if the distance function
/// ever returns less than the bound (a planner whose distance is not the space's), the
/// container warns once and scans linearly from then on.
///
/// **Thread safety**, as OMPL documents for NearestNeighborsGNAT: queries (nearest,
/// nearestK, nearestR, size, list) are const, use only local and thread-local scratch storage
/// (and atomics for the counters and the learnt argument order) and may run concurrently with
/// each other; add, remove, clear and the setters need exclusive access. A distance function
/// must not query the same container from inside a query on the same thread.

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"
#include "kinosteer/ompl/SteeringSpaceHooks.h"
#include "kinosteer/steering/Angle.h"

namespace kinosteer
{
    /// A cheap lower bound of a space's steering cost on features of its states (see the file
    /// comment for the proofs): lb(a, b) = max(c_q·‖q(a) − q(b)‖, c_θ·|wrap(θ_a − θ_b)|).
    struct SteeringNeighborBound
    {
        /// The features of one state: q (up to 3 coordinates) and the heading.
        struct Features
        {
            std::array<double, 3> q{{0.0, 0.0, 0.0}};  ///< bound coordinates (unused ones 0)
            double theta{0.0};                         ///< heading, rad (SE(2) spaces; else 0)
            double cosTheta{1.0};                      ///< cos θ (car spaces' lateral bound)
            double sinTheta{0.0};                      ///< sin θ
        };

        bool valid{false};          ///< false: no bound, scan linearly
        bool planar{true};          ///< SE(2) state (q = x, y and θ = yaw); else model coordinates
        double coordinateScale{0};  ///< c_q, cost per unit of ‖Δq‖
        double headingScale{0};     ///< c_θ, cost per radian of |wrap Δθ| (0: not used)
        double lateralRadius{0};    ///< ρ of the lateral-offset bound (cars; 0: not used)
        double lateralScale{0};     ///< cost per metre of the lateral bound f (min(1, w_rev) or 1)
        double absoluteSlack{0};    ///< subtracted from every bound, cost units
        /// The cost is the forward-only Dubins length a → b: directed() refines the bound.
        bool forwardOnly{false};
        std::string description;    ///< what the bound is, for logs and messages
        /// The informed model whose coordinates q are used (non-planar spaces).
        std::shared_ptr<const InformedBoundModel> model;

        /// Relative shrink of every bound (rounding of the solvers).
        static constexpr double kRelativeSlack = 1e-9;
        /// Absolute shrink, in units of the problem's length scale (ρ for the cars, 1 s else).
        static constexpr double kAbsoluteSlack = 1e-12;

        /// The bound of @p space, or an invalid one when there is none (not a Kinosteer
        /// steering space, or its informed model has no finite coordinate scale).
        static SteeringNeighborBound of(const ompl::base::StateSpace &space)
        {
            SteeringNeighborBound b;
            const double inf = std::numeric_limits<double>::infinity();
            if (const auto *d = dynamic_cast<const DubinsStateSpace *>(&space))
            {
                // L ≥ ‖Δp‖ and L ≥ ρ|Δθ| for every Dubins path (and the symmetric minimum).
                b.valid = true;
                b.coordinateScale = 1.0;
                b.headingScale = d->turningRadius();
                b.lateralRadius = d->turningRadius();
                b.lateralScale = 1.0;
                b.absoluteSlack = kAbsoluteSlack * d->turningRadius();
                b.forwardOnly = !d->isSymmetric();
                b.description = b.forwardOnly ? "Dubins: max(|dp|, rho |dtheta|, lateral offsets, point reach)"
                                              : "Dubins: max(|dp|, rho |dtheta|, lateral offsets)";
                return b;
            }
            if (const auto *rs = dynamic_cast<const ReedsSheppStateSpace *>(&space))
            {
                // L_f + w L_r + c n ≥ min(1, w)(L_f + L_r) ≥ min(1, w)·max(‖Δp‖, ρ|Δθ|).
                const double k = std::min(1.0, rs->steering().costWeights().reverseWeight);
                if (!(k > 0.0))
                    return b;
                b.valid = true;
                b.coordinateScale = k;
                b.headingScale = k * rs->turningRadius();
                b.lateralRadius = rs->turningRadius();
                b.lateralScale = k;
                b.absoluteSlack = kAbsoluteSlack * rs->turningRadius();
                b.description = "Reeds-Shepp: " + std::to_string(k) + " max(|dp|, rho |dtheta|, lateral offsets)";
                return b;
            }
            const auto *hooks = dynamic_cast<const SteeringSpaceHooks *>(&space);
            if (hooks == nullptr)
                return b;
            std::shared_ptr<const InformedBoundModel> m = hooks->informedBound();
            if (!m || !(m->scale > 0.0) || m->scale == inf || m->dimension == 0 || m->dimension > 3)
                return b;
            b.valid = true;
            b.planar = m->layout == InformedBoundModel::Layout::Planar;
            b.coordinateScale = 1.0 / m->scale;
            b.headingScale = b.planar && m->headingRate > 0.0 ? 1.0 / m->headingRate : 0.0;
            b.absoluteSlack = kAbsoluteSlack + m->absoluteSlack;
            b.description = "informed model: |dq| / sigma" + std::string(b.headingScale > 0.0 ? ", |dtheta| / omega" : "") +
                            " (" + m->description + ")";
            b.model = std::move(m);
            return b;
        }

        /// The features of @p s (a state of the space this bound was made for).
        Features features(const ompl::base::State *s) const
        {
            Features f;
            if (planar)
            {
                const auto *se2 = s->as<ompl::base::SE2StateSpace::StateType>();
                f.q[0] = se2->getX();
                f.q[1] = se2->getY();
                f.theta = se2->getYaw();
                if (lateralRadius > 0.0)
                {
                    f.cosTheta = std::cos(f.theta);
                    f.sinTheta = std::sin(f.theta);
                }
            }
            else
                model->coordinates(s, f.q.data());
            return f;
        }

        /// The bound from the coordinates alone, c_q·‖Δq‖ (before the slack).
        double coordinateBound(const Features &a, const Features &b) const
        {
            const double dx = a.q[0] - b.q[0], dy = a.q[1] - b.q[1], dz = a.q[2] - b.q[2];
            return coordinateScale * std::sqrt(dx * dx + dy * dy + dz * dz);
        }

        /// lb(a, b) ≤ cost(a → b) and ≤ cost(b → a).
        double operator()(const Features &a, const Features &b) const
        {
            double lb = coordinateBound(a, b);
            if (headingScale > 0.0)
                lb = std::max(lb, headingScale * std::fabs(wrapPi(a.theta - b.theta)));
            if (lateralRadius > 0.0)
            {
                const double dx = b.q[0] - a.q[0], dy = b.q[1] - a.q[1];
                const double ya = std::fabs(-a.sinTheta * dx + a.cosTheta * dy);
                const double yb = std::fabs(-b.sinTheta * dx + b.cosTheta * dy);
                lb = std::max(lb, lateralScale * lateralLength(std::max(ya, yb)));
            }
            return shrink(lb);
        }

        /// A lower bound of the forward-only Dubins length a → b, at least @p symmetricBound
        /// (operator()(a, b)): max(symmetricBound, R(a, p_b), R(b̄, p_a)). R(s, p) is the least
        /// length of a forward path of curvature ≤ 1/ρ from pose s to the point p, whatever its
        /// final heading (pointReach); the path a → b reaches p_b, and run backwards from b it
        /// is a forward path from b̄ = (p_b, θ_b + π) that reaches p_a. Only for forwardOnly
        /// bounds. Terms are computed while the bound is not above @p enough (a caller that
        /// only compares with a limit passes it; the result is then a valid, smaller bound).
        double directed(const Features &a, const Features &b, double symmetricBound,
                        double enough = std::numeric_limits<double>::infinity()) const
        {
            const double dx = b.q[0] - a.q[0], dy = b.q[1] - a.q[1];
            double lb = symmetricBound;
            if (lb > enough)
                return lb;
            // p_a in b̄'s frame (b's frame turned by π), then p_b in a's frame.
            lb = std::max(lb, shrink(pointReach(b.cosTheta * dx + b.sinTheta * dy, -b.sinTheta * dx + b.cosTheta * dy, enough)));
            if (lb > enough)
                return lb;
            return std::max(lb, shrink(pointReach(a.cosTheta * dx + a.sinTheta * dy, -a.sinTheta * dx + a.cosTheta * dy, enough)));
        }

        /// R: the least length of a forward path with curvature ≤ 1/ρ (ρ = lateralRadius)
        /// from the origin, heading +x, to the point (x, y), whatever the final heading; or a
        /// lower bound of it. Outside both turning discs (centres (0, ±ρ)) the shortest such
        /// path is an arc and a tangent segment, CS (Bui, Souères, Boissonnat and Laumond 1994,
        /// "Shortest path synthesis for Dubins non-holonomic robot"): R = min over the two turn
        /// directions of ρα + √(d² − ρ²), d the distance from the circle's centre and α the arc
        /// to the tangent point (α from coarseAtan2, less its error). Inside a disc (a CC path
        /// there) it returns 0: the caller's other bounds hold. The turn away from the point
        /// is evaluated only when the turn towards it exceeds a finite @p enough (else R ≤ enough,
        /// and 0 is returned).
        double pointReach(double x, double y, double enough = std::numeric_limits<double>::infinity()) const
        {
            const double ay = std::fabs(y);  // mirror: the point on the left (the turn towards it)
            const double toward = arcTangentLength(x, ay - lateralRadius);
            if (toward < 0.0)
                return 0.0;
            // R ≤ toward ≤ enough: R cannot decide anything, and 0 is a bound too.
            if (!(toward > enough) && enough < std::numeric_limits<double>::infinity())
                return 0.0;
            // Turning away: the right circle, centre (0, −ρ), seen mirrored (y ↦ −y).
            const double away = arcTangentLength(x, -ay - lateralRadius);
            return away < 0.0 ? toward : std::min(toward, away);
        }

        /// A lower bound of ρα + √(d² − ρ²) of the left-turn CS path from the origin (heading
        /// +x) to the point whose offset from the left circle's centre (0, ρ) is (cx, cy); −1
        /// inside the circle.
        double arcTangentLength(double cx, double cy) const
        {
            const double rho = lateralRadius;
            const double d2 = cx * cx + cy * cy;
            if (!(d2 >= rho * rho))
                return -1.0;
            const double t = std::sqrt(d2 - rho * rho);
            // The tangent point's angle on the circle is angle(c) − atan2(t, ρ); the start point
            // is at −π/2 and the car turns counter-clockwise: α = angle(i·c·(ρ − i t)) mod 2π.
            const double re = cx * rho + cy * t, im = cy * rho - cx * t;  // c·(ρ − i t)
            const double a = coarseAtan2(re, -im);                          // times i
            // The least α in [0, 2π) within kAtanError of a: near 0 from below it may be just
            // above 0 (then 0, not ~2π).
            double alpha;
            if (a >= 0.0)
                alpha = std::max(0.0, a - kAtanError);
            else
                alpha = a + kAtanError >= 0.0 ? 0.0 : a + 2.0 * kPi - kAtanError;
            return rho * alpha + t;
        }

        /// Largest error of coarseAtan2, rad (its polynomial's error is below 1e-5; the test
        /// checks it against std::atan2 with a margin).
        static constexpr double kAtanError = 1e-4;

        /// atan2(y, x) in [−π, π] to within kAtanError: a degree-11 odd minimax polynomial of
        /// atan on [−1, 1] with octant reduction (no libm call). Coarse on purpose: the bound
        /// subtracts its error. (The solvers' accurate fastAtan2 is in the library's private
        /// src/detail/FastMath.h, which an installed header cannot include.)
        static double coarseAtan2(double y, double x)
        {
            const double ax = std::fabs(x), ay = std::fabs(y);
            const double mx = std::max(ax, ay), mn = std::min(ax, ay);
            if (!(mx > 0.0))
                return 0.0;
            const double z = mn / mx, z2 = z * z;
            double r = z * (0.99997726 + z2 * (-0.33262347 + z2 * (0.19354346 + z2 * (-0.11643287 +
                                                                                     z2 * (0.05265332 + z2 * (-0.01172120))))));
            if (ay > ax)
                r = 0.5 * kPi - r;
            if (x < 0.0)
                r = kPi - r;
            return y < 0.0 ? -r : r;
        }

        /// The least length of a path of curvature ≤ 1/ρ whose end is @p y metres off the
        /// start's (or the end's) heading line: √(2ρy) for y ≤ ρ/2, y + ρ/2 beyond.
        double lateralLength(double y) const
        {
            return y <= 0.5 * lateralRadius ? std::sqrt(2.0 * lateralRadius * y) : y + 0.5 * lateralRadius;
        }

        /// @p lb with the slacks applied (never below 0).
        double shrink(double lb) const { return std::max(0.0, (1.0 - kRelativeSlack) * lb - absoluteSlack); }
    };

    namespace detail
    {
        /// Whether `e->state` of an element converts to a state pointer (OMPL's Motion *).
        template <class T, class = void>
        struct HasStateMember : std::false_type
        {
        };
        template <class T>
        struct HasStateMember<T, std::void_t<decltype(static_cast<const ompl::base::State *>(
                                     std::declval<const T &>()->state))>> : std::true_type
        {
        };

        /// Whether `e->state_` of an element converts to a state pointer (SST's, LBT-RRT's Motion *).
        template <class T, class = void>
        struct HasStateUnderscoreMember : std::false_type
        {
        };
        template <class T>
        struct HasStateUnderscoreMember<T, std::void_t<decltype(static_cast<const ompl::base::State *>(
                                               std::declval<const T &>()->state_))>> : std::true_type
        {
        };

        /// The default state function of element type T, or an empty function.
        template <class T>
        std::function<const ompl::base::State *(const T &)> defaultStateFunction()
        {
            if constexpr (std::is_convertible_v<T, const ompl::base::State *>)
                return [](const T &e) { return static_cast<const ompl::base::State *>(e); };
            else if constexpr (HasStateMember<T>::value)
                return [](const T &e) { return static_cast<const ompl::base::State *>(e->state); };
            else if constexpr (HasStateUnderscoreMember<T>::value)
                return [](const T &e) { return static_cast<const ompl::base::State *>(e->state_); };
            else
                return {};
        }

        /// The calling thread's space for default-constructed containers (innermost scope).
        inline ompl::base::StateSpacePtr &scopedNeighborSpace()
        {
            thread_local ompl::base::StateSpacePtr space;
            return space;
        }
    }  // namespace detail

    /// Makes containers default-constructed on this thread while it lives (what
    /// `planner->setNearestNeighbors<SteeringNearestNeighbors>()` does) take @p space's bound.
    /// Scopes nest; the previous space is restored on destruction.
    class SteeringNearestNeighborsScope
    {
    public:
        /// @param space the planner's state space.
        explicit SteeringNearestNeighborsScope(ompl::base::StateSpacePtr space)
          : previous_(std::exchange(detail::scopedNeighborSpace(), std::move(space)))
        {
        }
        ~SteeringNearestNeighborsScope() { detail::scopedNeighborSpace() = std::move(previous_); }
        SteeringNearestNeighborsScope(const SteeringNearestNeighborsScope &) = delete;
        SteeringNearestNeighborsScope &operator=(const SteeringNearestNeighborsScope &) = delete;

    private:
        ompl::base::StateSpacePtr previous_;
    };

    /// Exact, steering-aware nearest neighbours (see the file comment).
    /// @tparam T the element type (a planner's `Motion *`, a state pointer, …).
    template <class T>
    class SteeringNearestNeighbors : public ompl::NearestNeighbors<T>
    {
    public:
        /// Maps an element to its state.
        using StateFunction = std::function<const ompl::base::State *(const T &)>;

        /// Takes the space of the calling thread's innermost SteeringNearestNeighborsScope (a
        /// linear scan without one).
        SteeringNearestNeighbors() : stateOf_(detail::defaultStateFunction<T>())
        {
            setStateSpace(detail::scopedNeighborSpace());
        }

        /// Uses the bound of @p space (whose states the elements hold).
        explicit SteeringNearestNeighbors(const ompl::base::StateSpacePtr &space)
          : stateOf_(detail::defaultStateFunction<T>())
        {
            setStateSpace(space);
        }

        ~SteeringNearestNeighbors() override = default;

        /// Sets the space whose bound prunes (null: linear scan). Re-reads every element.
        void setStateSpace(const ompl::base::StateSpacePtr &space)
        {
            bound_ = space ? SteeringNeighborBound::of(*space) : SteeringNeighborBound{};
            space_ = space;
            rebuild();
        }

        /// Sets how an element's state is found (overrides the default). Re-reads every element.
        void setStateFunction(StateFunction f)
        {
            stateOf_ = std::move(f);
            rebuild();
        }

        /// The bound in use (bound().valid is false when the container scans linearly).
        const SteeringNeighborBound &bound() const { return bound_; }

        /// Whether queries prune (a bound, a state function, and no bound violation seen).
        bool prunes() const { return bound_.valid && static_cast<bool>(stateOf_) && !violated_.load(); }

        /// Whether queries use the directed bound of a forward-only Dubins cost: once exact values
        /// have shown that the distance function is d(element → query).
        bool usesDirectedBound() const
        {
            return prunes() && bound_.forwardOnly && order_.load(std::memory_order_relaxed) == kOrderForward;
        }

        /// Exact distance evaluations of all queries so far (diagnostics).
        std::uint64_t distanceEvaluations() const { return evaluations_.load(std::memory_order_relaxed); }
        /// Elements all queries so far considered (evaluated or pruned; diagnostics).
        std::uint64_t candidatesConsidered() const { return considered_.load(std::memory_order_relaxed); }

        void setDistanceFunction(const typename ompl::NearestNeighbors<T>::DistanceFunction &distFun) override
        {
            ompl::NearestNeighbors<T>::setDistanceFunction(distFun);
            violated_.store(false);
            order_.store(kOrderUnknown);
        }

        bool reportsSortedResults() const override { return true; }

        void clear() override
        {
            items_.clear();
            cells_.clear();
            nx_ = ny_ = 0;
            builtSize_ = 0;
        }

        void add(const T &data) override
        {
            if (!space_ && items_.empty() && !warnedNoSpace_)
            {
                // `planner->setNearestNeighbors<SteeringNearestNeighbors>()` outside a scope.
                warnedNoSpace_ = true;
                OMPL_WARN("SteeringNearestNeighbors has no state space and scans linearly: use "
                          "kinosteer::useSteeringNearestNeighbors(planner) or a SteeringNearestNeighborsScope");
            }
            items_.push_back(Item{data, featuresOf(data)});
            if (!prunes())
                return;
            const std::size_t i = items_.size() - 1;
            if (nx_ == 0)
            {
                if (items_.size() >= kMinIndexed)
                    buildGrid();
            }
            else if (items_.size() >= 2 * builtSize_ || !inside(items_[i].f))
                buildGrid();
            else
                cells_[cellOf(items_[i].f)].push_back(static_cast<std::uint32_t>(i));
        }

        void add(const std::vector<T> &data) override
        {
            for (const T &d : data)
                items_.push_back(Item{d, featuresOf(d)});
            buildGrid();
        }

        bool remove(const T &data) override
        {
            for (std::size_t i = 0; i < items_.size(); ++i)
                if (items_[i].data == data)
                {
                    items_.erase(items_.begin() + static_cast<std::ptrdiff_t>(i));
                    buildGrid();
                    return true;
                }
            return false;
        }

        T nearest(const T &data) const override
        {
            std::vector<std::pair<double, std::size_t>> best;
            search(data, 1, std::numeric_limits<double>::infinity(), best);
            if (best.empty())
                throw ompl::Exception("No elements found in nearest neighbors data structure");
            return items_[best.front().second].data;
        }

        void nearestK(const T &data, std::size_t k, std::vector<T> &nbh) const override
        {
            nbh.clear();
            if (k == 0)
                return;
            std::vector<std::pair<double, std::size_t>> best;
            search(data, k, std::numeric_limits<double>::infinity(), best);
            for (const auto &b : best)
                nbh.push_back(items_[b.second].data);
        }

        void nearestR(const T &data, double radius, std::vector<T> &nbh) const override
        {
            nbh.clear();
            std::vector<std::pair<double, std::size_t>> best;
            search(data, std::numeric_limits<std::size_t>::max(), radius, best);
            for (const auto &b : best)
                nbh.push_back(items_[b.second].data);
        }

        std::size_t size() const override { return items_.size(); }

        void list(std::vector<T> &data) const override
        {
            data.clear();
            data.reserve(items_.size());
            for (const Item &it : items_)
                data.push_back(it.data);
        }

    private:
        struct Item
        {
            T data;
            SteeringNeighborBound::Features f;
        };

        /// Below this many elements the grid is not built (a scan is as fast).
        static constexpr std::size_t kMinIndexed = 32;
        /// Target number of elements per grid cell.
        static constexpr double kPerCell = 2.0;

        bool indexed() const { return prunes() && items_.size() >= kMinIndexed; }

        SteeringNeighborBound::Features featuresOf(const T &data) const
        {
            if (!bound_.valid || !stateOf_)
                return {};
            return bound_.features(stateOf_(data));
        }

        bool inside(const SteeringNeighborBound::Features &f) const
        {
            return nx_ > 0 && f.q[0] >= lo_[0] && f.q[0] <= hi_[0] && f.q[1] >= lo_[1] && f.q[1] <= hi_[1];
        }

        std::size_t cellIndex(double v, int axis, std::size_t n) const
        {
            const double c = std::floor((v - lo_[axis]) / cell_);
            if (!(c > 0.0))
                return 0;
            return std::min(n - 1, static_cast<std::size_t>(c));
        }

        std::size_t cellOf(const SteeringNeighborBound::Features &f) const
        {
            return cellIndex(f.q[0], 0, nx_) + nx_ * cellIndex(f.q[1], 1, ny_);
        }

        /// Re-reads every element's features and rebuilds the grid.
        void rebuild()
        {
            for (Item &it : items_)
                it.f = featuresOf(it.data);
            buildGrid();
        }

        /// Rebuilds the grid over a box 1.5 times the elements' bounding box.
        void buildGrid()
        {
            cells_.clear();
            nx_ = ny_ = 0;
            builtSize_ = items_.size();
            if (!indexed())
                return;
            std::array<double, 2> lo{{items_[0].f.q[0], items_[0].f.q[1]}}, hi = lo;
            for (const Item &it : items_)
                for (int a = 0; a < 2; ++a)
                {
                    lo[a] = std::min(lo[a], it.f.q[a]);
                    hi[a] = std::max(hi[a], it.f.q[a]);
                }
            const double ex = hi[0] - lo[0], ey = hi[1] - lo[1];
            const double pad = 0.25 * std::max({ex, ey, 1e-9});
            for (int a = 0; a < 2; ++a)
            {
                lo_[a] = lo[a] - pad;
                hi_[a] = hi[a] + pad;
            }
            const double wx = hi_[0] - lo_[0], wy = hi_[1] - lo_[1];
            // Square cells, about kPerCell elements each over the padded box.
            const double cellsWanted = std::max(1.0, static_cast<double>(items_.size()) / kPerCell);
            cell_ = std::sqrt(wx * wy / cellsWanted);
            if (!(cell_ > 0.0))
                cell_ = std::max(wx, wy);
            nx_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(wx / cell_)));
            ny_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(wy / cell_)));
            constexpr std::size_t kMaxCells = std::size_t(1) << 22;
            while (nx_ * ny_ > kMaxCells)
            {
                cell_ *= 2.0;
                nx_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(wx / cell_)));
                ny_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(wy / cell_)));
            }
            hi_[0] = lo_[0] + cell_ * static_cast<double>(nx_);
            hi_[1] = lo_[1] + cell_ * static_cast<double>(ny_);
            cells_.assign(nx_ * ny_, {});
            for (std::size_t i = 0; i < items_.size(); ++i)
                cells_[cellOf(items_[i].f)].push_back(static_cast<std::uint32_t>(i));
        }

        /// Keeps @p best the k smallest (distance, index) pairs within @p radius, sorted.
        struct Best
        {
            std::size_t k;
            double radius;
            /// A max-heap on (distance, index) while the search runs; sorted by finish().
            std::vector<std::pair<double, std::size_t>> &out;

            /// The value a candidate must not exceed to matter.
            double limit() const { return out.size() < k ? radius : std::min(radius, out.front().first); }

            void offer(double d, std::size_t i)
            {
                if (d > radius)
                    return;
                if (out.size() < k)
                {
                    out.emplace_back(d, i);
                    std::push_heap(out.begin(), out.end());
                }
                else if (d < out.front().first)
                {
                    std::pop_heap(out.begin(), out.end());
                    out.back() = std::make_pair(d, i);
                    std::push_heap(out.begin(), out.end());
                }
            }

            /// Sorts the result by distance (then index).
            void finish() { std::sort_heap(out.begin(), out.end()); }
        };

        /// The linear scan (no index, or after a bound violation).
        void scan(const T &data, Best &best, std::uint64_t &evaluations, std::uint64_t &considered) const
        {
            const auto &dist = ompl::NearestNeighbors<T>::distFun_;
            for (std::size_t i = 0; i < items_.size(); ++i)
                best.offer(dist(items_[i].data, data), i);
            evaluations += items_.size();
            considered += items_.size();
        }

        /// A candidate of a search: its lower bound and index.
        struct Candidate
        {
            double key;
            std::uint32_t index;
        };

        /// Visits grid cells in rings of growing Chebyshev distance around the query's cell (the
        /// cells of ring r lie at least (r − 1)·cell from the query, so a ring beyond the k-th
        /// best distance or the radius, in units of the bound's coordinate scale, ends the
        /// search), and solves an element only when its bound does not exceed the current k-th
        /// best distance. For nearest / nearestK the order is close to best-first at little
        /// cost: (1) rings are read until they hold k elements, (2) the k of smallest bound
        /// are solved, which gives a k-th distance, (3) the rings within that distance are
        /// read one by one, keeping the elements whose bound is below it; before each ring,
        /// the kept elements whose bound is below every element of that ring are solved in
        /// increasing order of the bound (the k-th distance shrinks), and (4) the rest are
        /// solved in that order while the bound stays below the k-th distance.
        /// A radius query solves every element whose bound is within the radius, ring by
        /// ring. With a forward-only Dubins cost whose argument order is known, the directed
        /// bound is used too: in full for the elements of step (1), and in steps (3)–(4) only
        /// when a candidate (kept and ordered by the cheaper symmetric bound) is reached, as
        /// far as it decides against the k-th distance (computing it for every kept element
        /// cost more than the solves it saved).
        void search(const T &data, std::size_t k, double radius, std::vector<std::pair<double, std::size_t>> &out) const
        {
            out.clear();
            out.reserve(std::min(k, items_.size()) + 1);
            Best best{k, radius, out};
            const auto &dist = ompl::NearestNeighbors<T>::distFun_;
            std::uint64_t evaluations = 0, considered = 0;
            if (!(indexed() && nx_ > 0))
            {
                scan(data, best, evaluations, considered);
                best.finish();
                count(evaluations, considered);
                return;
            }
            const SteeringNeighborBound::Features fq = bound_.features(stateOf_(data));
            // The directed bound is used once an exact value has shown the distance function's
            // argument order (see noteOrder).
            const int order = order_.load(std::memory_order_relaxed);
            const bool directed = bound_.forwardOnly && order == kOrderForward;
            const bool watchOrder = bound_.forwardOnly && order == kOrderUnknown;
            bool ok = true;
            bool lazy = false;  // candidates are keyed by the symmetric bound (step 3 below)
            // The query's cell (its projection onto the grid box: projecting onto a convex set
            // does not increase distances to points inside it).
            const long cx = static_cast<long>(cellIndex(fq.q[0], 0, nx_)), cy = static_cast<long>(cellIndex(fq.q[1], 1, ny_));
            const long nx = static_cast<long>(nx_), ny = static_cast<long>(ny_);
            const long rings = std::max({cx, nx - 1 - cx, cy, ny - 1 - cy});
            // The least bound of the elements in rings ≥ r.
            const auto ringBound = [&](long r) {
                return r > rings ? std::numeric_limits<double>::infinity()
                                 : (r <= 1 ? 0.0 : bound_.shrink(bound_.coordinateScale * static_cast<double>(r - 1) * cell_));
            };
            // Calls f(i) for every element of ring r.
            const auto forRing = [&](long r, auto &&f) {
                const auto cell = [&](long x, long y) {
                    if (x < 0 || y < 0 || x >= nx || y >= ny)
                        return;
                    for (std::uint32_t i : cells_[static_cast<std::size_t>(x + nx * y)])
                        f(i);
                };
                const long x0 = cx - r, x1 = cx + r, y0 = cy - r, y1 = cy + r;
                // Its top and bottom rows, then its side columns.
                for (long x = x0; x <= x1; ++x)
                {
                    cell(x, y0);
                    if (y1 != y0)
                        cell(x, y1);
                }
                for (long y = y0 + 1; y < y1; ++y)
                {
                    cell(x0, y);
                    if (x1 != x0)
                        cell(x1, y);
                }
            };
            // The bound of element i if it does not exceed @p limit, else +inf; the directed one
            // is computed in full, or (@p decideOnly) only as far as it decides that.
            const auto boundOf = [&](std::uint32_t i, double limit, bool decideOnly) {
                ++considered;
                const double lb = bound_(items_[i].f, fq);
                if (lb > limit)
                    return std::numeric_limits<double>::infinity();
                if (!directed)
                    return lb;
                const double dlb = bound_.directed(items_[i].f, fq, lb, decideOnly ? limit : std::numeric_limits<double>::infinity());
                return dlb > limit ? std::numeric_limits<double>::infinity() : dlb;
            };
            // Solves element i, whose bound is @p lb.
            const auto solve = [&](std::uint32_t i, double lb) {
                if (directed && lazy)
                {
                    // Keyed by the symmetric bound: the directed one may still rule it out.
                    lb = bound_.directed(items_[i].f, fq, lb, best.limit());
                    if (lb > best.limit())
                        return;
                }
                const double d = dist(items_[i].data, data);
                ++evaluations;
                if (d < lb)
                {
                    ok = false;  // not a lower bound of this distance function
                    return;
                }
                if (watchOrder)
                    noteOrder(items_[i].f, fq, d);
                best.offer(d, i);
            };
            long r = 0;
            if (radius < std::numeric_limits<double>::infinity() || k >= items_.size())
            {
                for (; r <= rings && ok && !(ringBound(r) > best.limit()); ++r)
                    forRing(r, [&](std::uint32_t i) {
                        if (!ok)
                            return;
                        const double lb = boundOf(i, best.limit(), true);
                        if (lb < std::numeric_limits<double>::infinity())
                            solve(i, lb);
                    });
            }
            else
            {
                thread_local std::vector<Candidate> candidates;
                candidates.clear();
                const auto byKey = [](const Candidate &x, const Candidate &y) { return x.key < y.key; };
                // (1) Rings until they hold k elements; their bounds in full.
                for (; r <= rings && candidates.size() < k; ++r)
                    forRing(r, [&](std::uint32_t i) {
                        candidates.push_back(Candidate{boundOf(i, std::numeric_limits<double>::infinity(), false), i});
                    });
                // (2) The k of smallest bound.
                const std::size_t seeded = std::min(k, candidates.size());
                if (seeded > 0)
                    std::nth_element(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(seeded) - 1,
                                 candidates.end(), byKey);
                for (std::size_t j = 0; j < seeded && ok; ++j)
                    solve(candidates[j].index, candidates[j].key);
                candidates.erase(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(seeded));
                lazy = true;
                // (3) The rest of the rings within the k-th distance, ring by ring: before a
                // ring is read, the candidates whose bound is below every element of it are
                // solved (in increasing order of the bound), which shrinks the k-th distance.
                const auto keep = [&](double limit) {
                    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                                    [&](const Candidate &c) { return c.key > limit; }),
                                     candidates.end());
                };
                // candidates[0, sorted) is in increasing order of the key; the rest is appended.
                std::size_t sorted = 0;
                const auto solveBelow = [&](double below) {
                    const auto mid = candidates.begin() + static_cast<std::ptrdiff_t>(sorted);
                    std::sort(mid, candidates.end(), byKey);
                    std::inplace_merge(candidates.begin(), mid, candidates.end(), byKey);
                    std::size_t j = 0;
                    for (; j < candidates.size() && ok && !(candidates[j].key > below) && !(candidates[j].key > best.limit()); ++j)
                        solve(candidates[j].index, candidates[j].key);
                    candidates.erase(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(j));
                    keep(best.limit());
                    sorted = candidates.size();
                };
                keep(best.limit());
                for (; r <= rings && ok && !(ringBound(r) > best.limit()); ++r)
                {
                    solveBelow(ringBound(r));
                    if (!ok || ringBound(r) > best.limit())
                        break;
                    const double limit = best.limit();
                    forRing(r, [&](std::uint32_t i) {
                        // The symmetric bound only: solve() applies the directed one if the
                        // candidate is reached.
                        ++considered;
                        const double lb = bound_(items_[i].f, fq);
                        if (!(lb > limit))
                            candidates.push_back(Candidate{lb, i});
                    });
                }
                // (4) The rest in increasing order of the bound.
                if (ok)
                    solveBelow(std::numeric_limits<double>::infinity());
            }
            if (!ok)
            {
                if (!violated_.exchange(true))
                    OMPL_WARN("SteeringNearestNeighbors: the distance function returned less than the steering "
                              "bound (%s); scanning linearly from now on",
                              bound_.description.c_str());
                out.clear();
                scan(data, best, evaluations, considered);
            }
            best.finish();
            count(evaluations, considered);
        }

        void count(std::uint64_t evaluations, std::uint64_t considered) const
        {
            evaluations_.fetch_add(evaluations, std::memory_order_relaxed);
            considered_.fetch_add(considered, std::memory_order_relaxed);
        }

        /// Argument order of a forward-only Dubins distance function, learnt from its values:
        /// unknown until a value d(item, query) is below the directed bound of query → item (so
        /// the function is not the reversed one), or below the directed bound of item → query
        /// (so it is not the forward one: the symmetric bound, which holds for both, stays).
        static constexpr int kOrderUnknown = 0, kOrderForward = 1, kOrderOther = 2;

        /// Learns the order from exact value @p d of item @p a → query @p b.
        void noteOrder(const SteeringNeighborBound::Features &a, const SteeringNeighborBound::Features &b, double d) const
        {
            int unknown = kOrderUnknown;
            if (d < bound_.directed(a, b, 0.0))
                order_.store(kOrderOther, std::memory_order_relaxed);
            else if (d < bound_.directed(b, a, 0.0))
                order_.compare_exchange_strong(unknown, kOrderForward, std::memory_order_relaxed);
        }

        ompl::base::StateSpacePtr space_;
        SteeringNeighborBound bound_;
        StateFunction stateOf_;
        std::vector<Item> items_;
        std::vector<std::vector<std::uint32_t>> cells_;
        std::array<double, 2> lo_{{0.0, 0.0}}, hi_{{0.0, 0.0}};
        double cell_{1.0};
        std::size_t nx_{0}, ny_{0};
        std::size_t builtSize_{0};
        bool warnedNoSpace_{false};
        mutable std::atomic<bool> violated_{false};
        mutable std::atomic<int> order_{kOrderUnknown};
        mutable std::atomic<std::uint64_t> evaluations_{0};
        mutable std::atomic<std::uint64_t> considered_{0};
    };

    /// Gives @p planner a SteeringNearestNeighbors on its own state space: the one line
    /// `kinosteer::useSteeringNearestNeighbors(*planner);` for every OMPL planner with a
    /// `template <template <typename> class NN> void setNearestNeighbors()` (RRT, RRT*,
    /// InformedRRT*, SORRT*, RRT#, RRTXstatic, LazyRRT, TRRT, SST, …). Like OMPL's
    /// setNearestNeighbors() it clears the planner. Not for PRM / PRM*: OMPL 1.5.2's
    /// PRM::setup() never sets the distance function of a structure given through
    /// setNearestNeighbors() (any structure then throws std::bad_function_call), and its
    /// vertices need a state function; the harness does both in a PRM subclass.
    template <class Planner>
    void useSteeringNearestNeighbors(Planner &planner)
    {
        SteeringNearestNeighborsScope scope(planner.getSpaceInformation()->getStateSpace());
        planner.template setNearestNeighbors<SteeringNearestNeighbors>();
    }
}  // namespace kinosteer

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file PathTraversal.h
/// The generic interface the continuous motion validator checks: a planar motion
/// parameterized on [0, T] with upper bounds on how fast it moves.
///
/// A traversal gives the pose q(t) of the reference point and, for every t, bounds
/// |ṗ(t)| ≤ v and |θ̇(t)| ≤ ω valid on [t, pieceEnd(t)]. A footprint point at distance r
/// from the reference point then moves no faster than v + ω·r (its velocity is
/// ṗ + θ̇·R(θ+π/2)·r), so along a step Δt every footprint point moves at most
/// (v + ω·r_max)·Δt. Stepping by clearance / (v + ω·r_max) can therefore never jump over
/// an obstacle (conservative advancement).
///
/// Traversals that know more say so through twistPiece(): on a piece where the motion is a
/// constant body twist (a translation, or a rotation about one fixed centre: every arc and
/// straight of a car path, every constant control) the continuous validator replaces the
/// step-by-step advancement by one exact swept-region query (see ContinuousMotionValidator.h).
///
/// Ready adapters: CarPathTraversal (Dubins and Reeds–Shepp paths, parameter = arc length),
/// TwistTraversal (a constant control (v, ω) for a duration: propagated control segments
/// of all the SE(2) systems), FunctionTraversal (any other steering: a pose function and
/// global bounds, e.g. the sinusoidal unicycle or a double integrator seen as a translating
/// footprint).

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "kinosteer/steering/CarPath.h"
#include "kinosteer/steering/Pose2.h"

namespace kinosteer::collision
{
    /// Speed bounds valid on the parameter interval [t, end].
    struct SpeedBound
    {
        double linear{0.0};   ///< ≥ |dp/dt| of the reference point, metres per unit parameter
        double angular{0.0};  ///< ≥ |dθ/dt|, radians per unit parameter
        double end{std::numeric_limits<double>::infinity()};  ///< the bounds hold up to here

        /// The largest speed of a footprint point within @p radius of the reference point.
        double pointSpeed(double radius) const { return linear + angular * radius; }
    };

    /// A span of a traversal on which the motion is a constant body twist: the body moves
    /// with the body-frame velocity (vx, vy) and the angular velocity ω, all per unit
    /// parameter. Then for τ ∈ [0, end − t]
    /// @f[ q(t + τ) = q(t) \circ \exp(τ\,(v_x, v_y, ω)), @f]
    /// i.e. θ grows by ωτ and p moves by R(θ(t))·∫₀^τ R(ωs)(v_x, v_y) ds (RigidSweep2::poseAt):
    /// every footprint point translates (ω = 0) or turns about one fixed centre (ω ≠ 0).
    struct TwistPiece
    {
        double vx{0.0};     ///< body-frame velocity along the heading, metres per unit parameter
        double vy{0.0};     ///< body-frame velocity to the left, metres per unit parameter
        double omega{0.0};  ///< dθ/dt, radians per unit parameter
        double end{std::numeric_limits<double>::infinity()};  ///< the twist holds up to here
    };

    /// A parameterized planar motion; t ∈ [0, duration()].
    class PathTraversal
    {
    public:
        virtual ~PathTraversal() = default;
        /// T ≥ 0, in the traversal's parameter unit (arc length for cars, seconds for controls).
        virtual double duration() const = 0;
        /// The pose at parameter @p t ∈ [0, T] (implementations clamp).
        virtual Pose2 pose(double t) const = 0;
        /// Speed bounds valid on [t, result.end] (end > t unless t = T).
        virtual SpeedBound speedBound(double t) const = 0;
        /// The constant body twist of the motion on [t, result.end] (end > t for t < T), or
        /// nullopt when the traversal knows no such structure there (the default): the
        /// validator then advances on speedBound() alone. An implementation must agree with
        /// pose() to rounding: pose(t + τ) = RigidSweep2{pose(t), vx, vy, ω, ·}.poseAt(τ).
        virtual std::optional<TwistPiece> twistPiece(double t) const
        {
            (void)t;
            return std::nullopt;
        }
    };

    /// A Dubins or Reeds–Shepp path (a CarPath) from a start pose, parameterized by arc
    /// length s ∈ [0, L]: on each segment |ṗ| = 1 and |θ̇| = |κ| ∈ {0, 1/ρ}.
    /// The parameter is fraction·L, the same as SE2SteeringStateSpace::interpolate's.
    class CarPathTraversal final : public PathTraversal
    {
    public:
        /// @throws std::invalid_argument if @p start is not finite.
        CarPathTraversal(const Pose2 &start, const CarPath &path);
        /// The path length L, metres.
        double duration() const override { return length_; }
        /// The pose after driving s metres (closed form, clamped to [0, L]).
        Pose2 pose(double s) const override;
        /// Linear 1, angular |κ| of the segment containing s, valid to its end.
        SpeedBound speedBound(double s) const override;
        /// The segment containing s: twist (±1, 0, ±κ) (the sign of the gear), valid to its end.
        std::optional<TwistPiece> twistPiece(double s) const override;

    private:
        Pose2 start_;
        CarPath path_;
        double length_;
        std::array<Pose2, 5> segmentStart_{};
        std::array<double, 6> cumulative_{};
    };

    /// A constant twist for a duration: v m/s along the heading and ω rad/s, exactly
    /// θ(t) = θ₀ + ωt, p(t) = p₀ + v·t·sinc(ωt/2)·(cos, sin)(θ₀ + ωt/2). A car control
    /// (speed v, curvature κ) is the twist (v, v·κ); a unicycle control (v, ω) is itself.
    class TwistTraversal final : public PathTraversal
    {
    public:
        /// @throws std::invalid_argument if a value is not finite or @p duration < 0.
        TwistTraversal(const Pose2 &start, double v, double omega, double duration);
        /// The duration, seconds.
        double duration() const override { return duration_; }
        /// The pose after t seconds (closed form, clamped).
        Pose2 pose(double t) const override;
        /// |v| and |ω| for the whole duration.
        SpeedBound speedBound(double t) const override;
        /// (v, 0, ω) for the whole duration.
        std::optional<TwistPiece> twistPiece(double t) const override;

    private:
        Pose2 start_;
        double v_, omega_, duration_;
    };

    /// Any motion given as a pose function with global speed bounds (one piece, no twist
    /// structure: twistPiece() is nullopt).
    class FunctionTraversal final : public PathTraversal
    {
    public:
        /// @param duration T ≥ 0.
        /// @param pose q(t) for t ∈ [0, T].
        /// @param linearBound ≥ sup |ṗ|, @param angularBound ≥ sup |θ̇| (per unit parameter).
        /// @throws std::invalid_argument if a bound is negative or not finite, T < 0, or pose is empty.
        FunctionTraversal(double duration, std::function<Pose2(double)> pose, double linearBound,
                          double angularBound);
        /// T as given.
        double duration() const override { return duration_; }
        /// The pose function at t clamped to [0, T].
        Pose2 pose(double t) const override;
        /// The global bounds, valid to T.
        SpeedBound speedBound(double t) const override;

    private:
        double duration_;
        std::function<Pose2(double)> pose_;
        double linear_, angular_;
    };
}  // namespace kinosteer::collision

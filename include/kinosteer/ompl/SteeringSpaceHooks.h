// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file SteeringSpaceHooks.h
/// What generic code asks of a Kinosteer state space, as virtual hooks that each concrete
/// space implements in its own file (its OMPL adapter): the informed sampler and
/// SteeringPathLengthObjective (SteeringInformedSampler.h), makeSteeringMotionValidator()
/// (MakeSteeringMotionValidator.h) and the collision layer's continuous validator and
/// connector find a space's knowledge through one dynamic_cast to these interfaces, and never
/// name a concrete system. A new system implements them beside its state space; no generic
/// file changes.
///
/// - SteeringSpaceHooks: every Kinosteer steering space (the admissible informed bound, what
///   OMPL's own informed sampler would get wrong, the footprint-mode motion validator).
/// - CarPathSpace: spaces whose connections are car paths (CarPath: arcs of one turning
///   radius and straights), for the collision layer's exact traversals and its
///   obstacle-aware connector.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/State.h>

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "kinosteer/steering/CarPath.h"
#include "kinosteer/steering/Pose2.h"

namespace kinosteer
{
    struct FootprintResolution;  // SteeringMotionValidator.h

    /// An admissible lower bound of the cost of every chain of steering connections between
    /// two states of one space, as SteeringLowerBound and SteeringInformedSampler use it
    /// (derivations per system in SteeringInformedSampler.cpp): the raw bound and the
    /// coordinates q the sampler draws directly.
    struct InformedBoundModel
    {
        enum class Layout
        {
            Planar,   ///< SE(2): q = (x, y), the heading is the rest
            Velocity  ///< R^{2d} = (p, v): q = v, the positions are the rest
        };
        Layout layout{Layout::Planar};
        unsigned int dimension{2};       ///< of q
        unsigned int velocityOffset{0};  ///< index of v₀ in a Velocity-layout state (= d)
        double scale{1.0};               ///< σ: ‖q(a) − q(b)‖ ≤ σ·lb(a, b) (∞: no Euclidean bound)
        double headingRate{0.0};         ///< ω_max, or 0 when the heading is unbounded
        double absoluteSlack{0.0};       ///< subtracted from the bound, cost units
        std::string description;         ///< what the bound is, for messages
        /// lb(a, b) before the slacks, cost units; ≤ the cost of every chain from a to b.
        std::function<double(const ompl::base::State *, const ompl::base::State *)> raw;

        /// Writes q(@p s) (dimension values) to @p q.
        void coordinates(const ompl::base::State *s, double *q) const;
    };

    /// Absolute slack of the exact (optimal-cost) bounds, in units of the problem's length
    /// scale (ρ for the cars, 1 s for the double integrator): the 1e-12 coincidence level of
    /// the solvers, so that lb(a, a) = 0 and near-coincident pairs stay below their cost.
    inline constexpr double kInformedAbsoluteSlack = 1e-12;

    /// The hooks of a Kinosteer steering space (see the file comment).
    class SteeringSpaceHooks
    {
    public:
        virtual ~SteeringSpaceHooks() = default;

        /// The admissible lower bound for informed sampling, or null when there is none
        /// (informedUnsupportedReason() then says why).
        virtual std::shared_ptr<const InformedBoundModel> informedBound() const = 0;

        /// Why informed sampling has no admissible bound on this space; std::nullopt when
        /// informedBound() gives one.
        virtual std::optional<std::string> informedUnsupportedReason() const { return std::nullopt; }

        /// Why OMPL 1.5.2's Euclidean PathLengthDirectInfSampler (the default
        /// PathLengthOptimizationObjective's) would discard states on improving paths here, or
        /// std::nullopt when every connection costs at least the Euclidean distance of its
        /// positions (then the space reports ompl::base::STATE_SPACE_SE2).
        virtual std::optional<std::string> defaultObjectiveInformedRefusal() const = 0;

        /// The footprint-mode SteeringMotionValidator of this space for @p si (whose state
        /// space is this one), or null when the space has none.
        virtual ompl::base::MotionValidatorPtr makeFootprintMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                                            const FootprintResolution &res) const
        {
            (void)si;
            (void)res;
            return nullptr;
        }
    };

    /// Capacity of carPathAlternatives(): at most this many alternatives per pair of poses.
    inline constexpr std::size_t kMaxCarPathAlternatives = 48;

    /// The alternatives of one connection, cheapest first.
    using CarPathAlternatives = std::array<CarPath, kMaxCarPathAlternatives>;

    /// A state space whose connections are car paths (see the file comment).
    class CarPathSpace
    {
    public:
        virtual ~CarPathSpace() = default;

        /// The exact path that interpolate(@p a, @p b, ·) follows, driven from the pose of @p a
        /// (negative segment lengths are driven in reverse); interpolate's fraction is the
        /// fraction of its arc length.
        virtual CarPath carPath(const ompl::base::State *a, const ompl::base::State *b) const = 0;

        /// Every path the space's steering considers from @p from to @p to (one per word),
        /// in the order of their steering cost, the optimal (carPath's) first; writes them to
        /// @p out and returns how many (≥ 1).
        /// @throws std::invalid_argument if a pose is not finite.
        virtual std::size_t carPathAlternatives(const Pose2 &from, const Pose2 &to, CarPathAlternatives &out) const = 0;
    };
}  // namespace kinosteer

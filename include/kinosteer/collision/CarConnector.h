// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file CarConnector.h
/// Obstacle-aware analytical connection of car-like systems: when the optimal steering word
/// collides, try the next words in cost order and return the first one whose exact path
/// passes the continuous check. Generic: it takes any steering function that lists its words
/// (`candidates()`, e.g. DubinsSteering, ReedsSheppSteering) or any state space that lists its
/// car paths (kinosteer::CarPathSpace, implemented by each car space in its own file); it
/// names no concrete system.

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>

#include "kinosteer/collision/ContinuousMotionValidator.h"
#include "kinosteer/ompl/SteeringSpaceHooks.h"
#include "kinosteer/steering/CarPath.h"

namespace kinosteer::collision
{
    /// Options of the connectors.
    struct ConnectOptions
    {
        /// When false only the optimal word is checked (the plain steering connection).
        bool tryAlternatives{true};
        /// At most this many words are checked, cheapest first.
        std::size_t maxWords{std::numeric_limits<std::size_t>::max()};
        /// Contact margin of the continuous check, metres.
        double margin{kDefaultContactMargin};
    };

    /// What a connection attempt did.
    struct ConnectStats
    {
        std::size_t wordsTried{0};  ///< candidate words checked
        std::size_t queries{0};     ///< queries made (swept-region and distance)
        std::size_t rank{0};        ///< 0-based cost rank of the returned word (if any)
    };

    /// The index of the first of the @p count car paths (@p pathAt(i), in cost order, driven
    /// from @p from) whose continuous check passes, or nullopt. What every connector runs.
    /// @throws std::invalid_argument if the margin is not positive.
    std::optional<std::size_t> firstCollisionFree(const CollisionChecker &checker, const Pose2 &from,
                                                  std::size_t count,
                                                  const std::function<const CarPath &(std::size_t)> &pathAt,
                                                  const ConnectOptions &options, ConnectStats *stats);

    /// The cheapest collision-free word of @p steering from @p from to @p to, or nullopt when
    /// every tried word collides. @p Steering lists its words cheapest first:
    /// `static constexpr std::size_t kMaxCandidates` and
    /// `std::size_t candidates(const Pose2 &, const Pose2 &, std::array<Path, kMaxCandidates> &) const`,
    /// with `Path::path` a CarPath (DubinsSteering, ReedsSheppSteering). Thread-safe.
    /// @throws std::invalid_argument if a pose is not finite or the margin is not positive.
    template <class Steering>
    std::optional<typename Steering::Path> connectAvoiding(const Steering &steering, const CollisionChecker &checker,
                                                           const Pose2 &from, const Pose2 &to,
                                                           const ConnectOptions &options = {},
                                                           ConnectStats *stats = nullptr)
    {
        std::array<typename Steering::Path, Steering::kMaxCandidates> c;
        const std::size_t n = steering.candidates(from, to, c);
        const std::optional<std::size_t> i = firstCollisionFree(
            checker, from, n, [&c](std::size_t k) -> const CarPath & { return c[k].path; }, options, stats);
        if (!i)
            return std::nullopt;
        return c[*i];
    }

    /// The cheapest collision-free car path of @p space from @p from to @p to
    /// (CarPathSpace::carPathAlternatives order), or nullopt. Thread-safe.
    /// @throws std::invalid_argument if a pose is not finite or the margin is not positive.
    std::optional<CarPath> connectAvoiding(const CarPathSpace &space, const CollisionChecker &checker,
                                           const Pose2 &from, const Pose2 &to, const ConnectOptions &options = {},
                                           ConnectStats *stats = nullptr);
}  // namespace kinosteer::collision

#pragma once
/// @file CarConnector.h
/// Obstacle-aware analytical connection of the cars: when the shortest Dubins or
/// Reeds–Shepp word collides, try the next words in cost order and return the first one
/// whose exact path passes the continuous check.

#include <cstddef>
#include <limits>
#include <optional>

#include "kinosteer/collision/ContinuousMotionValidator.h"
#include "kinosteer/steering/DubinsSteering.h"
#include "kinosteer/steering/ReedsSheppSteering.h"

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

    /// The cheapest collision-free Dubins word from @p from to @p to (DubinsSteering::candidates
    /// order), or nullopt when every tried word collides. Thread-safe.
    /// @throws std::invalid_argument if a pose is not finite or the margin is not positive.
    std::optional<DubinsPath> connectAvoiding(const DubinsSteering &steering, const CollisionChecker &checker,
                                              const Pose2 &from, const Pose2 &to, const ConnectOptions &options = {},
                                              ConnectStats *stats = nullptr);

    /// The cheapest collision-free Reeds–Shepp candidate (ReedsSheppSteering::candidates order).
    /// @throws std::invalid_argument if a pose is not finite or the margin is not positive.
    std::optional<ReedsSheppPath> connectAvoiding(const ReedsSheppSteering &steering,
                                                  const CollisionChecker &checker, const Pose2 &from,
                                                  const Pose2 &to, const ConnectOptions &options = {},
                                                  ConnectStats *stats = nullptr);
}  // namespace kinosteer::collision

// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/collision/CarConnector.h"

#include <algorithm>

namespace kinosteer::collision
{
    std::optional<std::size_t> firstCollisionFree(const CollisionChecker &checker, const Pose2 &from,
                                                  std::size_t count,
                                                  const std::function<const CarPath &(std::size_t)> &pathAt,
                                                  const ConnectOptions &options, ConnectStats *stats)
    {
        ConnectStats local;
        const std::size_t limit =
            options.tryAlternatives ? std::min(count, options.maxWords) : std::min<std::size_t>(count, 1);
        std::optional<std::size_t> found;
        for (std::size_t i = 0; i < limit; ++i)
        {
            const ContinuousCheckResult r = checkTraversal(checker, CarPathTraversal(from, pathAt(i)), options.margin);
            ++local.wordsTried;
            local.queries += r.queries;
            if (r.valid)
            {
                local.rank = i;
                found = i;
                break;
            }
        }
        if (stats)
            *stats = local;
        return found;
    }

    std::optional<CarPath> connectAvoiding(const CarPathSpace &space, const CollisionChecker &checker,
                                           const Pose2 &from, const Pose2 &to, const ConnectOptions &options,
                                           ConnectStats *stats)
    {
        CarPathAlternatives c;
        const std::size_t n = space.carPathAlternatives(from, to, c);
        const std::optional<std::size_t> i = firstCollisionFree(
            checker, from, n, [&c](std::size_t k) -> const CarPath & { return c[k]; }, options, stats);
        if (!i)
            return std::nullopt;
        return c[*i];
    }
}  // namespace kinosteer::collision

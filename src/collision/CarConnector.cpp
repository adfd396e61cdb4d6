#include "kinosteer/collision/CarConnector.h"

#include <array>

namespace kinosteer::collision
{
    namespace
    {
        template <class PathT, std::size_t N>
        std::optional<PathT> firstValid(const std::array<PathT, N> &candidates, std::size_t count,
                                        const CollisionChecker &checker, const Pose2 &from,
                                        const ConnectOptions &options, ConnectStats *stats)
        {
            ConnectStats local;
            const std::size_t limit = options.tryAlternatives ? std::min(count, options.maxWords) : std::min<std::size_t>(count, 1);
            std::optional<PathT> found;
            for (std::size_t i = 0; i < limit; ++i)
            {
                const ContinuousCheckResult r =
                    checkTraversal(checker, CarPathTraversal(from, candidates[i].path), options.margin);
                ++local.wordsTried;
                local.queries += r.queries;
                if (r.valid)
                {
                    local.rank = i;
                    found = candidates[i];
                    break;
                }
            }
            if (stats)
                *stats = local;
            return found;
        }
    }  // namespace

    std::optional<DubinsPath> connectAvoiding(const DubinsSteering &steering, const CollisionChecker &checker,
                                              const Pose2 &from, const Pose2 &to, const ConnectOptions &options,
                                              ConnectStats *stats)
    {
        std::array<DubinsPath, 6> c;
        const std::size_t n = steering.candidates(from, to, c);
        return firstValid(c, n, checker, from, options, stats);
    }

    std::optional<ReedsSheppPath> connectAvoiding(const ReedsSheppSteering &steering,
                                                  const CollisionChecker &checker, const Pose2 &from,
                                                  const Pose2 &to, const ConnectOptions &options,
                                                  ConnectStats *stats)
    {
        std::array<ReedsSheppPath, kReedsSheppMaxCandidates> c;
        const std::size_t n = steering.candidates(from, to, c);
        return firstValid(c, n, checker, from, options, stats);
    }
}  // namespace kinosteer::collision

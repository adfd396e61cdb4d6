// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file PlanarProblem.h
/// The geometry of an OMPL.app-style planar problem: the keys of the [problem] section of a
/// .cfg file (ini format of OMPL.app's ompl_benchmark), and loading its world and robot.
/// This component parses no files: a config reader (the benchmark harness's one ini
/// parser, whose errors name FILE:LINE) hands it the parsed keys.
///
/// Keys read (others are kept in `keys`):
/// @code
///   [problem]
///   name = Maze
///   world = Maze_planar_env.dae      # a mesh, or a world text file (see World.h)
///   world.primitives = box 0 0 2 1; circle 5 5 1    # or: the world embedded in the config
///   robot = car2_planar_robot.dae    # a robot mesh (OMPL.app placement, see Footprint.h)
///   robot.footprint = box 4.5 1.8 1.2               # or: box / polygon / mesh text
///   start.x = …  start.y = …  start.theta = …       # radians
///   goal.x = …   goal.y = …   goal.theta = …
///   volume.min.x = …  volume.min.y = …  volume.max.x = …  volume.max.y = …
/// @endcode
/// File names are resolved by a ResourceResolver whose base directory is the config's folder.

#include <map>
#include <optional>
#include <string>

#include "kinosteer/collision/Footprint.h"
#include "kinosteer/collision/World.h"

namespace kinosteer::collision
{
    /// The [problem] section of a planar config.
    struct PlanarProblem
    {
        std::string configPath;                   ///< the file read ("" when parsed from text)
        std::string name;
        std::map<std::string, std::string> keys;  ///< every key of [problem], trimmed
        Pose2 start, goal;
        std::optional<Bounds2> bounds;            ///< from volume.min/max.x/y when all four are given

        /// A resolver for this config: its folder first, then @p extra, then KINOSTEER_RESOURCE_PATH.
        ResourceResolver resolver(std::vector<std::string> extra = {}) const;
    };

    /// The problem of already parsed [problem] keys (a config reader that knows the lines of
    /// its keys checks their numbers first, so that its messages can name them).
    /// @param keys every key of [problem] with its trimmed value (kept in the result's `keys`).
    /// @param configPath the config file (its folder resolves meshes), or "".
    /// @param source names the keys in messages.
    /// @throws std::invalid_argument naming @p source and the key for a missing start/goal key,
    ///         a value that is not a finite number, or invalid bounds.
    PlanarProblem planarProblemFromKeys(std::map<std::string, std::string> keys, const std::string &configPath,
                                        const std::string &source);

    /// The problem's world (`world` or `world.primitives`), with the problem's bounds if it
    /// has them. @throws std::invalid_argument if neither key is present; ResourceNotFoundError
    /// and GeometryError from the loaders.
    World loadWorld(const PlanarProblem &problem, const ResourceResolver &resolver);

    /// The problem's robot (`robot` mesh or `robot.footprint` text).
    /// @throws std::invalid_argument if neither key is present; loader errors as above.
    Footprint loadFootprint(const PlanarProblem &problem, const ResourceResolver &resolver,
                            Footprint::MeshMode mode = Footprint::MeshMode::ConvexHull);
}  // namespace kinosteer::collision

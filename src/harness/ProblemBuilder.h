// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file ProblemBuilder.h
/// A benchmark config → the problem it states: OMPL.app's key mapping (control,
/// statespace, threshold, objective, solution_length), the system's plugin, the world and
/// the robot's footprint, [benchmark] settings, the [planner] instances. Every key is
/// validated, and every error names FILE:LINE.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/spaces/RealVectorBounds.h>

#include "kinosteer/collision/CollisionChecker.h"
#include "kinosteer/collision/PlanarProblem.h"
#include "harness/IniConfig.h"
#include "harness/PlannerConfig.h"
#include "harness/Planners.h"
#include "harness/PluginLoader.h"

namespace kinosteer::harness
{
    /// mem_limit is a limit on each run's resident memory, as OMPL's Benchmark applies it:
    /// solve() stops once the run's process is mem_limit MB above its resident memory at the
    /// run's start (and the parent kills a child far past it). Under AddressSanitizer the
    /// shadow memory and the quarantine of freed blocks stay resident, so resident memory no
    /// longer measures the planner: sanitizer builds do not enforce mem_limit (and say so).
#if defined(__SANITIZE_ADDRESS__)
    inline constexpr bool kEnforceMemoryLimit = false;
#else
    inline constexpr bool kEnforceMemoryLimit = true;
#endif

    /// The optimization objective of a benchmark (OMPL.app's `objective` key).
    enum class ObjectiveKind
    {
        Length,           ///< path length: the steering cost (OMPL's PathLengthOptimizationObjective)
        MaxMinClearance,  ///< OMPL's MaximizeMinClearanceObjective (larger is better)
        MechanicalWork    ///< OMPL's MechanicalWorkOptimizationObjective
    };

    /// OMPL.app's name of @p k ("length", "max_min_clearance", "mechanical_work").
    const char *toString(ObjectiveKind k);

    /// Which solution paths are written to files (OMPL.app's `save_paths`).
    enum class SavePaths
    {
        None,
        All,
        Best
    };

    /// A validated benchmark problem.
    struct Problem
    {
        std::string configPath;  ///< the config file, for messages
        std::string name;
        std::shared_ptr<LoadedSystem> system;
        plugin::SystemSetup setup;
        std::shared_ptr<const collision::CollisionChecker> checker;
        Pose2 start, goal;
        double goalTolerance{1e-6};
        ompl::base::RealVectorBounds bounds{2};
        double timeLimit{1.0};  ///< seconds per run
        double memLimit{0.0};   ///< MB per run, 0 = none
        unsigned int runCount{1};
        unsigned long seed{1};
        bool continuous{true};      ///< motion_check = continuous (else discrete)
        bool geometricOnly{false};  ///< OMPL.app's `statespace` problems: geometric planners only
        std::string statespace;     ///< OMPL.app's statespace value, if given
        ObjectiveKind objective{ObjectiveKind::Length};
        std::optional<double> costThreshold;  ///< objective.threshold, or solution_length
        bool simplify{true};                  ///< OMPL.app's default
        SavePaths savePaths{SavePaths::None};
        std::vector<ConnectionMode> modes;
        std::vector<Setting> context;          ///< [problem] settings of every planner's space information
        std::vector<std::string> problemKeys;  ///< the [problem] keys of the harness and the system (for suggestions)
        std::vector<PlannerInstance> planners;
    };

    /// What the problem builder takes from the command line.
    struct ProblemOverrides
    {
        std::string pluginPath;    ///< colon-separated, searched first
        std::string resourcePath;  ///< colon-separated, after the config's directory
        long runCount{-1};         ///< overrides [benchmark] run_count when ≥ 0
        double timeLimit{-1.0};    ///< overrides [benchmark] time_limit when > 0
        long seed{-1};             ///< overrides [benchmark] seed when ≥ 0
        bool strict{false};        ///< an unknown planner name is an error
    };

    /// The limits a config or the command line can rely on (README, "Limits you can rely on").
    /// time_limit is in (0, kMaxTimeLimit] seconds.
    inline constexpr double kMaxTimeLimit = 1e6;
    /// mem_limit is in [0, kMaxMemLimit] MB (0: no limit).
    inline constexpr double kMaxMemLimit = 1e7;
    /// run_count (and --run-count) is in [1, kMaxRunCount].
    inline constexpr long kMaxRunCount = 1000000;
    /// --shard K/N needs 0 <= K < N <= kMaxShardCount.
    inline constexpr long kMaxShardCount = 1000000;
    /// [problem] name is at most this many bytes (it names the output files).
    inline constexpr std::size_t kMaxNameLength = 200;

    /// Why @p name cannot name the output files (empty when it can): it must be non-empty,
    /// at most kMaxNameLength bytes, not start with '.', and hold no '/' and no control
    /// character (NUL, tab, newline, DEL, …).
    std::string badNameReason(const std::string &name);

    /// [problem] name of @p config (default "kinosteer"), checked with badNameReason.
    /// @throws ConfigError "FILE:LINE: name = '…' …" naming the rule it breaks.
    std::string problemName(const IniConfig &config);

    /// The problem of @p config; notes go to @p warnings.
    /// @throws ConfigError naming FILE:LINE for any bad key or value, a start or goal in
    ///         collision, an unknown system; loader errors for missing meshes.
    Problem buildProblem(const IniConfig &config, const ProblemOverrides &overrides,
                         std::vector<std::string> &warnings);

    /// The planar geometry of @p config's [problem] (start, goal, volume, world and robot
    /// keys). Its numbers are checked here so that errors name their lines.
    /// @throws ConfigError "FILE:LINE: key 'k': 'text' is not a number" for a bad number, and
    ///         "FILE: [problem] has no 'k'" for a missing start or goal key.
    collision::PlanarProblem readPlanarProblem(const IniConfig &config);

    /// The geometry of the config file at @p path (IniConfig::load, then readPlanarProblem).
    collision::PlanarProblem readPlanarProblem(const std::string &path);

    /// The control planners' view of the problem (workspace, pose access).
    PlannerContext plannerContext(const Problem &problem);
}  // namespace kinosteer::harness

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file BenchmarkRunner.h
/// Runs an OMPL.app-style benchmark config: every [planner] in every connection mode, each
/// run in its own child process (a crash or a memory-limit overrun is recorded and the
/// benchmark goes on), with recorded per-run seeds, and returns the OMPL log experiment.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "harness/BenchmarkLog.h"
#include "harness/ConsoleSidecar.h"
#include "harness/IniConfig.h"
#include "harness/Planners.h"

namespace kinosteer::harness
{
    /// Command-line overrides and run control.
    struct BenchmarkOptions
    {
        std::string pluginPath;    ///< colon-separated, searched first
        std::string resourcePath;  ///< colon-separated, after the config's directory
        long runCount{-1};         ///< overrides [benchmark] run_count when ≥ 0
        double timeLimit{-1.0};    ///< overrides [benchmark] time_limit when > 0
        long seed{-1};             ///< overrides [benchmark] seed when ≥ 0
        unsigned int shardIndex{0}, shardCount{1};  ///< run the runs i with i % count == index
        unsigned int jobs{1};      ///< child processes at once
        /// Progress on stderr as one updating line (a terminal); else, unless quiet, a plain
        /// line per finished run.
        bool progress{false};
        bool quiet{false};
        bool checkOnly{false};     ///< validate everything, run nothing (result.jobs tells what would run)
        bool strict{false};        ///< an unknown planner name is an error (else skipped with a warning, as OMPL.app)
    };

    /// One run's drawing data, for the report (workspace poses along the path).
    struct RunPath
    {
        std::string planner;
        unsigned int run{0};
        bool solved{false};
        double length{0.0};
        std::vector<std::array<double, 3>> poses;
    };

    /// What the report draws of the problem.
    struct ProblemDrawing
    {
        std::array<double, 4> bounds{};  ///< xmin, ymin, xmax, ymax
        std::vector<std::vector<std::array<double, 2>>> polygons;
        std::vector<std::array<double, 3>> circles;  ///< cx, cy, r
        std::array<double, 3> start{}, goal{};
    };

    /// A solution path as OMPL.app's `save_paths` writes it: the interpolated path printed by
    /// OMPL's printAsMatrix (one state per line; control paths also give the control and its
    /// duration).
    struct SavedPath
    {
        std::string planner;  ///< the variant's log label
        unsigned int run{0};
        std::string matrix;
    };

    struct BenchmarkResult
    {
        Experiment experiment;
        ProblemDrawing drawing;
        std::vector<RunPath> paths;  ///< the best solved path of each planner (for the report)
        std::vector<SavedPath> savedPaths;  ///< [benchmark] save_paths: every solved run's, or each planner's best
        std::vector<std::string> warnings;
        /// The OMPL console messages of every run that had any, planners in log order, runs in
        /// run order: the console sidecar (writeConsoleFile).
        std::vector<RunConsole> console;
        /// Σ of the planners' solve() times, Σ of the wall times of the same runs (child
        /// process start to its result read), and Σ of the time spent in getPlannerData()
        /// for the tree size (which OMPL's own Benchmark spends too, and which grows with the
        /// tree: ~0.5 s for a 4 s control EST run). (runWallTime − plannerTime −
        /// plannerDataTime) / plannerTime is what the harness adds, also in the log as the
        /// experiment property "harness overhead REAL" (and "planner data time REAL").
        double plannerTime{0.0}, runWallTime{0.0}, plannerDataTime{0.0};
        /// The planner variants and runs this shard runs (or would run, with checkOnly).
        std::size_t variants{0}, jobs{0};
    };

    /// What the progress report shows, at a run's start or end.
    struct ProgressState
    {
        std::size_t done{0};          ///< runs finished
        std::size_t total{0};         ///< runs of this shard
        double elapsed{0.0};          ///< since the first run started, seconds
        double meanRunTime{0.0};      ///< mean wall time of the finished runs, seconds (0: none yet)
        unsigned int jobs{1};         ///< child processes at once
        std::vector<std::string> running;  ///< the runs in flight ("geometric_RRT[analytical] #3")
        std::string finished;         ///< the run that just finished ("" at a start)
    };

    /// A duration for people: "0 s", "12 s", "2m10s", "1h02m".
    std::string formatDuration(double seconds);

    /// Seconds left: the runs not finished × the mean run time ÷ the children that can run
    /// them at once (min(jobs, runs left)); < 0 when unknown (no run finished yet).
    double remainingSeconds(const ProgressState &state);

    /// The plain progress line (no terminal): "run 3/40 geometric_RRT[analytical] #1, elapsed
    /// 12 s, ETA 2m10s" (ETA ? before any run finished), without a newline.
    std::string progressLine(const ProgressState &state);

    /// The terminal's updating line: "\\r[3/40] elapsed 12 s, ETA 2m10s, running
    /// geometric_RRT[analytical] #1, …" cut to @p width − 1 columns, then "\\033[K" (clear to
    /// the end of the line).
    std::string progressTerminalLine(const ProgressState &state, std::size_t width);

    /// Validates @p config completely (keys, system, planners, world, start and goal) and
    /// runs it.
    /// @throws ConfigError / std::runtime_error with file:line before any planning on bad input.
    BenchmarkResult runBenchmark(const IniConfig &config, const BenchmarkOptions &options);
}  // namespace kinosteer::harness

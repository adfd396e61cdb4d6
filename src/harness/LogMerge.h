// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file LogMerge.h
/// Merges the shard logs of one experiment (`kinosteer_benchmark --shard K/N`, each shard
/// its own job on a cluster) into the log and drawing sidecar one unsharded run writes.
///
/// A shard K of N runs the runs whose index i (over variant, then run) has i % N == K, with
/// the per-run seeds of one long run (runSeed()). Its log holds every planner of the
/// experiment, each with its own runs in run order, and the experiment property
/// `shard STRING` = "K/N". From that the merge knows which run each record is, checks it by
/// its `seed INTEGER`, and puts the runs back into the unsharded order.
///
/// What the merged experiment is, apart from timings: the unsharded run's. Its header
/// fields and properties are the shards' (which must agree), `shard STRING` is "0/1", the
/// host and CPU text are shard 0's, the start time the earliest, the total time the sum,
/// `planner data time REAL` the sum and `harness overhead REAL` the shards' overheads
/// weighted by their planners' solve time (the Σ of the unsharded definition). Each
/// planner's parameters are those of the shard holding its first completed run, as an
/// unsharded run records them. The sidecar's world is shard 0's, its warnings those of every
/// shard without repeats (in shard order), each planner's best path the shortest solved one
/// of all shards (the earlier run on a tie), in planner order. The console sidecar
/// (ConsoleSidecar.h) holds every shard's runs in the unsharded order: planners in log order,
/// then runs in run order (the `run` of a console line is the run's index in the experiment,
/// as in the unsharded file), so its text is the unsharded run's.

#include <stdexcept>
#include <string>
#include <vector>

#include "harness/BenchmarkLog.h"
#include "harness/ConsoleSidecar.h"
#include "harness/Report.h"

namespace kinosteer::harness
{
    /// Shards that do not make one experiment: of different experiments or configs,
    /// repeated, missing, or not matching their shard's runs. what() names the logs.
    class MergeError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /// One shard as read: its log file name (for messages), experiment, drawing sidecar and
    /// console sidecar.
    struct ShardInput
    {
        std::string log;             ///< the shard's log file (names it in messages)
        Experiment experiment;       ///< its log as read
        DrawingSidecar sidecar;      ///< its drawing sidecar
        std::vector<RunConsole> console;        ///< its console sidecar's runs (readConsole())
        std::vector<std::size_t> consoleLines;  ///< the line of each console run (for messages; may be empty)
        std::string consoleFile;     ///< the console sidecar's name in messages (consolePathFor(log) when empty)
    };

    /// The merged experiment, its drawing sidecar and its console sidecar.
    struct MergedShards
    {
        Experiment experiment;            ///< the merged log
        DrawingSidecar sidecar;           ///< the merged drawing sidecar
        std::vector<RunConsole> console;  ///< every shard's console runs in the unsharded order
    };

    /// A shard's K and N from its `shard STRING` property.
    struct ShardId
    {
        unsigned int index{0}, count{1};
    };

    /// Reads the `shard STRING` property of @p e ("K/N", 0 <= K < N).
    /// @throws MergeError "LOG: ..." when it is missing or malformed.
    ShardId shardOf(const Experiment &e, const std::string &log);

    /// Merges every shard of one experiment, given in any order.
    /// @throws MergeError when the shards are not all N shards of one experiment and
    /// config: "A and B are not shards of one experiment: PROPERTY is X in A but Y in B",
    /// "shard K/N is given twice: A and B", "shards missing: K/N …", "A is not a shard
    /// (shard 0/1)", or a shard whose runs are not those its K/N holds (count or seed); and
    /// for the console sidecars "CONSOLE:LINE: …" when a console run names a planner not in
    /// the log, a run past the run count or one its shard does not hold, comes out of order
    /// (the log's planner order, then run order), or has other numbers of warning or error
    /// messages than the run's `ompl warnings INTEGER` / `ompl errors INTEGER` in the log
    /// (at most those when messages were dropped); and "LOG: planner P run R has N OMPL
    /// warnings but no line in CONSOLE" for a run with messages the console lacks.
    MergedShards mergeShards(const std::vector<ShardInput> &shards);

    /// The experiment property a config's identity is recorded in: `config hash STRING`,
    /// configHash() of the config file's bytes. Shards of different configs are refused;
    /// when both shards have it, their `config STRING` (the config's path) may differ.
    extern const char *const kConfigHashProperty;

    /// "fnv1a64:" and 16 hex digits: the 64-bit FNV-1a hash of @p text.
    std::string configHash(const std::string &text);
}  // namespace kinosteer::harness

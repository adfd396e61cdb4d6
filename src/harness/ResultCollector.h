// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file ResultCollector.h
/// Run records → the OMPL benchmark log: the experiment's description and properties, each
/// planner's runs in run order, its parameters, the best path for the report and the paths
/// save_paths asks for.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "harness/BenchmarkRunner.h"
#include "harness/ProcessPool.h"
#include "harness/RunRecord.h"
#include "harness/Variants.h"

namespace kinosteer::harness
{
    /// Collects the records of one benchmark into a BenchmarkResult.
    class ResultCollector
    {
    public:
        /// @p problem, @p variants and @p result must outlive the collector.
        ResultCollector(const Problem &problem, const std::vector<PreparedVariant> &variants, BenchmarkResult &result);

        /// The experiment's name, host, time, limits, properties and setup text; the
        /// planners' names and progress properties. @p shard reads "K/N".
        void describeExperiment(const std::string &shard);

        /// The outcome of a child that ran @p run of @p variant: its record if the child sent
        /// a complete, well-formed one of a completed run; else a crash with the reason (killed
        /// past its time or far past mem_limit, a signal, the run's own error, or a truncated
        /// or corrupt message, which is never half-read). Either way the run's "peak memory
        /// REAL" (the child's peak resident memory, MB) and "cpu time REAL" (its user + system
        /// time, s) from wait4.
        void addOutcome(std::size_t variant, unsigned int run, const ChildOutcome &outcome);

        /// A completed run (record.ok) of @p variant; @p wallTime: process start to result. A
        /// run that solve() stopped at mem_limit (record.memoryExceeded) keeps the planner's
        /// status, as in OMPL's Benchmark, and is named in the warnings. Every run gets "ompl
        /// warnings INTEGER" and "ompl errors INTEGER" (and, under a mem_limit, "memory
        /// exceeded BOOLEAN"); its console messages go to BenchmarkResult::console.
        void addRun(std::size_t variant, unsigned int run, RunRecord record, double wallTime);

        /// A run that crashed, was killed, or failed (@p why, in the warnings after its label
        /// and run: "… run 3 died of signal Aborted"): recorded with status CRASH, unsolved,
        /// its time the time limit.
        void addCrash(std::size_t variant, unsigned int run, RunRecord record, const std::string &why);

        /// Every run into the log (in run order), the harness overhead properties, the best
        /// solved path of each planner and the saved paths. @p totalTime: the runs' wall time.
        void finish(double totalTime);

    private:
        void collectPlanner(std::size_t variant);
        /// The console counts (and the mem_limit flag) as run properties.
        void countMessages(RunRecord &record) const;

        const Problem &pb_;
        const std::vector<PreparedVariant> &variants_;
        BenchmarkResult &result_;
        std::vector<std::vector<std::pair<unsigned int, RunRecord>>> records_;  ///< per variant
    };

    /// A deterministic per-run seed from the experiment seed, the planner's label and the run.
    unsigned long runSeed(unsigned long base, const std::string &label, unsigned int run);
}  // namespace kinosteer::harness

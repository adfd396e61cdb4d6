// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file BenchmarkLog.h
/// The text log format of OMPL's `ompl::tools::Benchmark::saveResultsToStream` (OMPL 1.5.2),
/// which `ompl_benchmark_statistics` turns into the SQLite database Planner Arena reads.
/// Written here directly so that one experiment can hold geometric and control planners
/// side by side (OMPL's Benchmark class binds one SimpleSetup of one kind).

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace kinosteer::harness
{
    /// One planner configuration and its runs. Property names carry their type as OMPL's
    /// do: "time REAL", "solved BOOLEAN", "status ENUM", "cusps INTEGER", "mode STRING".
    struct PlannerRecord
    {
        std::string name;                           ///< e.g. "geometric_RRT[analytical]"
        std::map<std::string, std::string> common;  ///< planner parameters, "name = value"
        std::vector<std::map<std::string, std::string>> runs;
        std::vector<std::string> progressProperties;                     ///< e.g. "time REAL", "best cost REAL"
        std::vector<std::vector<std::vector<std::string>>> progress;     ///< per run, per sample, per property
    };

    /// One experiment: a config file run with all its planners.
    struct Experiment
    {
        std::string name;
        std::string omplVersion;  ///< written as "OMPL version X" (Debian's macro is empty)
        std::string host;
        std::string startTime;  ///< ISO 8601
        std::string setup;      ///< free text, multi-line
        std::string cpuInfo;    ///< free text, multi-line (may be empty)
        unsigned long seed{0};
        double timeLimit{0.0};    ///< seconds per run
        double memoryLimit{0.0};  ///< MB per run
        unsigned int runCount{0};
        double totalTime{0.0};
        /// The enum section of a log that was read ("1 enum type\nstatus|…\n"), written back
        /// verbatim; empty: the status names of the OMPL this build uses (OMPL 2.0 lists
        /// ABORT and INFEASIBLE beyond 1.5's).
        std::string enumSection;
        std::map<std::string, std::string> properties;  ///< "name TYPE" → value
        std::vector<PlannerRecord> planners;
    };

    /// Writes @p e in OMPL's log format. Values that are not finite are written as OMPL
    /// does ("nan", "inf"), which ompl_benchmark_statistics stores as NULL.
    void writeLog(std::ostream &out, const Experiment &e);

    /// writeLog(@p e) as a string (for an OutputSet, OutputFiles.h).
    std::string logText(const Experiment &e);

    /// Writes @p e to @p path through a temporary file renamed into place: a reader never
    /// sees half a log.
    /// @throws std::runtime_error naming the path when it cannot be written.
    void writeLogFile(const std::string &path, const Experiment &e);

    /// Writes @p text to @p path atomically (temporary name, then rename).
    /// @throws std::runtime_error naming the path.
    void writeFileAtomically(const std::string &path, const std::string &text);
}  // namespace kinosteer::harness

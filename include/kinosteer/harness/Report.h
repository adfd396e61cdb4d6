#pragma once
/// @file Report.h
/// The planner quality report of a benchmark: `report.html` (self-contained: inline SVG and
/// CSS, no script, no network) and `summary.json` with the same figures — per planner and
/// connection mode the success rate, time to first solution, path length, goal distance and
/// cusps, and the world with each planner's best path drawn on it.

#include <string>

#include "kinosteer/harness/BenchmarkRunner.h"

namespace kinosteer::harness
{
    /// Per-planner figures of an experiment.
    struct PlannerSummary
    {
        std::string name;
        std::string mode;
        std::size_t runs{0}, solved{0}, approximate{0}, crashed{0};
        double medianTime{0.0}, medianLength{0.0}, medianGoalDistance{0.0}, bestLength{0.0};
        double medianCusps{0.0};
        std::vector<double> times, lengths, goalDistances;  ///< of the runs that produced a path
    };

    /// Computes the summaries of every planner of @p e.
    std::vector<PlannerSummary> summarize(const Experiment &e);

    /// Writes DIR/report.html and DIR/summary.json (atomically); returns the report path.
    /// @throws std::runtime_error naming the file that could not be written.
    std::string writeReport(const std::string &dir, const IniConfig &config, const BenchmarkResult &result);
}  // namespace kinosteer::harness

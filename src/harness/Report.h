// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Report.h
/// The planner quality report of a benchmark: `report.html` (self-contained: inline SVG and
/// CSS, no script, no network) and `summary.json` with the same figures — per planner and
/// connection mode the success rate, time to first solution, path length, goal distance and
/// cusps, and the world with each planner's best path drawn on it.
///
/// A report is built from a finished run (kinosteer_benchmark) or rebuilt from OMPL
/// benchmark logs (kinosteer_report). An OMPL log holds no geometry, so kinosteer_benchmark
/// writes a drawing sidecar beside each log, `<stem>.paths` (see writeDrawing()); a log
/// without one is reported without the world picture, and the report says so. Several logs
/// are compared side by side: per planner and mode, one column group per log.

#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "harness/BenchmarkRunner.h"
#include "harness/OutputFiles.h"

namespace kinosteer::harness
{
    /// Per-planner figures of an experiment.
    /// One sample time of a convergence curve: the best cost of the runs that have one then.
    struct CostPoint
    {
        double time{0.0};
        double median{0.0}, q1{0.0}, q3{0.0};  ///< quartiles by svg::quantile() (type 7)
        std::size_t runs{0};                   ///< runs with a finite best cost at @c time
    };

    /// Per-planner figures of an experiment.
    struct PlannerSummary
    {
        std::string name;
        std::string mode;
        std::size_t runs{0}, solved{0}, approximate{0}, crashed{0};
        double medianTime{0.0}, medianLength{0.0}, medianGoalDistance{0.0}, bestLength{0.0};
        double medianCusps{0.0};
        std::vector<double> times, lengths, goalDistances;  ///< of the runs that produced a path
        std::vector<double> solvedTimes, solvedLengths;     ///< of the solved runs
        /// Time to first solution of each solved run: the first progress sample time with a
        /// finite best cost when the run has one and it is earlier than "time REAL", else
        /// "time REAL" (so an upper bound within the progress sampling interval).
        std::vector<double> firstSolutionTimes;
        std::vector<double> finalGoalDistances;  ///< of every run (NaN when the run has none)
        std::vector<double> memory;  ///< "peak memory REAL" (else "memory REAL"), MB, of the runs that have it
        std::size_t exactArrivals{0};            ///< solved runs with goal distance ≤ kExactArrival
        /// Sums of "ompl warnings INTEGER" / "ompl errors INTEGER" over runs; -1 when no run has them.
        long long omplWarnings{-1}, omplErrors{-1};
        std::vector<CostPoint> convergence;  ///< see convergence()
    };

    /// A solved run arrives exactly when its goal distance is at most this (metres).
    constexpr double kExactArrival = 1e-9;

    /// Computes the summaries of every planner of @p e.
    std::vector<PlannerSummary> summarize(const Experiment &e);

    /// The convergence curve of @p p's progress property @p property (default the best
    /// cost): at every sample time of any run (ascending, distinct), each run's value is its
    /// last sample at or before that time (a step function carried forward); the runs whose
    /// value there is finite give the median and quartiles. Times where no run has a finite
    /// value are left out; empty when the planner has no such progress property.
    std::vector<CostPoint> convergence(const PlannerRecord &p, const std::string &property = "best cost REAL");

    /// The algorithm of a planner name: "control_RRT[sampled]" → "RRT" (the part between the
    /// first '_' and the '['; the whole name when it has neither).
    std::string algorithmOf(const std::string &plannerName);

    /// The median of @p solved's values over @p runs runs, the runs not in @p solved counted
    /// as +inf (never solved): +inf when half or more of the runs did not solve, NaN for 0 runs.
    double censoredMedian(std::vector<double> solved, std::size_t runs);

    /// An analytical planner beside the sampled planner of the same algorithm.
    struct TwinRatio
    {
        std::string sampled, analytical;
        /// Analytical / sampled censored median time to first solution. When the sampled
        /// planner did not solve half its runs its median exceeds the time limit: then the
        /// ratio is analytical / time limit, an upper bound (@c timeIsUpperBound).
        double timeRatio{0.0};
        bool timeIsUpperBound{false};
        double lengthRatio{0.0};  ///< analytical / sampled median solved length; NaN without both
    };

    /// Each sampled planner of @p sums paired with each analytical one of the same algorithm,
    /// in the order of @p sums.
    std::vector<TwinRatio> twinRatios(const std::vector<PlannerSummary> &sums, double timeLimit);

    /// True when the interquartile ranges of @p a and @p b (their finite values) are
    /// disjoint: a difference beyond the run-to-run spread. False when either has no value.
    bool differsBeyondSpread(const std::vector<double> &a, const std::vector<double> &b);

    /// The machine an experiment ran on, from its CPU information block (`lscpu` or
    /// /proc/cpuinfo text), else its "cpu model STRING" / "cpu cores INTEGER" properties.
    struct MachineInfo
    {
        std::string cpuModel;  ///< "" when unknown
        unsigned cores{0};     ///< 0 when unknown
    };

    /// See MachineInfo.
    MachineInfo machineOf(const Experiment &e);

    /// The config text a run was made from: the indented lines after "config text:" in the
    /// experiment's setup block (kinosteer_benchmark writes them there); "" when absent.
    std::string configTextOf(const Experiment &e);

    /// What the drawing sidecar of a log holds: the world, start and goal, the best solved
    /// path of each planner, and the warnings of the run (which the log keeps only in part).
    struct DrawingSidecar
    {
        ProblemDrawing drawing;
        std::vector<RunPath> paths;
        std::vector<std::string> warnings;
    };

    /// One experiment of a report.
    struct ReportInput
    {
        std::string label;   ///< the column-group name of a comparison
        std::string log;     ///< the log it was read from ("" for a run just made)
        std::string config;  ///< the config file of the run
        Experiment experiment;
        bool hasDrawing{false};  ///< false: no world picture (@p note says why)
        DrawingSidecar sidecar;
        std::string note;
    };

    /// The text of report.html and summary.json.
    struct ReportFiles
    {
        std::string html, json;
    };

    /// Renders a report. One input: the single-experiment report (summary.json as described
    /// in the README). Several: a comparison, summary.json {"logs": [one single-experiment
    /// object per input, with "label" and "log"], "comparison": [per planner and mode, the
    /// figures of each log or null]}.
    /// @throws std::invalid_argument when @p inputs is empty.
    ReportFiles renderReport(const std::vector<ReportInput> &inputs);

    /// Adds DIR/summary.json and DIR/report.html to @p out (written when it is committed);
    /// returns the report path.
    /// @throws std::runtime_error naming the file that could not be written.
    std::string addReportFiles(OutputSet &out, const std::string &dir, const ReportFiles &files);

    /// The report of a benchmark just run (report.html and summary.json's texts).
    ReportFiles renderRunReport(const IniConfig &config, const BenchmarkResult &result);

    /// The drawing sidecar format, line based (numbers at full precision, so a report
    /// rebuilt from a log and its sidecar is the report of the run, byte for byte):
    /// @code
    ///   kinosteer drawing 1
    ///   bounds XMIN YMIN XMAX YMAX
    ///   start X Y THETA
    ///   goal X Y THETA
    ///   polygons N            then N lines: K x1 y1 … xK yK
    ///   circles N             then N lines: CX CY R
    ///   warnings N            then N lines of text
    ///   paths N               then per path: 'path RUN SOLVED LENGTH POSES', the planner
    ///                         name on its own line, POSES lines 'X Y THETA'
    ///   end
    /// @endcode
    void writeDrawing(std::ostream &out, const DrawingSidecar &sidecar);
    /// writeDrawing(@p sidecar) as a string (for an OutputSet, OutputFiles.h).
    std::string drawingText(const DrawingSidecar &sidecar);
    /// Writes the sidecar to @p path atomically (temporary name, then rename).
    /// @throws std::runtime_error naming the path.
    void writeDrawingFile(const std::string &path, const DrawingSidecar &sidecar);
    /// Parses a sidecar; @p source names it in messages.
    /// @throws LogFormatError (BenchmarkLogReader.h) "SOURCE:LINE: expected …, got '…'".
    DrawingSidecar readDrawing(std::istream &in, const std::string &source);

    /// The sidecar path of a log: `DIR/STEM.log` → `DIR/STEM.paths` (a name without the
    /// .log extension gets .paths appended).
    std::string drawingPathFor(const std::string &logPath);

    /// Reads a log and, when it exists, its sidecar. The label is the log's file stem, the
    /// config the log's `config STRING` property, the warnings those of the sidecar (else
    /// the `warning:` lines of the log's setup block).
    /// @throws LogFormatError naming file:line for a missing or malformed log or sidecar.
    ReportInput readReportInput(const std::string &logPath);

    /// Labels for a comparison: the inputs' labels made unique (a repeated stem gets its
    /// parent directory, then a counter).
    void uniqueLabels(std::vector<ReportInput> &inputs);
}  // namespace kinosteer::harness

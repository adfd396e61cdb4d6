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

    /// Writes DIR/summary.json and DIR/report.html: both to temporary names first, renamed
    /// into place only when both are written. Returns the report path.
    /// @throws std::runtime_error naming the file that could not be written.
    std::string writeReportFiles(const std::string &dir, const ReportFiles &files);

    /// Writes DIR/report.html and DIR/summary.json (atomically) of a benchmark just run;
    /// returns the report path.
    /// @throws std::runtime_error naming the file that could not be written.
    std::string writeReport(const std::string &dir, const IniConfig &config, const BenchmarkResult &result);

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

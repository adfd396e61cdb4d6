// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file RunRecord.h
/// What one benchmark run reports: the typed record a run produces (in process or in a child
/// process) and its binary wire form between the child and the parent.
///
/// Wire form (little-endian as the machine writes it; child and parent are the same binary):
/// @code
///   "KSRR"  u32 version  u64 payload-length  payload  u64 FNV-1a-64(payload)
/// @endcode
/// In the payload a string is u64 length + bytes, a double its 8 bytes, a list u64 count +
/// items; a console message its level (i32) and text. Any byte of a name or value may be a tab or a newline; NaN and ±∞ travel exactly.
/// A message that is truncated, has trailing bytes, a wrong length, magic, version or
/// checksum is rejected (RecordError), never half-read.

#include <array>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinosteer::harness
{
    /// One OMPL console message of a run.
    struct ConsoleMessage
    {
        int level{0};      ///< ompl::msg::LogLevel (LOG_DEBUG 0 … LOG_ERROR 3)
        std::string text;  ///< the message as OMPL formatted it (without file and line)
        bool operator==(const ConsoleMessage &o) const { return level == o.level && text == o.text; }
    };

    /// The result of one run.
    struct RunRecord
    {
        /// The run's log properties ("time REAL" → "0.52"), as the OMPL log writes them.
        std::map<std::string, std::string> props;
        /// Progress samples: one row per sample, values in the order of the variant's progress names.
        std::vector<std::vector<std::string>> progress;
        /// Workspace poses (x, y, θ) along the solution, for the report.
        std::vector<std::array<double, 3>> poses;
        /// Every planner and SpaceInformation parameter after setup.
        std::map<std::string, std::string> params;
        /// The solution as OMPL's printAsMatrix (when save_paths asks for it), else "".
        std::string savedPath;
        /// What the run threw, if it did ("" otherwise).
        std::string error;
        /// The run's OMPL console messages, in order, the first 64 KiB of them (ConsoleCapture).
        std::vector<ConsoleMessage> console;
        std::uint64_t consoleDropped{0};  ///< messages past the kept ones
        std::uint64_t warnings{0};        ///< OMPL warnings of the run (kept or not)
        std::uint64_t errors{0};          ///< OMPL errors of the run (kept or not)
        /// solve() was stopped at [benchmark] mem_limit (resident memory that far above the
        /// run's start), as OMPL's Benchmark stops it; the planner's status stands.
        bool memoryExceeded{false};
        /// solve() had not returned at the time limit + hardStopGrace: the run's process
        /// recorded it as a timeout (status TIMEOUT, time = how long it ran) and ended.
        bool stoppedAtGrace{false};
        double residentAtStop{0.0};   ///< the resident memory that stopped it, MB
        double residentAtStart{0.0};  ///< resident memory of the run's process at its start, MB
        double solveTime{0.0};        ///< the planner's solve(), seconds
        double plannerDataTime{0.0};  ///< getPlannerData() for the tree size, seconds
        double pathLength{0.0};       ///< workspace length of the solution (∞ without one)
        double cost{0.0};             ///< the objective's cost of the solution (NaN without one)
        bool solved{false};           ///< an exact solution
        bool ok{false};               ///< the run completed (false: it threw; see error)
    };

    /// A message that is not a whole, well-formed record.
    class RecordError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /// The wire form of @p record (see the file comment).
    std::string serialize(const RunRecord &record);

    /// The record of a complete message.
    /// @throws RecordError naming what is wrong (truncated at byte N, bad checksum, …).
    RunRecord deserialize(const std::string &bytes);
}  // namespace kinosteer::harness

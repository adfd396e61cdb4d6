// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file ConsoleSidecar.h
/// OMPL's console messages of each run: captured in the run's process (ConsoleCapture, an
/// ompl::msg::OutputHandler), carried in its RunRecord, and written beside the OMPL log as
/// `STEM.console` (`STEM.shardKofN.console` for a shard), a line-based text file:
/// @code
///   # kinosteer console 1: planner<TAB>run<TAB>level<TAB>message
///   geometric_RRT[analytical]<TAB>0<TAB>info<TAB>geometric_RRT[analytical]: Starting planning with 1 states …
///   geometric_RRT[analytical]<TAB>0<TAB>warning<TAB>…
///   geometric_RRT[analytical]<TAB>0<TAB>dropped<TAB>17
/// @endcode
/// One message per line, planners in log order, runs in run order, messages in the order
/// they came; level is debug, info, warning or error; in the message a backslash, a tab, a
/// carriage return and a newline are written as \\ \\t \\r \\n. A run's last line with level
/// `dropped` gives the number of its messages not kept (past its first 64 KiB). Lines
/// starting with '#' after the header are comments. readConsole() reads it back strictly:
/// consoleText(readConsole(text)) is text for every file consoleText() writes.

#include <cstddef>
#include <cstdint>
#include <istream>
#include <mutex>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "harness/RunRecord.h"

namespace kinosteer::harness
{
    /// Keeps the OMPL messages of one run (level and text), the first @p maxBytes of text,
    /// and counts every warning and error (kept or not). Thread-safe (planners log from
    /// their own threads).
    class ConsoleCapture : public ompl::msg::OutputHandler
    {
    public:
        /// @p maxBytes: text kept, Σ of the kept messages' lengths (a message that does not fit is dropped, counted).
        explicit ConsoleCapture(std::size_t maxBytes = 64 * 1024);
        /// OMPL's callback: one message.
        void log(const std::string &text, ompl::msg::LogLevel level, const char *filename, int line) override;
        /// The messages, dropped count and warning and error counts into @p record.
        void moveInto(RunRecord &record);

    private:
        std::mutex mutex_;
        std::size_t maxBytes_, bytes_{0};
        std::vector<ConsoleMessage> messages_;
        std::uint64_t dropped_{0}, warnings_{0}, errors_{0};
    };

    /// Installs a ConsoleCapture as OMPL's output handler at log level LOG_INFO for the
    /// lifetime of the guard, then restores the previous handler and level.
    class ScopedConsoleCapture
    {
    public:
        /// @p capture must outlive the guard.
        explicit ScopedConsoleCapture(ConsoleCapture &capture);
        ~ScopedConsoleCapture();
        ScopedConsoleCapture(const ScopedConsoleCapture &) = delete;
        ScopedConsoleCapture &operator=(const ScopedConsoleCapture &) = delete;

    private:
        ompl::msg::OutputHandler *previous_;
        ompl::msg::LogLevel previousLevel_;
    };

    /// The console messages of one run, for the sidecar.
    struct RunConsole
    {
        std::string planner;  ///< the variant's log label
        unsigned int run{0};
        std::vector<ConsoleMessage> messages;
        std::uint64_t dropped{0};  ///< messages not kept
    };

    /// "debug", "info", "warning", "error" (OMPL's LOG_DEV2 and LOG_DEV1 read "debug").
    std::string levelName(int level);

    /// The sidecar's text (see the file comment).
    std::string consoleText(const std::vector<RunConsole> &runs);

    /// The sidecar beside an OMPL log: "out/tiny.log" → "out/tiny.console",
    /// "out/tiny.shard1of2.log" → "out/tiny.shard1of2.console" (a path not ending in .log
    /// gets ".console" appended).
    std::string consolePathFor(const std::string &logPath);

    /// Reads a console sidecar (consoleText()'s format) from @p in; @p name names it in
    /// messages. Each run is its consecutive lines of one planner and run. With @p lines, the
    /// line number of each run's first line goes there (one per run, for callers' messages).
    /// @throws LogFormatError "NAME:LINE: expected …, got '…'" for a missing or other first
    /// line, a line without 4 tab-separated fields, an empty planner, a run that is not a whole
    /// number (digits, no leading zero), an unknown level, an invalid escape, a `dropped` count
    /// that is not a whole number of at least 1, a line of a run after its `dropped` line, a
    /// run that comes again after other runs, or a file not ending in a newline.
    std::vector<RunConsole> readConsole(std::istream &in, const std::string &name,
                                        std::vector<std::size_t> *lines = nullptr);

    /// Reads the console sidecar @p path (readConsole()).
    /// @throws LogFormatError naming @p path when it cannot be opened or read (say it is a folder).
    std::vector<RunConsole> readConsoleFile(const std::string &path, std::vector<std::size_t> *lines = nullptr);

    /// Writes consoleText(@p runs) to @p path atomically.
    /// @throws std::runtime_error naming the path.
    void writeConsoleFile(const std::string &path, const std::vector<RunConsole> &runs);
}  // namespace kinosteer::harness

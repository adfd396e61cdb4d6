// SPDX-License-Identifier: BSD-3-Clause
// OMPL's console messages of a run: captured, bounded, written beside the log.

#include "harness/ConsoleSidecar.h"

#include "harness/BenchmarkLog.h"

namespace kinosteer::harness
{
    ConsoleCapture::ConsoleCapture(std::size_t maxBytes) : maxBytes_(maxBytes) {}

    void ConsoleCapture::log(const std::string &text, ompl::msg::LogLevel level, const char *, int)
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (level == ompl::msg::LOG_WARN)
            ++warnings_;
        else if (level == ompl::msg::LOG_ERROR)
            ++errors_;
        if (dropped_ > 0 || bytes_ + text.size() > maxBytes_)
        {
            ++dropped_;  // once one is dropped, the rest are too: the kept ones are a prefix
            return;
        }
        bytes_ += text.size();
        messages_.push_back({static_cast<int>(level), text});
    }

    void ConsoleCapture::moveInto(RunRecord &record)
    {
        std::lock_guard<std::mutex> lock(mutex_);
        record.console = std::move(messages_);
        messages_.clear();
        record.consoleDropped = dropped_;
        record.warnings = warnings_;
        record.errors = errors_;
    }

    ScopedConsoleCapture::ScopedConsoleCapture(ConsoleCapture &capture)
      : previous_(ompl::msg::getOutputHandler()), previousLevel_(ompl::msg::getLogLevel())
    {
        ompl::msg::useOutputHandler(&capture);
        ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
    }

    ScopedConsoleCapture::~ScopedConsoleCapture()
    {
        if (previous_)
            ompl::msg::useOutputHandler(previous_);
        else
            ompl::msg::noOutputHandler();
        ompl::msg::setLogLevel(previousLevel_);
    }

    std::string levelName(int level)
    {
        switch (level)
        {
            case ompl::msg::LOG_INFO:
                return "info";
            case ompl::msg::LOG_WARN:
                return "warning";
            case ompl::msg::LOG_ERROR:
                return "error";
            default:
                return "debug";
        }
    }

    namespace
    {
        std::string escaped(const std::string &s)
        {
            std::string out;
            out.reserve(s.size());
            for (char c : s)
                switch (c)
                {
                    case '\\':
                        out += "\\\\";
                        break;
                    case '\t':
                        out += "\\t";
                        break;
                    case '\n':
                        out += "\\n";
                        break;
                    case '\r':
                        out += "\\r";
                        break;
                    default:
                        out += c;
                }
            return out;
        }
    }  // namespace

    std::string consoleText(const std::vector<RunConsole> &runs)
    {
        std::string out = "# kinosteer console 1: planner\trun\tlevel\tmessage\n";
        for (const RunConsole &r : runs)
        {
            const std::string head = escaped(r.planner) + "\t" + std::to_string(r.run) + "\t";
            for (const ConsoleMessage &m : r.messages)
                out += head + levelName(m.level) + "\t" + escaped(m.text) + "\n";
            if (r.dropped > 0)
                out += head + "dropped\t" + std::to_string(r.dropped) + "\n";
        }
        return out;
    }

    std::string consolePathFor(const std::string &logPath)
    {
        const std::string ext = ".log";
        if (logPath.size() > ext.size() && logPath.compare(logPath.size() - ext.size(), ext.size(), ext) == 0)
            return logPath.substr(0, logPath.size() - ext.size()) + ".console";
        return logPath + ".console";
    }

    void writeConsoleFile(const std::string &path, const std::vector<RunConsole> &runs)
    {
        writeFileAtomically(path, consoleText(runs));
    }
}  // namespace kinosteer::harness

// SPDX-License-Identifier: BSD-3-Clause
// OMPL's console messages of a run: captured, bounded, written beside the log.

#include "harness/ConsoleSidecar.h"

#include <cerrno>
#include <cstring>
#include <exception>
#include <fstream>
#include <iterator>
#include <set>
#include <utility>

#include "harness/BenchmarkLog.h"
#include "harness/BenchmarkLogReader.h"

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

    namespace
    {
        const char *const kHeader = "# kinosteer console 1: planner\trun\tlevel\tmessage";

        /// @p text as a whole number without sign or leading zero (what std::to_string writes).
        template <class Int>
        bool wholeNumber(const std::string &text, Int &value)
        {
            if (text.empty() || text.size() > 20 || (text.size() > 1 && text[0] == '0'))
                return false;
            Int v = 0;
            for (char c : text)
            {
                if (c < '0' || c > '9')
                    return false;
                const Int d = static_cast<Int>(c - '0');
                if (v > (static_cast<Int>(-1) - d) / 10)
                    return false;  // past the type's range
                v = static_cast<Int>(v * 10 + d);
            }
            value = v;
            return true;
        }

        /// Line reader of the console sidecar, with NAME:LINE messages.
        class ConsoleReader
        {
        public:
            ConsoleReader(std::string text, std::string name) : text_(std::move(text)), name_(std::move(name)) {}

            [[noreturn]] void fail(const std::string &expected) const
            {
                throw LogFormatError(name_ + ":" + std::to_string(line_) + ": expected " + expected + ", got " +
                                     (eof_ ? std::string("the end of the file") : "'" + current_ + "'"));
            }

            /// The next line (without its newline); false at the end of the text.
            bool next()
            {
                ++line_;
                if (pos_ >= text_.size())
                {
                    eof_ = true;
                    current_.clear();
                    return false;
                }
                const std::size_t end = text_.find('\n', pos_);
                if (end == std::string::npos)
                {
                    current_ = text_.substr(pos_);
                    pos_ = text_.size();
                    fail("a newline at the end of the line");
                }
                current_ = text_.substr(pos_, end - pos_);
                pos_ = end + 1;
                return true;
            }

            const std::string &line() const { return current_; }
            std::size_t number() const { return line_; }

            /// @p field with its escapes undone (\\ \t \r \n); what it is named in messages.
            std::string unescaped(const std::string &field, const char *what) const
            {
                std::string out;
                out.reserve(field.size());
                for (std::size_t i = 0; i < field.size(); ++i)
                {
                    const char c = field[i];
                    if (c == '\r')
                        fail(std::string(what) + " with a carriage return written as \\r");
                    if (c != '\\')
                    {
                        out += c;
                        continue;
                    }
                    if (i + 1 == field.size())
                        fail(std::string(what) + " with \\\\, \\t, \\r or \\n after each backslash (it ends in one)");
                    switch (field[++i])
                    {
                        case '\\':
                            out += '\\';
                            break;
                        case 't':
                            out += '\t';
                            break;
                        case 'r':
                            out += '\r';
                            break;
                        case 'n':
                            out += '\n';
                            break;
                        default:
                            fail(std::string(what) + " with \\\\, \\t, \\r or \\n after each backslash, not \\" +
                                 std::string(1, field[i]));
                    }
                }
                return out;
            }

        private:
            std::string text_, name_, current_;
            std::size_t pos_{0}, line_{0};
            bool eof_{false};
        };

        /// The level a name stands for (the inverse of levelName()); false for another name.
        bool levelOf(const std::string &name, int &level)
        {
            if (name == "debug")
                level = ompl::msg::LOG_DEBUG;
            else if (name == "info")
                level = ompl::msg::LOG_INFO;
            else if (name == "warning")
                level = ompl::msg::LOG_WARN;
            else if (name == "error")
                level = ompl::msg::LOG_ERROR;
            else
                return false;
            return true;
        }
    }  // namespace

    std::vector<RunConsole> readConsole(std::istream &in, const std::string &name, std::vector<std::size_t> *lines)
    {
        std::string text;
        try
        {
            text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
        catch (const std::exception &e)  // a folder: "basic_filebuf::underflow error reading the file: Is a directory"
        {
            throw LogFormatError(name + ": cannot read the console sidecar: " + e.what());
        }
        if (in.bad())
            throw LogFormatError(name + ": cannot read the console sidecar");
        ConsoleReader r(std::move(text), name);
        const std::string header = std::string("the header '") + kHeader + "'";
        if (!r.next() || r.line() != kHeader)
            r.fail(header);
        std::vector<RunConsole> runs;
        std::vector<std::size_t> firsts;
        std::set<std::pair<std::string, unsigned int>> ended;  // runs before the current one
        bool afterDropped = false;  // the current run's dropped line was read
        const char *const line = "planner<TAB>run<TAB>level<TAB>message";
        while (r.next())
        {
            const std::string &l = r.line();
            if (!l.empty() && l[0] == '#')
                continue;
            std::size_t tabs[3], from = 0;
            for (std::size_t &t : tabs)
            {
                t = l.find('\t', from);
                if (t == std::string::npos)
                    r.fail(std::string("4 tab-separated fields ") + line);
                from = t + 1;
            }
            if (l.find('\t', from) != std::string::npos)
                r.fail(std::string("4 tab-separated fields ") + line + " (a tab in the message written as \\t)");
            const std::string planner = r.unescaped(l.substr(0, tabs[0]), "the planner");
            if (planner.empty())
                r.fail("a planner (the variant's log label) in the first field");
            unsigned int run = 0;
            if (!wholeNumber(l.substr(tabs[0] + 1, tabs[1] - tabs[0] - 1), run))
                r.fail("the run as a whole number (0 to 4294967295, no sign or leading zero) in the second field");
            const std::string level = l.substr(tabs[1] + 1, tabs[2] - tabs[1] - 1);
            const std::string field = l.substr(tabs[2] + 1);
            if (runs.empty() || runs.back().planner != planner || runs.back().run != run)
            {
                if (!runs.empty())
                    ended.insert({runs.back().planner, runs.back().run});
                if (ended.count({planner, run}))
                    r.fail("the lines of planner " + planner + " run " + std::to_string(run) +
                           " together (the run came before, other runs in between)");
                runs.push_back({planner, run, {}, 0});
                firsts.push_back(r.number());
                afterDropped = false;
            }
            else if (afterDropped)
                r.fail("no line of planner " + planner + " run " + std::to_string(run) +
                       " after its 'dropped' line (the run's last)");
            RunConsole &current = runs.back();
            if (level == "dropped")
            {
                if (!wholeNumber(field, current.dropped) || current.dropped == 0)
                    r.fail("the count of dropped messages as a whole number of at least 1 (no sign or leading zero)");
                afterDropped = true;
                continue;
            }
            int value = 0;
            if (!levelOf(level, value))
                r.fail("the level debug, info, warning, error or dropped in the third field");
            current.messages.push_back({value, r.unescaped(field, "the message")});
        }
        if (lines)
            *lines = std::move(firsts);
        return runs;
    }

    std::vector<RunConsole> readConsoleFile(const std::string &path, std::vector<std::size_t> *lines)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw LogFormatError(path + ": cannot open the console sidecar: " + std::strerror(errno));
        return readConsole(in, path, lines);
    }

    void writeConsoleFile(const std::string &path, const std::vector<RunConsole> &runs)
    {
        writeFileAtomically(path, consoleText(runs));
    }
}  // namespace kinosteer::harness

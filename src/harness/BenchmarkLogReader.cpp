// SPDX-License-Identifier: BSD-3-Clause
#include "harness/BenchmarkLogReader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <vector>

#include "detail/Parse.h"

namespace kinosteer::harness
{
    namespace
    {
        /// The lines of a log with their numbers, read front to back.
        class Cursor
        {
        public:
            Cursor(std::istream &in, std::string source) : source_(std::move(source))
            {
                std::string line;
                while (std::getline(in, line))
                    lines_.push_back(line);
            }

            bool atEnd() const { return next_ >= lines_.size(); }
            /// The number (1-based) of the line next() returns.
            std::size_t lineNumber() const { return next_ + 1; }

            [[noreturn]] void fail(std::size_t line, const std::string &expected) const
            {
                std::string got = line <= lines_.size() ? "'" + lines_[line - 1] + "'" : "the end of the file";
                throw LogFormatError(source_ + ":" + std::to_string(line) + ": expected " + expected + ", got " + got);
            }

            /// The next line; @p expected says what it should be, for the message at the end.
            const std::string &next(const std::string &expected)
            {
                if (atEnd())
                    fail(lineNumber(), expected);
                return lines_[next_++];
            }

            /// The text after @p prefix on the next line ("OMPL version 1.5.2" → "1.5.2").
            std::string after(const std::string &prefix)
            {
                const std::string &l = next("'" + prefix + "…'");
                if (l.compare(0, prefix.size(), prefix) != 0)
                    fail(lineNumber() - 1, "'" + prefix + "…'");
                return l.substr(prefix.size());
            }

            /// The number N of a line "N suffix" (a whole number ≥ 0).
            std::size_t count(const std::string &suffix) { return static_cast<std::size_t>(wholeBefore(suffix)); }

            unsigned long wholeBefore(const std::string &suffix)
            {
                const std::string what = "'N " + suffix + "' with a whole number N";
                const std::string num = numberText(suffix, what);
                unsigned long v = 0;
                if (!parseInteger(num, v))
                    fail(lineNumber() - 1, what);
                return v;
            }

            /// The number X of a line "X suffix" (OMPL writes non-finite values as nan / inf).
            double realBefore(const std::string &suffix)
            {
                const std::string what = "'X " + suffix + "' with a number X";
                const std::string num = numberText(suffix, what);
                double v = 0.0;
                if (!parseReal(num, v))
                    fail(lineNumber() - 1, what);
                return v;
            }

            /// A "<<<|" … "|>>>" block: the lines between, each with its newline.
            std::string block(const std::string &what)
            {
                const std::size_t open = lineNumber();
                if (next("'<<<|' opening the " + what) != "<<<|")
                    fail(open, "'<<<|' opening the " + what);
                std::string text;
                while (true)
                {
                    if (atEnd())
                        fail(lineNumber(), "'|>>>' closing the " + what + " opened at line " + std::to_string(open));
                    const std::string &l = lines_[next_++];
                    if (l == "|>>>")
                        return text;
                    text += l;
                    text += '\n';
                }
            }

            /// "key = value" (the first " = " separates them; the value may be empty).
            std::pair<std::string, std::string> property(const std::string &what)
            {
                const std::string &l = next("a '" + what + " = value' line");
                const auto eq = l.find(" = ");
                if (eq == std::string::npos || eq == 0)
                    fail(lineNumber() - 1, "a '" + what + " = value' line");
                return {l.substr(0, eq), l.substr(eq + 3)};
            }

        private:
            std::string numberText(const std::string &suffix, const std::string &what)
            {
                const std::string &l = next(what);
                const std::string tail = " " + suffix;
                if (l.size() <= tail.size() || l.compare(l.size() - tail.size(), tail.size(), tail) != 0)
                    fail(lineNumber() - 1, what);
                return l.substr(0, l.size() - tail.size());
            }

            std::string source_;
            std::vector<std::string> lines_;
            std::size_t next_{0};
        };

        /// Splits @p line into @p n values each terminated by @p sep (the writer's "v; v; ").
        bool splitTerminated(const std::string &line, const std::string &sep, std::size_t n,
                             std::vector<std::string> &out)
        {
            out.clear();
            std::size_t pos = 0;
            for (std::size_t i = 0; i < n; ++i)
            {
                const auto at = line.find(sep, pos);
                if (at == std::string::npos)
                    return false;
                out.push_back(line.substr(pos, at - pos));
                pos = at + sep.size();
            }
            return pos == line.size();
        }

        /// Splits a line of values each terminated by @p sep, however many there are.
        bool splitAll(const std::string &line, char sep, std::vector<std::string> &out)
        {
            out.clear();
            std::size_t pos = 0;
            while (pos < line.size())
            {
                const auto at = line.find(sep, pos);
                if (at == std::string::npos)
                    return false;
                out.push_back(line.substr(pos, at - pos));
                pos = at + 1;
            }
            return true;
        }

        PlannerRecord readPlanner(Cursor &c)
        {
            PlannerRecord p;
            p.name = c.next("a planner name");
            if (p.name.empty())
                c.fail(c.lineNumber() - 1, "a planner name");
            const std::size_t common = c.count("common properties");
            for (std::size_t i = 0; i < common; ++i)
                p.common.insert(c.property("common property"));
            const std::size_t nprops = c.count("properties for each run");
            std::vector<std::string> names;
            for (std::size_t i = 0; i < nprops; ++i)
            {
                names.push_back(c.next("a run property name"));
                if (names.back().empty())
                    c.fail(c.lineNumber() - 1, "a run property name ('name TYPE')");
            }
            const std::size_t nruns = c.count("runs");
            std::vector<std::string> values;
            for (std::size_t r = 0; r < nruns; ++r)
            {
                const std::string what = std::to_string(nprops) + " run values each followed by '; '";
                const std::string &l = c.next(what);
                if (!splitTerminated(l, "; ", nprops, values))
                    c.fail(c.lineNumber() - 1, what);
                std::map<std::string, std::string> run;
                for (std::size_t i = 0; i < nprops; ++i)
                    run[names[i]] = values[i];
                p.runs.push_back(std::move(run));
            }
            // Optional progress block, then ".".
            const std::size_t at = c.lineNumber();
            const std::string &l = c.next("'.' ending planner " + p.name + " or its progress properties");
            if (l == ".")
                return p;
            const std::string suffix = " progress properties for each run";
            if (l.size() <= suffix.size() || l.compare(l.size() - suffix.size(), suffix.size(), suffix) != 0)
                c.fail(at, "'.' ending planner " + p.name + " or 'N progress properties for each run'");
            unsigned long nprog = 0;
            if (!parseInteger(l.substr(0, l.size() - suffix.size()), nprog))
                c.fail(at, "'N progress properties for each run' with a whole number N");
            for (unsigned long i = 0; i < nprog; ++i)
                p.progressProperties.push_back(c.next("a progress property name"));
            const std::size_t progRuns = c.count("runs");
            std::vector<std::string> samples, sampleValues;
            for (std::size_t r = 0; r < progRuns; ++r)
            {
                const std::string what = "progress samples 'v,v,;' of run " + std::to_string(r);
                const std::string &pl = c.next(what);
                if (!splitAll(pl, ';', samples))
                    c.fail(c.lineNumber() - 1, what);
                std::vector<std::vector<std::string>> run;
                for (const auto &s : samples)
                {
                    if (!splitAll(s, ',', sampleValues))
                        c.fail(c.lineNumber() - 1, what);
                    run.push_back(sampleValues);
                }
                p.progress.push_back(std::move(run));
            }
            if (c.next("'.' ending planner " + p.name) != ".")
                c.fail(c.lineNumber() - 1, "'.' ending planner " + p.name);
            return p;
        }
    }  // namespace

    Experiment readLog(std::istream &in, const std::string &source)
    {
        Cursor c(in, source);
        Experiment e;
        e.omplVersion = c.after("OMPL version ");
        e.name = c.after("Experiment ");
        const std::size_t nprops = c.count("experiment properties");
        for (std::size_t i = 0; i < nprops; ++i)
            e.properties.insert(c.property("experiment property"));
        e.host = c.after("Running on ");
        e.startTime = c.after("Starting at ");
        e.setup = c.block("setup block");
        e.cpuInfo = c.block("CPU information block");
        e.seed = c.wholeBefore("is the random seed");
        e.timeLimit = c.realBefore("seconds per run");
        e.memoryLimit = c.realBefore("MB per run");
        {
            const unsigned long runs = c.wholeBefore("runs per planner");
            if (runs > std::numeric_limits<unsigned int>::max())
                c.fail(c.lineNumber() - 1, "a run count below 2^32");
            e.runCount = static_cast<unsigned int>(runs);
        }
        e.totalTime = c.realBefore("seconds spent to collect the data");
        {
            const std::size_t at = c.lineNumber();
            const std::string &l = c.next("'N enum type'");
            char *end = nullptr;
            const unsigned long n = std::strtoul(l.c_str(), &end, 10);
            const std::string rest = end ? end : "";
            if (end == l.c_str() || (rest != " enum type" && rest != " enum types"))
                c.fail(at, "'N enum type'");
            e.enumSection = l + '\n';
            for (unsigned long i = 0; i < n; ++i)
            {
                const std::string &en = c.next("an enum 'name|value|value…'");
                if (en.find('|') == std::string::npos)
                    c.fail(c.lineNumber() - 1, "an enum 'name|value|value…'");
                e.enumSection += en + '\n';
            }
        }
        const std::size_t nplanners = c.count("planners");
        for (std::size_t i = 0; i < nplanners; ++i)
            e.planners.push_back(readPlanner(c));
        while (!c.atEnd())
        {
            const std::size_t at = c.lineNumber();
            if (!c.next("the end of the log").empty())
                c.fail(at, "the end of the log after " + std::to_string(nplanners) + " planners");
        }
        return e;
    }

    Experiment readLogFile(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw LogFormatError(path + ": cannot open benchmark log: " + std::strerror(errno));
        return readLog(in, path);
    }
}  // namespace kinosteer::harness

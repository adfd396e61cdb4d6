// SPDX-License-Identifier: BSD-3-Clause
#include "harness/BenchmarkLog.h"

#include <ompl/base/PlannerStatus.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "detail/Parse.h"

namespace kinosteer::harness
{
    namespace
    {
        void block(std::ostream &out, const std::string &text)
        {
            out << "<<<|\n" << text;
            if (!text.empty() && text.back() != '\n')
                out << '\n';
            out << "|>>>\n";
        }
    }  // namespace

    void writeLog(std::ostream &stream, const Experiment &e)
    {
        // Counts through a "C"-locale stream and reals through formatPrecision(v, 17) (printf's
        // "%.17g" in the "C" locale: every double reads back exactly, and the logs written so
        // far round-trip byte for byte): the global locale never reaches the log (a German one
        // would write "0,1 seconds per run" and "1.000 runs").
        std::ostringstream out;
        out.imbue(std::locale::classic());
        out << "OMPL version " << (e.omplVersion.empty() ? "0.0.0" : e.omplVersion) << '\n';
        out << "Experiment " << (e.name.empty() ? "NO_NAME" : e.name) << '\n';
        out << e.properties.size() << " experiment properties\n";
        for (const auto &[k, v] : e.properties)
            out << k << " = " << v << '\n';
        out << "Running on " << (e.host.empty() ? "UNKNOWN" : e.host) << '\n';
        out << "Starting at " << e.startTime << '\n';
        block(out, e.setup);
        block(out, e.cpuInfo);
        out << e.seed << " is the random seed\n";
        out << formatPrecision(e.timeLimit, 17) << " seconds per run\n";
        out << formatPrecision(e.memoryLimit, 17) << " MB per run\n";
        out << e.runCount << " runs per planner\n";
        out << formatPrecision(e.totalTime, 17) << " seconds spent to collect the data\n";
        if (!e.enumSection.empty())
            out << e.enumSection;  // as read from a log (OMPL 2.0 has two more statuses than 1.5)
        else
        {
            out << "1 enum type\nstatus";
            for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i)
                out << '|'
                    << ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(i)).asString();
            out << '\n';
        }
        out << e.planners.size() << " planners\n";
        for (const PlannerRecord &p : e.planners)
        {
            out << p.name << '\n';
            out << p.common.size() << " common properties\n";
            for (const auto &[k, v] : p.common)
                out << k << " = " << v << '\n';
            std::set<std::string> names;
            for (const auto &run : p.runs)
                for (const auto &kv : run)
                    names.insert(kv.first);
            out << names.size() << " properties for each run\n";
            for (const auto &n : names)
                out << n << '\n';
            out << p.runs.size() << " runs\n";
            for (const auto &run : p.runs)
            {
                for (const auto &n : names)
                {
                    auto it = run.find(n);
                    if (it != run.end())
                        out << it->second;
                    out << "; ";
                }
                out << '\n';
            }
            if (!p.progressProperties.empty() && !p.progress.empty())
            {
                out << p.progressProperties.size() << " progress properties for each run\n";
                for (const auto &n : p.progressProperties)
                    out << n << '\n';
                out << p.progress.size() << " runs\n";
                for (const auto &run : p.progress)
                {
                    for (const auto &sample : run)
                    {
                        for (const auto &v : sample)
                            out << v << ',';
                        out << ';';
                    }
                    out << '\n';
                }
            }
            out << ".\n";
        }
        stream << out.str();
    }

    void writeFileAtomically(const std::string &path, const std::string &text)
    {
        const std::string tmp = path + ".tmp." + std::to_string(::getpid());
        {
            std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
            if (!out)
                throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
            out << text;
            out.flush();
            if (!out)
            {
                std::remove(tmp.c_str());
                throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
            }
        }
        if (std::rename(tmp.c_str(), path.c_str()) != 0)
        {
            const int err = errno;
            std::remove(tmp.c_str());
            throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + std::strerror(err));
        }
    }

    std::string logText(const Experiment &e)
    {
        std::ostringstream text;
        writeLog(text, e);
        return text.str();
    }

    void writeLogFile(const std::string &path, const Experiment &e) { writeFileAtomically(path, logText(e)); }
}  // namespace kinosteer::harness

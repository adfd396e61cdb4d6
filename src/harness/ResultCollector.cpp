// SPDX-License-Identifier: BSD-3-Clause
// Run records → the OMPL log experiment, the report's paths, the saved paths.

#include "harness/ResultCollector.h"

#include <ompl/base/PlannerStatus.h>
#include <ompl/tools/benchmark/MachineSpecs.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <optional>
#include <sstream>

#include "kinosteer/Version.h"
#include "harness/RunSupport.h"

namespace kinosteer::harness
{
    unsigned long runSeed(unsigned long base, const std::string &label, unsigned int run)
    {
        // FNV-1a over the label, mixed with the base seed and the run.
        std::uint64_t h = 1469598103934665603ull ^ base;
        for (char c : label)
            h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
        h = (h ^ run) * 1099511628211ull;
        return static_cast<unsigned long>((h >> 16) % 2000000000ull) + 1;
    }

    ResultCollector::ResultCollector(const Problem &problem, const std::vector<PreparedVariant> &variants,
                                     BenchmarkResult &result)
      : pb_(problem), variants_(variants), result_(result), records_(variants.size())
    {
    }

    void ResultCollector::describeExperiment(const std::string &shard)
    {
        Experiment &e = result_.experiment;
        e.name = pb_.name;
        e.omplVersion = KINOSTEER_OMPL_VERSION;
        char host[256] = "unknown";
        gethostname(host, sizeof host);
        e.host = host;
        const std::time_t now = std::time(nullptr);
        char buf[64];
        std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
        e.startTime = buf;
        e.seed = pb_.seed;
        e.timeLimit = pb_.timeLimit;
        e.memoryLimit = pb_.memLimit;
        e.runCount = pb_.runCount;
        e.properties["kinosteer version STRING"] = KINOSTEER_VERSION;
        e.properties["system STRING"] = pb_.system->system().name();
        e.properties["shard STRING"] = shard;
        e.properties["config STRING"] = pb_.configPath;
        e.properties["objective STRING"] = toString(pb_.objective);
        e.properties["motion check STRING"] = pb_.continuous ? "continuous" : "discrete";
        e.properties["simplify BOOLEAN"] = pb_.simplify ? "1" : "0";
        e.properties["goal threshold REAL"] = fmt(pb_.goalTolerance);
        if (!pb_.statespace.empty())
            e.properties["statespace STRING"] = pb_.statespace;
        e.cpuInfo = ompl::machine::getCPUInfo();
        std::ostringstream setup;
        setup << "Kinosteer " << KINOSTEER_VERSION << " benchmark of " << pb_.configPath << "\nsystem "
              << pb_.system->system().name() << " (" << pb_.system->path() << ")\nstart " << toString(pb_.start)
              << "\ngoal " << toString(pb_.goal) << " tolerance " << pb_.goalTolerance << "\n";
        for (const auto &w : result_.warnings)
            setup << "warning: " << w << "\n";
        // The config text, indented (a line "|>>>" would end the block): the report shows it.
        if (std::ifstream config{pb_.configPath})
        {
            setup << "config text:\n";
            for (std::string line; std::getline(config, line);)
                setup << "  " << line << "\n";
        }
        e.setup = setup.str();
        e.planners.resize(variants_.size());
        for (std::size_t v = 0; v < variants_.size(); ++v)
        {
            e.planners[v].name = variants_[v].variant.label;
            e.planners[v].progressProperties = variants_[v].progressNames;
        }
    }

    namespace
    {
        /// Why a child's outcome is no completed run ("" when it is one; then @p record holds it).
        std::string failureOf(const ChildOutcome &o, RunRecord &record, double memLimit)
        {
            if (o.killed)
                return " exceeded its time limit and was stopped";
            if (o.memoryKilled)
                return " was killed: resident memory " + fmt(std::round(o.residentAtKill * 10.0) / 10.0) +
                       " MB, far past mem_limit = " + fmt(memLimit) + " MB";
            if (o.bytes.empty())
                return o.signal != 0 ? " " + o.describe() : " failed (memory limit?)";
            try
            {
                record = deserialize(o.bytes);
            }
            catch (const RecordError &e)
            {
                record = RunRecord();
                return " sent a corrupt result (" + std::string(e.what()) + "; the child " + o.describe() + ")";
            }
            if (record.ok)
                return "";
            return !record.error.empty() ? " failed: " + record.error : " failed (" + o.describe() + ")";
        }
    }  // namespace

    void ResultCollector::addOutcome(std::size_t variant, unsigned int run, const ChildOutcome &o)
    {
        RunRecord record;
        const std::string failure = failureOf(o, record, pb_.memLimit);
        // The run's process as wait4 measured it: peak resident memory (MB) and CPU time.
        record.props["peak memory REAL"] = fmt(o.peakResidentMB);
        record.props["cpu time REAL"] = fmt(o.cpuTime);
        if (failure.empty())
            addRun(variant, run, std::move(record), o.wallTime);
        else
            addCrash(variant, run, std::move(record), failure);
    }

    void ResultCollector::addRun(std::size_t variant, unsigned int run, RunRecord r, double wallTime)
    {
        result_.runWallTime += wallTime;
        result_.plannerTime += r.solveTime;
        result_.plannerDataTime += r.plannerDataTime;
        r.props["seed INTEGER"] = std::to_string(runSeed(pb_.seed, variants_[variant].variant.label, run));
        r.props["crashed BOOLEAN"] = "0";
        if (r.stoppedAtGrace)
            result_.warnings.push_back(variants_[variant].variant.label + " run " + std::to_string(run) +
                                       ": solve() had not returned " + fmt(r.solveTime) + " s after it began (time_limit = " +
                                       fmt(pb_.timeLimit) + " s + a grace of " + fmt(hardStopGrace(pb_.timeLimit)) +
                                       " s); the run was stopped and is recorded as a timeout");
        if (r.memoryExceeded)
            result_.warnings.push_back(variants_[variant].variant.label + " run " + std::to_string(run) +
                                       " was stopped at mem_limit = " + fmt(pb_.memLimit) + " MB (resident " +
                                       fmt(std::round(r.residentAtStop * 10.0) / 10.0) + " MB, from " +
                                       fmt(std::round(r.residentAtStart * 10.0) / 10.0) + " MB at its start)");
        countMessages(r);
        records_[variant].emplace_back(run, std::move(r));
    }

    void ResultCollector::addCrash(std::size_t variant, unsigned int run, RunRecord r, const std::string &why)
    {
        const std::string &label = variants_[variant].variant.label;
        r.ok = false;
        r.solved = false;
        r.props["seed INTEGER"] = std::to_string(runSeed(pb_.seed, label, run));
        r.props["status ENUM"] = std::to_string(static_cast<int>(ompl::base::PlannerStatus::CRASH));
        r.props["solved BOOLEAN"] = "0";
        r.props["time REAL"] = fmt(pb_.timeLimit);
        r.props["crashed BOOLEAN"] = "1";
        countMessages(r);
        result_.warnings.push_back(label + " run " + std::to_string(run) + why);
        records_[variant].emplace_back(run, std::move(r));
    }

    void ResultCollector::countMessages(RunRecord &r) const
    {
        if (pb_.memLimit > 0)
            r.props["memory exceeded BOOLEAN"] = r.memoryExceeded ? "1" : "0";
        r.props["ompl warnings INTEGER"] = std::to_string(r.warnings);
        r.props["ompl errors INTEGER"] = std::to_string(r.errors);
    }

    void ResultCollector::finish(double totalTime)
    {
        Experiment &e = result_.experiment;
        e.totalTime = totalTime;
        // What the harness adds to the planners' own time: process start, space and planner
        // setup, measuring and reporting the path (the wall time of a run beyond its solve()).
        if (result_.plannerTime > 0.0)
            e.properties["harness overhead REAL"] =
                fmt((result_.runWallTime - result_.plannerTime - result_.plannerDataTime) / result_.plannerTime);
        e.properties["planner data time REAL"] = fmt(result_.plannerDataTime);
        for (std::size_t v = 0; v < variants_.size(); ++v)
            collectPlanner(v);
    }

    void ResultCollector::collectPlanner(std::size_t v)
    {
        const PreparedVariant &pv = variants_[v];
        auto &list = records_[v];
        std::sort(list.begin(), list.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
        PlannerRecord &rec = result_.experiment.planners[v];
        // Every planner and SpaceInformation parameter (after setup, as the first run that
        // finished reported them; the config's own values if none did), and Kinosteer's
        // description of the variant.
        rec.common = pv.params;
        rec.common.insert(pv.spaceParams.begin(), pv.spaceParams.end());
        for (const auto &[run, r] : list)
            if (r.ok)
            {
                rec.common = r.params;
                break;
            }
        rec.common["steer mode"] = toString(pv.variant.mode);
        if (pv.variant.steered && pb_.setup.avoidingPropagator)
            rec.common["steering"] = "cheapest collision-free word";
        if (!pv.sampler.empty())
            rec.common["valid state sampler"] = pv.sampler;
        const bool higherIsBetter = pb_.objective == ObjectiveKind::MaxMinClearance;
        RunPath best;
        best.planner = pv.variant.label;
        best.length = INFINITY;
        std::optional<SavedPath> bestSaved;  // save_paths = shortest: this planner's best
        double bestCost = higherIsBetter ? -INFINITY : INFINITY;
        for (auto &[run, r] : list)
        {
            const bool solved = r.ok && r.solved;
            if (solved && r.pathLength < best.length)
            {
                best.run = run;
                best.solved = true;
                best.length = r.pathLength;
                best.poses = r.poses;
            }
            if (solved && !r.savedPath.empty())
            {
                if (pb_.savePaths == SavePaths::All)
                    result_.savedPaths.push_back({best.planner, run, r.savedPath});
                else if (higherIsBetter ? r.cost > bestCost : r.cost < bestCost)
                {
                    bestCost = r.cost;
                    bestSaved = SavedPath{best.planner, run, r.savedPath};
                }
            }
            if (!r.console.empty() || r.consoleDropped > 0)
                result_.console.push_back({best.planner, run, std::move(r.console), r.consoleDropped});
            rec.runs.push_back(std::move(r.props));
            rec.progress.push_back(std::move(r.progress));
        }
        if (bestSaved)
            result_.savedPaths.push_back(*bestSaved);
        if (best.solved)
            result_.paths.push_back(best);
    }
}  // namespace kinosteer::harness

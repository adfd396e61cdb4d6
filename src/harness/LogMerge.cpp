// SPDX-License-Identifier: BSD-3-Clause
// Shard logs of one experiment → the log and sidecar of the unsharded run (see LogMerge.h).

#include "harness/LogMerge.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include <ompl/util/Console.h>

#include "detail/Parse.h"
#include "harness/ResultCollector.h"
#include "harness/RunSupport.h"

namespace kinosteer::harness
{
    const char *const kConfigHashProperty = "config hash STRING";

    std::string configHash(const std::string &text)
    {
        std::uint64_t h = 14695981039346656037ull;  // the FNV-1a 64 offset basis
        for (char c : text)
            h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
        char buf[32];
        std::snprintf(buf, sizeof buf, "fnv1a64:%016" PRIx64, h);
        return buf;
    }

    namespace
    {
        const char *const kShard = "shard STRING";
        const char *const kOverhead = "harness overhead REAL";
        const char *const kDataTime = "planner data time REAL";

        /// Properties that differ between shards of one experiment (timings, the shard).
        bool perShard(const std::string &key) { return key == kShard || key == kOverhead || key == kDataTime; }

        std::string value(const std::map<std::string, std::string> &m, const std::string &key)
        {
            const auto it = m.find(key);
            return it == m.end() ? std::string() : it->second;
        }

        double number(const std::string &text)
        {
            double v = 0.0;
            return kinosteer::parseDouble(text, v) == kinosteer::ParsedNumber::Ok ? v : 0.0;
        }

        /// "A and B are not shards of one experiment: WHAT is X in A but Y in B".
        [[noreturn]] void differ(const ShardInput &a, const ShardInput &b, const std::string &what,
                                 const std::string &x, const std::string &y)
        {
            throw MergeError(a.log + " and " + b.log + " are not shards of one experiment: " + what + " is '" + x +
                             "' in " + a.log + " but '" + y + "' in " + b.log);
        }

        /// Everything that must agree between two shards of one experiment and config.
        void checkSameExperiment(const ShardInput &a, const ShardInput &b)
        {
            const Experiment &x = a.experiment, &y = b.experiment;
            if (x.name != y.name)
                differ(a, b, "the experiment name", x.name, y.name);
            if (x.omplVersion != y.omplVersion)
                differ(a, b, "the OMPL version", x.omplVersion, y.omplVersion);
            if (x.seed != y.seed)
                differ(a, b, "the seed", std::to_string(x.seed), std::to_string(y.seed));
            if (x.timeLimit != y.timeLimit)
                differ(a, b, "the time limit", fmt(x.timeLimit), fmt(y.timeLimit));
            if (x.memoryLimit != y.memoryLimit)
                differ(a, b, "the memory limit", fmt(x.memoryLimit), fmt(y.memoryLimit));
            if (x.runCount != y.runCount)
                differ(a, b, "the run count", std::to_string(x.runCount), std::to_string(y.runCount));
            std::set<std::string> keys;
            for (const auto &[k, v] : x.properties)
                keys.insert(k);
            for (const auto &[k, v] : y.properties)
                keys.insert(k);
            // With the config's hash in both, its path may differ (a shard started from another
            // folder); the hash tells whether it is the same config.
            const bool hashed = x.properties.count(kConfigHashProperty) && y.properties.count(kConfigHashProperty);
            for (const auto &k : keys)
            {
                if (perShard(k) || (hashed && k == "config STRING"))
                    continue;
                const bool inX = x.properties.count(k) != 0, inY = y.properties.count(k) != 0;
                if (!inX || !inY || x.properties.at(k) != y.properties.at(k))
                    differ(a, b, "property '" + k + "'", inX ? x.properties.at(k) : "(absent)",
                           inY ? y.properties.at(k) : "(absent)");
            }
            auto names = [](const Experiment &e) {
                std::string s;
                for (const auto &p : e.planners)
                    s += (s.empty() ? "" : ", ") + p.name;
                return s;
            };
            if (names(x) != names(y))
                differ(a, b, "the planner list", names(x), names(y));
            // A shard holding no run of a planner has no progress block for it, so no progress
            // property names: only names both logs give must agree.
            for (std::size_t v = 0; v < x.planners.size(); ++v)
            {
                std::string px, py;
                for (const auto &p : x.planners[v].progressProperties)
                    px += (px.empty() ? "" : ", ") + p;
                for (const auto &p : y.planners[v].progressProperties)
                    py += (py.empty() ? "" : ", ") + p;
                if (px != py && !px.empty() && !py.empty())
                    differ(a, b, "the progress properties of " + x.planners[v].name, px, py);
            }
        }

        std::string shardText(unsigned int k, unsigned int n) { return std::to_string(k) + "/" + std::to_string(n); }

        /// A run's `ompl warnings INTEGER` or `ompl errors INTEGER`; false when it has none.
        bool messageCount(const std::map<std::string, std::string> &run, const char *key, std::uint64_t &count)
        {
            const auto it = run.find(key);
            return it != run.end() && kinosteer::parseInteger(it->second, count);
        }

        /// The console runs of all shards (checked against their logs) in the unsharded order.
        /// @p owner[v][r] is the shard holding run r of planner v and the run's place there.
        std::vector<RunConsole> mergeConsoles(const std::vector<const ShardInput *> &byIndex,
                                              const std::vector<std::vector<std::pair<unsigned int, std::size_t>>> &owner,
                                              unsigned int n)
        {
            const Experiment &e0 = byIndex.front()->experiment;
            const unsigned int runCount = e0.runCount;
            std::map<std::string, std::size_t> plannerIndex;
            std::string plannerList;
            for (std::size_t v = 0; v < e0.planners.size(); ++v)
            {
                plannerIndex.emplace(e0.planners[v].name, v);
                plannerList += (plannerList.empty() ? "" : ", ") + e0.planners[v].name;
            }
            // merged[v][r]: the console run of run r of planner v, if any.
            std::vector<std::vector<const RunConsole *>> merged(e0.planners.size(),
                                                                std::vector<const RunConsole *>(runCount, nullptr));
            for (unsigned int k = 0; k < n; ++k)
            {
                const ShardInput &s = *byIndex[k];
                const std::string file = s.consoleFile.empty() ? consolePathFor(s.log) : s.consoleFile;
                std::size_t lastV = 0;
                unsigned int lastRun = 0;
                for (std::size_t i = 0; i < s.console.size(); ++i)
                {
                    const RunConsole &c = s.console[i];
                    const std::string at =
                        file + ":" + (i < s.consoleLines.size() ? std::to_string(s.consoleLines[i]) : "run " + std::to_string(i + 1));
                    const std::string what = "planner " + c.planner + " run " + std::to_string(c.run);
                    const auto found = plannerIndex.find(c.planner);
                    if (found == plannerIndex.end())
                        throw MergeError(at + ": planner " + c.planner + " is not in the shard's log " + s.log +
                                         " (its planners: " + plannerList + ")");
                    const std::size_t v = found->second;
                    if (c.run >= runCount)
                        throw MergeError(at + ": " + what + " is not a run of the experiment (" + s.log + ": " +
                                         std::to_string(runCount) + " runs per planner, 0 to " +
                                         std::to_string(runCount - 1) + ")");
                    if (owner[v][c.run].first != k)
                        throw MergeError(at + ": " + what + " is not a run of shard " + shardText(k, n) + " (" + s.log +
                                         "); shard " + shardText(owner[v][c.run].first, n) + " holds it");
                    if (i > 0 && (v < lastV || (v == lastV && c.run <= lastRun)))
                        throw MergeError(at + ": " + what + " comes after planner " + e0.planners[lastV].name + " run " +
                                         std::to_string(lastRun) + ", expected the log's planner order, then run order");
                    lastV = v;
                    lastRun = c.run;
                    // Its messages are those the log counts (all of them unless some were dropped).
                    const auto &props = s.experiment.planners[v].runs[owner[v][c.run].second];
                    const std::tuple<const char *, int, const char *> counted[] = {
                        {"ompl warnings INTEGER", ompl::msg::LOG_WARN, "warning"},
                        {"ompl errors INTEGER", ompl::msg::LOG_ERROR, "error"}};
                    for (const auto &[key, level, name] : counted)
                    {
                        std::uint64_t logged = 0, kept = 0;
                        if (!messageCount(props, key, logged))
                            continue;
                        for (const ConsoleMessage &m : c.messages)
                            kept += m.level == level ? 1 : 0;
                        if (c.dropped == 0 ? kept != logged : kept > logged)
                            throw MergeError(at + ": " + what + " has " + std::to_string(kept) + " " + name +
                                             " messages" + (c.dropped ? " kept" : "") + ", but its '" + key + "' in " +
                                             s.log + " is " + std::to_string(logged));
                    }
                    merged[v][c.run] = &c;
                }
            }
            std::vector<RunConsole> out;
            for (std::size_t v = 0; v < merged.size(); ++v)
                for (unsigned int r = 0; r < runCount; ++r)
                {
                    if (merged[v][r])
                    {
                        out.push_back(*merged[v][r]);
                        continue;
                    }
                    // A run without console lines has no warnings or errors.
                    const ShardInput &s = *byIndex[owner[v][r].first];
                    const auto &props = s.experiment.planners[v].runs[owner[v][r].second];
                    for (const char *key : {"ompl warnings INTEGER", "ompl errors INTEGER"})
                    {
                        std::uint64_t logged = 0;
                        if (messageCount(props, key, logged) && logged > 0)
                            throw MergeError(s.log + ": planner " + e0.planners[v].name + " run " + std::to_string(r) +
                                             " has '" + key + "' " + std::to_string(logged) + " but no line in " +
                                             (s.consoleFile.empty() ? consolePathFor(s.log) : s.consoleFile));
                    }
                }
            return out;
        }
    }  // namespace

    ShardId shardOf(const Experiment &e, const std::string &log)
    {
        const auto it = e.properties.find(kShard);
        if (it == e.properties.end())
            throw MergeError(log + ": no experiment property '" + std::string(kShard) +
                             "' (not a log of kinosteer_benchmark)");
        const std::string &s = it->second;
        const auto slash = s.find('/');
        long k = -1, n = -1;
        if (slash == std::string::npos || !kinosteer::parseInteger(s.substr(0, slash), k) ||
            !kinosteer::parseInteger(s.substr(slash + 1), n) || k < 0 || n < 1 || k >= n)
            throw MergeError(log + ": experiment property '" + std::string(kShard) + "' is '" + s +
                             "', expected K/N with 0 <= K < N");
        return {static_cast<unsigned int>(k), static_cast<unsigned int>(n)};
    }

    MergedShards mergeShards(const std::vector<ShardInput> &shards)
    {
        if (shards.empty())
            throw MergeError("no shard logs to merge");
        // Which shard is which; every shard of the same N, each exactly once.
        std::vector<ShardId> ids;
        for (const auto &s : shards)
            ids.push_back(shardOf(s.experiment, s.log));
        const unsigned int n = ids.front().count;
        for (std::size_t i = 0; i < shards.size(); ++i)
        {
            if (ids[i].count == 1)
                throw MergeError(shards[i].log + " is not a shard (shard 0/1): there is nothing to merge");
            if (ids[i].count != n)
                differ(shards.front(), shards[i], "the shard count", std::to_string(n), std::to_string(ids[i].count));
        }
        std::vector<const ShardInput *> byIndex(n, nullptr);
        for (std::size_t i = 0; i < shards.size(); ++i)
        {
            const ShardInput *&slot = byIndex[ids[i].index];
            if (slot)
                throw MergeError("shard " + shardText(ids[i].index, n) + " is given twice: " + slot->log + " and " +
                                 shards[i].log);
            slot = &shards[i];
        }
        std::string missing;
        for (unsigned int k = 0; k < n; ++k)
            if (!byIndex[k])
                missing += " " + shardText(k, n);
        if (!missing.empty())
            throw MergeError("shards missing:" + missing + " (given " + std::to_string(shards.size()) + " of " +
                             std::to_string(n) + ")");
        const ShardInput &first = *byIndex[0];
        for (unsigned int k = 1; k < n; ++k)
            checkSameExperiment(first, *byIndex[k]);

        // Each shard's runs are its run indices in order: check them by their seeds.
        const Experiment &e0 = first.experiment;
        const std::size_t planners = e0.planners.size();
        const unsigned int runCount = e0.runCount;
        // owner[v][r]: the shard holding run r of planner v, and its place there.
        std::vector<std::vector<std::pair<unsigned int, std::size_t>>> owner(planners);
        std::vector<std::vector<std::string>> progressNames(planners);
        for (std::size_t v = 0; v < planners; ++v)
        {
            const std::string &label = e0.planners[v].name;
            std::vector<std::size_t> next(n, 0);
            for (unsigned int r = 0; r < runCount; ++r)
            {
                const auto k = static_cast<unsigned int>((v * runCount + r) % n);
                const ShardInput &s = *byIndex[k];
                const PlannerRecord &p = s.experiment.planners[v];
                const std::size_t at = next[k]++;
                if (at >= p.runs.size())
                    throw MergeError(s.log + ": planner " + label + " holds " + std::to_string(p.runs.size()) +
                                     " runs, shard " + shardText(k, n) + " of " + std::to_string(runCount) +
                                     " runs per planner holds more (run " + std::to_string(r) + " is missing)");
                const std::string expected = std::to_string(runSeed(e0.seed, label, r));
                const std::string seed = value(p.runs[at], "seed INTEGER");
                if (seed != expected)
                    throw MergeError(s.log + ": planner " + label + " run " + std::to_string(at + 1) + " of the shard has seed '" +
                                     seed + "', but run " + std::to_string(r) + " of the experiment, which shard " +
                                     shardText(k, n) + " holds there, has seed " + expected);
                owner[v].emplace_back(k, at);
            }
            for (unsigned int k = 0; k < n; ++k)
            {
                const PlannerRecord &p = byIndex[k]->experiment.planners[v];
                if (p.runs.size() != next[k])
                    throw MergeError(byIndex[k]->log + ": planner " + label + " holds " + std::to_string(p.runs.size()) +
                                     " runs, shard " + shardText(k, n) + " of " + std::to_string(runCount) +
                                     " runs per planner holds " + std::to_string(next[k]));
                // Progress: one entry per run, or none at all (a planner without progress properties).
                if (!p.progress.empty() && p.progress.size() != p.runs.size())
                    throw MergeError(byIndex[k]->log + ": planner " + label + " has progress data of " +
                                     std::to_string(p.progress.size()) + " runs but " + std::to_string(p.runs.size()) +
                                     " runs");
            }
            // The progress property names: those of the shards that hold runs with progress.
            std::vector<std::string> names;
            for (unsigned int k = 0; k < n && names.empty(); ++k)
                names = byIndex[k]->experiment.planners[v].progressProperties;
            for (unsigned int k = 0; k < n; ++k)
            {
                const PlannerRecord &p = byIndex[k]->experiment.planners[v];
                if (!p.runs.empty() && p.progress.empty() != names.empty())
                    throw MergeError(byIndex[k]->log + ": planner " + label +
                                     (names.empty() ? " has progress data, the other shards none"
                                                    : " has no progress data, other shards have"));
            }
            progressNames[v] = names;
        }

        MergedShards out;
        Experiment &m = out.experiment;
        m = e0;
        m.properties[kShard] = "0/1";
        m.totalTime = 0.0;
        double dataTime = 0.0, overheadWeighted = 0.0, solveTime = 0.0;
        bool anyOverhead = false, anyDataTime = false;
        for (const ShardInput *s : byIndex)
        {
            const Experiment &e = s->experiment;
            m.totalTime += e.totalTime;
            m.startTime = std::min(m.startTime, e.startTime);
            if (e.properties.count(kDataTime))
            {
                anyDataTime = true;
                dataTime += number(e.properties.at(kDataTime));
            }
            // The shard's overhead is (wall − solve − data) / solve; weighted by its solve time
            // (Σ of its completed runs' times) the sum is the unsharded definition's numerator.
            double solve = 0.0;
            for (const auto &p : e.planners)
                for (const auto &run : p.runs)
                    if (value(run, "crashed BOOLEAN") != "1")
                        solve += number(value(run, "time REAL"));
            if (e.properties.count(kOverhead))
            {
                anyOverhead = true;
                overheadWeighted += number(e.properties.at(kOverhead)) * solve;
                solveTime += solve;
            }
        }
        m.properties.erase(kOverhead);
        m.properties.erase(kDataTime);
        if (anyOverhead && solveTime > 0.0)
            m.properties[kOverhead] = fmt(overheadWeighted / solveTime);
        if (anyDataTime)
            m.properties[kDataTime] = fmt(dataTime);

        for (std::size_t v = 0; v < planners; ++v)
        {
            PlannerRecord &rec = m.planners[v];
            rec.runs.clear();
            rec.progress.clear();
            rec.progressProperties = progressNames[v];
            bool haveCommon = false;
            for (const auto &[k, at] : owner[v])
            {
                const PlannerRecord &p = byIndex[k]->experiment.planners[v];
                rec.runs.push_back(p.runs[at]);
                if (!rec.progressProperties.empty())
                    rec.progress.push_back(p.progress[at]);
                // The parameters an unsharded run records: those its first completed run reported,
                // which is what the shard holding that run recorded.
                if (!haveCommon && value(p.runs[at], "crashed BOOLEAN") == "0")
                {
                    rec.common = p.common;
                    haveCommon = true;
                }
            }
        }

        out.console = mergeConsoles(byIndex, owner, n);

        // The sidecar: shard 0's world, every shard's warnings once, each planner's best path.
        out.sidecar.drawing = first.sidecar.drawing;
        std::set<std::string> seen;
        for (const ShardInput *s : byIndex)
            for (const auto &w : s->sidecar.warnings)
                if (seen.insert(w).second)
                    out.sidecar.warnings.push_back(w);
        for (const auto &p : e0.planners)
        {
            const RunPath *best = nullptr;
            for (const ShardInput *s : byIndex)
                for (const auto &path : s->sidecar.paths)
                    if (path.planner == p.name && path.solved &&
                        (!best || path.length < best->length || (path.length == best->length && path.run < best->run)))
                        best = &path;
            if (best)
                out.sidecar.paths.push_back(*best);
        }
        return out;
    }
}  // namespace kinosteer::harness

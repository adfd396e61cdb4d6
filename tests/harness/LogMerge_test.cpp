// SPDX-License-Identifier: BSD-3-Clause
// Merging shard logs: an experiment cut into N shards the way kinosteer_benchmark --shard K/N
// cuts it (run i of (planner, run) order in shard i % N) merges back into the experiment,
// byte for byte in the log apart from the timings, from shards given in any order; the
// sidecar keeps each planner's shortest path and every warning once; shards of other
// experiments or configs, repeated, missing or inconsistent shards are refused by name; the
// console sidecar merges into the unsharded one byte for byte, and console runs that are not
// their shard's (planner, run, order, message counts) are refused with CONSOLE:LINE.

#include <gtest/gtest.h>

#include <ompl/util/Console.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "harness/BenchmarkLog.h"
#include "harness/BenchmarkLogReader.h"
#include "harness/ConsoleSidecar.h"
#include "harness/LogMerge.h"
#include "harness/ResultCollector.h"

using namespace kinosteer::harness;

namespace
{
    const unsigned int kRuns = 5;
    const char *const kPlanners[] = {"geometric_RRT[analytical]", "control_KPIECE1[sampled]", "control_SST[sampled]"};

    /// The console sidecar of the unsharded experiment, as ResultCollector builds it: planners
    /// in log order, runs in run order, only runs with messages or dropped ones. Run r of
    /// planner v has (v + r) % 3 warnings, an error when r == 2, an info when r is even;
    /// planner 2's run 3 dropped all of its 4 messages, planner 0's run 4 dropped 2.
    std::vector<RunConsole> wholeConsole()
    {
        std::vector<RunConsole> out;
        for (std::size_t v = 0; v < 3; ++v)
            for (unsigned int r = 0; r < kRuns; ++r)
            {
                RunConsole c{kPlanners[v], r, {}, 0};
                if (v == 2 && r == 3)
                    c.dropped = 4;
                else
                {
                    if (r % 2 == 0)
                        c.messages.push_back({ompl::msg::LOG_INFO, std::string(kPlanners[v]) + ": run " + std::to_string(r) + "\tstarts"});
                    for (std::size_t w = 0; w < (v + r) % 3; ++w)
                        c.messages.push_back({ompl::msg::LOG_WARN, "warning " + std::to_string(w) + "\n of run " + std::to_string(r)});
                    if (r == 2)
                        c.messages.push_back({ompl::msg::LOG_ERROR, "error \\ " + std::to_string(v)});
                    if (v == 0 && r == 4)
                        c.dropped = 2;
                }
                if (!c.messages.empty() || c.dropped > 0)
                    out.push_back(c);
            }
        return out;
    }

    /// An unsharded experiment: 3 planners × 5 runs with their seeds, progress and a crash.
    Experiment whole()
    {
        Experiment e;
        e.name = "merge";
        e.omplVersion = "1.5.2";
        e.host = "node0";
        e.startTime = "2026-12-18T09:00:00";
        e.setup = "Kinosteer benchmark\nwarning: refused geometric_PRM[analytical]\n";
        e.cpuInfo = "cpu\n";
        e.seed = 7;
        e.timeLimit = 0.2;
        e.runCount = kRuns;
        e.totalTime = 9.0;
        e.properties["config STRING"] = "x.cfg";
        e.properties[kConfigHashProperty] = configHash("[problem]\n");
        e.properties["shard STRING"] = "0/1";
        e.properties["harness overhead REAL"] = "0.5";
        e.properties["planner data time REAL"] = "0.25";
        for (std::size_t v = 0; v < 3; ++v)
        {
            PlannerRecord p;
            p.name = kPlanners[v];
            p.common["range"] = "3";
            if (v != 2)  // control_SST: no progress properties (as some OMPL planners)
                p.progressProperties = {"time REAL", "best cost REAL"};
            for (unsigned int r = 0; r < kRuns; ++r)
            {
                // Planner 1's run 0 crashed: its parameters are those its run 1 reported.
                const bool crashed = v == 1 && r == 0;
                std::map<std::string, std::string> run;
                run["seed INTEGER"] = std::to_string(runSeed(e.seed, p.name, r));
                run["time REAL"] = std::to_string(0.1 + 0.01 * r);
                run["crashed BOOLEAN"] = crashed ? "1" : "0";
                run["solved BOOLEAN"] = crashed ? "0" : "1";
                run["path length REAL"] = std::to_string(10 + v * 10 + r);
                // The OMPL messages counted (wholeConsole(): planner 2's run 3 had 1 warning, dropped).
                run["ompl warnings INTEGER"] = std::to_string((v + r) % 3);
                run["ompl errors INTEGER"] = r == 2 ? "1" : "0";
                p.runs.push_back(run);
                if (v != 2)
                    p.progress.push_back({{std::to_string(r), std::to_string(v)}});
            }
            e.planners.push_back(p);
        }
        return e;
    }

    /// Shard k of n of @p e, as kinosteer_benchmark --shard k/n writes it; its sidecar holds
    /// its own shortest path per planner and its warnings.
    ShardInput shard(const Experiment &e, unsigned int k, unsigned int n)
    {
        ShardInput s;
        s.log = "out/merge.shard" + std::to_string(k) + "of" + std::to_string(n) + ".log";
        s.experiment = e;
        Experiment &x = s.experiment;
        x.properties["shard STRING"] = std::to_string(k) + "/" + std::to_string(n);
        x.properties["harness overhead REAL"] = k % 2 ? "0.25" : "0.75";
        x.properties["planner data time REAL"] = "0.5";
        x.host = "node" + std::to_string(k);
        x.startTime = "2026-12-18T09:00:" + std::string(n - k < 10 ? "0" : "") + std::to_string(n - k);
        x.totalTime = 1.0 + k;
        s.sidecar.drawing.bounds = {-1, -2, 3, 4};
        s.sidecar.warnings = {"refused geometric_PRM[analytical]", "from shard " + std::to_string(k)};
        for (std::size_t v = 0; v < e.planners.size(); ++v)
        {
            PlannerRecord &p = x.planners[v];
            p.runs.clear();
            p.progress.clear();
            p.common.clear();
            p.common["range"] = "the config's";  // what a shard without a completed run records
            RunPath best;
            for (unsigned int r = 0; r < e.runCount; ++r)
                if ((v * e.runCount + r) % n == k)
                {
                    p.runs.push_back(e.planners[v].runs[r]);
                    if (!e.planners[v].progress.empty())
                        p.progress.push_back(e.planners[v].progress[r]);
                    const bool ok = e.planners[v].runs[r].at("crashed BOOLEAN") == "0";
                    if (ok && p.common.at("range") == "the config's")
                        p.common = e.planners[v].common;
                    const double length = 10.0 + v * 10 + r;
                    if (ok && (!best.solved || length < best.length))
                        best = RunPath{p.name, r, true, length, {{double(r), double(v), 0.0}}};
                }
            if (best.solved)
                s.sidecar.paths.push_back(best);
        }
        // The console sidecar: the shard's runs of the unsharded one, read back from its text.
        std::vector<RunConsole> console;
        for (const RunConsole &c : wholeConsole())
        {
            std::size_t v = 0;
            while (kPlanners[v] != c.planner)
                ++v;
            if ((v * e.runCount + c.run) % n == k)
                console.push_back(c);
        }
        std::istringstream consoleIn(consoleText(console));
        s.console = readConsole(consoleIn, consolePathFor(s.log), &s.consoleLines);
        // As written and read back: a planner without runs in the shard loses its progress
        // property names (the log has no progress block for it).
        std::ostringstream out;
        writeLog(out, x);
        std::istringstream in(out.str());
        x = readLog(in, s.log);
        return s;
    }

    std::vector<ShardInput> shards(const Experiment &e, unsigned int n)
    {
        std::vector<ShardInput> out;
        for (unsigned int k = 0; k < n; ++k)
            out.push_back(shard(e, k, n));
        return out;
    }

    std::string text(const Experiment &e)
    {
        std::ostringstream out;
        writeLog(out, e);
        return out.str();
    }

    /// The message mergeShards throws for @p in ("" if it merges).
    std::string refusal(const std::vector<ShardInput> &in)
    {
        try
        {
            mergeShards(in);
        }
        catch (const MergeError &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(LogMerge, ShardsInAnyOrderMergeIntoTheUnshardedLogApartFromTimings)
{
    const Experiment e = whole();
    for (unsigned int n : {2u, 3u, 4u, 7u, 16u})
    {
        std::vector<ShardInput> in = shards(e, n);
        std::reverse(in.begin(), in.end());
        std::rotate(in.begin(), in.begin() + 1, in.end());
        const MergedShards m = mergeShards(in);
        Experiment expected = e;
        // The timings: the sum of the shards' totals and data times, the overheads weighted by
        // solve time, the earliest start; host and CPU are shard 0's.
        double total = 0.0, weighted = 0.0, solve = 0.0;
        for (unsigned int k = 0; k < n; ++k)
        {
            total += 1.0 + k;
            double s = 0.0;
            for (std::size_t v = 0; v < 3; ++v)
                for (unsigned int r = 0; r < kRuns; ++r)
                    if ((v * kRuns + r) % n == k && !(v == 1 && r == 0))
                        s += 0.1 + 0.01 * r;
            weighted += (k % 2 ? 0.25 : 0.75) * s;
            solve += s;
        }
        EXPECT_DOUBLE_EQ(m.experiment.totalTime, total) << n;
        EXPECT_NEAR(std::stod(m.experiment.properties.at("harness overhead REAL")), weighted / solve, 1e-9) << n;
        EXPECT_DOUBLE_EQ(std::stod(m.experiment.properties.at("planner data time REAL")), 0.5 * n) << n;
        EXPECT_EQ(m.experiment.startTime, "2026-12-18T09:00:01") << n;
        EXPECT_EQ(m.experiment.host, "node0") << n;
        EXPECT_EQ(m.experiment.properties.at("shard STRING"), "0/1") << n;
        expected.totalTime = m.experiment.totalTime;
        expected.startTime = m.experiment.startTime;
        expected.properties["harness overhead REAL"] = m.experiment.properties.at("harness overhead REAL");
        expected.properties["planner data time REAL"] = m.experiment.properties.at("planner data time REAL");
        EXPECT_EQ(text(m.experiment), text(expected)) << n << " shards";

        // Best paths: run 0 of each planner, but planner 1's (crashed) run 1, in planner order.
        ASSERT_EQ(m.sidecar.paths.size(), 3u) << n;
        for (std::size_t v = 0; v < 3; ++v)
        {
            EXPECT_EQ(m.sidecar.paths[v].planner, kPlanners[v]);
            EXPECT_EQ(m.sidecar.paths[v].run, v == 1 ? 1u : 0u);
            EXPECT_EQ(m.sidecar.paths[v].length, v == 1 ? 21.0 : 10.0 + 10 * v);
        }
        ASSERT_EQ(m.sidecar.warnings.size(), n + 1) << n;
        EXPECT_EQ(m.sidecar.warnings[0], "refused geometric_PRM[analytical]");
        EXPECT_EQ(m.sidecar.warnings[1], "from shard 0");
        EXPECT_EQ(m.sidecar.warnings[n], "from shard " + std::to_string(n - 1));
        EXPECT_EQ(m.sidecar.drawing.bounds[3], 4.0);

        // The console sidecar: the unsharded one, byte for byte.
        EXPECT_EQ(consoleText(m.console), consoleText(wholeConsole())) << n << " shards";
    }
}

TEST(LogMerge, ConsoleRunsThatAreNotTheirShardsAreRefusedWithTheirLine)
{
    const Experiment e = whole();
    // Shard 0 of 2 holds runs 0, 2, 4 of planner 0 and runs 1, 3 of planner 1 (run i of
    // (planner, run) order in shard i % 2); its console's runs: planner 0 runs 0, 2, 4 at
    // lines 2, 3, 7, planner 1 runs 1, 3 at lines 10, 12, planner 2 runs 0, 2, 4 at 13, 16, 19.
    const std::vector<ShardInput> in = shards(e, 2);
    ASSERT_EQ(in[0].consoleLines, (std::vector<std::size_t>{2, 3, 7, 10, 12, 13, 16, 19}));
    auto with = [&](auto change) {
        std::vector<ShardInput> x = in;
        change(x[0]);
        return refusal(x);
    };
    const std::string file = "out/merge.shard0of2.console:";
    EXPECT_EQ(with([](ShardInput &s) { s.console[1].planner = "geometric_PRM[analytical]"; }),
              file + "3: planner geometric_PRM[analytical] is not in the shard's log out/merge.shard0of2.log (its planners: "
                     "geometric_RRT[analytical], control_KPIECE1[sampled], control_SST[sampled])");
    EXPECT_EQ(with([](ShardInput &s) { s.console.back().run = 5; }),
              file + "19: planner control_SST[sampled] run 5 is not a run of the experiment (out/merge.shard0of2.log: 5 runs "
                     "per planner, 0 to 4)");
    EXPECT_EQ(with([](ShardInput &s) { s.console[1].run = 1; }),
              file + "3: planner geometric_RRT[analytical] run 1 is not a run of shard 0/2 (out/merge.shard0of2.log); shard "
                     "1/2 holds it");
    EXPECT_EQ(with([](ShardInput &s) { std::swap(s.console[3], s.console[4]); }),
              file + "12: planner control_KPIECE1[sampled] run 1 comes after planner control_KPIECE1[sampled] run 3, "
                     "expected the log's planner order, then run order");
    EXPECT_EQ(with([](ShardInput &s) { s.console.insert(s.console.begin() + 1, s.console[1]); }),
              file + "7: planner geometric_RRT[analytical] run 2 comes after planner geometric_RRT[analytical] run 2, "
                     "expected the log's planner order, then run order");
    // The messages against the log's counts: all of them, or at most them with some dropped.
    EXPECT_EQ(with([](ShardInput &s) { s.console[1].messages.pop_back(); }),
              file + "3: planner geometric_RRT[analytical] run 2 has 0 error messages, but its 'ompl errors INTEGER' in "
                     "out/merge.shard0of2.log is 1");
    EXPECT_EQ(with([](ShardInput &s) { s.console[2].messages.push_back({ompl::msg::LOG_WARN, "more"}); }),
              file + "7: planner geometric_RRT[analytical] run 4 has 2 warning messages kept, but its 'ompl warnings "
                     "INTEGER' in out/merge.shard0of2.log is 1");
    EXPECT_EQ(with([](ShardInput &s) { s.console[2].messages.erase(s.console[2].messages.begin() + 1); }), "");
    EXPECT_EQ(with([](ShardInput &s) { s.console.erase(s.console.begin() + 3); }),
              "out/merge.shard0of2.log: planner control_KPIECE1[sampled] run 1 has 'ompl warnings INTEGER' 2 but no line "
              "in out/merge.shard0of2.console");
    // Without line numbers (a caller that has none), the run's place in the console.
    EXPECT_EQ(with([](ShardInput &s) {
                  s.consoleLines.clear();
                  s.consoleFile = "c.console";
                  s.console[0].planner = "x";
              }),
              "c.console:run 1: planner x is not in the shard's log out/merge.shard0of2.log (its planners: "
              "geometric_RRT[analytical], control_KPIECE1[sampled], control_SST[sampled])");
    // A shard whose runs have no messages and whose log counts none merges with an empty console.
    std::vector<ShardInput> quiet = in;
    for (auto &s : quiet)
    {
        s.console.clear();
        for (auto &p : s.experiment.planners)
            for (auto &run : p.runs)
                run["ompl warnings INTEGER"] = run["ompl errors INTEGER"] = "0";
    }
    EXPECT_EQ(consoleText(mergeShards(quiet).console), "# kinosteer console 1: planner\trun\tlevel\tmessage\n");
}

TEST(LogMerge, RepeatedMissingAndUnshardedLogsAreRefused)
{
    const Experiment e = whole();
    std::vector<ShardInput> in = shards(e, 4);
    std::vector<ShardInput> twice = in;
    twice[2] = in[1];
    twice[2].log = "copy/merge.shard1of4.log";
    EXPECT_EQ(refusal(twice), "shard 1/4 is given twice: out/merge.shard1of4.log and copy/merge.shard1of4.log");
    std::vector<ShardInput> three(in.begin(), in.begin() + 3);
    EXPECT_EQ(refusal(three), "shards missing: 3/4 (given 3 of 4)");
    std::vector<ShardInput> two = {in[3], in[1]};
    EXPECT_EQ(refusal(two), "shards missing: 0/4 2/4 (given 2 of 4)");
    ShardInput whole1{"out/merge.log", e, {}, {}, {}, {}};
    EXPECT_EQ(refusal({whole1}), "out/merge.log is not a shard (shard 0/1): there is nothing to merge");
    EXPECT_EQ(refusal({}), "no shard logs to merge");
    std::vector<ShardInput> mixed = {in[0], shard(e, 1, 3)};
    EXPECT_EQ(refusal(mixed), "out/merge.shard0of4.log and out/merge.shard1of3.log are not shards of one experiment: "
                              "the shard count is '4' in out/merge.shard0of4.log but '3' in out/merge.shard1of3.log");
    std::vector<ShardInput> bad = in;
    bad[2].experiment.properties["shard STRING"] = "2 of 4";
    EXPECT_EQ(refusal(bad),
              "out/merge.shard2of4.log: experiment property 'shard STRING' is '2 of 4', expected K/N with 0 <= K < N");
    bad[2].experiment.properties.erase("shard STRING");
    EXPECT_NE(refusal(bad).find("out/merge.shard2of4.log: no experiment property 'shard STRING'"), std::string::npos);
}

TEST(LogMerge, ShardsOfOtherExperimentsOrConfigsAreRefused)
{
    const Experiment e = whole();
    auto withChange = [&](auto change) {
        std::vector<ShardInput> in = shards(e, 2);
        change(in[1].experiment);
        return refusal(in);
    };
    const std::string prefix =
        "out/merge.shard0of2.log and out/merge.shard1of2.log are not shards of one experiment: ";
    EXPECT_EQ(withChange([](Experiment &x) { x.properties[kConfigHashProperty] = configHash("[problem]\nx = 1\n"); }),
              prefix + "property 'config hash STRING' is '" + configHash("[problem]\n") +
                  "' in out/merge.shard0of2.log but '" + configHash("[problem]\nx = 1\n") +
                  "' in out/merge.shard1of2.log");
    EXPECT_EQ(withChange([](Experiment &x) { x.properties.erase(kConfigHashProperty); }),
              prefix + "property 'config hash STRING' is '" + configHash("[problem]\n") +
                  "' in out/merge.shard0of2.log but '(absent)' in out/merge.shard1of2.log");
    EXPECT_EQ(withChange([](Experiment &x) { x.name = "other"; }),
              prefix + "the experiment name is 'merge' in out/merge.shard0of2.log but 'other' in out/merge.shard1of2.log");
    EXPECT_EQ(withChange([](Experiment &x) { x.seed = 8; }),
              prefix + "the seed is '7' in out/merge.shard0of2.log but '8' in out/merge.shard1of2.log");
    EXPECT_EQ(withChange([](Experiment &x) { x.timeLimit = 0.5; }),
              prefix + "the time limit is '0.2' in out/merge.shard0of2.log but '0.5' in out/merge.shard1of2.log");
    EXPECT_EQ(withChange([](Experiment &x) { x.runCount = 6; }),
              prefix + "the run count is '5' in out/merge.shard0of2.log but '6' in out/merge.shard1of2.log");
    EXPECT_NE(withChange([](Experiment &x) { x.planners.pop_back(); }).find(prefix + "the planner list is"),
              std::string::npos);
    // Timings and the host may differ: they merge; so may the config's path when both
    // shards have the config's hash (but not without it).
    EXPECT_EQ(withChange([](Experiment &x) { x.host = "elsewhere"; }), "");
    EXPECT_EQ(withChange([](Experiment &x) { x.properties["config STRING"] = "/abs/x.cfg"; }), "");
    std::vector<ShardInput> unhashed = shards(e, 2);
    for (auto &s : unhashed)
        s.experiment.properties.erase(kConfigHashProperty);
    unhashed[1].experiment.properties["config STRING"] = "/abs/x.cfg";
    EXPECT_EQ(refusal(unhashed), prefix + "property 'config STRING' is 'x.cfg' in out/merge.shard0of2.log but "
                                          "'/abs/x.cfg' in out/merge.shard1of2.log");
}

TEST(LogMerge, ShardsWhoseRunsAreNotTheirShardsAreRefused)
{
    const Experiment e = whole();
    std::vector<ShardInput> in = shards(e, 2);
    // Shard 1 holds runs 1, 3 of planner 0; a changed seed is named with the run it should be.
    in[1].experiment.planners[0].runs[1]["seed INTEGER"] = "12";
    EXPECT_EQ(refusal(in), "out/merge.shard1of2.log: planner geometric_RRT[analytical] run 2 of the shard has seed '12', "
                           "but run 3 of the experiment, which shard 1/2 holds there, has seed " +
                               std::to_string(runSeed(7, "geometric_RRT[analytical]", 3)));
    in = shards(e, 2);
    in[0].experiment.planners[2].runs.pop_back();  // control_SST has no progress data
    EXPECT_NE(refusal(in).find("out/merge.shard0of2.log: planner control_SST[sampled] holds 2 runs"), std::string::npos);
    in = shards(e, 2);
    in[0].experiment.planners[2].runs.push_back(in[0].experiment.planners[2].runs.back());
    EXPECT_EQ(refusal(in), "out/merge.shard0of2.log: planner control_SST[sampled] holds 4 runs, shard 0/2 of 5 runs "
                           "per planner holds 3");
    // Progress data of some runs only, or of one shard only.
    in = shards(e, 2);
    in[1].experiment.planners[0].progress.pop_back();
    EXPECT_EQ(refusal(in), "out/merge.shard1of2.log: planner geometric_RRT[analytical] has progress data of 1 runs but 2 runs");
    in = shards(e, 2);
    in[1].experiment.planners[0].progress.clear();
    in[1].experiment.planners[0].progressProperties.clear();
    EXPECT_EQ(refusal(in), "out/merge.shard1of2.log: planner geometric_RRT[analytical] has no progress data, other shards have");
}

TEST(LogMerge, ConfigHashIsFnv1a64OfTheBytes)
{
    EXPECT_EQ(configHash(""), "fnv1a64:cbf29ce484222325");
    EXPECT_EQ(configHash("a"), "fnv1a64:af63dc4c8601ec8c");
    EXPECT_NE(configHash("[problem]\n"), configHash("[problem] \n"));
}

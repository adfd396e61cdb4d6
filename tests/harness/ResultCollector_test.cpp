// SPDX-License-Identifier: BSD-3-Clause
// Child outcomes into the log: a complete record is a run; a truncated or corrupt message,
// a signal, a kill and a run's own error are crashed runs with their reason, never half-read;
// each run's memory, CPU time, console and mem_limit stop are recorded; the progress lines.

#include "harness/ProblemBuilder.h"
#include "harness/ResultCollector.h"
#include "harness/Variants.h"

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>

namespace
{
    using namespace kinosteer::harness;

    const char *kConfig = R"([problem]
system = dubins
world.primitives = box 0 -4 1 4
robot.footprint = box 1.0 0.5 0.3
start.x = -5
start.y = 0
start.theta = 0
goal.x = 5
goal.y = 0
goal.theta = 0
volume.min.x = -8
volume.min.y = -7
volume.max.x = 8
volume.max.y = 7

[benchmark]
time_limit = 2
run_count = 6
connections = analytical

[planner]
rrt =
)";

    bool contains(const std::string &s, const std::string &part) { return s.find(part) != std::string::npos; }

    ChildOutcome exitedWith(std::string bytes, int code = 0)
    {
        ChildOutcome o;
        o.bytes = std::move(bytes);
        o.exited = true;
        o.exitCode = code;
        o.wallTime = 0.5;
        return o;
    }
}  // namespace

TEST(ResultCollector, ChildOutcomesBecomeRunsOrCrashedRuns)
{
    const IniConfig cfg = IniConfig::parse(kConfig, "collector.cfg");
    std::vector<std::string> warnings;
    const Problem pb = buildProblem(cfg, ProblemOverrides{}, warnings);
    const std::vector<PreparedVariant> variants = prepareVariants(pb, warnings);
    ASSERT_EQ(variants[0].variant.label, "geometric_RRT[analytical]");
    BenchmarkResult result;
    ResultCollector collector(pb, variants, result);
    collector.describeExperiment("0/1");

    RunRecord good;
    good.ok = true;
    good.solved = true;
    good.solveTime = 0.25;
    good.pathLength = 11.0;
    good.cost = 11.0;
    good.poses = {{-5, 0, 0}, {5, 0, 0}};
    good.props = {{"time REAL", "0.25"}, {"solved BOOLEAN", "1"}, {"path length REAL", "11"}};
    good.params = {{"range", "0"}};
    const std::string bytes = serialize(good);
    RunRecord failed;
    failed.error = "ran out of memory";

    collector.addOutcome(0, 5, exitedWith(bytes));                               // run 5: fine
    collector.addOutcome(0, 1, exitedWith(bytes.substr(0, bytes.size() / 2)));    // truncated
    std::string flipped = bytes;
    flipped[bytes.size() / 2] ^= 0x01;
    collector.addOutcome(0, 2, exitedWith(flipped));                             // corrupt
    ChildOutcome aborted;
    aborted.signal = SIGABRT;
    collector.addOutcome(0, 3, aborted);
    ChildOutcome killed;
    killed.killed = true;
    collector.addOutcome(0, 4, killed);
    collector.addOutcome(0, 0, exitedWith(serialize(failed)));
    collector.finish(3.0);

    const PlannerRecord &rec = result.experiment.planners.at(0);
    ASSERT_EQ(rec.runs.size(), 6u);
    for (int run = 0; run < 5; ++run)
    {
        SCOPED_TRACE(run);
        EXPECT_EQ(rec.runs[run].at("crashed BOOLEAN"), "1");
        EXPECT_EQ(rec.runs[run].at("solved BOOLEAN"), "0");
        EXPECT_EQ(rec.runs[run].at("status ENUM"), "7");  // OMPL's PlannerStatus::CRASH
        EXPECT_EQ(rec.runs[run].at("time REAL"), "2");     // the time limit
        EXPECT_EQ(rec.runs[run].count("path length REAL"), 0u);  // nothing of a half-read message
    }
    EXPECT_EQ(rec.runs[5].at("crashed BOOLEAN"), "0");
    EXPECT_EQ(rec.runs[5].at("path length REAL"), "11");
    EXPECT_EQ(rec.runs[5].at("seed INTEGER"), std::to_string(runSeed(pb.seed, "geometric_RRT[analytical]", 5)));
    EXPECT_EQ(rec.common.at("range"), "0");  // the parameters of the completed run
    ASSERT_EQ(result.paths.size(), 1u);
    EXPECT_EQ(result.paths[0].run, 5u);
    EXPECT_EQ(result.plannerTime, 0.25);

    auto warned = [&](const std::string &part) {
        for (const auto &w : result.warnings)
            if (contains(w, part))
                return true;
        return false;
    };
    EXPECT_TRUE(warned("geometric_RRT[analytical] run 0 failed: ran out of memory"));
    EXPECT_TRUE(warned("run 1 sent a corrupt result (run record of"));
    EXPECT_TRUE(warned("run 2 sent a corrupt result (run record checksum mismatch"));
    EXPECT_TRUE(warned("run 3 died of signal Aborted"));
    EXPECT_TRUE(warned("run 4 exceeded its time limit and was stopped"));
}

TEST(ResultCollector, MemoryCpuTimeConsoleAndTheMemoryLimitOfEachRun)
{
    std::string text = kConfig;
    text.replace(text.find("time_limit = 2"), 14, "time_limit = 2\nmem_limit = 100");
    const IniConfig cfg = IniConfig::parse(text, "collector.cfg");
    std::vector<std::string> warnings;
    const Problem pb = buildProblem(cfg, ProblemOverrides{}, warnings);
    const std::vector<PreparedVariant> variants = prepareVariants(pb, warnings);
    BenchmarkResult result;
    ResultCollector collector(pb, variants, result);
    collector.describeExperiment("0/1");

    RunRecord stopped;  // solve() stopped at mem_limit: the planner's status stands
    stopped.ok = true;
    stopped.props = {{"time REAL", "0.7"}, {"status ENUM", "4"}, {"solved BOOLEAN", "0"}, {"memory REAL", "131"}};
    stopped.memoryExceeded = true;
    stopped.residentAtStart = 30.0;
    stopped.residentAtStop = 131.04;
    stopped.console = {{ompl::msg::LOG_INFO, "RRT: Created 5 states"}, {ompl::msg::LOG_WARN, "a\twarning"}};
    stopped.consoleDropped = 3;
    stopped.warnings = 4;
    stopped.errors = 1;
    ChildOutcome o = exitedWith(serialize(stopped));
    o.peakResidentMB = 140.5;
    o.cpuTime = 0.625;
    collector.addOutcome(0, 0, o);

    RunRecord quiet;
    quiet.ok = true;
    quiet.props = {{"time REAL", "0.1"}, {"status ENUM", "6"}, {"solved BOOLEAN", "1"}};
    collector.addOutcome(0, 1, exitedWith(serialize(quiet)));

    ChildOutcome memKilled;  // killed by the parent, far past the limit
    memKilled.memoryKilled = true;
    memKilled.residentAtKill = 412.34;
    memKilled.signal = SIGKILL;
    memKilled.peakResidentMB = 412.5;
    memKilled.cpuTime = 1.5;
    collector.addOutcome(0, 2, memKilled);
    collector.finish(2.0);

    const PlannerRecord &rec = result.experiment.planners.at(0);
    ASSERT_EQ(rec.runs.size(), 3u);
    const auto &r0 = rec.runs[0];
    EXPECT_EQ(r0.at("status ENUM"), "4");  // TIMEOUT, as the planner returned it
    EXPECT_EQ(r0.at("crashed BOOLEAN"), "0");
    EXPECT_EQ(r0.at("memory exceeded BOOLEAN"), "1");
    EXPECT_EQ(r0.at("memory REAL"), "131");  // OMPL's, from the run
    EXPECT_EQ(r0.at("peak memory REAL"), "140.5");  // wait4's
    EXPECT_EQ(r0.at("cpu time REAL"), "0.625");
    EXPECT_EQ(r0.at("ompl warnings INTEGER"), "4");
    EXPECT_EQ(r0.at("ompl errors INTEGER"), "1");
    EXPECT_EQ(rec.runs[1].at("memory exceeded BOOLEAN"), "0");
    EXPECT_EQ(rec.runs[1].at("ompl warnings INTEGER"), "0");
    const auto &r2 = rec.runs[2];
    EXPECT_EQ(r2.at("status ENUM"), "7");  // no result came back: CRASH
    EXPECT_EQ(r2.at("crashed BOOLEAN"), "1");
    EXPECT_EQ(r2.at("peak memory REAL"), "412.5");
    EXPECT_EQ(r2.at("cpu time REAL"), "1.5");

    auto warned = [&](const std::string &part) {
        for (const auto &w : result.warnings)
            if (contains(w, part))
                return true;
        return false;
    };
    EXPECT_TRUE(warned("geometric_RRT[analytical] run 0 was stopped at mem_limit = 100 MB (resident 131 MB, from 30 MB "
                       "at its start)"));
    EXPECT_TRUE(warned("geometric_RRT[analytical] run 2 was killed: resident memory 412.3 MB, far past mem_limit = "
                       "100 MB"));
    EXPECT_FALSE(warned("run 1"));

    // Only the run with messages is in the console sidecar.
    ASSERT_EQ(result.console.size(), 1u);
    EXPECT_EQ(result.console[0].planner, "geometric_RRT[analytical]");
    EXPECT_EQ(result.console[0].run, 0u);
    EXPECT_EQ(result.console[0].messages, stopped.console);
    EXPECT_EQ(result.console[0].dropped, 3u);
}

TEST(Progress, DurationsEtaAndTheLines)
{
    EXPECT_EQ(formatDuration(0.0), "0 s");
    EXPECT_EQ(formatDuration(12.4), "12 s");
    EXPECT_EQ(formatDuration(59.6), "1m00s");
    EXPECT_EQ(formatDuration(130.0), "2m10s");
    EXPECT_EQ(formatDuration(3725.0), "1h02m");
    EXPECT_EQ(formatDuration(-1.0), "?");
    EXPECT_EQ(formatDuration(NAN), "?");

    ProgressState st;
    st.total = 40;
    st.jobs = 2;
    EXPECT_LT(remainingSeconds(st), 0.0);  // nothing finished: unknown
    st.done = 3;
    st.meanRunTime = 7.0;
    EXPECT_DOUBLE_EQ(remainingSeconds(st), 37 * 7.0 / 2);
    st.done = 39;  // one left: one child runs it
    EXPECT_DOUBLE_EQ(remainingSeconds(st), 7.0);
    st.done = 40;
    EXPECT_EQ(remainingSeconds(st), 0.0);

    st.done = 3;
    st.elapsed = 12.2;
    st.meanRunTime = 7.0;
    st.finished = "geometric_RRT[analytical] #1";
    st.running = {"geometric_RRT[analytical] #3", "control_KPIECE1[sampled] #0"};
    EXPECT_EQ(progressLine(st), "run 3/40 geometric_RRT[analytical] #1, elapsed 12 s, ETA 2m10s");
    EXPECT_EQ(progressTerminalLine(st, 200),
              "\r[3/40] elapsed 12 s, ETA 2m10s, running geometric_RRT[analytical] #3, control_KPIECE1[sampled] "
              "#0\033[K");
    // Cut to the terminal's width (one column spare: no wrap).
    const std::string cut = progressTerminalLine(st, 40);
    EXPECT_EQ(cut, "\r[3/40] elapsed 12 s, ETA 2m10s, runn...\033[K");
    EXPECT_EQ(cut.size() - 1 - 3, 39u);
    st.done = 0;
    st.meanRunTime = 0.0;
    st.running.clear();
    EXPECT_EQ(progressTerminalLine(st, 80), "\r[0/40] elapsed 12 s, ETA ?\033[K");
}

// SPDX-License-Identifier: BSD-3-Clause
// Child outcomes into the log: a complete record is a run; a truncated or corrupt message,
// a signal, a kill and a run's own error are crashed runs with their reason, never half-read.

#include "harness/ProblemBuilder.h"
#include "harness/ResultCollector.h"
#include "harness/Variants.h"

#include <gtest/gtest.h>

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

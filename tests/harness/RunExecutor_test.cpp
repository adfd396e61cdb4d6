// SPDX-License-Identifier: BSD-3-Clause
// One real planner run in this process (no fork): the record holds what the log needs (OMPL's
// console messages and memory too), and survives its wire form; mem_limit stops solve() on
// resident memory as OMPL's Benchmark does.

#include "harness/ProblemBuilder.h"
#include "harness/RunExecutor.h"
#include "harness/RunSupport.h"
#include "harness/Variants.h"

#include <ompl/base/PlannerStatus.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
    using namespace kinosteer::harness;

    /// A wall with a wide gap; the dubins car; geometric and control RRT.
    const char *kConfig = R"([problem]
name = executor
system = dubins
turningradius = 1.0
world.primitives = box 0 -4 1 4
robot.footprint = box 1.0 0.5 0.3
start.x = -5
start.y = 0
start.theta = 0
goal.x = 5
goal.y = 0
goal.theta = 0
goal_tolerance = 0.1
volume.min.x = -8
volume.min.y = -7
volume.max.x = 8
volume.max.y = 7

[benchmark]
time_limit = 20
run_count = 1
seed = 3

[planner]
rrt =
rrt.range = 3
)";

    const PreparedVariant &variantNamed(const std::vector<PreparedVariant> &variants, const std::string &label)
    {
        for (const auto &v : variants)
            if (v.variant.label == label)
                return v;
        throw std::runtime_error("no variant " + label);
    }
}  // namespace

TEST(RunExecutor, OneGeometricRunInProcess)
{
    const IniConfig cfg = IniConfig::parse(kConfig, "executor.cfg");
    std::vector<std::string> warnings;
    const Problem pb = buildProblem(cfg, ProblemOverrides{}, warnings);
    const std::vector<PreparedVariant> variants = prepareVariants(pb, warnings);
    const PreparedVariant &rrt = variantNamed(variants, "geometric_RRT[analytical]");

    RunExecutor executor(pb, rrt, 12345);
    const RunRecord r = executor.run();
    ASSERT_TRUE(r.ok);
    ASSERT_TRUE(r.solved) << "RRT did not solve an open problem in 20 s";
    EXPECT_EQ(r.props.at("solved BOOLEAN"), "1");
    EXPECT_EQ(r.props.at("seed INTEGER"), "12345");
    EXPECT_EQ(r.props.at("correct solution BOOLEAN"), "1");
    EXPECT_GT(std::stol(r.props.at("collision checks INTEGER")), 0);
    EXPECT_GE(r.solveTime, 0.0);
    EXPECT_EQ(r.params.at("range"), "3");  // the config's parameter, after setup
    // The densified path: from the start to within the goal tolerance, at least as long as
    // the straight line, its cost the steering length (objective = length).
    ASSERT_GE(r.poses.size(), 200u);
    EXPECT_NEAR(r.poses.front()[0], -5.0, 1e-9);
    EXPECT_NEAR(r.poses.front()[1], 0.0, 1e-9);
    EXPECT_LE(std::hypot(r.poses.back()[0] - 5.0, r.poses.back()[1]), 0.1 + 1e-9);
    EXPECT_GE(r.pathLength, 10.0 - 0.1);
    EXPECT_TRUE(std::isfinite(r.cost));
    EXPECT_GE(r.cost, 10.0 - 0.1);
    EXPECT_NEAR(std::stod(r.props.at("path length REAL")), r.pathLength, 1e-9 * r.pathLength);
    // Progress rows have one value per progress property; the last is the end of the run.
    ASSERT_FALSE(r.progress.empty());
    for (const auto &row : r.progress)
        EXPECT_EQ(row.size(), rrt.progressNames.size());
    EXPECT_TRUE(r.savedPath.empty());  // save_paths = none
    // OMPL's console, kept instead of printed: RRT reports the states it created.
    bool created = false;
    for (const auto &m : r.console)
        created = created || (m.level == ompl::msg::LOG_INFO && m.text.find("Created") != std::string::npos);
    EXPECT_TRUE(created) << r.console.size() << " messages";
    EXPECT_EQ(r.consoleDropped, 0u);
    EXPECT_EQ(r.errors, 0u);
    // OMPL's "memory REAL": this process's resident memory after solve() (MB, not a delta).
    EXPECT_GT(std::stod(r.props.at("memory REAL")), 1.0);
    EXPECT_LE(std::stod(r.props.at("memory REAL")), peakResidentMB() + 1.0);
    EXPECT_FALSE(r.memoryExceeded);

    const RunRecord back = deserialize(serialize(r));
    EXPECT_EQ(back.props, r.props);
    EXPECT_EQ(back.progress, r.progress);
    EXPECT_EQ(back.poses, r.poses);
    EXPECT_EQ(back.params, r.params);
    EXPECT_EQ(back.pathLength, r.pathLength);
    EXPECT_EQ(back.cost, r.cost);
}

TEST(RunExecutor, OneControlRunInProcess)
{
    const IniConfig cfg = IniConfig::parse(kConfig, "executor.cfg");
    std::vector<std::string> warnings;
    const Problem pb = buildProblem(cfg, ProblemOverrides{}, warnings);
    const std::vector<PreparedVariant> variants = prepareVariants(pb, warnings);
    const PreparedVariant &rrt = variantNamed(variants, "control_RRT[steered]");
    RunExecutor executor(pb, rrt, 7);
    const RunRecord r = executor.run();
    ASSERT_TRUE(r.ok);
    ASSERT_TRUE(r.solved) << "steered control RRT did not solve an open problem in 20 s";
    EXPECT_FALSE(r.poses.empty());
    EXPECT_TRUE(std::isfinite(r.cost));
    EXPECT_GT(r.cost, 0.0);  // measured along the propagated states (OMPL's PathControl::cost is 0)
    EXPECT_TRUE(std::isfinite(std::stod(r.props.at("duration REAL"))));
}

TEST(RunExecutor, MemLimitStopsSolveOnResidentMemoryWithThePlannersStatus)
{
    if (!kEnforceMemoryLimit)
        GTEST_SKIP() << "sanitizer builds do not enforce mem_limit";
    // The goal is walled in: RRT grows its tree until something stops it. mem_limit = 4 MB
    // of resident memory above the run's start stops it long before the 60 s time limit.
    std::string text = kConfig;
    text.replace(text.find("world.primitives = box 0 -4 1 4"), 31,
                 "world.primitives = box 0 -4 1 4; box 5 1.5 3 0.4; box 5 -1.5 3 0.4; box 3.3 0 0.4 3.4; box 6.7 0 0.4 "
                 "3.4");
    text.replace(text.find("time_limit = 20"), 15, "time_limit = 60\nmem_limit = 4");
    const IniConfig cfg = IniConfig::parse(text, "walled.cfg");
    std::vector<std::string> warnings;
    const Problem pb = buildProblem(cfg, ProblemOverrides{}, warnings);
    ASSERT_EQ(pb.memLimit, 4.0);
    const std::vector<PreparedVariant> variants = prepareVariants(pb, warnings);
    RunExecutor executor(pb, variantNamed(variants, "geometric_RRT[analytical]"), 5);
    const RunRecord r = executor.run();
    ASSERT_TRUE(r.ok);
    EXPECT_FALSE(r.solved);
    EXPECT_TRUE(r.memoryExceeded);
    EXPECT_LT(r.solveTime, 50.0);
    EXPECT_GE(r.residentAtStop, r.residentAtStart + 4.0);
    // The planner's own status, as OMPL's Benchmark records it (not a crash).
    const int status = std::stoi(r.props.at("status ENUM"));
    EXPECT_TRUE(status == ompl::base::PlannerStatus::TIMEOUT || status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION)
        << status;
    EXPECT_GE(std::stod(r.props.at("memory REAL")), r.residentAtStart + 4.0);
}

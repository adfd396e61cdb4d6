// SPDX-License-Identifier: BSD-3-Clause
// The [planner] section read by OMPL.app's rules (BenchmarkOptions::readOptions).
#include <gtest/gtest.h>

#include "harness/PlannerConfig.h"
#include "harness/Planners.h"

using namespace kinosteer::harness;

namespace
{
    PlannerSection read(const std::string &text, bool strict = false)
    {
        return readPlannerSection(IniConfig::parse("[planner]\n" + text, "p.cfg"), knownPlanners(), strict);
    }

    std::string param(const PlannerInstance &p, const std::string &key)
    {
        std::string v = "<unset>";
        for (const auto &s : p.params)
            if (s.key == key)
                v = s.value;  // the last one wins
        return v;
    }
}  // namespace

// OMPL.app's example_complex.cfg, [planner] section: three RRTConnect instances (range 50,
// then 100, then 200) and two KPIECE instances with their own problem overrides.
TEST(PlannerConfig, OmplAppExampleComplex)
{
    const PlannerSection s = read("rrtconnect.range=50\n"
                                  "rrtconnect=\n"
                                  "rrtconnect.range=100\n"
                                  "rrtconnect=\n"
                                  "rrtconnect.range=200\n"
                                  "kpiece=\n"
                                  "problem.longest_valid_segment_fraction = 0.2\n"
                                  "kpiece=\n"
                                  "problem.projection.cellsize_factor = 4.0\n");
    ASSERT_EQ(s.instances.size(), 5u);
    EXPECT_EQ(s.instances[0].planner, "rrtconnect");
    EXPECT_EQ(param(s.instances[0], "range"), "50");
    EXPECT_EQ(param(s.instances[1], "range"), "100");
    EXPECT_EQ(param(s.instances[2], "range"), "200");
    EXPECT_EQ(s.instances[0].where, "p.cfg:2");  // created by its parameter line
    EXPECT_EQ(s.instances[3].planner, "kpiece");
    ASSERT_EQ(s.instances[3].context.size(), 1u);
    EXPECT_EQ(s.instances[3].context[0].key, "longest_valid_segment_fraction");
    EXPECT_EQ(s.instances[3].context[0].value, "0.2");
    ASSERT_EQ(s.instances[4].context.size(), 1u);
    EXPECT_EQ(s.instances[4].context[0].key, "projection.cellsize_factor");
    EXPECT_TRUE(s.warnings.empty());
}

TEST(PlannerConfig, RenamesCaseAndPendingOverrides)
{
    const PlannerSection s = read("problem.objective.threshold = 3\n"
                                  "RRTstar =\n"
                                  "rrtstar.name = RRT*prune\n"
                                  "rrtstar.range = 2 # inline comment\n"
                                  "rrt.range = 1\n"
                                  "rrtstar.goal_bias = 0.1\n"
                                  "problem.objective = length\n");
    ASSERT_EQ(s.instances.size(), 2u);
    EXPECT_EQ(s.instances[0].planner, "rrtstar");  // names are lower-cased, as OMPL.app does
    EXPECT_EQ(s.instances[0].name, "RRT*prune");
    EXPECT_EQ(param(s.instances[0], "range"), "2");
    EXPECT_EQ(param(s.instances[0], "goal_bias"), "0.1");  // the last instance of rrtstar, not of rrt
    EXPECT_EQ(param(s.instances[0], "name"), "<unset>");     // a rename is no parameter
    ASSERT_EQ(s.instances[0].context.size(), 1u);            // written before any planner: for the next one
    EXPECT_EQ(s.instances[0].context[0].key, "objective.threshold");
    EXPECT_EQ(s.instances[1].planner, "rrt");
    EXPECT_TRUE(s.instances[1].context.empty());
    ASSERT_EQ(s.objectives.size(), 1u);
    EXPECT_EQ(s.objectives[0].value, "length");
}

TEST(PlannerConfig, UnknownNamesAreSkippedOrStrictErrors)
{
    const PlannerSection s = read("aps =\nrrt =\nkpeice.range = 3\naps.name = APS4\naps.num_planners = 4\n");
    ASSERT_EQ(s.instances.size(), 1u);
    ASSERT_EQ(s.warnings.size(), 2u);
    EXPECT_EQ(s.warnings[0], "p.cfg:2: unknown planner 'aps' (the nearest known planner is 'anytimepathshortening'): "
                             "skipped, as ompl_benchmark skips it (also on line 5, 6)");
    EXPECT_EQ(s.warnings[1], "p.cfg:4: unknown planner 'kpeice' (the nearest known planner is 'kpiece'): skipped, "
                             "as ompl_benchmark skips it");
    try
    {
        read("rrt =\nlazzyprm =\n", true);
        FAIL() << "no error with strict";
    }
    catch (const ConfigError &e)
    {
        EXPECT_STREQ(e.what(), "p.cfg:3: unknown planner 'lazzyprm' (the nearest known planner is 'lazyprm')");
    }
    EXPECT_EQ(nearestPlanner("RRT#"), "rrtsharp");
    EXPECT_EQ(nearestPlanner("SPARStwo"), "spars2");
    EXPECT_EQ(nearestPlanner("kpiece1"), "kpiece");
    try
    {
        read("", true);
    }
    catch (const ConfigError &)
    {
        ADD_FAILURE() << "an empty section is no error here";
    }
    EXPECT_THROW(read("rrt. = 1\n"), ConfigError);
    EXPECT_THROW(read("rrt.name =\n"), ConfigError);
}

TEST(PlannerConfig, EveryOmplAppNameIsKnown)
{
    // CFGBenchmark::allocPlanner of OMPL.app, geometric and control.
    for (const char *n : {"rrt", "est", "kpiece", "pdst", "sst", "sycloprrt", "syclopest", "rrtconnect", "lazyrrt",
                          "rrtstar", "lbtrrt", "lazylbtrrt", "trrt", "rrtxstatic", "bitstar", "abitstar", "aitstar",
                          "biest", "projest", "sbl", "bkpiece", "lbkpiece", "prm", "lazyprm", "prmstar",
                          "lazyprmstar", "spars", "spars2", "stride", "fmt", "bfmt", "anytimepathshortening",
                          "cforest"})
    {
        const auto &app = omplAppPlanners();
        EXPECT_NE(std::find(app.begin(), app.end(), n), app.end()) << n;
        EXPECT_FALSE(plannerVariants(n, ConnectionMode::Analytical).empty() &&
                     plannerVariants(n, ConnectionMode::Sampled).empty())
            << n;
    }
    EXPECT_EQ(omplAppPlanners().size(), 33u);
    EXPECT_EQ(knownPlanners().size(), 37u);
}

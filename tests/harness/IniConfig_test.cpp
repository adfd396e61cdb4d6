// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "harness/IniConfig.h"

using namespace kinosteer::harness;

namespace
{
    std::string omplappDir()
    {
        const char *p = std::getenv("KINOSTEER_RESOURCE_PATH");
        return p ? p : "../shared/data/omplapp";
    }

    template <class F>
    std::string errorOf(F f)
    {
        try
        {
            f();
        }
        catch (const ConfigError &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(IniConfig, ReadsOmplAppConfigs)
{
    for (const char *name : {"Maze_planar.cfg", "BugTrap_planar.cfg", "Maze_kcar.cfg", "RandomPolygons_planar.cfg",
                             "BugTrap_dcar.cfg"})
    {
        const IniConfig cfg = IniConfig::load(omplappDir() + "/" + name);
        EXPECT_TRUE(cfg.hasSection("problem")) << name;
        EXPECT_TRUE(cfg.hasSection("benchmark")) << name;
        EXPECT_TRUE(cfg.hasSection("planner")) << name;
        EXPECT_FALSE(cfg.requireString("problem", "world").empty());
        EXPECT_GT(cfg.requireNumber("benchmark", "time_limit"), 0.0);
        EXPECT_GT(cfg.integer("benchmark", "run_count", 0), 0);
        EXPECT_EQ(cfg.directory(), omplappDir());
    }
    const IniConfig maze = IniConfig::load(omplappDir() + "/Maze_planar.cfg");
    EXPECT_DOUBLE_EQ(maze.requireNumber("problem", "goal.theta"), 0.802851455917);
    EXPECT_DOUBLE_EQ(maze.requireNumber("problem", "volume.min.x"), -55.0);
    EXPECT_EQ(maze.section("planner").size(), 7u);
    EXPECT_EQ(maze.section("planner").front()->key, "est");
    EXPECT_EQ(maze.section("planner").front()->value, "");
}

TEST(IniConfig, ErrorsNameFileAndLine)
{
    EXPECT_EQ(errorOf([] { IniConfig::parse("[problem]\nname = x\nstart.x = 1O\n", "a.cfg").requireNumber("problem", "start.x"); }),
              "a.cfg:3: key 'start.x': '1O' is not a number");
    EXPECT_EQ(errorOf([] { IniConfig::parse("[problem]\nstart.x = nan\n", "a.cfg").requireNumber("problem", "start.x"); }),
              "a.cfg:2: key 'start.x': 'nan' is not finite");
    EXPECT_EQ(errorOf([] { IniConfig::parse("[problem]\nthis is no key\n", "b.cfg"); }),
              "b.cfg:2: expected 'key = value', got 'this is no key'");
    EXPECT_EQ(errorOf([] { IniConfig::parse("start.x = 1\n", "c.cfg"); }), "c.cfg:1: key outside of any [section]");
    EXPECT_EQ(errorOf([] { IniConfig::parse("[problem\n", "d.cfg"); }), "d.cfg:1: malformed section header '[problem'");
    EXPECT_EQ(errorOf([] { IniConfig::parse("[p]\na=1\n# c\na = 2\n", "e.cfg"); }),
              "e.cfg:4: key 'a' already given on line 2");
    EXPECT_EQ(errorOf([] { IniConfig::parse("[p]\n[p]\n", "f.cfg"); }), "f.cfg:2: section [p] given twice (first on line 1)");
    EXPECT_EQ(errorOf([] { IniConfig::parse("[benchmark]\n", "g.cfg").requireNumber("benchmark", "time_limit"); }),
              "g.cfg: missing key 'time_limit' in [benchmark]");
    EXPECT_EQ(errorOf([] { IniConfig::parse("[b]\nrun_count = 2.5\n", "h.cfg").integer("b", "run_count", 1); }),
              "h.cfg:2: key 'run_count': '2.5' is not a whole number in [0, 1000000000]");
    // A value past the range names it (rather than wrapping or saturating).
    EXPECT_EQ(errorOf([] { IniConfig::parse("[b]\nseed = 4294967296\n", "h.cfg").integer("b", "seed", 1); }),
              "h.cfg:2: key 'seed': '4294967296' is not a whole number in [0, 1000000000]");
    EXPECT_EQ(errorOf([] { IniConfig::parse("[b]\nx = 1e400\n", "h.cfg").requireNumber("b", "x"); }),
              "h.cfg:2: key 'x': '1e400' is not a number");
    EXPECT_EQ(errorOf([] { IniConfig::load("/nonexistent/x.cfg"); }).rfind("/nonexistent/x.cfg: cannot open", 0), 0u);
}

TEST(IniConfig, UnknownKeysSuggestTheNearest)
{
    const IniConfig cfg = IniConfig::parse("[problem]\nstart.x = 1\nstrat.y = 2\nturningradius = 3\n", "k.cfg");
    cfg.requireNumber("problem", "start.x");
    cfg.use("problem", "turningradius");
    const std::vector<std::string> known = {"start.x", "start.y", "start.theta", "turningradius"};
    EXPECT_EQ(errorOf([&] { cfg.rejectUnused("problem", known); }),
              "k.cfg:3: unknown key 'strat.y' in [problem] (did you mean 'start.y'?)");
    const IniConfig far = IniConfig::parse("[problem]\nzzzzzz = 1\n", "z.cfg");
    EXPECT_EQ(errorOf([&] { far.rejectUnused("problem", known); }), "z.cfg:2: unknown key 'zzzzzz' in [problem]");
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(editDistance("", "abc"), 3u);
    EXPECT_EQ(*nearest("rrt.rang", {"rrt.range", "rrt.goal_bias"}), "rrt.range");
}

TEST(IniConfig, CommentsBlanksAndBooleans)
{
    const IniConfig cfg = IniConfig::parse("; top\n\n[benchmark]\n  save_paths = TRUE  \n# x\nquiet=off\n", "c.cfg");
    EXPECT_TRUE(cfg.boolean("benchmark", "save_paths", false));
    EXPECT_FALSE(cfg.boolean("benchmark", "quiet", true));
    EXPECT_TRUE(cfg.boolean("benchmark", "absent", true));
    EXPECT_EQ(errorOf([] { IniConfig::parse("[b]\nx = maybe\n", "b.cfg").boolean("b", "x", false); }),
              "b.cfg:2: key 'x': 'maybe' is not true/false");
}

TEST(IniConfig, FollowsBoostProgramOptionsRules)
{
    // '#' starts a comment anywhere on a line; spaces around keys and values are dropped.
    const IniConfig cfg = IniConfig::parse("[problem]\nstart.x = 1.5 # metres\n  name=a#b\n", "c.cfg");
    EXPECT_DOUBLE_EQ(cfg.requireNumber("problem", "start.x"), 1.5);
    EXPECT_EQ(cfg.requireString("problem", "name"), "a");
    // A UTF-8 byte order mark is not part of the first line.
    EXPECT_EQ(IniConfig::parse("\xEF\xBB\xBF[problem]\nname = m\n", "bom.cfg").requireString("problem", "name"), "m");
    // A NUL byte cuts nothing short silently.
    EXPECT_EQ(errorOf([] { IniConfig::parse(std::string("[b]\nx = 0.1\0zz\n", 16), "n.cfg"); }),
              "n.cfg:2: the line holds a NUL byte");
    // Only at the start of the file: a BOM elsewhere is text (here, not 'key = value').
    const IniConfig bom2 = IniConfig::parse("[problem]\n\xEF\xBB\xBFname = m\n", "bom2.cfg");
    EXPECT_FALSE(bom2.has("problem", "name"));
    EXPECT_TRUE(bom2.has("problem", "\xEF\xBB\xBFname"));
    // A NUL in a key, in a comment, or on the last line without a newline is refused too.
    EXPECT_EQ(errorOf([] { IniConfig::parse(std::string("[b]\n# c\0\n", 9), "n2.cfg"); }),
              "n2.cfg:2: the line holds a NUL byte");
    EXPECT_EQ(errorOf([] { IniConfig::parse(std::string("[b]\nx = 1\0", 10), "n3.cfg"); }),
              "n3.cfg:2: the line holds a NUL byte");
}

TEST(IniConfig, PlannerLinesRepeatOtherKeysDoNot)
{
    const IniConfig cfg = IniConfig::parse("[planner]\nrrt=\nrrt.range = 1\nrrt=\nrrt.range = 2\n", "p.cfg");
    ASSERT_EQ(cfg.section("planner").size(), 4u);
    EXPECT_EQ(cfg.section("planner")[3]->value, "2");
    EXPECT_EQ(errorOf([] { IniConfig::parse("[benchmark]\nrun_count = 1\nrun_count = 2\n", "r.cfg"); }),
              "r.cfg:3: key 'run_count' already given on line 2");
}

TEST(IniConfig, UnknownOrWronglyCasedSectionsAreErrors)
{
    const std::vector<std::string> known = {"problem", "benchmark", "planner"};
    EXPECT_EQ(errorOf([&] { IniConfig::parse("[problem]\n[Benchmark]\n", "s.cfg").rejectSectionsOtherThan(known); }),
              "s.cfg:2: unknown section [Benchmark] (section names are lower case: [benchmark]); the sections are "
              "[problem], [benchmark], [planner]");
    EXPECT_EQ(errorOf([&] { IniConfig::parse("[planer]\n", "t.cfg").rejectSectionsOtherThan(known); }),
              "t.cfg:1: unknown section [planer] (did you mean [planner]?); the sections are [problem], [benchmark], "
              "[planner]");
    EXPECT_EQ(errorOf([&] { IniConfig::parse("[problem]\n[planner]\n", "u.cfg").rejectSectionsOtherThan(known); }), "");
}

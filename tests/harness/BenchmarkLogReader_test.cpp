// SPDX-License-Identifier: BSD-3-Clause
// The log reader is the inverse of the writer: writer → reader → writer is byte-identical,
// the parsed experiment holds the written figures, and a malformed log is refused with
// FILE:LINE and what was expected. The drawing sidecar round-trips the same way.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "harness/BenchmarkLogReader.h"
#include "harness/Report.h"

using namespace kinosteer::harness;

namespace
{
    /// An experiment with what real logs hold: multi-line blocks, an empty block, runs
    /// that lack properties others have, non-finite values, progress samples.
    Experiment sample()
    {
        Experiment e;
        e.name = "reader_log";
        e.omplVersion = "1.5.2";
        e.host = "testhost";
        e.startTime = "2026-12-12T10:00:00";
        e.setup = "two planners\nsecond line\nwarning: refused geometric_PRM[analytical]: asymmetric";
        e.cpuInfo = "";
        e.seed = 4294967297ul;
        e.timeLimit = 0.1;  // not a short decimal in binary: %.17g must round-trip it
        e.memoryLimit = 0;
        e.runCount = 2;
        e.totalTime = 3.0 / 7.0;
        e.properties["steer mode STRING"] = "analytical";
        e.properties["config STRING"] = "/some/where/x.cfg";
        e.properties["empty STRING"] = "";
        for (const char *name : {"geometric_RRT[analytical]", "control_KPIECE1[sampled]"})
        {
            PlannerRecord p;
            p.name = name;
            p.common["range"] = "0";
            p.common["steer mode"] = "analytical";
            for (int r = 0; r < 2; ++r)
            {
                std::map<std::string, std::string> run;
                run["time REAL"] = r ? "0.123456789012345678" : "inf";
                run["solved BOOLEAN"] = r == 0 ? "1" : "0";
                if (r == 0)
                    run["path length REAL"] = "12.5";
                run["goal distance REAL"] = "nan";
                p.runs.push_back(run);
            }
            p.progressProperties = {"time REAL", "best cost REAL"};
            p.progress = {{{"0.1", "20"}, {"0.2", "15"}}, {}};
            e.planners.push_back(p);
        }
        PlannerRecord none;  // a planner without runs or progress
        none.name = "control_SST[sampled]";
        e.planners.push_back(none);
        return e;
    }

    std::string text(const Experiment &e)
    {
        std::ostringstream o;
        writeLog(o, e);
        return o.str();
    }

    Experiment parse(const std::string &log, const std::string &source = "t.log")
    {
        std::istringstream in(log);
        return readLog(in, source);
    }

    /// The message of the LogFormatError that parsing @p log throws ("" if none).
    std::string errorOf(const std::string &log)
    {
        try
        {
            parse(log);
        }
        catch (const LogFormatError &e)
        {
            return e.what();
        }
        return "";
    }

    /// @p log with its line @p line (1-based) replaced by @p with.
    std::string replaceLine(const std::string &log, int line, const std::string &with)
    {
        std::istringstream in(log);
        std::string out, l;
        for (int k = 1; std::getline(in, l); ++k)
            out += (k == line ? with : l) + "\n";
        return out;
    }

    int lineOf(const std::string &log, const std::string &exact)
    {
        std::istringstream in(log);
        std::string l;
        for (int k = 1; std::getline(in, l); ++k)
            if (l == exact)
                return k;
        return -1;
    }
}  // namespace

TEST(BenchmarkLogReader, RoundTripIsByteIdentical)
{
    const std::string once = text(sample());
    const Experiment back = parse(once);
    EXPECT_EQ(text(back), once);
    // And the figures are what was written.
    EXPECT_EQ(back.name, "reader_log");
    EXPECT_EQ(back.omplVersion, "1.5.2");
    EXPECT_EQ(back.seed, 4294967297ul);
    EXPECT_EQ(back.timeLimit, 0.1);
    EXPECT_EQ(back.totalTime, 3.0 / 7.0);
    EXPECT_EQ(back.runCount, 2u);
    EXPECT_EQ(back.setup, sample().setup + "\n");  // blocks keep the newline the log has
    EXPECT_EQ(back.cpuInfo, "");
    EXPECT_EQ(back.properties.at("config STRING"), "/some/where/x.cfg");
    EXPECT_EQ(back.properties.at("empty STRING"), "");
    ASSERT_EQ(back.planners.size(), 3u);
    const PlannerRecord &p = back.planners[0];
    EXPECT_EQ(p.name, "geometric_RRT[analytical]");
    EXPECT_EQ(p.common.at("steer mode"), "analytical");
    ASSERT_EQ(p.runs.size(), 2u);
    EXPECT_EQ(p.runs[0].at("path length REAL"), "12.5");
    EXPECT_EQ(p.runs[1].at("path length REAL"), "");  // the log leaves it empty
    EXPECT_EQ(p.runs[1].at("time REAL"), "0.123456789012345678");
    ASSERT_EQ(p.progress.size(), 2u);
    EXPECT_EQ(p.progress[0][1][1], "15");
    EXPECT_TRUE(p.progress[1].empty());
    EXPECT_TRUE(back.planners[2].runs.empty());
    // A second pass changes nothing either.
    EXPECT_EQ(text(parse(text(back))), once);
}

TEST(BenchmarkLogReader, SummariesOfTheReadLogAreThoseOfTheWrittenOne)
{
    const Experiment e = sample();
    const auto a = summarize(e), b = summarize(parse(text(e)));
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        EXPECT_EQ(a[i].name, b[i].name);
        EXPECT_EQ(a[i].solved, b[i].solved);
        EXPECT_EQ(a[i].runs, b[i].runs);
        EXPECT_EQ(a[i].lengths, b[i].lengths);
        EXPECT_TRUE(a[i].medianLength == b[i].medianLength ||
                    (std::isnan(a[i].medianLength) && std::isnan(b[i].medianLength)));
    }
}

TEST(BenchmarkLogReader, MalformedLogsNameFileLineAndWhatWasExpected)
{
    const std::string good = text(sample());
    EXPECT_EQ(errorOf(""), "t.log:1: expected 'OMPL version …', got the end of the file");
    EXPECT_EQ(errorOf(replaceLine(good, 1, "OMPL 1.5.2")), "t.log:1: expected 'OMPL version …', got 'OMPL 1.5.2'");
    const int seedLine = lineOf(good, "4294967297 is the random seed");
    ASSERT_GT(seedLine, 0);
    EXPECT_EQ(errorOf(replaceLine(good, seedLine, "x is the random seed")),
              "t.log:" + std::to_string(seedLine) +
                  ": expected 'N is the random seed' with a whole number N, got 'x is the random seed'");
    const int runsLine = lineOf(good, "nan; 12.5; 1; inf; ");
    ASSERT_GT(runsLine, 0);
    EXPECT_NE(errorOf(replaceLine(good, runsLine, "nan; 12.5; inf; ")).find("t.log:" + std::to_string(runsLine) +
                                                                           ": expected 4 run values each followed by '; '"),
              std::string::npos);
    // Truncated inside a block, and after a planner count that promises more.
    EXPECT_NE(errorOf("OMPL version 1\nExperiment x\n0 experiment properties\nRunning on h\nStarting at t\n<<<|\nabc\n")
                  .find("t.log:8: expected '|>>>' closing the setup block opened at line 6"),
              std::string::npos);
    const std::string cut = good.substr(0, good.rfind("control_SST[sampled]"));
    const std::string msg = errorOf(cut);
    EXPECT_NE(msg.find("expected a planner name, got the end of the file"), std::string::npos) << msg;
    // Trailing garbage.
    EXPECT_NE(errorOf(good + "more\n").find("expected the end of the log after 3 planners, got 'more'"),
              std::string::npos);
}

TEST(BenchmarkLogReader, MissingFileIsNamed)
{
    try
    {
        readLogFile("/nonexistent/dir/x.log");
        FAIL() << "no error";
    }
    catch (const LogFormatError &e)
    {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.log: cannot open benchmark log"), std::string::npos)
            << e.what();
    }
}

TEST(DrawingSidecar, RoundTripIsByteIdentical)
{
    DrawingSidecar s;
    s.drawing.bounds = {-8, -7, 8, 7};
    s.drawing.start = {-5, 0, 0.1};
    s.drawing.goal = {5, 0, 1.5707963267948966};
    s.drawing.polygons = {{{0, 0}, {1, 0}, {1, 1.0 / 3.0}}, {{2, 2}, {3, 2}, {3, 3}, {2, 3}}};
    s.drawing.circles = {{4, 4, 0.5}};
    s.warnings = {"refused geometric_PRM[analytical]: asymmetric"};
    RunPath p;
    p.planner = "geometric_RRT[analytical]";
    p.run = 1;
    p.solved = true;
    p.length = 10.0 / 3.0;
    p.poses = {{-5, 0, 0}, {0, 1.0 / 7.0, 0.2}, {5, 0, 0}};
    s.paths = {p};
    std::ostringstream a;
    writeDrawing(a, s);
    std::istringstream in(a.str());
    const DrawingSidecar back = readDrawing(in, "x.paths");
    std::ostringstream b;
    writeDrawing(b, back);
    EXPECT_EQ(a.str(), b.str());
    EXPECT_EQ(back.drawing.polygons[0][2][1], 1.0 / 3.0);
    EXPECT_EQ(back.paths.at(0).poses.at(1)[1], 1.0 / 7.0);
    EXPECT_EQ(back.paths.at(0).planner, p.planner);
    EXPECT_EQ(back.warnings, s.warnings);
    // Malformed: a pose line short of a value.
    std::string bad = a.str();
    bad.replace(bad.find("5 0 0\nend"), 5, "5 0");
    std::istringstream badIn(bad);
    try
    {
        readDrawing(badIn, "x.paths");
        FAIL() << "no error";
    }
    catch (const LogFormatError &e)
    {
        EXPECT_NE(std::string(e.what()).find("x.paths:17: expected a pose 'X Y THETA', got '5 0'"), std::string::npos)
            << e.what();
    }
}

TEST(DrawingSidecar, PathBesideTheLog)
{
    EXPECT_EQ(drawingPathFor("out/tiny.log"), "out/tiny.paths");
    EXPECT_EQ(drawingPathFor("out/tiny.shard0of2.log"), "out/tiny.shard0of2.paths");
    EXPECT_EQ(drawingPathFor("results"), "results.paths");
}

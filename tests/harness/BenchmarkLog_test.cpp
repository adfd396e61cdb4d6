// SPDX-License-Identifier: BSD-3-Clause
// The log writer against the real checker: /usr/bin/ompl_benchmark_statistics (ompl-demos)
// must turn our log into a database with the experiment, both planners, their runs and
// the progress samples.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "harness/BenchmarkLog.h"

using namespace kinosteer::harness;

namespace
{
    std::string run(const std::string &cmd)
    {
        std::string out;
        FILE *p = popen((cmd + " 2>&1").c_str(), "r");
        if (!p)
            return "popen failed";
        char buf[4096];
        while (std::fgets(buf, sizeof buf, p))
            out += buf;
        const int rc = pclose(p);
        return out + "\n[rc=" + std::to_string(rc) + "]";
    }

    Experiment sample()
    {
        Experiment e;
        e.name = "unit_log";
        e.omplVersion = "1.5.2";
        e.host = "testhost";
        e.startTime = "2026-12-12T10:00:00";
        e.setup = "two planners\nsecond line";
        e.cpuInfo = "test cpu";
        e.seed = 42;
        e.timeLimit = 1.5;
        e.memoryLimit = 512;
        e.runCount = 2;
        e.totalTime = 3.25;
        e.properties["steer mode STRING"] = "analytical";
        e.properties["kinosteer version STRING"] = "0.1.0";
        for (const char *name : {"geometric_RRT[analytical]", "control_RRT[sampled]"})
        {
            PlannerRecord p;
            p.name = name;
            p.common["range"] = "0";
            for (int r = 0; r < 2; ++r)
            {
                std::map<std::string, std::string> runProps;
                runProps["time REAL"] = std::to_string(0.5 + r);
                runProps["solved BOOLEAN"] = r == 0 ? "1" : "0";
                runProps["status ENUM"] = r == 0 ? "6" : "4";
                runProps["solution length REAL"] = r == 0 ? "12.5" : "nan";
                runProps["cusps INTEGER"] = "1";
                p.runs.push_back(runProps);
            }
            p.progressProperties = {"time REAL", "best cost REAL"};
            p.progress = {{{"0.1", "20"}, {"0.2", "15"}}, {{"0.1", "inf"}}};
            e.planners.push_back(p);
        }
        return e;
    }
}  // namespace

TEST(BenchmarkLog, OmplBenchmarkStatisticsReadsIt)
{
    const std::string dir = ::testing::TempDir();
    const std::string log = dir + "/kinosteer_unit.log", db = dir + "/kinosteer_unit.db";
    std::remove(db.c_str());
    writeLogFile(log, sample());
    const std::string out = run("/usr/bin/ompl_benchmark_statistics " + log + " -d " + db);
    ASSERT_NE(out.find("[rc=0]"), std::string::npos) << out;
    EXPECT_EQ(run("sqlite3 " + db + " 'select name, runcount, seed, version, steermode from experiments'"),
              "unit_log|2|42|OMPL 1.5.2|analytical\n\n[rc=0]");
    EXPECT_EQ(run("sqlite3 " + db + " 'select name from plannerConfigs order by id'"),
              "geometric_RRT[analytical]\ncontrol_RRT[sampled]\n\n[rc=0]");
    EXPECT_EQ(run("sqlite3 " + db + " 'select count(*), sum(solved), count(solution_length), sum(cusps) from runs'"),
              "4|2|2|4\n\n[rc=0]");
    EXPECT_EQ(run("sqlite3 " + db + " 'select count(*), max(best_cost) from progress'"), "6|20.0\n\n[rc=0]");
}

TEST(BenchmarkLog, AtomicWriteLeavesNoPartialFile)
{
    const std::string dir = ::testing::TempDir();
    EXPECT_THROW(writeFileAtomically("/nonexistent-dir/x.log", "data"), std::runtime_error);
    const std::string path = dir + "/atomic.txt";
    writeFileAtomically(path, "first");
    writeFileAtomically(path, "second");
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    EXPECT_EQ(s.str(), "second");
}

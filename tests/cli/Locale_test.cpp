// SPDX-License-Identifier: BSD-3-Clause
// Numbers in and out under a German locale (',' as the decimal point, '.' grouping thousands),
// as a host program that calls setlocale(LC_ALL, "de_DE.UTF-8") has it: configs parse, logs
// and sidecars are written and read, JSON and reports are written, all with '.' decimals.
// The locale must be installed (scripts/debian-packages.txt lists locales-all): the test fails
// without it rather than passing without having tested anything.

#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>

#include "detail/Json.h"
#include "detail/Parse.h"
#include "harness/BenchmarkLog.h"
#include "harness/BenchmarkLogReader.h"
#include "harness/IniConfig.h"
#include "harness/Report.h"

using namespace kinosteer;
using namespace kinosteer::harness;

namespace
{
    class GermanLocale : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            ASSERT_NE(std::setlocale(LC_ALL, "de_DE.UTF-8"), nullptr)
                << "the de_DE.UTF-8 locale is not installed (apt-get install locales-all)";
            try
            {
                std::locale::global(std::locale("de_DE.UTF-8"));
            }
            catch (const std::runtime_error &e)
            {
                FAIL() << "std::locale(\"de_DE.UTF-8\"): " << e.what();
            }
            // The locale really is German: C and C++ formatting use ',' and group thousands.
            char buf[32];
            std::snprintf(buf, sizeof buf, "%g", 0.5);
            ASSERT_STREQ(buf, "0,5");
            std::ostringstream s;
            s << 0.5 << ' ' << 1234567;
            ASSERT_EQ(s.str(), "0,5 1.234.567");
        }
        void TearDown() override
        {
            std::locale::global(std::locale::classic());
            std::setlocale(LC_ALL, "C");
        }

        static std::string read(const std::string &path)
        {
            std::ifstream f(path, std::ios::binary);
            std::ostringstream s;
            s << f.rdbuf();
            return s.str();
        }
        std::string dir_ = (std::filesystem::temp_directory_path() / "kinosteer_locale_test").string();
    };

    Experiment sampleExperiment()
    {
        Experiment e;
        e.name = "locale";
        e.omplVersion = "1.5.2";
        e.host = "h";
        e.startTime = "2026-12-18T00:00:00";
        e.seed = 1234567;
        e.timeLimit = 0.1;
        e.memoryLimit = 4096.5;
        e.runCount = 1000;
        e.totalTime = 12345.25;
        e.properties["harness overhead REAL"] = "0.125";
        PlannerRecord p;
        p.name = "geometric_RRT[analytical]";
        p.common["steer mode"] = "analytical";
        p.runs.push_back({{"solved BOOLEAN", "1"}, {"time REAL", "0.5"}, {"path length REAL", "1234.5"}});
        p.progressProperties = {"time REAL", "best cost REAL"};
        p.progress = {{{"0.25", "20.5"}}};
        e.planners.push_back(p);
        return e;
    }
}  // namespace

TEST_F(GermanLocale, NumbersParseWithAPoint)
{
    double v = 0.0;
    EXPECT_EQ(parseDouble("2.5", v), ParsedNumber::Ok);
    EXPECT_EQ(v, 2.5);
    EXPECT_EQ(parseDouble("2,5", v), ParsedNumber::NotANumber) << "',' is never a decimal point";
    EXPECT_EQ(formatDouble(1234.5), "1234.5");
    EXPECT_EQ(formatFixed(0.5, 3), "0.500");
    EXPECT_EQ(formatPrecision(1234.5, 5), "1234.5");
}

TEST_F(GermanLocale, ConfigParses)
{
    const IniConfig cfg = IniConfig::parse("[problem]\nturningradius = 1.25\nstart.x = -5.5e-1\n", "de.cfg");
    EXPECT_EQ(cfg.requireNumber("problem", "turningradius"), 1.25);
    EXPECT_EQ(cfg.requireNumber("problem", "start.x"), -0.55);
    const IniConfig comma = IniConfig::parse("[problem]\nturningradius = 1,25\n", "de.cfg");
    EXPECT_THROW(comma.requireNumber("problem", "turningradius"), std::exception);
}

TEST_F(GermanLocale, LogIsWrittenAndReadWithAPoint)
{
    std::filesystem::create_directories(dir_);
    const std::string path = dir_ + "/locale.log";
    const Experiment e = sampleExperiment();
    writeLogFile(path, e);
    const std::string text = read(path);
    EXPECT_NE(text.find("\n0.10000000000000001 seconds per run\n"), std::string::npos) << text;  // %.17g
    EXPECT_NE(text.find("\n4096.5 MB per run\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n1000 runs per planner\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n1234567 is the random seed\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n12345.25 seconds spent"), std::string::npos) << text;
    EXPECT_EQ(text.find(','), text.find("0.25,") + 4) << "the only commas are OMPL's progress separators";

    // A stream the caller imbued with the German locale gets the same text.
    std::ostringstream german;
    german.imbue(std::locale());
    writeLog(german, e);
    EXPECT_EQ(german.str(), text);

    const Experiment back = readLogFile(path);
    EXPECT_EQ(back.timeLimit, 0.1);
    EXPECT_EQ(back.memoryLimit, 4096.5);
    EXPECT_EQ(back.totalTime, 12345.25);
    EXPECT_EQ(back.runCount, 1000u);
    EXPECT_EQ(back.seed, 1234567u);
    ASSERT_EQ(back.planners.size(), 1u);
    EXPECT_EQ(back.planners[0].runs.at(0).at("path length REAL"), "1234.5");
}

TEST_F(GermanLocale, JsonAndReportsUseAPoint)
{
    std::ostringstream out;
    out.imbue(std::locale());
    detail::JsonWriter j(out);
    j.beginArray().value(0.5).value(1234567).value(1e-7).endArray();
    EXPECT_EQ(out.str(), "[0.5,1234567,1e-07]\n");

    ReportInput in;
    in.label = "locale";
    in.experiment = sampleExperiment();
    in.hasDrawing = true;
    in.sidecar.drawing.bounds = {-10.5, -7.25, 10.5, 7.25};
    in.sidecar.drawing.start = {-5.5, 0.5, 0.25};
    in.sidecar.drawing.goal = {5.5, -0.5, 1.5};
    RunPath p;
    p.planner = "geometric_RRT[analytical]";
    p.run = 0;
    p.solved = true;
    p.length = 1234.5;
    p.poses = {{-5.5, 0.5, 0.25}, {0.0, 1.0 / 7.0, 0.5}, {5.5, -0.5, 1.5}};
    in.sidecar.paths = {p};
    const ReportFiles files = renderReport({in});
    EXPECT_NE(files.json.find("\"time_limit\":0.1,"), std::string::npos) << files.json;
    EXPECT_NE(files.json.find("\"seed\":1234567,"), std::string::npos) << files.json;
    EXPECT_NE(files.json.find("\"median_length\":1234.5,"), std::string::npos) << files.json;
    EXPECT_NE(files.json.find("\"harness_overhead\":0.125,"), std::string::npos) << files.json;
    EXPECT_NE(files.html.find("<td>1234.500</td>"), std::string::npos) << "fixed-point table cells";
    EXPECT_NE(files.html.find(", 0.1 s each, seed 1234567,"), std::string::npos);
    EXPECT_NE(files.html.find(" run 0: 1234.500 m</title>"), std::string::npos) << "the path's title";
    EXPECT_EQ(files.html.find("1.234.5"), std::string::npos) << "no grouped thousands";
    EXPECT_EQ(files.html.find("1234,5"), std::string::npos) << "no decimal comma";

    // The drawing sidecar round-trips bit-exactly.
    std::filesystem::create_directories(dir_);
    const std::string sidecar = dir_ + "/locale.paths";
    writeDrawingFile(sidecar, in.sidecar);
    const std::string text = read(sidecar);
    EXPECT_NE(text.find("bounds -10.5 -7.25 10.5 7.25\n"), std::string::npos) << text;
    EXPECT_EQ(text.find(','), std::string::npos) << text;
    std::ifstream f(sidecar);
    const DrawingSidecar back = readDrawing(f, sidecar);
    ASSERT_EQ(back.paths.size(), 1u);
    EXPECT_EQ(back.paths[0].length, 1234.5);
    EXPECT_EQ(back.paths[0].poses[1][1], 1.0 / 7.0);
    EXPECT_EQ(back.drawing.bounds[1], -7.25);
}

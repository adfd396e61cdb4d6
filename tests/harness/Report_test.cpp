// SPDX-License-Identifier: BSD-3-Clause
// The report's charts and figures on synthetic experiments with known answers: quartiles
// and whiskers (type 7 quantiles, Tukey whiskers), ECDF steps, median best cost over time
// (each run carried forward, only runs with a cost), tick choice on linear and log axes,
// ε-accuracy shares, analytical/sampled ratios, "beyond spread" marks, machine info, the
// config text, escaping, and that the HTML has every section and is deterministic.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "detail/Parse.h"
#include "harness/Report.h"
#include "harness/Svg.h"

using namespace kinosteer::harness;

namespace
{
    constexpr double kInf = std::numeric_limits<double>::infinity();
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

    std::map<std::string, std::string> run(double time, bool solved, double length, double goalDistance)
    {
        auto f = [](double v) { return std::isnan(v) ? std::string("nan") : std::isinf(v) ? std::string("inf") : std::to_string(v); };
        return {{"time REAL", f(time)},
                {"solved BOOLEAN", solved ? "1" : "0"},
                {"path length REAL", f(length)},
                {"goal distance REAL", f(goalDistance)},
                {"approximate solution BOOLEAN", solved ? "0" : "1"},
                {"crashed BOOLEAN", "0"}};
    }

    /// RRT* style progress: best cost (listed first, so lookup is by name) and time.
    PlannerRecord optimizing()
    {
        PlannerRecord p;
        p.name = "geometric_RRTstar[analytical]";
        p.common["steer mode"] = "analytical";
        p.progressProperties = {"best cost REAL", "time REAL"};
        p.progress = {{{"inf", "0.1"}, {"10", "0.2"}, {"8", "0.4"}},
                      {{"12", "0.15"}, {"9", "0.3"}},
                      {{"inf", "0.1"}, {"inf", "0.2"}}};
        p.runs = {run(0.5, true, 8, 0), run(0.35, true, 9, 0), run(0.5, false, kNaN, kNaN)};
        return p;
    }

    PlannerRecord sampled(const std::string &name, std::vector<double> goalDistances)
    {
        PlannerRecord p;
        p.name = name;
        p.common["steer mode"] = "sampled";
        p.progressProperties = {"time REAL", "best cost REAL"};
        for (double d : goalDistances)
        {
            p.runs.push_back(run(2.0, false, 30, d));
            p.progress.push_back({{"1", "inf"}, {"2", "inf"}});
        }
        return p;
    }

    PlannerRecord analytical(const std::string &name, std::vector<double> times)
    {
        PlannerRecord p;
        p.name = name;
        p.common["steer mode"] = "analytical";
        p.progressProperties = {"time REAL", "best cost REAL"};
        for (double t : times)
        {
            p.runs.push_back(run(t, true, 20, 0));
            p.progress.push_back({{std::to_string(t), "20"}});
        }
        return p;
    }

    Experiment experiment()
    {
        Experiment e;
        e.name = "synthetic";
        e.omplVersion = "1.5.2";
        e.host = "box";
        e.startTime = "2026-12-18T00:00:00";
        e.timeLimit = 2.0;
        e.runCount = 3;
        e.seed = 5;
        e.properties["goal threshold REAL"] = "0.05";
        e.properties["kinosteer version STRING"] = "0.1.0";
        e.cpuInfo = "Architecture:   x86_64\nCPU(s):                                  2\n"
                    "Model name:                              AMD EPYC\n";
        e.setup = "Kinosteer 0.1.0 benchmark of x.cfg\nwarning: w\nconfig text:\n  [problem]\n  name = a<b>\n";
        e.planners = {sampled("control_RRT[sampled]", {0.04, 0.5, 1.0}),
                      analytical("geometric_RRT[analytical]", {0.01, 0.02, 0.03}),
                      analytical("control_RRT[steered]", {0.1, 0.2, 0.3}), optimizing()};
        return e;
    }

    const PlannerSummary &byName(const std::vector<PlannerSummary> &sums, const std::string &name)
    {
        for (const auto &s : sums)
            if (s.name == name)
                return s;
        throw std::runtime_error("no planner " + name);
    }
}  // namespace

TEST(Svg, QuantilesAreType7AndWhiskersTukey)
{
    EXPECT_DOUBLE_EQ(svg::quantile({1, 2, 3, 4}, 0.25), 1.75);
    EXPECT_DOUBLE_EQ(svg::quantile({1, 2, 3, 4}, 0.5), 2.5);
    EXPECT_DOUBLE_EQ(svg::quantile({1, 2, 3, 4}, 0.75), 3.25);
    EXPECT_DOUBLE_EQ(svg::quantile({7}, 0.25), 7.0);
    EXPECT_TRUE(std::isnan(svg::quantile({}, 0.5)));

    const svg::BoxStats b = svg::boxStats({4, 100, 2, kNaN, 1, 3, kInf});
    EXPECT_EQ(b.n, 5u);  // NaN and inf left out
    EXPECT_DOUBLE_EQ(b.q1, 2.0);
    EXPECT_DOUBLE_EQ(b.median, 3.0);
    EXPECT_DOUBLE_EQ(b.q3, 4.0);
    EXPECT_DOUBLE_EQ(b.whiskerLow, 1.0);   // fences -1 and 7
    EXPECT_DOUBLE_EQ(b.whiskerHigh, 4.0);
    ASSERT_EQ(b.outliers.size(), 1u);
    EXPECT_DOUBLE_EQ(b.outliers[0], 100.0);
    EXPECT_EQ(svg::boxStats({kNaN}).n, 0u);
}

TEST(Svg, EcdfCountsEveryCaseAndSkipsMissingValues)
{
    const auto steps = svg::ecdf({0.5, 0.2, 0.2, kNaN, kInf}, 5);
    ASSERT_EQ(steps.size(), 2u);
    EXPECT_DOUBLE_EQ(steps[0].x, 0.2);
    EXPECT_DOUBLE_EQ(steps[0].share, 0.4);
    EXPECT_DOUBLE_EQ(steps[1].x, 0.5);
    EXPECT_DOUBLE_EQ(steps[1].share, 0.6);
    EXPECT_TRUE(svg::ecdf({1.0}, 0).empty());
}

TEST(Svg, NiceTicks)
{
    EXPECT_EQ(svg::linearTicks(0, 10), (std::vector<double>{0, 2, 4, 6, 8, 10}));
    EXPECT_EQ(svg::linearTicks(0.013, 4.7), (std::vector<double>{0, 1, 2, 3, 4, 5}));
    const auto t = svg::linearTicks(0.1, 0.7);  // step 0.1
    ASSERT_EQ(t.size(), 7u);
    EXPECT_NE(t[2], 0.3);
    EXPECT_EQ(svg::tickLabel(t[2]), "0.3");  // 3 × 0.1 = 0.30000000000000004 is labelled 0.3
    EXPECT_EQ(svg::decadeTicks(0.013, 4.7), (std::vector<double>{0.01, 0.1, 1, 10}));
    EXPECT_EQ(svg::decadeTicks(1, 1), (std::vector<double>{1, 10}));
    EXPECT_TRUE(svg::decadeTicks(0, 1).empty());
    EXPECT_EQ(svg::tickLabel(0.01), "0.01");
    EXPECT_EQ(svg::tickLabel(1e-5), "1e-05");
    EXPECT_EQ(svg::tickLabel(0.0), "0");
    EXPECT_EQ(svg::tickLabel(10), "10");
    EXPECT_EQ(svg::tickLabel(2e6), "2e+06");

    const svg::Axis log = svg::logAxis(0.013, 4.7);
    EXPECT_TRUE(log.log);
    EXPECT_DOUBLE_EQ(log.lo, 0.01);
    EXPECT_DOUBLE_EQ(log.hi, 10);
    EXPECT_NEAR(log.fraction(0.1), 1.0 / 3.0, 1e-12);
    EXPECT_EQ(log.fraction(0.0), 0.0);  // 0 on a log axis sits at its left end
    EXPECT_TRUE(svg::autoAxis({0.002, 2.0}).log);
    EXPECT_FALSE(svg::autoAxis({0.0, 3.0}).log);
    EXPECT_DOUBLE_EQ(svg::autoAxis({0.0, 3.0}).lo, 0.0);
    EXPECT_DOUBLE_EQ(svg::linearAxis(5, 5).hi - svg::linearAxis(5, 5).lo > 0 ? 1 : 0, 1);
}

TEST(Svg, EscapesNamesInTextAndAttributes)
{
    EXPECT_EQ(svg::escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
    svg::Series s;
    s.name = "x<y>&\"";
    s.color = "#123456";
    s.x = {1, 2};
    s.y = {0.5, 1};
    svg::Frame f;
    f.id = "t";
    const std::string out = svg::lineChart(f, svg::logAxis(1, 10), svg::linearAxis(0, 1), {s});
    EXPECT_NE(out.find("x&lt;y&gt;&amp;&quot;"), std::string::npos);
    EXPECT_EQ(out.find("x<y>"), std::string::npos);
    EXPECT_NE(out.find(">0.2</text>"), std::string::npos) << out;  // tick labels: 0, 0.2 … 1 on the y axis,
    EXPECT_NE(out.find(">10</text>"), std::string::npos) << out;   // 1 and 10 on the x axis
}

TEST(Report, ConvergenceCarriesEachRunForward)
{
    const auto c = convergence(optimizing());
    // Sample times 0.1, 0.15, 0.2, 0.3, 0.4; at 0.1 no run has a cost.
    ASSERT_EQ(c.size(), 4u);
    EXPECT_DOUBLE_EQ(c[0].time, 0.15);
    EXPECT_EQ(c[0].runs, 1u);
    EXPECT_DOUBLE_EQ(c[0].median, 12);
    EXPECT_DOUBLE_EQ(c[1].time, 0.2);
    EXPECT_EQ(c[1].runs, 2u);
    EXPECT_DOUBLE_EQ(c[1].median, 11);
    EXPECT_DOUBLE_EQ(c[1].q1, 10.5);
    EXPECT_DOUBLE_EQ(c[1].q3, 11.5);
    EXPECT_DOUBLE_EQ(c[2].median, 9.5);  // 0.3: run 0 still 10, run 1 now 9
    EXPECT_DOUBLE_EQ(c[3].median, 8.5);
    EXPECT_TRUE(convergence(optimizing(), "no such REAL").empty());
}

TEST(Report, SummaryFirstSolutionTimesAndAccuracy)
{
    const auto sums = summarize(experiment());
    const auto &star = byName(sums, "geometric_RRTstar[analytical]");
    EXPECT_EQ(star.firstSolutionTimes, (std::vector<double>{0.2, 0.15}));  // progress, not the 0.5 s run time
    EXPECT_EQ(star.exactArrivals, 2u);
    EXPECT_DOUBLE_EQ(censoredMedian(star.firstSolutionTimes, star.runs), 0.2);
    EXPECT_EQ(censoredMedian({0.2}, 3), kInf);
    EXPECT_TRUE(std::isnan(censoredMedian({}, 0)));
    EXPECT_EQ(star.omplWarnings, -1);
    EXPECT_TRUE(star.memory.empty());

    const auto &s = byName(sums, "control_RRT[sampled]");
    const auto acc = svg::ecdf(s.finalGoalDistances, s.runs);  // the ε-accuracy shares
    ASSERT_EQ(acc.size(), 3u);
    EXPECT_DOUBLE_EQ(acc[0].x, 0.04);
    EXPECT_NEAR(acc[0].share, 1.0 / 3.0, 1e-15);
    EXPECT_DOUBLE_EQ(acc[2].share, 1.0);
}

TEST(Report, TwinRatiosAndSpread)
{
    EXPECT_EQ(algorithmOf("control_RRT[sampled]"), "RRT");
    EXPECT_EQ(algorithmOf("geometric_RRTstar[analytical]"), "RRTstar");
    EXPECT_EQ(algorithmOf("plain"), "plain");

    const auto twins = twinRatios(summarize(experiment()), 2.0);
    ASSERT_EQ(twins.size(), 2u);  // RRT[sampled] with geometric_RRT and control_RRT[steered], not RRTstar
    EXPECT_EQ(twins[0].analytical, "geometric_RRT[analytical]");
    EXPECT_EQ(twins[1].analytical, "control_RRT[steered]");
    EXPECT_TRUE(twins[0].timeIsUpperBound);  // the sampled planner never solved: 0.02 s / 2 s
    EXPECT_DOUBLE_EQ(twins[0].timeRatio, 0.01);
    EXPECT_TRUE(std::isnan(twins[0].lengthRatio));

    PlannerSummary a, b;
    a.name = "geometric_X[analytical]";
    a.mode = "analytical";
    b.name = "control_X[sampled]";
    b.mode = "sampled";
    a.runs = b.runs = 3;
    a.firstSolutionTimes = {0.01, 0.02, 0.03};
    b.firstSolutionTimes = {1, 1, 1};
    a.medianLength = 10;
    b.medianLength = 20;
    const auto t = twinRatios({b, a}, 2.0);
    ASSERT_EQ(t.size(), 1u);
    EXPECT_FALSE(t[0].timeIsUpperBound);
    EXPECT_DOUBLE_EQ(t[0].timeRatio, 0.02);
    EXPECT_DOUBLE_EQ(t[0].lengthRatio, 0.5);

    EXPECT_TRUE(differsBeyondSpread({1, 2, 3}, {10, 11, 12}));
    EXPECT_FALSE(differsBeyondSpread({1, 2, 3}, {2, 3, 4}));  // IQRs 1.5…2.5 and 2.5…3.5 touch
    EXPECT_FALSE(differsBeyondSpread({}, {1}));
}

TEST(Report, MachineAndConfigText)
{
    const Experiment e = experiment();
    EXPECT_EQ(machineOf(e).cpuModel, "AMD EPYC");
    EXPECT_EQ(machineOf(e).cores, 2u);
    Experiment p;
    p.cpuInfo = "processor\t: 0\nmodel name\t: Intel(R) Xeon(R)\nprocessor\t: 1\nmodel name\t: Intel(R) Xeon(R)\n";
    EXPECT_EQ(machineOf(p).cpuModel, "Intel(R) Xeon(R)");
    EXPECT_EQ(machineOf(p).cores, 2u);
    Experiment q;
    q.properties["cpu model STRING"] = "M1";
    q.properties["cpu cores INTEGER"] = "8";
    EXPECT_EQ(machineOf(q).cpuModel, "M1");
    EXPECT_EQ(machineOf(q).cores, 8u);
    EXPECT_EQ(machineOf(Experiment{}).cores, 0u);
    EXPECT_EQ(configTextOf(e), "[problem]\nname = a<b>\n");
    EXPECT_EQ(configTextOf(Experiment{}), "");
}

TEST(Report, SingleReportHasEverySectionAndIsDeterministic)
{
    Experiment e = experiment();
    e.planners.push_back(sampled("control_<odd>&\"[sampled]", {0.3}));
    ReportInput in;
    in.label = "synthetic";
    in.config = "x.cfg";
    in.experiment = e;
    in.note = "no drawing";
    const ReportFiles a = renderReport({in}), b = renderReport({in});
    EXPECT_EQ(a.html, b.html);
    EXPECT_EQ(a.json, b.json);
    for (const char *id : {"id='headline'", "id='accuracy'", "id='twins'", "id='convergence'", "id='solved-by-time'",
                           "id='box-time'", "id='box-length'", "id='box-goal-distance'", "id='machine'",
                           "id='config'", "AMD EPYC", "name = a&lt;b&gt;", "control_&lt;odd&gt;&amp;&quot;[sampled]",
                           "goal tolerance 0.05", "&lt; 0.01×"})
        EXPECT_NE(a.html.find(id), std::string::npos) << id;
    EXPECT_EQ(a.html.find("control_<odd>"), std::string::npos);
    EXPECT_EQ(a.html.find("id='box-memory'"), std::string::npos);  // no memory measured: no chart
    EXPECT_EQ(a.html.find("OMPL warnings"), std::string::npos);
    EXPECT_EQ(a.html.find("<script"), std::string::npos);
    // 2 of 3 analytical RRT* runs and all 6 other analytical runs solved; 1 of 4 sampled runs within 0.05.
    EXPECT_NE(a.html.find("8/9 runs solved, 8 arriving exactly"), std::string::npos) << a.html;
    EXPECT_NE(a.html.find("1 ended within the goal tolerance 0.05"), std::string::npos);
    EXPECT_NE(a.html.find("Fastest to a first solution: <b>geometric_RRT[analytical]</b>, median 0.02 s."),
              std::string::npos);
    EXPECT_NE(a.html.find("Lowest best cost at the end: <b>geometric_RRTstar[analytical]</b>, median 8.5."),
              std::string::npos);
    for (const char *key : {"\"cpu_model\":\"AMD EPYC\"", "\"cores\":2", "\"config_text\":\"[problem]\\nname = a<b>\\n\"",
                            "\"sampled_within_tolerance\":1", "\"time_ratio_is_upper_bound\":true",
                            "\"solved_by_time\":[[0.15,0.3333333333333333],[0.2,0.6666666666666666]]",
                            "\"goal_accuracy\":[[0.04,0.3333333333333333],[0.5,0.6666666666666666],[1,1]]",
                            "\"convergence\":[{\"time\":0.15,\"median\":12,\"q1\":12,\"q3\":12,\"runs\":1}",
                            "\"ompl_warnings\":null"})
        EXPECT_NE(a.json.find(key), std::string::npos) << key << "\n" << a.json;

    // Memory and OMPL warning counts appear when the runs have them.
    for (auto &r : in.experiment.planners[0].runs)
    {
        r["memory REAL"] = "12.5";
        r["ompl warnings INTEGER"] = "2";
    }
    const ReportFiles m = renderReport({in});
    EXPECT_NE(m.html.find("id='box-memory'"), std::string::npos);
    EXPECT_NE(m.html.find("OMPL warnings"), std::string::npos);
    EXPECT_NE(m.json.find("\"ompl_warnings\":6"), std::string::npos);
    EXPECT_NE(m.json.find("\"memory_box\":{\"n\":3,\"q1\":12.5"), std::string::npos);
}

TEST(Report, ComparisonRatiosToTheFirstLogAndSpreadMarks)
{
    ReportInput a, b;
    a.label = "a";
    b.label = "b";
    a.experiment = experiment();
    b.experiment = experiment();
    // b: the analytical RRT 10 times slower, beyond the spread; RRT* the same.
    b.experiment.planners[1] = analytical("geometric_RRT[analytical]", {0.1, 0.2, 0.3});
    const ReportFiles r = renderReport({a, b});
    EXPECT_NE(r.json.find("{\"label\":\"b\",\"runs\":3,\"solved\":3,\"success_rate\":1,\"median_time\":0.2,"
                          "\"median_length\":20,\"median_goal_distance\":0,\"time_ratio\":" +
                          kinosteer::formatDouble(0.2 / 0.02) +
                          ",\"length_ratio\":1,\"time_beyond_spread\":true,\"length_beyond_spread\":false}"),
              std::string::npos)
        << r.json;
    EXPECT_NE(r.json.find("\"time_ratio\":1,\"length_ratio\":1,\"time_beyond_spread\":false"), std::string::npos);
    EXPECT_NE(r.html.find("<td class='beyond'>10×</td>"), std::string::npos) << r.html;
    for (const char *id : {"id='comparison'", "id='box-time'", "AMD EPYC", "Config text of a"})
        EXPECT_NE(r.html.find(id), std::string::npos) << id;
}

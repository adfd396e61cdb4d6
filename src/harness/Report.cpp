// SPDX-License-Identifier: BSD-3-Clause
#include "harness/Report.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "detail/Json.h"
#include "detail/Parse.h"
#include "detail/Statistics.h"
#include "harness/BenchmarkLogReader.h"
#include "harness/Svg.h"

namespace kinosteer::harness
{
    namespace
    {
        using detail::median;

        double num(const std::map<std::string, std::string> &run, const std::string &key)
        {
            auto it = run.find(key);
            if (it == run.end() || it->second.empty() || it->second == "nan")
                return std::numeric_limits<double>::quiet_NaN();
            if (it->second == "inf")
                return std::numeric_limits<double>::infinity();
            double v = std::numeric_limits<double>::quiet_NaN();
            parseDouble(it->second, v);  // anything else that is not a number counts as no value
            return v;
        }

        /// A string stream that formats numbers in the "C" locale whatever the global one is
        /// (an ostringstream takes std::locale::global's at construction: "2,5", "12.345").
        struct CStream : std::ostringstream
        {
            CStream() { imbue(std::locale::classic()); }
        };

        std::string esc(const std::string &s) { return svg::escape(s); }

        std::string fixed(double v, int digits = 3)
        {
            if (std::isnan(v))
                return "–";
            return formatFixed(v, digits);
        }

        const char *kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf",
                                 "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#393b79", "#637939"};

        /// A planner's colour: its row in the tables.
        std::string colorAt(std::size_t i) { return kColors[i % (sizeof kColors / sizeof kColors[0])]; }

        /// The world, start, goal and the best path of each planner, as inline SVG.
        /// @p colorOf gives the colour index of a planner (its row in the tables), so a path
        /// has its planner's colour even when other planners drew none.
        std::string worldSvg(const ProblemDrawing &d, const std::vector<RunPath> &paths,
                             const std::function<std::size_t(const std::string &)> &colorOf)
        {
            const double w = d.bounds[2] - d.bounds[0], h = d.bounds[3] - d.bounds[1];
            const double scale = 560.0 / std::max(w, h);
            auto X = [&](double x) { return (x - d.bounds[0]) * scale; };
            auto Y = [&](double y) { return (d.bounds[3] - y) * scale; };
            CStream s;
            s << std::setprecision(5);
            s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w * scale << "' height='" << h * scale
              << "' class='world'><rect width='100%' height='100%' fill='#fafafa' stroke='#333'/>";
            for (const auto &poly : d.polygons)
            {
                s << "<polygon fill='#888' points='";
                for (const auto &p : poly)
                    s << X(p[0]) << ',' << Y(p[1]) << ' ';
                s << "'/>";
            }
            for (const auto &c : d.circles)
                s << "<circle fill='#888' cx='" << X(c[0]) << "' cy='" << Y(c[1]) << "' r='" << c[2] * scale << "'/>";
            for (const auto &p : paths)
            {
                s << "<polyline fill='none' stroke-width='2' stroke='" << colorAt(colorOf(p.planner)) << "' points='";
                for (const auto &q : p.poses)
                    s << X(q[0]) << ',' << Y(q[1]) << ' ';
                s << "'><title>" << esc(p.planner) << " run " << p.run << ": " << fixed(p.length) << " m</title></polyline>";
            }
            auto marker = [&](const std::array<double, 3> &pose, const char *color, const char *label) {
                const double x = X(pose[0]), y = Y(pose[1]);
                s << "<circle cx='" << x << "' cy='" << y << "' r='5' fill='" << color << "'/><line x1='" << x
                  << "' y1='" << y << "' x2='" << x + 14 * std::cos(pose[2]) << "' y2='" << y - 14 * std::sin(pose[2])
                  << "' stroke='" << color << "' stroke-width='3'/><text x='" << x + 8 << "' y='" << y - 8
                  << "' font-size='12'>" << label << "</text>";
            };
            marker(d.start, "#2a2", "start");
            marker(d.goal, "#c22", "goal");
            s << "</svg>";
            return s.str();
        }

        /// The index of progress property @p name of @p p, or -1.
        long progressIndex(const PlannerRecord &p, const std::string &name)
        {
            const auto it = std::find(p.progressProperties.begin(), p.progressProperties.end(), name);
            return it == p.progressProperties.end() ? -1 : static_cast<long>(it - p.progressProperties.begin());
        }

        double realOf(const std::vector<std::string> &sample, long index)
        {
            double v = std::numeric_limits<double>::quiet_NaN();
            if (index >= 0 && static_cast<std::size_t>(index) < sample.size())
                parseReal(sample[static_cast<std::size_t>(index)], v);
            return v;
        }

        double property(const Experiment &e, const std::string &key, double fallback)
        {
            const auto it = e.properties.find(key);
            double v = fallback;
            if (it != e.properties.end())
                parseDouble(it->second, v);
            return v;
        }
    }  // namespace

    std::vector<CostPoint> convergence(const PlannerRecord &p, const std::string &property)
    {
        const long ti = progressIndex(p, "time REAL"), ci = progressIndex(p, property);
        std::vector<CostPoint> out;
        if (ti < 0 || ci < 0)
            return out;
        std::vector<double> times;
        for (const auto &run : p.progress)
            for (const auto &sample : run)
                if (std::isfinite(realOf(sample, ti)))
                    times.push_back(realOf(sample, ti));
        std::sort(times.begin(), times.end());
        times.erase(std::unique(times.begin(), times.end()), times.end());
        for (double t : times)
        {
            std::vector<double> values;
            for (const auto &run : p.progress)
            {
                double last = std::numeric_limits<double>::quiet_NaN();
                for (const auto &sample : run)  // samples are in time order; carry the last forward
                {
                    const double st = realOf(sample, ti);
                    if (std::isfinite(st) && st <= t)
                        last = realOf(sample, ci);
                }
                if (std::isfinite(last))
                    values.push_back(last);
            }
            if (values.empty())
                continue;
            std::sort(values.begin(), values.end());
            out.push_back({t, svg::quantile(values, 0.5), svg::quantile(values, 0.25), svg::quantile(values, 0.75),
                           values.size()});
        }
        return out;
    }

    std::vector<PlannerSummary> summarize(const Experiment &e)
    {
        std::vector<PlannerSummary> out;
        for (const PlannerRecord &p : e.planners)
        {
            PlannerSummary s;
            s.name = p.name;
            auto m = p.common.find("steer mode");
            s.mode = m == p.common.end() ? "" : m->second;
            std::vector<double> cusps;
            const long ti = progressIndex(p, "time REAL"), ci = progressIndex(p, "best cost REAL");
            for (std::size_t r = 0; r < p.runs.size(); ++r)
            {
                const auto &run = p.runs[r];
                ++s.runs;
                const bool solved = num(run, "solved BOOLEAN") == 1.0;
                const double goalDistance = num(run, "goal distance REAL");
                s.finalGoalDistances.push_back(goalDistance);
                if (solved)
                {
                    ++s.solved;
                    const double time = num(run, "time REAL");
                    s.solvedTimes.push_back(time);
                    s.solvedLengths.push_back(num(run, "path length REAL"));
                    double first = time;
                    if (r < p.progress.size())
                        for (const auto &sample : p.progress[r])
                            if (std::isfinite(realOf(sample, ci)) && std::isfinite(realOf(sample, ti)))
                            {
                                first = std::isfinite(time) ? std::min(time, realOf(sample, ti)) : realOf(sample, ti);
                                break;
                            }
                    s.firstSolutionTimes.push_back(first);
                    if (goalDistance <= kExactArrival)
                        ++s.exactArrivals;
                }
                if (num(run, "approximate solution BOOLEAN") == 1.0)
                    ++s.approximate;
                if (num(run, "crashed BOOLEAN") == 1.0)
                    ++s.crashed;
                // The peak resident memory of the run's process (kinosteer_benchmark), or a "memory" property.
                const double memory = std::isfinite(num(run, "peak memory REAL")) ? num(run, "peak memory REAL")
                                                                                  : num(run, "memory REAL");
                if (std::isfinite(memory))
                    s.memory.push_back(memory);
                for (auto [key, sum] : {std::pair("ompl warnings INTEGER", &s.omplWarnings),
                                        std::pair("ompl errors INTEGER", &s.omplErrors)})
                    if (std::isfinite(num(run, key)))
                        *sum = std::max(*sum, 0LL) + static_cast<long long>(num(run, key));
                const double len = num(run, "path length REAL");
                if (std::isfinite(len))
                {
                    s.times.push_back(num(run, "time REAL"));
                    s.lengths.push_back(len);
                    s.goalDistances.push_back(goalDistance);
                    if (std::isfinite(num(run, "cusps INTEGER")))  // systems without a heading have none
                        cusps.push_back(num(run, "cusps INTEGER"));
                }
            }
            s.medianTime = median(s.solvedTimes);
            s.medianLength = median(s.solvedLengths);
            s.medianGoalDistance = median(s.goalDistances);
            s.medianCusps = median(cusps);
            s.bestLength = s.solvedLengths.empty()
                               ? std::numeric_limits<double>::quiet_NaN()
                               : *std::min_element(s.solvedLengths.begin(), s.solvedLengths.end());
            s.convergence = convergence(p);
            out.push_back(s);
        }
        return out;
    }

    std::string algorithmOf(const std::string &name)
    {
        const std::size_t us = name.find('_');
        const std::size_t from = us == std::string::npos ? 0 : us + 1;
        const std::size_t br = name.find('[', from);
        return name.substr(from, br == std::string::npos ? std::string::npos : br - from);
    }

    double censoredMedian(std::vector<double> solved, std::size_t runs)
    {
        if (runs == 0)
            return std::numeric_limits<double>::quiet_NaN();
        solved.resize(std::max(runs, solved.size()), std::numeric_limits<double>::infinity());
        for (double &v : solved)
            if (std::isnan(v))
                v = std::numeric_limits<double>::infinity();
        return median(solved);
    }

    std::vector<TwinRatio> twinRatios(const std::vector<PlannerSummary> &sums, double timeLimit)
    {
        std::vector<TwinRatio> out;
        for (const auto &s : sums)
        {
            if (s.mode != "sampled")
                continue;
            const double sampledTime = censoredMedian(s.firstSolutionTimes, s.runs);
            for (const auto &a : sums)
            {
                if (a.mode != "analytical" || algorithmOf(a.name) != algorithmOf(s.name))
                    continue;
                TwinRatio t;
                t.sampled = s.name;
                t.analytical = a.name;
                const double analyticalTime = censoredMedian(a.firstSolutionTimes, a.runs);
                if (!std::isfinite(analyticalTime))
                    t.timeRatio = std::numeric_limits<double>::quiet_NaN();
                else if (std::isfinite(sampledTime))
                    t.timeRatio = analyticalTime / sampledTime;
                else
                {
                    t.timeRatio = analyticalTime / timeLimit;
                    t.timeIsUpperBound = true;
                }
                t.lengthRatio = a.medianLength / s.medianLength;  // NaN when either solved none
                out.push_back(t);
            }
        }
        return out;
    }

    bool differsBeyondSpread(const std::vector<double> &a, const std::vector<double> &b)
    {
        const svg::BoxStats x = svg::boxStats(a), y = svg::boxStats(b);
        if (x.n == 0 || y.n == 0)
            return false;
        return x.q3 < y.q1 || y.q3 < x.q1;
    }

    MachineInfo machineOf(const Experiment &e)
    {
        MachineInfo m;
        std::istringstream in(e.cpuInfo);
        std::string line;
        unsigned processors = 0;
        auto valueAfterColon = [](const std::string &l) {
            std::string v = l.substr(l.find(':') + 1);
            const std::size_t b = v.find_first_not_of(" \t");
            return b == std::string::npos ? std::string() : v.substr(b);
        };
        auto starts = [&line](const char *p) { return line.compare(0, std::strlen(p), p) == 0; };
        while (std::getline(in, line))
        {
            if (line.find(':') == std::string::npos)
                continue;
            if ((starts("Model name:") || starts("model name")) && m.cpuModel.empty())
                m.cpuModel = valueAfterColon(line);
            else if (starts("CPU(s):") && m.cores == 0)
                parseInteger(valueAfterColon(line), m.cores);
            else if (starts("processor"))
                ++processors;
        }
        if (m.cores == 0)
            m.cores = processors;
        if (m.cpuModel.empty())
        {
            const auto it = e.properties.find("cpu model STRING");
            if (it != e.properties.end())
                m.cpuModel = it->second;
        }
        if (m.cores == 0)
        {
            const auto it = e.properties.find("cpu cores INTEGER");
            if (it != e.properties.end())
                parseInteger(it->second, m.cores);
        }
        return m;
    }

    std::string configTextOf(const Experiment &e)
    {
        std::istringstream in(e.setup);
        std::string line, text;
        bool inside = false;
        while (std::getline(in, line))
        {
            if (!inside)
                inside = line == "config text:";
            else if (line.compare(0, 2, "  ") == 0)
                text += line.substr(2) + "\n";
            else
                break;
        }
        return text;
    }

    namespace
    {
        double bestKnownLength(const std::vector<PlannerSummary> &sums)
        {
            double best = std::numeric_limits<double>::infinity();
            for (const auto &s : sums)
                if (std::isfinite(s.bestLength))
                    best = std::min(best, s.bestLength);
            return best;
        }

        double successRate(const PlannerSummary &s) { return s.runs ? double(s.solved) / s.runs : 0.0; }

        std::string property(const Experiment &e, const std::string &key)
        {
            auto it = e.properties.find(key);
            return it == e.properties.end() ? "" : it->second;
        }

        void boxMember(detail::JsonWriter &json, const std::string &key, const std::vector<double> &values)
        {
            const svg::BoxStats b = svg::boxStats(values);
            json.key(key).beginObject().member("n", b.n).member("q1", b.q1).member("median", b.median);
            json.member("q3", b.q3).member("whisker_low", b.whiskerLow).member("whisker_high", b.whiskerHigh);
            json.member("outliers", b.outliers).endObject();
        }

        void stepsMember(detail::JsonWriter &json, const std::string &key, const std::vector<svg::Step> &steps)
        {
            json.key(key).beginArray();
            for (const auto &s : steps)
                json.beginArray().value(s.x).value(s.share).endArray();
            json.endArray();
        }

        /// The headline figures of an experiment: sampled vs analytical connections.
        struct Headline
        {
            std::size_t analyticalPlanners{0}, analyticalRuns{0}, analyticalSolved{0}, analyticalExact{0};
            std::size_t sampledPlanners{0}, sampledRuns{0}, sampledSolved{0}, sampledWithinTolerance{0};
            double sampledClosest{std::numeric_limits<double>::quiet_NaN()};
            double sampledMedianGoalDistance{std::numeric_limits<double>::quiet_NaN()};
            double tolerance{std::numeric_limits<double>::quiet_NaN()};
            std::string fastest, cheapest;  ///< lowest median first-solution time, lowest final median cost
            double fastestTime{std::numeric_limits<double>::quiet_NaN()};
            double cheapestCost{std::numeric_limits<double>::quiet_NaN()};
        };

        Headline headlineOf(const Experiment &e, const std::vector<PlannerSummary> &sums)
        {
            Headline h;
            h.tolerance = property(e, "goal threshold REAL", std::numeric_limits<double>::quiet_NaN());
            std::vector<double> sampledDistances;
            for (const auto &s : sums)
                if (s.mode == "analytical")
                {
                    ++h.analyticalPlanners;
                    h.analyticalRuns += s.runs;
                    h.analyticalSolved += s.solved;
                    h.analyticalExact += s.exactArrivals;
                }
                else if (s.mode == "sampled")
                {
                    ++h.sampledPlanners;
                    h.sampledRuns += s.runs;
                    h.sampledSolved += s.solved;
                    for (double d : s.finalGoalDistances)
                        if (std::isfinite(d))
                        {
                            sampledDistances.push_back(d);
                            if (d <= h.tolerance)
                                ++h.sampledWithinTolerance;
                            if (!(d >= h.sampledClosest))
                                h.sampledClosest = d;
                        }
                }
            h.sampledMedianGoalDistance = median(sampledDistances);
            for (const auto &s : sums)
            {
                const double t = censoredMedian(s.firstSolutionTimes, s.runs);
                if (std::isfinite(t) && !(t >= h.fastestTime))
                    h.fastest = s.name, h.fastestTime = t;
                if (!s.convergence.empty() && !(s.convergence.back().median >= h.cheapestCost))
                    h.cheapest = s.name, h.cheapestCost = s.convergence.back().median;
            }
            return h;
        }

        /// The members of one experiment's summary.json object, written into an open object.
        void experimentMembers(detail::JsonWriter &json, const ReportInput &in)
        {
            const Experiment &e = in.experiment;
            const auto sums = summarize(e);
            const double bestKnown = bestKnownLength(sums);
            json.member("experiment", e.name).member("config", in.config).member("seed", e.seed);
            json.member("time_limit", e.timeLimit).member("run_count", e.runCount);
            json.member("best_known_length", bestKnown);
            // What the harness added to the planners' own time (absent in logs of other tools).
            for (const auto &[key, property] : {std::pair("harness_overhead", "harness overhead REAL"),
                                                std::pair("planner_data_time", "planner data time REAL")})
            {
                const auto it = e.properties.find(property);
                double v = std::numeric_limits<double>::quiet_NaN();
                if (it != e.properties.end())
                    parseDouble(it->second, v);
                json.member(key, v);
            }
            const MachineInfo machine = machineOf(e);
            json.key("machine").beginObject().member("host", e.host).member("cpu_model", machine.cpuModel);
            json.member("cores", machine.cores).endObject();
            json.member("ompl_version", e.omplVersion).member("kinosteer_version", property(e, "kinosteer version STRING"));
            json.member("config_text", configTextOf(e));
            const Headline hl = headlineOf(e, sums);
            json.key("headline").beginObject()
                .member("goal_tolerance", hl.tolerance)
                .member("analytical_runs", hl.analyticalRuns)
                .member("analytical_solved", hl.analyticalSolved)
                .member("analytical_exact_arrivals", hl.analyticalExact)
                .member("sampled_runs", hl.sampledRuns)
                .member("sampled_solved", hl.sampledSolved)
                .member("sampled_within_tolerance", hl.sampledWithinTolerance)
                .member("sampled_closest_goal_distance", hl.sampledClosest)
                .member("sampled_median_goal_distance", hl.sampledMedianGoalDistance)
                .member("fastest_planner", hl.fastest)
                .member("fastest_median_first_solution_time", hl.fastestTime)
                .member("cheapest_planner", hl.cheapest)
                .member("cheapest_median_final_cost", hl.cheapestCost)
                .endObject();
            json.key("planners").beginArray();
            for (const auto &s : sums)
            {
                json.beginObject()
                    .member("name", s.name)
                    .member("mode", s.mode)
                    .member("runs", s.runs)
                    .member("solved", s.solved)
                    .member("approximate", s.approximate)
                    .member("crashed", s.crashed)
                    .member("success_rate", successRate(s))
                    .member("median_time", s.medianTime)
                    .member("median_length", s.medianLength)
                    .member("median_length_relative", s.medianLength / bestKnown)
                    .member("median_goal_distance", s.medianGoalDistance)
                    .member("median_cusps", s.medianCusps)
                    .member("median_first_solution_time", censoredMedian(s.firstSolutionTimes, s.runs))
                    .member("exact_arrivals", s.exactArrivals);
                boxMember(json, "time_box", s.firstSolutionTimes);
                boxMember(json, "length_box", s.lengths);
                boxMember(json, "goal_distance_box", s.finalGoalDistances);
                if (!s.memory.empty())
                    boxMember(json, "memory_box", s.memory);
                for (auto [key, v] : {std::pair("ompl_warnings", s.omplWarnings), std::pair("ompl_errors", s.omplErrors)})
                    if (v >= 0)
                        json.member(key, v);
                    else
                        json.nullMember(key);
                stepsMember(json, "solved_by_time", svg::ecdf(s.firstSolutionTimes, s.runs));
                stepsMember(json, "goal_accuracy", svg::ecdf(s.finalGoalDistances, s.runs));
                json.key("convergence").beginArray();
                for (const auto &c : s.convergence)
                    json.beginObject().member("time", c.time).member("median", c.median).member("q1", c.q1)
                        .member("q3", c.q3).member("runs", c.runs).endObject();
                json.endArray().endObject();
            }
            json.endArray().key("twins").beginArray();
            for (const auto &t : twinRatios(sums, e.timeLimit))
                json.beginObject().member("sampled", t.sampled).member("analytical", t.analytical)
                    .member("time_ratio", t.timeRatio).member("time_ratio_is_upper_bound", t.timeIsUpperBound)
                    .member("length_ratio", t.lengthRatio).endObject();
            json.endArray().key("warnings").beginArray();
            for (const auto &w : in.sidecar.warnings)
                json.value(w);
            json.endArray();
        }

        const char *kStyle =
            "<style>body{font-family:sans-serif;margin:2em;max-width:1150px;color:#222}table{border-collapse:collapse}"
            "td,th{border:1px solid #ccc;padding:4px 8px;text-align:right}td:first-child,th:first-child{text-align:left}"
            ".warn{color:#a40}.headline{font-size:1.15em;background:#f4f7fb;border-left:4px solid #1f77b4;"
            "padding:.6em 1em}.note{color:#555;font-size:.9em;max-width:60em}.beyond{font-weight:bold;color:#b00}"
            "svg.chart{display:block;margin:.3em 0 1em}pre{background:#f6f6f6;padding:.6em;overflow:auto}"
            "section{margin-bottom:1.5em}</style>";

        /// The world section's content: the picture, or why there is none.
        std::string worldSection(const ReportInput &in, const std::vector<std::string> &rows)
        {
            auto colorOf = [&rows](const std::string &planner) {
                return static_cast<std::size_t>(std::find(rows.begin(), rows.end(), planner) - rows.begin());
            };
            if (in.hasDrawing)
                return worldSvg(in.sidecar.drawing, in.sidecar.paths, colorOf);
            return "<p class='warn'>" + esc(in.note) + "</p>";
        }

        /// A figure with 4 significant digits ("0.3142", "12.35", "1.2e-07"); "–" for NaN.
        std::string sig(double v)
        {
            if (std::isnan(v))
                return "–";
            if (std::isinf(v))
                return v > 0 ? "∞" : "−∞";
            return formatPrecision(v, 4);
        }

        std::string ratioText(double r, bool upperBound)
        {
            if (!std::isfinite(r))
                return "–";
            return (upperBound ? "&lt; " : "") + formatPrecision(r, 3) + "×";
        }

        /// The range of the positive finite values of @p v, widened by @p extra values.
        std::pair<double, double> positiveRange(const std::vector<double> &v)
        {
            double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
            for (double x : v)
                if (std::isfinite(x) && x > 0.0)
                    lo = std::min(lo, x), hi = std::max(hi, x);
            return {lo, hi};
        }

        std::string machineSection(const ReportInput &in)
        {
            const Experiment &e = in.experiment;
            const MachineInfo m = machineOf(e);
            CStream h;
            h << "<section id='machine'><h2>Machine and versions</h2><table>"
              << "<tr><th>host</th><td>" << esc(e.host) << "</td></tr><tr><th>CPU</th><td>"
              << esc(m.cpuModel.empty() ? "unknown (the log has no CPU information)" : m.cpuModel)
              << "</td></tr><tr><th>cores</th><td>" << (m.cores ? std::to_string(m.cores) : "unknown")
              << "</td></tr><tr><th>OMPL</th><td>" << esc(e.omplVersion) << "</td></tr><tr><th>Kinosteer</th><td>"
              << esc(property(e, "kinosteer version STRING").empty() ? "unknown" : property(e, "kinosteer version STRING"))
              << "</td></tr><tr><th>started</th><td>" << esc(e.startTime) << "</td></tr><tr><th>config</th><td><code>"
              << esc(in.config) << "</code></td></tr></table>";
            const std::string text = configTextOf(e);
            h << "<details id='config'><summary>Config text</summary>";
            if (text.empty())
                h << "<p class='note'>The log holds no config text (made by an older kinosteer_benchmark or another tool).</p>";
            else
                h << "<pre>" << esc(text) << "</pre>";
            h << "</details></section>";
            return h.str();
        }

        svg::Frame frame(const std::string &id, const std::string &title, const std::string &x, const std::string &y)
        {
            svg::Frame f;
            f.id = id;
            f.title = title;
            f.xLabel = x;
            f.yLabel = y;
            return f;
        }

        /// The box plots of one figure, one row per planner.
        std::string boxSection(const std::string &id, const std::string &heading, const std::string &unit,
                               const std::vector<svg::BoxRow> &rows, const std::string &note)
        {
            std::vector<double> all;
            for (const auto &r : rows)
            {
                all.push_back(r.stats.whiskerLow);
                all.push_back(r.stats.whiskerHigh);
                all.insert(all.end(), r.stats.outliers.begin(), r.stats.outliers.end());
            }
            svg::Frame f = frame(id, heading, heading + (unit.empty() ? "" : " (" + unit + ")"), "");
            f.left = 250;
            f.right = 50;
            f.top = 8;
            f.bottom = 40;
            return "<h3>" + esc(heading) + "</h3><p class='note'>" + note + "</p>" +
                   svg::boxChart(f, svg::autoAxis(all), rows);
        }

        std::string singleHtml(const ReportInput &in, const std::vector<PlannerSummary> &sums)
        {
            const Experiment &e = in.experiment;
            const double bestKnown = bestKnownLength(sums);
            const Headline hl = headlineOf(e, sums);
            CStream h;
            h << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Kinosteer report: " << esc(e.name)
              << "</title>" << kStyle << "</head><body>";
            h << "<h1>" << esc(e.name) << "</h1><p>Config <code>" << esc(in.config) << "</code>, " << e.runCount
              << " runs per planner, " << e.timeLimit << " s each, seed " << e.seed << ", " << esc(e.host) << ", "
              << esc(e.startTime) << " (OMPL " << esc(e.omplVersion) << ")</p>";
            // The headline: what the analytical connections reach against the sampled ones.
            h << "<p class='headline' id='headline'>";
            if (hl.analyticalPlanners)
                h << "<b>Analytical connections</b> (" << hl.analyticalPlanners << " planners): " << hl.analyticalSolved
                  << "/" << hl.analyticalRuns << " runs solved, " << hl.analyticalExact
                  << " arriving exactly at the goal (goal distance ≤ 1e-9). ";
            if (hl.sampledPlanners)
            {
                h << "<b>Sampled connections</b> (" << hl.sampledPlanners << " planners): " << hl.sampledSolved << "/"
                  << hl.sampledRuns << " runs solved in " << e.timeLimit << " s";
                if (std::isfinite(hl.tolerance))
                    h << ", " << hl.sampledWithinTolerance << " ended within the goal tolerance " << sig(hl.tolerance);
                h << "; the closest final goal distance " << sig(hl.sampledClosest) << ", median "
                  << sig(hl.sampledMedianGoalDistance) << ".";
            }
            if (!hl.analyticalPlanners && !hl.sampledPlanners)
                h << sums.size() << " planners without a connection mode.";
            if (!hl.fastest.empty())
                h << "<br>Fastest to a first solution: <b>" << esc(hl.fastest) << "</b>, median " << sig(hl.fastestTime)
                  << " s.";
            if (!hl.cheapest.empty())
                h << " Lowest best cost at the end: <b>" << esc(hl.cheapest) << "</b>, median " << sig(hl.cheapestCost)
                  << ".";
            h << "</p>";
            for (const auto &w : in.sidecar.warnings)
                h << "<p class='warn'>" << esc(w) << "</p>";

            // Sampled vs analytical: ε-accuracy of the final goal distance.
            h << "<section><h2 id='accuracy-heading'>Sampled vs analytical: the accuracy a connection reaches</h2>"
                 "<p class='note'>Share of runs whose final goal distance is ≤ ε, for every ε: how close a sampled "
                 "connection gets to the goal within the time limit (solid lines), beside the analytical planners' "
                 "exact arrivals (dashed: a goal distance of 0 is drawn at the left edge).</p>";
            {
                std::vector<double> distances;
                for (const auto &s : sums)
                    distances.insert(distances.end(), s.finalGoalDistances.begin(), s.finalGoalDistances.end());
                if (std::isfinite(hl.tolerance))
                    distances.push_back(hl.tolerance);
                auto [lo, hi] = positiveRange(distances);
                if (!(lo <= hi))
                    lo = 1e-3, hi = 1.0;
                lo = std::min(lo, hi / 100.0);
                const svg::Axis x = svg::logAxis(lo, hi), y = svg::linearAxis(0.0, 1.0);
                std::vector<svg::Series> series;
                for (std::size_t i = 0; i < sums.size(); ++i)
                {
                    const auto &s = sums[i];
                    if (s.mode != "sampled" && s.mode != "analytical")
                        continue;
                    svg::Series ser;
                    ser.name = s.name;
                    ser.color = colorAt(i);
                    ser.steps = true;
                    ser.dashed = s.mode == "analytical";
                    ser.x.push_back(x.lo);
                    ser.y.push_back(0.0);
                    for (const auto &st : svg::ecdf(s.finalGoalDistances, s.runs))
                    {
                        ser.x.push_back(std::max(st.x, x.lo));
                        ser.y.push_back(st.share);
                    }
                    ser.x.push_back(x.hi);
                    ser.y.push_back(ser.y.back());
                    series.push_back(ser);
                }
                std::vector<svg::Marker> markers;
                if (std::isfinite(hl.tolerance))
                    markers.push_back({hl.tolerance, "goal tolerance " + sig(hl.tolerance)});
                svg::Frame f = frame("accuracy", "Share of runs with final goal distance at most epsilon",
                                     "ε: final goal distance", "share of runs");
                f.height = std::max(300, 40 + 16 * static_cast<int>(series.size()));
                h << svg::lineChart(f, x, y, series, markers);
            }
            const auto twins = twinRatios(sums, e.timeLimit);
            h << "<table id='twins'><tr><th>sampled planner</th><th>solved</th><th>median final goal distance</th>"
                 "<th>closest</th><th>analytical twin</th><th>solved</th><th>exact arrivals</th>"
                 "<th>time analytical / sampled</th><th>length analytical / sampled</th></tr>";
            for (const auto &t : twins)
            {
                const auto sOf = [&](const std::string &n) {
                    return *std::find_if(sums.begin(), sums.end(), [&](const PlannerSummary &p) { return p.name == n; });
                };
                const PlannerSummary s = sOf(t.sampled), a = sOf(t.analytical);
                const svg::BoxStats g = svg::boxStats(s.finalGoalDistances);
                double closest = std::numeric_limits<double>::quiet_NaN();
                for (double d : s.finalGoalDistances)
                    if (std::isfinite(d) && !(d >= closest))
                        closest = d;
                h << "<tr><td>" << esc(s.name) << "</td><td>" << s.solved << "/" << s.runs << "</td><td>"
                  << sig(g.median) << "</td><td>" << sig(closest) << "</td><td>" << esc(a.name) << "</td><td>"
                  << a.solved << "/" << a.runs << "</td><td>" << a.exactArrivals << "/" << a.runs << "</td><td>"
                  << ratioText(t.timeRatio, t.timeIsUpperBound) << "</td><td>" << ratioText(t.lengthRatio, false)
                  << "</td></tr>";
            }
            h << "</table><p class='note'>Time: median time to first solution, a run that did not solve counted "
                 "as never; when the sampled planner solved fewer than half its runs its median exceeds the "
                 "time limit and the ratio is an upper bound (&lt;). Length: median solved path lengths (– when "
                 "either solved none).</p></section>";

            // Convergence over time.
            h << "<section><h2 id='convergence-heading'>Convergence: best cost over time</h2><p class='note'>Median "
                 "best cost (progress property <code>best cost</code>) at every progress sample time, each run's "
                 "last sample carried forward, over the runs that have a solution by then; band: interquartile "
                 "range. A planner that stops at its first solution is a dot.</p>";
            {
                std::vector<double> times, costs;
                std::vector<std::string> none;
                for (const auto &s : sums)
                {
                    if (s.convergence.empty())
                        none.push_back(s.name);
                    for (const auto &c : s.convergence)
                    {
                        times.push_back(c.time);
                        costs.push_back(c.q1);
                        costs.push_back(c.q3);
                    }
                }
                times.push_back(e.timeLimit);
                auto [lo, hi] = positiveRange(times);
                if (!(lo <= hi))
                    lo = 1e-3, hi = 1.0;
                std::vector<double> finiteCosts;
                for (double c : costs)
                    if (std::isfinite(c))
                        finiteCosts.push_back(c);
                const auto [cmin, cmax] = finiteCosts.empty() ? std::pair(0.0, 1.0)
                                                              : std::pair(*std::min_element(finiteCosts.begin(), finiteCosts.end()),
                                                                          *std::max_element(finiteCosts.begin(), finiteCosts.end()));
                const svg::Axis x = svg::logAxis(lo, hi), y = svg::linearAxis(cmin, cmax);
                std::vector<svg::Series> series;
                for (std::size_t i = 0; i < sums.size(); ++i)
                {
                    if (sums[i].convergence.empty())
                        continue;
                    svg::Series ser;
                    ser.name = sums[i].name;
                    ser.color = colorAt(i);
                    ser.steps = true;
                    for (const auto &c : sums[i].convergence)
                    {
                        ser.x.push_back(c.time);
                        ser.y.push_back(c.median);
                        ser.lo.push_back(c.q1);
                        ser.hi.push_back(c.q3);
                    }
                    series.push_back(ser);
                }
                svg::Frame f = frame("convergence", "Median best cost over time", "time (s)", "best cost");
                f.height = std::max(300, 40 + 16 * static_cast<int>(series.size()));
                h << svg::lineChart(f, x, y, series, {{e.timeLimit, "time limit"}});
                if (!none.empty())
                {
                    h << "<p class='note'>No solution in any run: ";
                    for (std::size_t i = 0; i < none.size(); ++i)
                        h << (i ? ", " : "") << esc(none[i]);
                    h << ".</p>";
                }
            }
            h << "</section>";

            // Share solved by time t.
            h << "<section><h2 id='solved-by-time-heading'>Share of runs solved by time t</h2><p class='note'>"
                 "Empirical CDF of the time to first solution (the first progress sample with a finite best cost, "
                 "or the run's time) over all runs of a planner.</p>";
            {
                std::vector<double> times{e.timeLimit};
                for (const auto &s : sums)
                    times.insert(times.end(), s.firstSolutionTimes.begin(), s.firstSolutionTimes.end());
                auto [lo, hi] = positiveRange(times);
                if (!(lo <= hi))
                    lo = 1e-3, hi = 1.0;
                const svg::Axis x = svg::logAxis(lo, hi), y = svg::linearAxis(0.0, 1.0);
                std::vector<svg::Series> series;
                std::vector<std::string> never;
                for (std::size_t i = 0; i < sums.size(); ++i)
                {
                    const auto steps = svg::ecdf(sums[i].firstSolutionTimes, sums[i].runs);
                    if (steps.empty())
                    {
                        never.push_back(sums[i].name);
                        continue;
                    }
                    svg::Series ser;
                    ser.name = sums[i].name;
                    ser.color = colorAt(i);
                    ser.steps = true;
                    ser.x.push_back(x.lo);
                    ser.y.push_back(0.0);
                    for (const auto &st : steps)
                    {
                        ser.x.push_back(st.x);
                        ser.y.push_back(st.share);
                    }
                    ser.x.push_back(x.hi);
                    ser.y.push_back(ser.y.back());
                    series.push_back(ser);
                }
                svg::Frame f = frame("solved-by-time", "Share of runs solved by time t", "time t (s)", "share solved");
                f.height = std::max(300, 40 + 16 * static_cast<int>(series.size()));
                h << svg::lineChart(f, x, y, series, {{e.timeLimit, "time limit"}});
                if (!never.empty())
                {
                    h << "<p class='note'>Never solved: ";
                    for (std::size_t i = 0; i < never.size(); ++i)
                        h << (i ? ", " : "") << esc(never[i]);
                    h << ".</p>";
                }
            }
            h << "</section>";

            // The table.
            bool hasWarnings = false;
            for (const auto &s : sums)
                hasWarnings = hasWarnings || s.omplWarnings >= 0 || s.omplErrors >= 0;
            h << "<section><h2>Planners</h2><table id='planners'><tr><th>planner</th><th>mode</th><th>success</th>"
                 "<th>approx.</th><th>crashed</th><th>median time (s)</th><th>median first solution (s)</th>"
                 "<th>median length (m)</th><th>length / best</th><th>median goal distance</th><th>median cusps</th>";
            if (hasWarnings)
                h << "<th>OMPL warnings</th><th>OMPL errors</th>";
            h << "</tr>";
            for (std::size_t i = 0; i < sums.size(); ++i)
            {
                const auto &s = sums[i];
                h << "<tr><td style='color:" << colorAt(i) << "'>" << esc(s.name) << "</td><td>" << esc(s.mode)
                  << "</td><td>" << s.solved << "/" << s.runs << "</td><td>" << s.approximate << "</td><td>" << s.crashed
                  << "</td><td>" << fixed(s.medianTime) << "</td><td>" << sig(censoredMedian(s.firstSolutionTimes, s.runs))
                  << "</td><td>" << fixed(s.medianLength) << "</td><td>" << fixed(s.medianLength / bestKnown)
                  << "</td><td>" << fixed(s.medianGoalDistance, 6) << "</td><td>" << fixed(s.medianCusps, 1) << "</td>";
                if (hasWarnings)
                    h << "<td>" << (s.omplWarnings >= 0 ? std::to_string(s.omplWarnings) : "–") << "</td><td>"
                      << (s.omplErrors >= 0 ? std::to_string(s.omplErrors) : "–") << "</td>";
                h << "</tr>";
            }
            h << "</table></section>";

            // Box plots.
            auto rows = [&](std::vector<double> PlannerSummary::*field, const char *empty) {
                std::vector<svg::BoxRow> out;
                for (std::size_t i = 0; i < sums.size(); ++i)
                    out.push_back({sums[i].name, colorAt(i), svg::boxStats(sums[i].*field), empty});
                return out;
            };
            const std::string boxNote = "Box: quartiles (linear interpolation, type 7) and median; whiskers: the "
                                        "extreme runs within 1.5 interquartile ranges of the box; circles: runs beyond.";
            h << "<section id='boxes'><h2>Distributions</h2>";
            h << boxSection("box-time", "Time to first solution", "s", rows(&PlannerSummary::firstSolutionTimes, "no solution"),
                            "Solved runs. " + boxNote);
            h << boxSection("box-length", "Path length", "m", rows(&PlannerSummary::lengths, "no path"),
                            "Runs that produced a path, approximate ones included. " + boxNote);
            h << boxSection("box-goal-distance", "Final goal distance", "", rows(&PlannerSummary::finalGoalDistances, "no value"),
                            "All runs. " + boxNote);
            bool hasMemory = false;
            for (const auto &s : sums)
                hasMemory = hasMemory || !s.memory.empty();
            if (hasMemory)
                h << boxSection("box-memory", "Memory", "MB", rows(&PlannerSummary::memory, "not measured"),
                                "Peak resident memory of each run's process (run property <code>peak memory</code>). " + boxNote);
            h << "</section>";

            std::vector<std::string> names;
            for (const auto &p : sums)
                names.push_back(p.name);
            h << "<section><h2>World and best paths</h2>" << worldSection(in, names) << "</section>";
            h << machineSection(in);
            h << "</body></html>\n";
            return h.str();
        }

        ReportFiles renderSingle(const ReportInput &in)
        {
            const auto sums = summarize(in.experiment);
            ReportFiles out;
            std::ostringstream json;
            detail::JsonWriter writer(json, detail::NonFinite::Null);
            writer.beginObject();
            experimentMembers(writer, in);
            writer.endObject();
            out.json = json.str();
            out.html = singleHtml(in, sums);
            return out;
        }

        /// Several experiments side by side: per planner (name and mode), one column group per input.
        ReportFiles renderComparison(const std::vector<ReportInput> &inputs)
        {
            std::vector<std::vector<PlannerSummary>> sums;
            std::vector<std::string> rows;  // planner names, in order of first appearance
            for (const auto &in : inputs)
            {
                sums.push_back(summarize(in.experiment));
                for (const auto &s : sums.back())
                    if (std::find(rows.begin(), rows.end(), s.name) == rows.end())
                        rows.push_back(s.name);
            }
            auto find = [&](std::size_t log, const std::string &name) -> const PlannerSummary * {
                for (const auto &s : sums[log])
                    if (s.name == name)
                        return &s;
                return nullptr;
            };
            // Ratios to the first log, and whether the difference exceeds the run-to-run spread.
            struct Relative
            {
                double time{std::numeric_limits<double>::quiet_NaN()}, length{std::numeric_limits<double>::quiet_NaN()};
                bool timeBeyond{false}, lengthBeyond{false};
            };
            auto relative = [&](std::size_t log, const std::string &name) {
                Relative r;
                const PlannerSummary *s = find(log, name), *base = find(0, name);
                if (!s || !base)
                    return r;
                r.time = s->medianTime / base->medianTime;
                r.length = s->medianLength / base->medianLength;
                r.timeBeyond = differsBeyondSpread(s->solvedTimes, base->solvedTimes);
                r.lengthBeyond = differsBeyondSpread(s->solvedLengths, base->solvedLengths);
                return r;
            };

            ReportFiles out;
            std::ostringstream json;
            detail::JsonWriter w(json, detail::NonFinite::Null);
            w.beginObject().key("logs").beginArray();
            for (const auto &in : inputs)
            {
                w.beginObject().member("label", in.label).member("log", in.log);
                experimentMembers(w, in);
                w.endObject();
            }
            w.endArray().key("comparison").beginArray();
            for (const auto &row : rows)
            {
                std::string mode;
                for (std::size_t i = 0; i < inputs.size() && mode.empty(); ++i)
                    if (const PlannerSummary *s = find(i, row))
                        mode = s->mode;
                w.beginObject().member("name", row).member("mode", mode).key("logs").beginArray();
                for (std::size_t i = 0; i < inputs.size(); ++i)
                {
                    const PlannerSummary *s = find(i, row);
                    if (!s)
                    {
                        w.null();
                        continue;
                    }
                    const Relative r = relative(i, row);
                    w.beginObject()
                        .member("label", inputs[i].label)
                        .member("runs", s->runs)
                        .member("solved", s->solved)
                        .member("success_rate", successRate(*s))
                        .member("median_time", s->medianTime)
                        .member("median_length", s->medianLength)
                        .member("median_goal_distance", s->medianGoalDistance)
                        .member("time_ratio", r.time)
                        .member("length_ratio", r.length)
                        .member("time_beyond_spread", r.timeBeyond)
                        .member("length_beyond_spread", r.lengthBeyond)
                        .endObject();
                }
                w.endArray().endObject();
            }
            w.endArray().endObject();
            out.json = json.str();

            std::string title;
            for (std::size_t i = 0; i < inputs.size(); ++i)
                title += (i ? " vs " : "") + inputs[i].label;
            CStream h;
            h << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Kinosteer comparison: " << esc(title)
              << "</title>" << kStyle << "</head><body><h1>Comparison: " << esc(title) << "</h1>";
            h << "<h2>Logs</h2><table id='logs'><tr><th>label</th><th>log</th><th>experiment</th><th>system</th>"
                 "<th>config</th><th>runs</th><th>time limit (s)</th><th>seed</th><th>host</th><th>CPU</th>"
                 "<th>cores</th><th>started</th><th>OMPL</th><th>Kinosteer</th></tr>";
            for (const auto &in : inputs)
            {
                const Experiment &e = in.experiment;
                const MachineInfo m = machineOf(e);
                h << "<tr><td>" << esc(in.label) << "</td><td><code>" << esc(in.log) << "</code></td><td>"
                  << esc(e.name) << "</td><td>" << esc(property(e, "system STRING")) << "</td><td><code>"
                  << esc(in.config) << "</code></td><td>" << e.runCount << "</td><td>" << e.timeLimit << "</td><td>"
                  << e.seed << "</td><td>" << esc(e.host) << "</td><td>" << esc(m.cpuModel) << "</td><td>"
                  << (m.cores ? std::to_string(m.cores) : "") << "</td><td>" << esc(e.startTime) << "</td><td>"
                  << esc(e.omplVersion) << "</td><td>" << esc(property(e, "kinosteer version STRING")) << "</td></tr>";
            }
            h << "</table>";
            for (const auto &in : inputs)
                for (const auto &wn : in.sidecar.warnings)
                    h << "<p class='warn'>" << esc(in.label) << ": " << esc(wn) << "</p>";
            for (const auto &in : inputs)
            {
                const std::string text = configTextOf(in.experiment);
                if (!text.empty())
                    h << "<details class='config'><summary>Config text of " << esc(in.label) << "</summary><pre>"
                      << esc(text) << "</pre></details>";
            }

            const std::size_t cols = inputs.size() > 1 ? 6 : 4;
            h << "<h2>Planners</h2><p class='note'>× columns: median time and length relative to the first log ("
              << esc(inputs[0].label) << "); <span class='beyond'>bold red</span>: the interquartile ranges of the "
                 "two logs' solved runs (their times, their lengths) are disjoint, a difference beyond the "
                 "run-to-run spread.</p><table id='comparison'><tr><th rowspan='2'>planner</th><th rowspan='2'>mode</th>";
            for (std::size_t i = 0; i < inputs.size(); ++i)
                h << "<th colspan='" << (i ? cols : 4) << "'>" << esc(inputs[i].label) << "</th>";
            h << "</tr><tr>";
            for (std::size_t i = 0; i < inputs.size(); ++i)
            {
                h << "<th>success</th><th>median time (s)</th><th>median length (m)</th><th>median goal distance</th>";
                if (i)
                    h << "<th>time ×</th><th>length ×</th>";
            }
            h << "</tr>";
            for (std::size_t r = 0; r < rows.size(); ++r)
            {
                std::string mode;
                for (std::size_t i = 0; i < inputs.size() && mode.empty(); ++i)
                    if (const PlannerSummary *s = find(i, rows[r]))
                        mode = s->mode;
                h << "<tr><td style='color:" << colorAt(r) << "'>" << esc(rows[r]) << "</td><td>" << esc(mode)
                  << "</td>";
                for (std::size_t i = 0; i < inputs.size(); ++i)
                {
                    const PlannerSummary *s = find(i, rows[r]);
                    if (!s)
                    {
                        h << "<td colspan='" << (i ? cols : 4) << "' style='text-align:center'>not run</td>";
                        continue;
                    }
                    h << "<td>" << s->solved << "/" << s->runs << "</td><td>" << fixed(s->medianTime) << "</td><td>"
                      << fixed(s->medianLength) << "</td><td>" << fixed(s->medianGoalDistance, 6) << "</td>";
                    if (i)
                    {
                        const Relative rel = relative(i, rows[r]);
                        h << "<td" << (rel.timeBeyond ? " class='beyond'" : "") << ">" << ratioText(rel.time, false)
                          << "</td><td" << (rel.lengthBeyond ? " class='beyond'" : "") << ">"
                          << ratioText(rel.length, false) << "</td>";
                    }
                }
                h << "</tr>";
            }
            h << "</table><h2>World and best paths</h2>";
            for (const auto &in : inputs)
                h << "<div style='display:inline-block;vertical-align:top;margin:0 1em 1em 0'><h3>" << esc(in.label)
                  << "</h3>" << worldSection(in, rows) << "</div>";
            // The distributions, one box per planner and log.
            auto boxRows = [&](std::vector<double> PlannerSummary::*field, const char *empty) {
                std::vector<svg::BoxRow> out;
                for (std::size_t r = 0; r < rows.size(); ++r)
                    for (std::size_t i = 0; i < inputs.size(); ++i)
                        if (const PlannerSummary *s = find(i, rows[r]))
                            out.push_back({inputs[i].label + ": " + rows[r], colorAt(r), svg::boxStats(s->*field), empty});
                return out;
            };
            const std::string boxNote = "Box: quartiles (type 7) and median; whiskers within 1.5 IQR; circles: runs beyond.";
            h << "<section id='boxes'><h2>Distributions</h2>";
            h << boxSection("box-time", "Time to first solution", "s", boxRows(&PlannerSummary::firstSolutionTimes, "no solution"),
                            "Solved runs. " + boxNote);
            h << boxSection("box-length", "Path length", "m", boxRows(&PlannerSummary::lengths, "no path"),
                            "Runs that produced a path. " + boxNote);
            h << boxSection("box-goal-distance", "Final goal distance", "", boxRows(&PlannerSummary::finalGoalDistances, "no value"),
                            "All runs. " + boxNote);
            h << "</section></body></html>\n";
            out.html = h.str();
            return out;
        }

        /// The sidecar's numbers: "%.17g" in the "C" locale, so a rebuilt report draws the same figures.
        void putNumbers(std::ostream &out, std::initializer_list<double> values)
        {
            bool first = true;
            for (double v : values)
            {
                out << (first ? "" : " ") << formatPrecision(v, 17);
                first = false;
            }
        }

        std::string oneLine(std::string s)
        {
            std::replace(s.begin(), s.end(), '\n', ' ');
            return s;
        }

        /// Line reader of the sidecar, with file:line messages.
        class SidecarCursor
        {
        public:
            SidecarCursor(std::istream &in, std::string source) : in_(in), source_(std::move(source)) {}

            [[noreturn]] void fail(const std::string &expected) const
            {
                throw LogFormatError(source_ + ":" + std::to_string(line_) + ": expected " + expected + ", got " +
                                     (eof_ ? std::string("the end of the file") : "'" + text_ + "'"));
            }

            const std::string &next(const std::string &expected)
            {
                ++line_;
                if (!std::getline(in_, text_))
                {
                    eof_ = true;
                    fail(expected);
                }
                return text_;
            }

            /// A line "KEYWORD v1 … vN" (N = @p n, or any number when @p n < 0) of numbers.
            std::vector<double> numbers(const std::string &keyword, int n, const std::string &expected)
            {
                next(expected);
                std::vector<double> out;
                std::size_t pos = 0;
                if (!keyword.empty())
                {
                    if (text_.compare(0, keyword.size() + 1, keyword + " ") != 0)
                        fail(expected);
                    pos = keyword.size() + 1;
                }
                while (pos < text_.size())
                {
                    const std::size_t space = std::min(text_.find(' ', pos), text_.size());
                    double v = 0.0;
                    const std::string token = text_.substr(pos, space - pos);
                    // inf and nan stand for a missing value (a path length of an unsolved run).
                    if (token == "inf" || token == "-inf" || token == "nan")
                        v = token == "nan" ? std::numeric_limits<double>::quiet_NaN()
                                           : (token[0] == '-' ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
                    else if (token.empty() || token[0] == ' ' || parseDouble(token, v) != ParsedNumber::Ok)
                        fail(expected);
                    out.push_back(v);
                    pos = space == text_.size() ? space : space + 1;
                }
                if (n >= 0 && out.size() != static_cast<std::size_t>(n))
                    fail(expected);
                return out;
            }

            std::size_t count(const std::string &keyword)
            {
                const std::string what = "'" + keyword + " N'";
                const auto v = numbers(keyword, 1, what);
                if (!(v[0] >= 0.0) || v[0] != std::floor(v[0]) || v[0] > 1e9)
                    fail(what + " with a whole number N");
                return static_cast<std::size_t>(v[0]);
            }

        private:
            std::istream &in_;
            std::string source_, text_;
            std::size_t line_{0};
            bool eof_{false};
        };

        std::array<double, 3> triple(const std::vector<double> &v) { return {v[0], v[1], v[2]}; }
    }  // namespace

    ReportFiles renderReport(const std::vector<ReportInput> &inputs)
    {
        if (inputs.empty())
            throw std::invalid_argument("renderReport: no experiment to report");
        return inputs.size() == 1 ? renderSingle(inputs.front()) : renderComparison(inputs);
    }

    std::string addReportFiles(OutputSet &out, const std::string &dir, const ReportFiles &files)
    {
        const std::string report = dir + "/report.html";
        out.add(dir + "/summary.json", files.json);
        out.add(report, files.html);
        return report;
    }

    ReportFiles renderRunReport(const IniConfig &config, const BenchmarkResult &result)
    {
        ReportInput in;
        in.label = result.experiment.name;
        in.config = config.path();
        in.experiment = result.experiment;
        in.hasDrawing = true;
        in.sidecar.drawing = result.drawing;
        in.sidecar.paths = result.paths;
        in.sidecar.warnings = result.warnings;
        return renderReport({in});
    }

    void writeDrawing(std::ostream &stream, const DrawingSidecar &s)
    {
        CStream out;  // the caller's stream may carry any locale: counts and numbers go through "C"
        const ProblemDrawing &d = s.drawing;
        out << "kinosteer drawing 1\nbounds ";
        putNumbers(out, {d.bounds[0], d.bounds[1], d.bounds[2], d.bounds[3]});
        out << "\nstart ";
        putNumbers(out, {d.start[0], d.start[1], d.start[2]});
        out << "\ngoal ";
        putNumbers(out, {d.goal[0], d.goal[1], d.goal[2]});
        out << "\npolygons " << d.polygons.size() << '\n';
        for (const auto &poly : d.polygons)
        {
            out << poly.size();
            for (const auto &p : poly)
                out << ' ' << formatPrecision(p[0], 17) << ' ' << formatPrecision(p[1], 17);
            out << '\n';
        }
        out << "circles " << d.circles.size() << '\n';
        for (const auto &c : d.circles)
        {
            putNumbers(out, {c[0], c[1], c[2]});
            out << '\n';
        }
        out << "warnings " << s.warnings.size() << '\n';
        for (const auto &w : s.warnings)
            out << oneLine(w) << '\n';
        out << "paths " << s.paths.size() << '\n';
        for (const auto &p : s.paths)
        {
            out << "path " << p.run << ' ' << (p.solved ? 1 : 0) << ' ' << formatPrecision(p.length, 17) << ' ' << p.poses.size() << '\n'
                << oneLine(p.planner) << '\n';
            for (const auto &q : p.poses)
            {
                putNumbers(out, {q[0], q[1], q[2]});
                out << '\n';
            }
        }
        out << "end\n";
        stream << out.str();
    }

    std::string drawingText(const DrawingSidecar &sidecar)
    {
        CStream text;
        writeDrawing(text, sidecar);
        return text.str();
    }

    void writeDrawingFile(const std::string &path, const DrawingSidecar &sidecar)
    {
        writeFileAtomically(path, drawingText(sidecar));
    }

    DrawingSidecar readDrawing(std::istream &in, const std::string &source)
    {
        SidecarCursor c(in, source);
        DrawingSidecar s;
        if (c.next("'kinosteer drawing 1'") != "kinosteer drawing 1")
            c.fail("'kinosteer drawing 1' (a Kinosteer drawing sidecar, format 1)");
        const auto b = c.numbers("bounds", 4, "'bounds XMIN YMIN XMAX YMAX'");
        s.drawing.bounds = {b[0], b[1], b[2], b[3]};
        if (!(b[2] > b[0] && b[3] > b[1]) || !std::isfinite(b[2] - b[0]) || !std::isfinite(b[3] - b[1]))
            c.fail("finite bounds with XMIN < XMAX and YMIN < YMAX");
        s.drawing.start = triple(c.numbers("start", 3, "'start X Y THETA'"));
        s.drawing.goal = triple(c.numbers("goal", 3, "'goal X Y THETA'"));
        const std::size_t npoly = c.count("polygons");
        for (std::size_t i = 0; i < npoly; ++i)
        {
            const std::string what = "a polygon 'K x1 y1 … xK yK'";
            const auto v = c.numbers("", -1, what);
            // K is compared with the line's length before it is converted (K may be 1e300 or inf).
            if (v.empty() || !(v[0] >= 1 && v[0] <= static_cast<double>(v.size())) || v[0] != std::floor(v[0]) ||
                v.size() != 1 + 2 * static_cast<std::size_t>(v[0]))
                c.fail(what);
            std::vector<std::array<double, 2>> poly;
            for (std::size_t k = 1; k + 1 < v.size(); k += 2)
                poly.push_back({v[k], v[k + 1]});
            s.drawing.polygons.push_back(poly);
        }
        const std::size_t ncirc = c.count("circles");
        for (std::size_t i = 0; i < ncirc; ++i)
            s.drawing.circles.push_back(triple(c.numbers("", 3, "a circle 'CX CY R'")));
        const std::size_t nwarn = c.count("warnings");
        for (std::size_t i = 0; i < nwarn; ++i)
            s.warnings.push_back(c.next("a warning line"));
        const std::size_t npaths = c.count("paths");
        for (std::size_t i = 0; i < npaths; ++i)
        {
            const std::string what = "'path RUN SOLVED LENGTH POSES'";
            const auto h = c.numbers("path", 4, what);
            if (!(h[0] >= 0 && h[0] <= std::numeric_limits<unsigned int>::max()) || h[0] != std::floor(h[0]) ||
                (h[1] != 0 && h[1] != 1) || h[3] < 0 ||
                h[3] != std::floor(h[3]) || h[3] > 1e9)
                c.fail(what + " with whole RUN and POSES and SOLVED 0 or 1");
            RunPath p;
            p.run = static_cast<unsigned int>(h[0]);
            p.solved = h[1] == 1;
            p.length = h[2];
            p.planner = c.next("the planner name of a path");
            if (p.planner.empty())
                c.fail("the planner name of a path");
            for (std::size_t k = 0; k < static_cast<std::size_t>(h[3]); ++k)
                p.poses.push_back(triple(c.numbers("", 3, "a pose 'X Y THETA'")));
            s.paths.push_back(std::move(p));
        }
        if (c.next("'end'") != "end")
            c.fail("'end'");
        return s;
    }

    std::string drawingPathFor(const std::string &logPath)
    {
        const std::string ext = ".log";
        if (logPath.size() > ext.size() && logPath.compare(logPath.size() - ext.size(), ext.size(), ext) == 0)
            return logPath.substr(0, logPath.size() - ext.size()) + ".paths";
        return logPath + ".paths";
    }

    ReportInput readReportInput(const std::string &logPath)
    {
        ReportInput in;
        in.log = logPath;
        in.experiment = readLogFile(logPath);
        in.label = std::filesystem::path(logPath).stem().string();
        in.config = property(in.experiment, "config STRING");
        const std::string sidecar = drawingPathFor(logPath);
        std::error_code ec;
        if (std::filesystem::exists(sidecar, ec))
        {
            std::ifstream f(sidecar, std::ios::binary);
            if (!f)
                throw LogFormatError(sidecar + ": cannot open drawing sidecar: " + std::strerror(errno));
            in.sidecar = readDrawing(f, sidecar);
            in.hasDrawing = true;
        }
        else
        {
            in.note = "No drawing sidecar " + sidecar +
                      " beside the log (an OMPL log holds no geometry): the world and the best paths are not drawn.";
            std::istringstream setup(in.experiment.setup);
            std::string line;
            const std::string prefix = "warning: ";
            while (std::getline(setup, line))
                if (line.compare(0, prefix.size(), prefix) == 0)
                    in.sidecar.warnings.push_back(line.substr(prefix.size()));
        }
        return in;
    }

    void uniqueLabels(std::vector<ReportInput> &inputs)
    {
        auto repeated = [&](const std::string &label) {
            return std::count_if(inputs.begin(), inputs.end(), [&](const ReportInput &i) { return i.label == label; }) >
                   1;
        };
        std::vector<bool> clash(inputs.size());
        for (std::size_t i = 0; i < inputs.size(); ++i)
            clash[i] = repeated(inputs[i].label);
        for (std::size_t i = 0; i < inputs.size(); ++i)
            if (clash[i])
            {
                const std::string parent =
                    std::filesystem::path(inputs[i].log).parent_path().filename().string();
                if (!parent.empty())
                    inputs[i].label = parent + "/" + inputs[i].label;
            }
        for (std::size_t i = 0; i < inputs.size(); ++i)
            clash[i] = repeated(inputs[i].label);
        std::map<std::string, int> seen;
        for (std::size_t i = 0; i < inputs.size(); ++i)
            if (clash[i])
            {
                const std::string base = inputs[i].label;
                inputs[i].label = base + " (" + std::to_string(++seen[base]) + ")";
            }
    }
}  // namespace kinosteer::harness

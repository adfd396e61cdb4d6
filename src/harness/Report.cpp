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
#include "harness/BenchmarkLogReader.h"

namespace kinosteer::harness
{
    namespace
    {
        double median(std::vector<double> v)
        {
            if (v.empty())
                return std::numeric_limits<double>::quiet_NaN();
            std::sort(v.begin(), v.end());
            const std::size_t n = v.size();
            return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
        }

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

        std::string esc(const std::string &s)
        {
            std::string o;
            for (char c : s)
                switch (c)
                {
                    case '<': o += "&lt;"; break;
                    case '>': o += "&gt;"; break;
                    case '&': o += "&amp;"; break;
                    case '"': o += "&quot;"; break;
                    default: o += c;
                }
            return o;
        }

        std::string fixed(double v, int digits = 3)
        {
            if (std::isnan(v))
                return "–";
            return formatFixed(v, digits);
        }

        const char *kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                 "#17becf", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22"};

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
                s << "<polyline fill='none' stroke-width='2' stroke='" << kColors[colorOf(p.planner) % 10] << "' points='";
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

        /// One horizontal strip of dots per planner (a distribution at a glance).
        std::string stripSvg(const std::vector<PlannerSummary> &sums, std::vector<double> PlannerSummary::*field,
                             const std::string &unit)
        {
            double hi = 0.0;
            for (const auto &p : sums)
                for (double v : p.*field)
                    if (std::isfinite(v))
                        hi = std::max(hi, v);
            if (hi <= 0.0)
                hi = 1.0;
            const double left = 230, width = 420, row = 22;
            CStream s;
            s << std::setprecision(5);
            s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << left + width + 40 << "' height='"
              << row * sums.size() + 30 << "'>";
            for (std::size_t i = 0; i < sums.size(); ++i)
            {
                const double y = row * i + 15;
                s << "<text x='0' y='" << y + 4 << "' font-size='12'>" << esc(sums[i].name) << "</text>";
                s << "<line x1='" << left << "' x2='" << left + width << "' y1='" << y << "' y2='" << y
                  << "' stroke='#ddd'/>";
                for (double v : sums[i].*field)
                    if (std::isfinite(v))
                        s << "<circle cx='" << left + width * v / hi << "' cy='" << y << "' r='3' fill='"
                          << kColors[i % 10] << "' fill-opacity='0.6'/>";
            }
            const double y = row * sums.size() + 20;
            s << "<text x='" << left << "' y='" << y << "' font-size='11'>0</text><text x='" << left + width - 40
              << "' y='" << y << "' font-size='11'>" << fixed(hi, 2) << " " << unit << "</text></svg>";
            return s.str();
        }
    }  // namespace

    std::vector<PlannerSummary> summarize(const Experiment &e)
    {
        std::vector<PlannerSummary> out;
        for (const PlannerRecord &p : e.planners)
        {
            PlannerSummary s;
            s.name = p.name;
            auto m = p.common.find("steer mode");
            s.mode = m == p.common.end() ? "" : m->second;
            std::vector<double> cusps, solvedTimes, solvedLengths;
            for (const auto &run : p.runs)
            {
                ++s.runs;
                const bool solved = num(run, "solved BOOLEAN") == 1.0;
                if (solved)
                {
                    ++s.solved;
                    solvedTimes.push_back(num(run, "time REAL"));
                    solvedLengths.push_back(num(run, "path length REAL"));
                }
                if (num(run, "approximate solution BOOLEAN") == 1.0)
                    ++s.approximate;
                if (num(run, "crashed BOOLEAN") == 1.0)
                    ++s.crashed;
                const double len = num(run, "path length REAL");
                if (std::isfinite(len))
                {
                    s.times.push_back(num(run, "time REAL"));
                    s.lengths.push_back(len);
                    s.goalDistances.push_back(num(run, "goal distance REAL"));
                    if (std::isfinite(num(run, "cusps INTEGER")))  // systems without a heading have none
                        cusps.push_back(num(run, "cusps INTEGER"));
                }
            }
            s.medianTime = median(solvedTimes);
            s.medianLength = median(solvedLengths);
            s.medianGoalDistance = median(s.goalDistances);
            s.medianCusps = median(cusps);
            s.bestLength = solvedLengths.empty() ? std::numeric_limits<double>::quiet_NaN()
                                                 : *std::min_element(solvedLengths.begin(), solvedLengths.end());
            out.push_back(s);
        }
        return out;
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
                    .endObject();
            }
            json.endArray().key("warnings").beginArray();
            for (const auto &w : in.sidecar.warnings)
                json.value(w);
            json.endArray();
        }

        const char *kStyle =
            "<style>body{font-family:sans-serif;margin:2em;max-width:1100px}table{border-collapse:collapse}"
            "td,th{border:1px solid #ccc;padding:4px 8px;text-align:right}td:first-child,th:first-child{text-align:left}"
            ".warn{color:#a40}</style>";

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

        ReportFiles renderSingle(const ReportInput &in)
        {
            const Experiment &e = in.experiment;
            const auto sums = summarize(e);
            const double bestKnown = bestKnownLength(sums);
            ReportFiles out;
            std::ostringstream json;
            detail::JsonWriter writer(json, detail::NonFinite::Null);
            writer.beginObject();
            experimentMembers(writer, in);
            writer.endObject();
            out.json = json.str();

            CStream h;
            h << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Kinosteer report: " << esc(e.name)
              << "</title>" << kStyle << "</head><body>";
            h << "<h1>" << esc(e.name) << "</h1><p>Config <code>" << esc(in.config) << "</code>, " << e.runCount
              << " runs per planner, " << e.timeLimit << " s each, seed " << e.seed << ", " << esc(e.host) << ", "
              << esc(e.startTime) << " (OMPL " << esc(e.omplVersion) << ")</p>";
            for (const auto &w : in.sidecar.warnings)
                h << "<p class='warn'>" << esc(w) << "</p>";
            std::vector<std::string> rows;
            for (const auto &p : sums)
                rows.push_back(p.name);
            h << "<h2>World and best paths</h2>" << worldSection(in, rows);
            h << "<h2>Planners</h2><table><tr><th>planner</th><th>mode</th><th>success</th><th>approx.</th>"
                 "<th>crashed</th><th>median time (s)</th><th>median length (m)</th><th>length / best</th>"
                 "<th>median goal distance</th><th>median cusps</th></tr>";
            for (std::size_t i = 0; i < sums.size(); ++i)
            {
                const auto &s = sums[i];
                h << "<tr><td style='color:" << kColors[i % 10] << "'>" << esc(s.name) << "</td><td>" << s.mode
                  << "</td><td>" << s.solved << "/" << s.runs << "</td><td>" << s.approximate << "</td><td>" << s.crashed
                  << "</td><td>" << fixed(s.medianTime) << "</td><td>" << fixed(s.medianLength) << "</td><td>"
                  << fixed(s.medianLength / bestKnown) << "</td><td>" << fixed(s.medianGoalDistance, 6) << "</td><td>"
                  << fixed(s.medianCusps, 1) << "</td></tr>";
            }
            h << "</table><h2>Time to solution</h2>" << stripSvg(sums, &PlannerSummary::times, "s");
            h << "<h2>Path length</h2>" << stripSvg(sums, &PlannerSummary::lengths, "m");
            h << "<h2>Goal distance</h2>" << stripSvg(sums, &PlannerSummary::goalDistances, "");
            h << "</body></html>\n";
            out.html = h.str();
            return out;
        }

        std::string property(const Experiment &e, const std::string &key)
        {
            auto it = e.properties.find(key);
            return it == e.properties.end() ? "" : it->second;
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
                    w.beginObject()
                        .member("label", inputs[i].label)
                        .member("runs", s->runs)
                        .member("solved", s->solved)
                        .member("success_rate", successRate(*s))
                        .member("median_time", s->medianTime)
                        .member("median_length", s->medianLength)
                        .member("median_goal_distance", s->medianGoalDistance)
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
            h << "<h2>Logs</h2><table><tr><th>label</th><th>log</th><th>experiment</th><th>system</th><th>config</th>"
                 "<th>runs</th><th>time limit (s)</th><th>seed</th><th>host</th><th>started</th><th>OMPL</th></tr>";
            for (const auto &in : inputs)
            {
                const Experiment &e = in.experiment;
                h << "<tr><td>" << esc(in.label) << "</td><td><code>" << esc(in.log) << "</code></td><td>"
                  << esc(e.name) << "</td><td>" << esc(property(e, "system STRING")) << "</td><td><code>"
                  << esc(in.config) << "</code></td><td>" << e.runCount << "</td><td>" << e.timeLimit << "</td><td>"
                  << e.seed << "</td><td>" << esc(e.host) << "</td><td>" << esc(e.startTime) << "</td><td>"
                  << esc(e.omplVersion) << "</td></tr>";
            }
            h << "</table>";
            for (const auto &in : inputs)
                for (const auto &w : in.sidecar.warnings)
                    h << "<p class='warn'>" << esc(in.label) << ": " << esc(w) << "</p>";

            h << "<h2>Planners</h2><table><tr><th rowspan='2'>planner</th><th rowspan='2'>mode</th>";
            for (const auto &in : inputs)
                h << "<th colspan='4'>" << esc(in.label) << "</th>";
            h << "</tr><tr>";
            for (std::size_t i = 0; i < inputs.size(); ++i)
                h << "<th>success</th><th>median time (s)</th><th>median length (m)</th><th>median goal distance</th>";
            h << "</tr>";
            for (std::size_t r = 0; r < rows.size(); ++r)
            {
                std::string mode;
                for (std::size_t i = 0; i < inputs.size() && mode.empty(); ++i)
                    if (const PlannerSummary *s = find(i, rows[r]))
                        mode = s->mode;
                h << "<tr><td style='color:" << kColors[r % 10] << "'>" << esc(rows[r]) << "</td><td>" << esc(mode)
                  << "</td>";
                for (std::size_t i = 0; i < inputs.size(); ++i)
                {
                    const PlannerSummary *s = find(i, rows[r]);
                    if (!s)
                    {
                        h << "<td colspan='4' style='text-align:center'>not run</td>";
                        continue;
                    }
                    h << "<td>" << s->solved << "/" << s->runs << "</td><td>" << fixed(s->medianTime) << "</td><td>"
                      << fixed(s->medianLength) << "</td><td>" << fixed(s->medianGoalDistance, 6) << "</td>";
                }
                h << "</tr>";
            }
            h << "</table><h2>World and best paths</h2>";
            for (const auto &in : inputs)
                h << "<div style='display:inline-block;vertical-align:top;margin:0 1em 1em 0'><h3>" << esc(in.label)
                  << "</h3>" << worldSection(in, rows) << "</div>";
            // The distributions, one strip per planner and log.
            std::vector<PlannerSummary> strips;
            for (const auto &name : rows)
                for (std::size_t i = 0; i < inputs.size(); ++i)
                    if (const PlannerSummary *s = find(i, name))
                    {
                        strips.push_back(*s);
                        strips.back().name = inputs[i].label + ": " + name;
                    }
            h << "<h2>Time to solution</h2>" << stripSvg(strips, &PlannerSummary::times, "s");
            h << "<h2>Path length</h2>" << stripSvg(strips, &PlannerSummary::lengths, "m");
            h << "<h2>Goal distance</h2>" << stripSvg(strips, &PlannerSummary::goalDistances, "");
            h << "</body></html>\n";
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

    std::string writeReportFiles(const std::string &dir, const ReportFiles &files)
    {
        const std::string summary = dir + "/summary.json", report = dir + "/report.html";
        const std::string suffix = ".tmp." + std::to_string(::getpid());
        writeFileAtomically(summary + suffix, files.json);
        try
        {
            writeFileAtomically(report + suffix, files.html);
        }
        catch (...)
        {
            std::remove((summary + suffix).c_str());
            throw;
        }
        for (const auto &[tmp, path] : {std::pair(summary + suffix, summary), std::pair(report + suffix, report)})
            if (std::rename(tmp.c_str(), path.c_str()) != 0)
            {
                const int err = errno;
                std::remove((summary + suffix).c_str());
                std::remove((report + suffix).c_str());
                throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + std::strerror(err));
            }
        return report;
    }

    std::string writeReport(const std::string &dir, const IniConfig &config, const BenchmarkResult &result)
    {
        ReportInput in;
        in.label = result.experiment.name;
        in.config = config.path();
        in.experiment = result.experiment;
        in.hasDrawing = true;
        in.sidecar.drawing = result.drawing;
        in.sidecar.paths = result.paths;
        in.sidecar.warnings = result.warnings;
        return writeReportFiles(dir, renderReport({in}));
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

    void writeDrawingFile(const std::string &path, const DrawingSidecar &sidecar)
    {
        CStream text;
        writeDrawing(text, sidecar);
        writeFileAtomically(path, text.str());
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
            if (v.empty() || v[0] < 1 || v[0] != std::floor(v[0]) || v.size() != 1 + 2 * static_cast<std::size_t>(v[0]))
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
            if (h[0] < 0 || h[0] != std::floor(h[0]) || (h[1] != 0 && h[1] != 1) || h[3] < 0 ||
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

#include "kinosteer/harness/Report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <sstream>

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
            return std::strtod(it->second.c_str(), nullptr);
        }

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

        std::string jsonNum(double v)
        {
            if (!std::isfinite(v))
                return "null";
            std::ostringstream o;
            o << std::setprecision(12) << v;
            return o.str();
        }

        std::string fixed(double v, int digits = 3)
        {
            if (std::isnan(v))
                return "–";
            std::ostringstream o;
            o << std::fixed << std::setprecision(digits) << v;
            return o.str();
        }

        const char *kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                 "#17becf", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22"};

        /// The world, start, goal and the best path of each planner, as inline SVG.
        std::string worldSvg(const BenchmarkResult &r)
        {
            const auto &d = r.drawing;
            const double w = d.bounds[2] - d.bounds[0], h = d.bounds[3] - d.bounds[1];
            const double scale = 560.0 / std::max(w, h);
            auto X = [&](double x) { return (x - d.bounds[0]) * scale; };
            auto Y = [&](double y) { return (d.bounds[3] - y) * scale; };
            std::ostringstream s;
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
            std::size_t k = 0;
            for (const auto &p : r.paths)
            {
                s << "<polyline fill='none' stroke-width='2' stroke='" << kColors[k++ % 10] << "' points='";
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
            std::ostringstream s;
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

    std::string writeReport(const std::string &dir, const IniConfig &config, const BenchmarkResult &result)
    {
        const Experiment &e = result.experiment;
        const auto sums = summarize(e);
        double bestKnown = std::numeric_limits<double>::infinity();
        for (const auto &s : sums)
            if (std::isfinite(s.bestLength))
                bestKnown = std::min(bestKnown, s.bestLength);

        std::ostringstream json;
        json << "{\"experiment\":\"" << esc(e.name) << "\",\"config\":\"" << esc(config.path())
             << "\",\"seed\":" << e.seed << ",\"time_limit\":" << jsonNum(e.timeLimit) << ",\"run_count\":" << e.runCount
             << ",\"best_known_length\":" << jsonNum(bestKnown) << ",\"planners\":[";
        for (std::size_t i = 0; i < sums.size(); ++i)
        {
            const auto &s = sums[i];
            json << (i ? "," : "") << "{\"name\":\"" << esc(s.name) << "\",\"mode\":\"" << s.mode << "\",\"runs\":" << s.runs
                 << ",\"solved\":" << s.solved << ",\"approximate\":" << s.approximate << ",\"crashed\":" << s.crashed
                 << ",\"success_rate\":" << jsonNum(s.runs ? double(s.solved) / s.runs : 0.0)
                 << ",\"median_time\":" << jsonNum(s.medianTime) << ",\"median_length\":" << jsonNum(s.medianLength)
                 << ",\"median_length_relative\":" << jsonNum(s.medianLength / bestKnown)
                 << ",\"median_goal_distance\":" << jsonNum(s.medianGoalDistance)
                 << ",\"median_cusps\":" << jsonNum(s.medianCusps) << "}";
        }
        json << "],\"warnings\":[";
        for (std::size_t i = 0; i < result.warnings.size(); ++i)
            json << (i ? "," : "") << "\"" << esc(result.warnings[i]) << "\"";
        json << "]}\n";

        std::ostringstream h;
        h << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Kinosteer report: " << esc(e.name)
          << "</title><style>body{font-family:sans-serif;margin:2em;max-width:1100px}table{border-collapse:collapse}"
             "td,th{border:1px solid #ccc;padding:4px 8px;text-align:right}td:first-child,th:first-child{text-align:left}"
             ".warn{color:#a40}</style></head><body>";
        h << "<h1>" << esc(e.name) << "</h1><p>Config <code>" << esc(config.path()) << "</code>, " << e.runCount
          << " runs per planner, " << e.timeLimit << " s each, seed " << e.seed << ", " << esc(e.host) << ", "
          << esc(e.startTime) << " (OMPL " << esc(e.omplVersion) << ")</p>";
        for (const auto &w : result.warnings)
            h << "<p class='warn'>" << esc(w) << "</p>";
        h << "<h2>World and best paths</h2>" << worldSvg(result);
        h << "<h2>Planners</h2><table><tr><th>planner</th><th>mode</th><th>success</th><th>approx.</th>"
             "<th>crashed</th><th>median time (s)</th><th>median length (m)</th><th>length / best</th>"
             "<th>median goal distance</th><th>median cusps</th></tr>";
        for (std::size_t i = 0; i < sums.size(); ++i)
        {
            const auto &s = sums[i];
            h << "<tr><td style='color:" << kColors[i % 10] << "'>" << esc(s.name) << "</td><td>" << s.mode << "</td><td>"
              << s.solved << "/" << s.runs << "</td><td>" << s.approximate << "</td><td>" << s.crashed << "</td><td>"
              << fixed(s.medianTime) << "</td><td>" << fixed(s.medianLength) << "</td><td>"
              << fixed(s.medianLength / bestKnown) << "</td><td>" << fixed(s.medianGoalDistance, 6) << "</td><td>"
              << fixed(s.medianCusps, 1) << "</td></tr>";
        }
        h << "</table><h2>Time to solution</h2>" << stripSvg(sums, &PlannerSummary::times, "s");
        h << "<h2>Path length</h2>" << stripSvg(sums, &PlannerSummary::lengths, "m");
        h << "<h2>Goal distance</h2>" << stripSvg(sums, &PlannerSummary::goalDistances, "");
        h << "</body></html>\n";

        const std::string report = dir + "/report.html";
        writeFileAtomically(dir + "/summary.json", json.str());
        writeFileAtomically(report, h.str());
        return report;
    }
}  // namespace kinosteer::harness

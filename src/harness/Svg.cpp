// SPDX-License-Identifier: BSD-3-Clause
#include "harness/Svg.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/Parse.h"

namespace kinosteer::harness::svg
{
    namespace
    {
        constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

        /// A pixel coordinate: one decimal, "C" locale.
        std::string px(double v) { return formatFixed(std::round(v * 10.0) / 10.0 + 0.0, 1); }

        std::vector<double> finite(const std::vector<double> &values)
        {
            std::vector<double> out;
            for (double v : values)
                if (std::isfinite(v))
                    out.push_back(v);
            return out;
        }

        /// Every k-th label of @p n ticks, so that at most about 9 are written.
        std::size_t labelStride(std::size_t n) { return n <= 9 ? 1 : (n + 8) / 9; }
    }  // namespace

    std::string escape(const std::string &s)
    {
        std::string o;
        o.reserve(s.size());
        for (char c : s)
            switch (c)
            {
                case '<': o += "&lt;"; break;
                case '>': o += "&gt;"; break;
                case '&': o += "&amp;"; break;
                case '"': o += "&quot;"; break;
                case '\'': o += "&#39;"; break;
                default: o += c;
            }
        return o;
    }

    double quantile(const std::vector<double> &sorted, double p)
    {
        if (sorted.empty())
            return kNaN;
        const double h = (static_cast<double>(sorted.size()) - 1.0) * std::clamp(p, 0.0, 1.0);
        const std::size_t i = static_cast<std::size_t>(std::floor(h));
        if (i + 1 >= sorted.size())
            return sorted.back();
        return sorted[i] + (h - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
    }

    BoxStats boxStats(std::vector<double> values)
    {
        BoxStats b;
        values = finite(values);
        if (values.empty())
        {
            b.q1 = b.median = b.q3 = b.whiskerLow = b.whiskerHigh = kNaN;
            return b;
        }
        std::sort(values.begin(), values.end());
        b.n = values.size();
        b.q1 = quantile(values, 0.25);
        b.median = quantile(values, 0.5);
        b.q3 = quantile(values, 0.75);
        const double iqr = b.q3 - b.q1;
        const double lowFence = b.q1 - 1.5 * iqr, highFence = b.q3 + 1.5 * iqr;
        b.whiskerLow = b.q1;
        b.whiskerHigh = b.q3;
        for (double v : values)
        {
            if (v < lowFence || v > highFence)
                b.outliers.push_back(v);
            else
            {
                b.whiskerLow = std::min(b.whiskerLow, v);
                b.whiskerHigh = std::max(b.whiskerHigh, v);
            }
        }
        return b;
    }

    std::vector<Step> ecdf(std::vector<double> values, std::size_t total)
    {
        values = finite(values);
        std::sort(values.begin(), values.end());
        std::vector<Step> out;
        if (total == 0)
            return out;
        for (std::size_t i = 0; i < values.size(); ++i)
        {
            const double share = static_cast<double>(i + 1) / static_cast<double>(total);
            if (!out.empty() && out.back().x == values[i])
                out.back().share = share;
            else
                out.push_back({values[i], share});
        }
        return out;
    }

    std::vector<double> linearTicks(double lo, double hi, int target)
    {
        if (!std::isfinite(lo) || !std::isfinite(hi))
            return {};
        if (hi < lo)
            std::swap(lo, hi);
        if (hi == lo)
            return {lo};
        const double raw = (hi - lo) / std::max(1, target);
        const double mag = std::pow(10.0, std::floor(std::log10(raw)));
        const double norm = raw / mag;
        const double step = (norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0) * mag;
        const double first = std::floor(lo / step + 1e-9), last = std::ceil(hi / step - 1e-9);
        std::vector<double> ticks;
        for (double k = first; k <= last + 0.5; k += 1.0)
            ticks.push_back(k * step + 0.0);  // + 0.0: no "-0"
        return ticks;
    }

    std::vector<double> decadeTicks(double lo, double hi)
    {
        if (!(lo > 0.0) || !(hi >= lo) || !std::isfinite(hi))
            return {};
        int first = static_cast<int>(std::floor(std::log10(lo) + 1e-12));
        int last = static_cast<int>(std::ceil(std::log10(hi) - 1e-12));
        if (last <= first)
            last = first + 1;
        std::vector<double> ticks;
        for (int k = first; k <= last; ++k)
        {
            double v = 0.0;
            parseDouble("1e" + std::to_string(k), v);  // the nearest double of 10^k, as written
            ticks.push_back(v);
        }
        return ticks;
    }

    std::string tickLabel(double v)
    {
        const double a = std::abs(v);
        if (a < 1e-300)
            return "0";
        if (a >= 1e-4 && a < 1e6)
            return formatPrecision(v, 6);
        return formatPrecision(v, 3);
    }

    double Axis::fraction(double v) const
    {
        double f = 0.0;
        if (log)
            f = v > 0.0 ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : 0.0;
        else
            f = (v - lo) / (hi - lo);
        return std::isnan(f) ? 0.0 : std::clamp(f, 0.0, 1.0);
    }

    Axis linearAxis(double lo, double hi)
    {
        if (!std::isfinite(lo) || !std::isfinite(hi))
            lo = 0.0, hi = 1.0;
        if (hi < lo)
            std::swap(lo, hi);
        if (hi == lo)
        {
            const double pad = lo == 0.0 ? 1.0 : std::abs(lo) * 0.5;
            lo = lo >= 0.0 && lo - pad < 0.0 ? 0.0 : lo - pad;
            hi += pad;
        }
        Axis a;
        a.ticks = linearTicks(lo, hi);
        a.lo = a.ticks.front();
        a.hi = a.ticks.back();
        return a;
    }

    Axis logAxis(double lo, double hi)
    {
        Axis a;
        a.log = true;
        a.ticks = decadeTicks(lo, hi);
        if (a.ticks.empty())
            return linearAxis(lo, hi);
        a.lo = a.ticks.front();
        a.hi = a.ticks.back();
        return a;
    }

    Axis autoAxis(const std::vector<double> &values)
    {
        const auto v = finite(values);
        if (v.empty())
            return linearAxis(0.0, 1.0);
        const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
        if (*mn > 0.0 && *mx / *mn > 100.0)
            return logAxis(*mn, *mx);
        return linearAxis(std::min(0.0, *mn), *mx);
    }

    namespace
    {
        struct Plot
        {
            double x0, x1, y0, y1;  // pixel box: x0 left, x1 right, y0 top, y1 bottom
            double X(const Axis &a, double v) const { return x0 + (x1 - x0) * a.fraction(v); }
            double Y(const Axis &a, double v) const { return y1 - (y1 - y0) * a.fraction(v); }
        };

        std::string open(const Frame &f, int height)
        {
            return "<svg xmlns='http://www.w3.org/2000/svg' class='chart' id='" + escape(f.id) + "' width='" +
                   std::to_string(f.width) + "' height='" + std::to_string(height) + "' role='img'><title>" +
                   escape(f.title) + "</title>";
        }

        /// Grid lines and labels of the x axis (below the plot) and, when @p y, of the y axis.
        std::string axes(const Plot &p, const Axis &x, const Axis *y, const Frame &f, int height)
        {
            std::string s;
            const std::size_t xs = labelStride(x.ticks.size());
            for (std::size_t i = 0; i < x.ticks.size(); ++i)
            {
                const std::string X = px(p.X(x, x.ticks[i]));
                s += "<line x1='" + X + "' x2='" + X + "' y1='" + px(p.y0) + "' y2='" + px(p.y1 + 4) +
                     "' stroke='#e3e3e3'/>";
                if (i % xs == 0)
                    s += "<text x='" + X + "' y='" + px(p.y1 + 16) + "' font-size='11' text-anchor='middle'>" +
                         escape(tickLabel(x.ticks[i])) + "</text>";
            }
            s += "<text x='" + px((p.x0 + p.x1) / 2) + "' y='" + std::to_string(height - 6) +
                 "' font-size='12' text-anchor='middle'>" + escape(f.xLabel) + (x.log ? " (log scale)" : "") +
                 "</text>";
            if (y)
            {
                const std::size_t ys = labelStride(y->ticks.size());
                for (std::size_t i = 0; i < y->ticks.size(); ++i)
                {
                    const std::string Y = px(p.Y(*y, y->ticks[i]));
                    s += "<line x1='" + px(p.x0 - 4) + "' x2='" + px(p.x1) + "' y1='" + Y + "' y2='" + Y +
                         "' stroke='#e3e3e3'/>";
                    if (i % ys == 0)
                        s += "<text x='" + px(p.x0 - 7) + "' y='" + px(p.Y(*y, y->ticks[i]) + 4) +
                             "' font-size='11' text-anchor='end'>" + escape(tickLabel(y->ticks[i])) + "</text>";
                }
                s += "<text font-size='12' text-anchor='middle' transform='translate(13," +
                     px((p.y0 + p.y1) / 2) + ") rotate(-90)'>" + escape(f.yLabel) + (y->log ? " (log scale)" : "") +
                     "</text>";
            }
            s += "<rect x='" + px(p.x0) + "' y='" + px(p.y0) + "' width='" + px(p.x1 - p.x0) + "' height='" +
                 px(p.y1 - p.y0) + "' fill='none' stroke='#999'/>";
            return s;
        }

        /// The points of a series as pixel pairs, steps expanded.
        std::vector<std::pair<double, double>> points(const Plot &p, const Axis &x, const Axis &y,
                                                      const std::vector<double> &xs, const std::vector<double> &ys,
                                                      bool steps)
        {
            std::vector<std::pair<double, double>> out;
            for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i)
            {
                if (!std::isfinite(xs[i]) || !std::isfinite(ys[i]))
                    continue;
                if (steps && !out.empty())
                    out.push_back({p.X(x, xs[i]), out.back().second});
                out.push_back({p.X(x, xs[i]), p.Y(y, ys[i])});
            }
            return out;
        }

        std::string pointList(const std::vector<std::pair<double, double>> &pts)
        {
            std::string s;
            for (const auto &[a, b] : pts)
                s += (s.empty() ? "" : " ") + px(a) + "," + px(b);
            return s;
        }
    }  // namespace

    std::string lineChart(const Frame &f, const Axis &x, const Axis &y, const std::vector<Series> &series,
                          const std::vector<Marker> &markers)
    {
        const Plot p{double(f.left), double(f.width - f.right), double(f.top), double(f.height - f.bottom)};
        std::string s = open(f, f.height) + axes(p, x, &y, f, f.height);
        for (const auto &m : markers)
        {
            const std::string X = px(p.X(x, m.x));
            s += "<line x1='" + X + "' x2='" + X + "' y1='" + px(p.y0) + "' y2='" + px(p.y1) +
                 "' stroke='#555' stroke-dasharray='2,3'/><text x='" + px(p.X(x, m.x) + 3) + "' y='" +
                 px(p.y0 + 11) + "' font-size='10' fill='#555'>" + escape(m.label) + "</text>";
        }
        for (const auto &ser : series)
            if (!ser.lo.empty() && ser.lo.size() == ser.x.size() && ser.hi.size() == ser.x.size())
            {
                auto upper = points(p, x, y, ser.x, ser.hi, ser.steps);
                auto lower = points(p, x, y, ser.x, ser.lo, ser.steps);
                std::reverse(lower.begin(), lower.end());
                upper.insert(upper.end(), lower.begin(), lower.end());
                if (upper.size() > 2)
                    s += "<polygon class='band' fill='" + escape(ser.color) + "' fill-opacity='0.15' points='" +
                         pointList(upper) + "'/>";
            }
        for (const auto &ser : series)
        {
            const auto pts = points(p, x, y, ser.x, ser.y, ser.steps);
            const std::string dash = ser.dashed ? "' stroke-dasharray='6,3" : "";
            if (pts.size() == 1)
                s += "<circle cx='" + px(pts[0].first) + "' cy='" + px(pts[0].second) + "' r='3.5' fill='" +
                     escape(ser.color) + "'><title>" + escape(ser.name) + "</title></circle>";
            else if (pts.size() > 1)
                s += "<polyline class='series' fill='none' stroke-width='2' stroke='" + escape(ser.color) + dash +
                     "' points='" + pointList(pts) + "'><title>" + escape(ser.name) + "</title></polyline>";
        }
        // The legend, right of the plot.
        for (std::size_t i = 0; i < series.size(); ++i)
        {
            const double ly = f.top + 8 + 16.0 * static_cast<double>(i);
            const double lx = f.width - f.right + 10;
            s += "<line x1='" + px(lx) + "' x2='" + px(lx + 18) + "' y1='" + px(ly) + "' y2='" + px(ly) +
                 "' stroke-width='3' stroke='" + escape(series[i].color) +
                 (series[i].dashed ? "' stroke-dasharray='6,3" : "") + "'/><text x='" + px(lx + 23) + "' y='" +
                 px(ly + 4) + "' font-size='11'>" + escape(series[i].name) + "</text>";
        }
        return s + "</svg>";
    }

    std::string boxChart(const Frame &f, const Axis &x, const std::vector<BoxRow> &rows)
    {
        const double row = 22.0;
        const int height = f.top + static_cast<int>(row * static_cast<double>(rows.size())) + f.bottom;
        const Plot p{double(f.left), double(f.width - f.right), double(f.top), double(height - f.bottom)};
        std::string s = open(f, height) + axes(p, x, nullptr, f, height);
        for (std::size_t i = 0; i < rows.size(); ++i)
        {
            const BoxRow &r = rows[i];
            const BoxStats &b = r.stats;
            const double cy = f.top + row * (static_cast<double>(i) + 0.5);
            const std::string c = escape(r.color), Y = px(cy);
            s += "<text x='" + px(p.x0 - 8) + "' y='" + px(cy + 4) + "' font-size='11' text-anchor='end' fill='" + c +
                 "'>" + escape(r.name) + "</text>";
            if (b.n == 0)
            {
                s += "<text x='" + px(p.x0 + 6) + "' y='" + px(cy + 4) + "' font-size='11' fill='#777'>" +
                     escape(r.note.empty() ? "no value" : r.note) + "</text>";
                continue;
            }
            s += "<g class='box'><title>" + escape(r.name) + ": median " + escape(tickLabel(b.median)) +
                 ", quartiles " + escape(tickLabel(b.q1)) + " – " + escape(tickLabel(b.q3)) + ", whiskers " +
                 escape(tickLabel(b.whiskerLow)) + " – " + escape(tickLabel(b.whiskerHigh)) + ", " +
                 std::to_string(b.outliers.size()) + " outliers, n = " + std::to_string(b.n) + "</title>";
            const double wl = p.X(x, b.whiskerLow), wh = p.X(x, b.whiskerHigh);
            const double q1 = p.X(x, b.q1), q3 = p.X(x, b.q3), md = p.X(x, b.median);
            s += "<line x1='" + px(wl) + "' x2='" + px(wh) + "' y1='" + Y + "' y2='" + Y + "' stroke='" + c + "'/>";
            for (double w : {wl, wh})
                s += "<line x1='" + px(w) + "' x2='" + px(w) + "' y1='" + px(cy - 4) + "' y2='" + px(cy + 4) +
                     "' stroke='" + c + "'/>";
            s += "<rect x='" + px(q1) + "' y='" + px(cy - 7) + "' width='" + px(std::max(q3 - q1, 1.0)) +
                 "' height='14' fill='" + c + "' fill-opacity='0.3' stroke='" + c + "'/>";
            s += "<line x1='" + px(md) + "' x2='" + px(md) + "' y1='" + px(cy - 7) + "' y2='" + px(cy + 7) +
                 "' stroke='#000' stroke-width='2'/>";
            for (double o : b.outliers)
                s += "<circle cx='" + px(p.X(x, o)) + "' cy='" + Y + "' r='2.5' fill='none' stroke='" + c + "'/>";
            s += "<text x='" + px(p.x1 + 6) + "' y='" + px(cy + 4) + "' font-size='10' fill='#555'>n=" +
                 std::to_string(b.n) + "</text></g>";
        }
        return s + "</svg>";
    }
}  // namespace kinosteer::harness::svg

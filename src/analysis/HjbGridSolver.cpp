// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/analysis/HjbGridSolver.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace kinosteer::analysis
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        /// A foot this far outside the grid (in cells) still counts as inside: the flow of
        /// a node on the boundary moving along it lands there up to rounding.
        constexpr double kInsideSlack = 1e-9;
        /// Speeds below this (state units per second) are treated as this, so Δt stays
        /// finite at equilibria.
        constexpr double kSpeedFloor = 1e-9;
        /// Golden-section iterations of the control refinement: 0.618³⁰ ≈ 5e-7 of the
        /// bracket, below the O(h) discretisation error of any practical grid.
        constexpr int kGoldenIterations = 30;
    }  // namespace

    HjbGridSolver::HjbGridSolver(HjbProblem problem, HjbGrid grid, HjbOptions options)
      : problem_(std::move(problem)), grid_(grid), options_(options)
    {
        if (!problem_.flow || !problem_.speed || (!problem_.runningCost && !problem_.arcCost))
            throw std::invalid_argument("HjbProblem needs flow, speed and runningCost (or arcCost) callbacks");
        if (problem_.maxArcSteps < 1)
            throw std::invalid_argument("HjbProblem: maxArcSteps must be at least 1");
        for (int k = 0; k < 2; ++k)
        {
            if (grid_.nodes[k] < 3)
                throw std::invalid_argument("HjbGrid needs at least 3 nodes per axis (axis " + std::to_string(k) +
                                            " has " + std::to_string(grid_.nodes[k]) + ")");
            if (!(grid_.high(k) > grid_.low(k)))
                throw std::invalid_argument("HjbGrid axis " + std::to_string(k) + " has an empty range");
            h_[k] = grid_.spacing(k);
        }
        hMin_ = std::min(h_[0], h_[1]);
        if (!(problem_.uMin <= problem_.uMax))
            throw std::invalid_argument("HjbProblem: uMin must not exceed uMax");
        if (problem_.controlSamples < 2)
            throw std::invalid_argument("HjbProblem: controlSamples must be at least 2");
        if (!(options_.courant > 0.0) || !(options_.tolerance > 0.0) || options_.maxSweeps < 1 ||
            !(options_.unreachable > 0.0))
            throw std::invalid_argument("HjbOptions: courant, tolerance, maxSweeps and unreachable must be positive");
        for (int k = 0; k < 2; ++k)
        {
            const double f = (problem_.target(k) - grid_.low(k)) / h_[k];
            target_[k] = static_cast<int>(std::lround(f));
            if (std::fabs(f - target_[k]) > 1e-9 || target_[k] < 0 || target_[k] >= grid_.nodes[k])
                throw std::invalid_argument("HjbProblem: the target must be a grid node (axis " + std::to_string(k) +
                                            " offset " + std::to_string(f) + " cells)");
        }
        values_.assign(static_cast<std::size_t>(grid_.nodes[0]) * static_cast<std::size_t>(grid_.nodes[1]), 0.0);
    }

    Eigen::Vector2d HjbGridSolver::node(int i, int j) const
    {
        return Eigen::Vector2d(grid_.low(0) + i * h_[0], grid_.low(1) + j * h_[1]);
    }

    double HjbGridSolver::value(const Eigen::Vector2d &x) const
    {
        double f[2];
        int c[2];
        for (int k = 0; k < 2; ++k)
        {
            f[k] = (x(k) - grid_.low(k)) / h_[k];
            if (!(f[k] >= -kInsideSlack && f[k] <= grid_.nodes[k] - 1 + kInsideSlack))
                return kInf;
            c[k] = std::min(std::max(static_cast<int>(std::floor(f[k])), 0), grid_.nodes[k] - 2);
            f[k] = std::min(std::max(f[k] - c[k], 0.0), 1.0);
        }
        const double v00 = values_[index(c[0], c[1])];
        const double v10 = values_[index(c[0] + 1, c[1])];
        const double v01 = values_[index(c[0], c[1] + 1)];
        const double v11 = values_[index(c[0] + 1, c[1] + 1)];
        return (1 - f[1]) * ((1 - f[0]) * v00 + f[0] * v10) + f[1] * ((1 - f[0]) * v01 + f[0] * v11);
    }

    double HjbGridSolver::backup(const Eigen::Vector2d &x, double u, double &dt, double bound) const
    {
        dt = options_.courant * hMin_ / std::max(problem_.speed(x, u), kSpeedFloor);
        double best = kInf;
        double running = 0.0;
        Eigen::Vector2d at = x;
        double costAt = problem_.arcCost ? 0.0 : problem_.runningCost(x, u);
        for (int k = 1; k <= problem_.maxArcSteps; ++k)
        {
            const double t = k * dt;
            const Eigen::Vector2d next = problem_.flow(x, u, t);
            if (problem_.arcCost)
                running = problem_.arcCost(x, u, t);
            else
            {
                // Simpson's rule on [t − Δt, t].
                const double costNext = problem_.runningCost(next, u);
                const double costMid = problem_.runningCost(problem_.flow(x, u, t - 0.5 * dt), u);
                running += dt / 6.0 * (costAt + 4.0 * costMid + costNext);
                costAt = costNext;
            }
            if (running >= std::min(best, bound))
                break;  // V ≥ 0: a longer arc cannot do better
            at = next;
            const double vNext = value(at);
            if (vNext == kInf)
                break;  // the arc left the grid
            best = std::min(best, running + vNext);
        }
        return best;
    }

    double HjbGridSolver::bestBackup(const Eigen::Vector2d &x, double &uBest, double &dtBest) const
    {
        const int n = problem_.controlSamples;
        const double du = (problem_.uMax - problem_.uMin) / (n - 1);
        double best = kInf;
        int bestK = -1;
        for (int k = 0; k < n; ++k)
        {
            const double u = (k == n - 1) ? problem_.uMax : problem_.uMin + k * du;
            double dt;
            const double c = backup(x, u, dt, best);
            if (c < best)
            {
                best = c;
                bestK = k;
                uBest = u;
                dtBest = dt;
            }
        }
        if (bestK < 0 || !problem_.refineControl)
            return best;
        // Golden-section search on [u_{k−1}, u_{k+1}] (the sampled minimum's neighbours).
        constexpr double g = 0.6180339887498949;
        double a = std::max(problem_.uMin, uBest - du), b = std::min(problem_.uMax, uBest + du);
        double x1 = b - g * (b - a), x2 = a + g * (b - a), dt1, dt2;
        double f1 = backup(x, x1, dt1, kInf), f2 = backup(x, x2, dt2, kInf);
        for (int it = 0; it < kGoldenIterations; ++it)
        {
            if (f1 < f2)
            {
                b = x2;
                x2 = x1;
                f2 = f1;
                dt2 = dt1;
                x1 = b - g * (b - a);
                f1 = backup(x, x1, dt1, kInf);
            }
            else
            {
                a = x1;
                x1 = x2;
                f1 = f2;
                dt1 = dt2;
                x2 = a + g * (b - a);
                f2 = backup(x, x2, dt2, kInf);
            }
        }
        if (f1 < best)
        {
            best = f1;
            uBest = x1;
            dtBest = dt1;
        }
        if (f2 < best)
        {
            best = f2;
            uBest = x2;
            dtBest = dt2;
        }
        return best;
    }

    HjbReport HjbGridSolver::solve()
    {
        HjbReport report;
        const int n0 = grid_.nodes[0], n1 = grid_.nodes[1];
        std::fill(values_.begin(), values_.end(), 0.0);
        for (report.sweeps = 1; report.sweeps <= options_.maxSweeps; ++report.sweeps)
        {
            // Alternate the four sweep orders so information travels along every direction.
            const int order = (report.sweeps - 1) % 4;
            const bool iUp = (order & 1) == 0, jUp = (order & 2) == 0;
            double change = 0.0;
            for (int jj = 0; jj < n1; ++jj)
            {
                const int j = jUp ? jj : n1 - 1 - jj;
                for (int ii = 0; ii < n0; ++ii)
                {
                    const int i = iUp ? ii : n0 - 1 - ii;
                    if (i == target_[0] && j == target_[1])
                        continue;
                    double u, dt;
                    double v = bestBackup(node(i, j), u, dt);
                    v = std::min(v, options_.unreachable);
                    double &slot = values_[index(i, j)];
                    change = std::max(change, std::fabs(v - slot));
                    slot = v;
                }
            }
            report.lastChange = change;
            if (change <= options_.tolerance)
            {
                report.converged = true;
                break;
            }
        }
        if (report.sweeps > options_.maxSweeps)
            report.sweeps = options_.maxSweeps;
        return report;
    }

    double HjbGridSolver::optimalControl(const Eigen::Vector2d &x, double *dt) const
    {
        double u = 0.0, step = 0.0;
        bestBackup(x, u, step);
        if (dt)
            *dt = step;
        return u;
    }

    std::vector<Eigen::Vector2d> HjbGridSolver::trajectory(const Eigen::Vector2d &start, double maxTime,
                                                           double stopRadius, double *time) const
    {
        std::vector<Eigen::Vector2d> out{start};
        Eigen::Vector2d x = start;
        double t = 0.0;
        while (t < maxTime && (x - problem_.target).norm() > stopRadius && value(x) < kInf)
        {
            double dt = 0.0;
            const double u = optimalControl(x, &dt);
            if (!(dt > 0.0) || !std::isfinite(dt))
                break;
            x = problem_.flow(x, u, dt);
            t += dt;
            out.push_back(x);
        }
        if (time)
            *time = t;
        return out;
    }

    namespace
    {
        /// A perceptually ordered colour map (dark blue → teal → yellow), t ∈ [0, 1].
        std::string heatColour(double t)
        {
            static const double stops[5][3] = {
                {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
            t = std::min(std::max(t, 0.0), 1.0) * 4.0;
            const int k = std::min(static_cast<int>(t), 3);
            const double f = t - k;
            char buf[16];
            std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                          static_cast<int>(stops[k][0] + f * (stops[k + 1][0] - stops[k][0])),
                          static_cast<int>(stops[k][1] + f * (stops[k + 1][1] - stops[k][1])),
                          static_cast<int>(stops[k][2] + f * (stops[k + 1][2] - stops[k][2])));
            return buf;
        }
    }  // namespace

    void HjbGridSolver::writeSvg(const std::string &file, const std::vector<Eigen::Vector2d> &path, double clip,
                                 int maxCells) const
    {
        std::ofstream out(file);
        if (!out)
            throw std::runtime_error("cannot write SVG file '" + file + "'");
        const double W = 600.0, Hgt = 600.0, margin = 50.0;
        const int cx = std::min(maxCells, grid_.nodes[0]), cy = std::min(maxCells, grid_.nodes[1]);
        const double wx = (grid_.high(0) - grid_.low(0)), wy = (grid_.high(1) - grid_.low(1));
        auto px = [&](double x) { return margin + (x - grid_.low(0)) / wx * W; };
        auto py = [&](double y) { return margin + (grid_.high(1) - y) / wy * Hgt; };
        out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W + 2 * margin << "\" height=\""
            << Hgt + 2 * margin << "\">\n";
        out << "<title>" << problem_.name << " value function</title>\n";
        out.precision(6);
        const double cw = W / cx, ch = Hgt / cy;
        for (int j = 0; j < cy; ++j)
            for (int i = 0; i < cx; ++i)
            {
                const Eigen::Vector2d c(grid_.low(0) + (i + 0.5) * wx / cx, grid_.high(1) - (j + 0.5) * wy / cy);
                const double v = value(c);
                out << "<rect x=\"" << margin + i * cw << "\" y=\"" << margin + j * ch << "\" width=\"" << cw + 0.05
                    << "\" height=\"" << ch + 0.05 << "\" fill=\"" << heatColour(std::isfinite(v) ? v / clip : 1.0)
                    << "\"/>\n";
            }
        if (!path.empty())
        {
            out << "<polyline fill=\"none\" stroke=\"#ff3030\" stroke-width=\"2\" points=\"";
            for (const auto &p : path)
                out << px(p(0)) << ',' << py(p(1)) << ' ';
            out << "\"/>\n";
            out << "<circle cx=\"" << px(path.front()(0)) << "\" cy=\"" << py(path.front()(1))
                << "\" r=\"4\" fill=\"white\"/>\n";
        }
        out << "<circle cx=\"" << px(problem_.target(0)) << "\" cy=\"" << py(problem_.target(1))
            << "\" r=\"4\" fill=\"black\"/>\n";
        out << "<text x=\"" << margin + W / 2 << "\" y=\"" << Hgt + 1.7 * margin
            << "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"14\">x₀ [" << grid_.low(0) << ", "
            << grid_.high(0) << "]</text>\n";
        out << "<text x=\"15\" y=\"" << margin + Hgt / 2 << "\" font-family=\"sans-serif\" font-size=\"14\" "
            << "transform=\"rotate(-90 15 " << margin + Hgt / 2 << ")\" text-anchor=\"middle\">x₁ [" << grid_.low(1)
            << ", " << grid_.high(1) << "]</text>\n";
        out << "<text x=\"" << margin << "\" y=\"30\" font-family=\"sans-serif\" font-size=\"14\">" << problem_.name
            << ": V from 0 (dark) to " << clip << " (yellow)</text>\n";
        out << "</svg>\n";
        if (!out)
            throw std::runtime_error("error while writing SVG file '" + file + "'");
    }
}  // namespace kinosteer::analysis

// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_analyze hjb --system double_integrator [--cost min_time|lqr] [--resolution H]
//                       [--start X,V] [--svg FILE] [--json]
// Grid HJB value function of the one-axis double integrator, compared with its closed form
// (minimum time, |u| ≤ 1) or with the Riccati value xᵀPx (LQR, Q = I, R = 1).

#include <cmath>

#include "Command.h"
#include "detail/Json.h"
#include "kinosteer/analysis/DoubleIntegratorHjb.h"
#include "kinosteer/analysis/Riccati.h"

namespace kinosteer::cli
{
    namespace
    {
        /// The fewest grid cells per axis of [−2, 2] that give a usable value function.
        constexpr int kMinCells = 16;

        int run(const std::vector<std::string> &argv, std::ostream &out)
        {
            const Args args(argv, {"system", "cost", "resolution", "start", "svg", "tolerance"}, {"json"});
            const std::string system = args.get("system", "double_integrator");
            if (system != "double_integrator")
                throw UsageError("unknown --system '" + system + "' (known: double_integrator)");
            const std::string cost = args.get("cost", "min_time");
            if (cost != "min_time" && cost != "lqr")
                throw UsageError("unknown --cost '" + cost + "' (known: min_time, lqr)");
            const double h = args.number("resolution", 0.0625);
            if (!(h > 0.0) || !std::isfinite(h))
                throw UsageError("--resolution must be a grid spacing > 0 (got " + args.get("resolution", "") + ")");
            // [−2, 2]² with the origin on a node: an odd node count per axis. 2/h is bounded
            // before it is rounded (lround(2/1e-9) overflows an int).
            if (2.0 / h > 1024.0)
                throw UsageError("--resolution " + args.get("resolution", "") +
                                 " needs more than 1025² nodes (at most 1025² allowed)");
            const int nodes = 2 * static_cast<int>(std::lround(2.0 / h)) + 1;
            if (nodes > 1025)
                throw UsageError("--resolution " + args.get("resolution", "") + " needs " + std::to_string(nodes) +
                                 "² nodes (at most 1025² allowed)");
            // Coarser grids are not an approximation: with 6 cells per axis (h = 0.7) cells the
            // scheme never reaches kept their "unreached" value (max error 2e5), with 8 (h = 0.5)
            // the feedback from (1, 0) stopped at once (0 s), with 14 (h = 0.3) the LQR value's
            // max error was 355. From 16 cells (h <= 0.25) the errors fall with h.
            if (nodes - 1 < kMinCells)
                throw UsageError("--resolution " + args.get("resolution", "") + " leaves " +
                                 std::to_string(nodes - 1) + " grid cells per axis on [-2, 2]; at least " +
                                 std::to_string(kMinCells) + " are needed (H <= 0.25): coarser grids give no usable "
                                 "value function or feedback");
            std::vector<double> start{1.0, 0.0};
            if (args.has("start"))
            {
                start = args.numbers("start");
                if (start.size() != 2)
                    throw UsageError("--start needs two numbers X,V (got '" + args.require("start") + "')");
            }
            analysis::HjbOptions options;
            options.tolerance = args.number("tolerance", 1e-8);

            Eigen::Matrix2d P = Eigen::Matrix2d::Zero();
            const bool lqr = cost == "lqr";
            analysis::HjbProblem problem;
            if (lqr)
            {
                Eigen::MatrixXd A(2, 2), B(2, 1);
                A << 0, 1, 0, 0;
                B << 0, 1;
                P = analysis::solveCare(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1)).P;
                problem = analysis::lqrDoubleIntegrator(Eigen::Matrix2d::Identity(), 1.0, 6.0);
            }
            else
                problem = analysis::minimumTimeDoubleIntegrator(1.0);
            auto exact = [&](const Eigen::Vector2d &x) {
                return lqr ? x.dot(P * x) : analysis::minimumTimeToOrigin(x(0), x(1));
            };

            analysis::HjbGridSolver solver(problem, analysis::doubleIntegratorGrid(nodes), options);
            const analysis::HjbReport report = solver.solve();
            double meanErr = 0.0, maxErr = 0.0, meanExact = 0.0;
            int count = 0;
            for (int i = 0; i <= 40; ++i)
                for (int j = 0; j <= 40; ++j)
                {
                    const Eigen::Vector2d x(-1.0 + 0.05 * i, -1.0 + 0.05 * j);
                    const double e = std::fabs(solver.value(x) - exact(x));
                    meanErr += e;
                    maxErr = std::max(maxErr, e);
                    meanExact += exact(x);
                    ++count;
                }
            meanErr /= count;
            meanExact /= count;
            const Eigen::Vector2d x0(start[0], start[1]);
            if (!std::isfinite(solver.value(x0)))
                throw UsageError("--start must lie inside the grid [-2, 2]²");
            double time = 0.0;
            const auto path = solver.trajectory(x0, 20.0, 2.0 * solver.grid().spacing(0), &time);
            if (args.has("svg"))
                solver.writeSvg(args.require("svg"), path, lqr ? 10.0 : 5.0);

            if (args.has("json"))
            {
                kinosteer::detail::JsonWriter json(out);
                json.beginObject();
                json.member("system", system).member("cost", cost).member("nodes_per_axis", nodes);
                json.member("spacing", solver.grid().spacing(0)).member("sweeps", report.sweeps);
                json.member("converged", report.converged).member("last_change", report.lastChange);
                json.member("mean_error", meanErr).member("max_error", maxErr);
                json.member("mean_relative_error", meanErr / meanExact);
                json.member("start", start).member("value_at_start", solver.value(x0));
                json.member("exact_at_start", exact(x0)).member("trajectory_time", time);
                json.member("trajectory_points", static_cast<int>(path.size()));
                if (args.has("svg"))
                    json.member("svg", args.require("svg"));
                json.endObject();
                return 0;
            }
            out << problem.name << " on [-2, 2]², " << nodes << "² nodes (h = " << solver.grid().spacing(0) << "), "
                << report.sweeps << " sweeps" << (report.converged ? "" : " (NOT converged)") << "\n";
            out << "error against the " << (lqr ? "Riccati value xᵀPx" : "closed-form time-to-go")
                << " on [-1, 1]²: mean " << meanErr << ", max " << maxErr << "\n";
            out << "V(" << start[0] << ", " << start[1] << ") = " << solver.value(x0) << " (exact " << exact(x0)
                << "); the optimal feedback from there takes " << time << " s\n";
            if (args.has("svg"))
                out << "heat map written to " << args.require("svg") << "\n";
            return 0;
        }

        const RegisterCommand reg(
            "hjb", "grid HJB value function (semi-Lagrangian) of the double integrator",
            "usage: kinosteer_analyze hjb --system double_integrator [--cost min_time|lqr] [--resolution H]\n"
            "                             [--start X,V] [--svg FILE] [--tolerance T] [--json]\n"
            "  H: grid spacing on [-2, 2]² (default 0.0625), at most 0.25 (at least 16 cells per axis) and at\n"
            "     least 1/256 (at most 1025 nodes per axis); --start: trajectory start (default 1,0)\n",
            run);
    }  // namespace
}  // namespace kinosteer::cli

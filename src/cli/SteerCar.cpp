// SPDX-License-Identifier: BSD-3-Clause
// `kinosteer_analyze steer` for the car systems: dubins and reeds_shepp.

#include <cmath>
#include <iomanip>
#include <ostream>

#include "Command.h"
#include "detail/Json.h"
#include "detail/Parse.h"
#include "detail/SystemDefaults.h"
#include "kinosteer/steering/Angle.h"
#include "kinosteer/steering/DubinsSteering.h"
#include "kinosteer/steering/ReedsSheppSteering.h"

namespace kinosteer::cli
{
    namespace
    {
        Pose2 poseArg(const Args &args, const std::string &key)
        {
            const std::vector<double> v = args.numbers(key);
            if (v.size() != 3)
                throw UsageError("--" + key + " needs X,Y,THETA (3 numbers), got " + std::to_string(v.size()));
            return Pose2{v[0], v[1], v[2]};
        }

        double radiusArg(const Args &args)
        {
            const double r = args.number("radius", defaults::car::kTurningRadius);
            if (!(r > 0.0))
                throw UsageError("--radius must be > 0, got " + args.get("radius", ""));
            return r;
        }

        /// ‖Δp‖ + ρ·|Δθ| between the path's end and the goal.
        double endError(const Pose2 &end, const Pose2 &goal, double rho)
        {
            return std::hypot(end.x - goal.x, end.y - goal.y) + rho * std::fabs(angleDiff(end.theta, goal.theta));
        }

        void writePath(kinosteer::detail::JsonWriter &j, const CarPath &p)
        {
            j.key("segments").beginArray();
            for (std::size_t i = 0; i < p.count; ++i)
            {
                const char type[2] = {segmentLetter(p.segments[i].type), 0};
                j.beginObject().member("type", std::string(type)).member("length", p.segments[i].length).endObject();
            }
            j.endArray();
        }

        void printText(std::ostream &out, const std::string &system, const CarPath &p, double cost, const Pose2 &end,
                       double err)
        {
            out << std::setprecision(12);
            out << system << ": word " << (p.word().empty() ? "(none: start = goal)" : p.word()) << "\n";
            for (std::size_t i = 0; i < p.count; ++i)
                out << "  " << segmentLetter(p.segments[i].type) << "  " << std::setw(18) << p.segments[i].length
                    << " m\n";
            out << "length " << p.length() << " m, cost " << cost << ", cusps " << p.cusps() << "\n";
            out << "end (" << end.x << ", " << end.y << ", " << wrapPi(end.theta) << "), end error " << err << "\n";
        }

        template <class Steering, class Candidates>
        int run(const std::string &system, const Steering &steer, const Args &args, std::ostream &out,
                Candidates &all)
        {
            const Pose2 from = poseArg(args, "from"), to = poseArg(args, "to");
            const auto best = steer.solve(from, to);
            const CarPath &p = best.path;
            const Pose2 end = endPose(from, p);
            const double err = endError(end, to, steer.turningRadius());
            const double rho = steer.turningRadius();
            requireReached(system, err, std::hypot(to.x - from.x, to.y - from.y) + rho * kPi,
                           "turning radius " + formatPrecision(rho, 6));
            // The position alone, against the query's and the path's size: ρ·π in the scale
            // above would let a radius of 1e200 return an empty path 3.6 m short of the goal.
            requireReached(system, std::hypot(end.x - to.x, end.y - to.y),
                           std::hypot(to.x - from.x, to.y - from.y) + p.length(),
                           "position only, turning radius " + formatPrecision(rho, 6));
            const double cost = steer.cost(best);
            std::size_t n = 0;
            if (args.has("all"))
                n = steer.candidates(from, to, all);
            if (args.has("json"))
            {
                kinosteer::detail::JsonWriter j(out);
                j.beginObject().member("system", system).member("turning_radius", steer.turningRadius());
                j.member("word", p.word()).member("cost", cost).member("length", p.length()).member("cusps", p.cusps());
                writePath(j, p);
                j.key("end").value(std::vector<double>{end.x, end.y, wrapPi(end.theta)});
                j.member("end_error", err);
                if (args.has("all"))
                {
                    j.key("candidates").beginArray();
                    for (std::size_t i = 0; i < n; ++i)
                    {
                        j.beginObject().member("word", all[i].path.word()).member("cost", steer.cost(all[i]));
                        writePath(j, all[i].path);
                        j.endObject();
                    }
                    j.endArray();
                }
                j.endObject();
            }
            else
            {
                printText(out, system, p, cost, end, err);
                for (std::size_t i = 0; i < n; ++i)
                    out << "  candidate " << i << ": " << all[i].path.word() << "  cost " << steer.cost(all[i]) << "\n";
            }
            return 0;
        }

        const RegisterSteerSystem dubins(
            "dubins", "[--radius R] [--all]  shortest forward path (6 words); --all lists every word by length",
            {"radius"},
            [](const Args &args, std::ostream &out) {
                const DubinsSteering steer(radiusArg(args));
                std::array<DubinsPath, 6> all;
                return run("dubins", steer, args, out, all);
            },
            {"all"});

        const RegisterSteerSystem reedsShepp(
            "reeds_shepp",
            "[--radius R] [--reverse-weight W] [--cusp-cost C] [--all]  forward/reverse path minimizing "
            "L_fwd + W*L_rev + C*cusps",
            {"radius", "reverse-weight", "cusp-cost"},
            [](const Args &args, std::ostream &out) {
                ReedsSheppCost cost;
                cost.reverseWeight = args.number("reverse-weight", defaults::reeds_shepp::kReverseWeight);
                cost.cuspCost = args.number("cusp-cost", defaults::reeds_shepp::kCuspCost);
                if (cost.reverseWeight < 0.0)
                    throw UsageError("--reverse-weight must be >= 0");
                if (cost.cuspCost < 0.0)
                    throw UsageError("--cusp-cost must be >= 0");
                const ReedsSheppSteering steer(radiusArg(args), cost);
                std::array<ReedsSheppPath, kReedsSheppMaxCandidates> all;
                return run("reeds_shepp", steer, args, out, all);
            },
            {"all"});
    }  // namespace
}  // namespace kinosteer::cli

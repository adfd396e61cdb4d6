// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_analyze steer --system lqr_double_integrator --from P…,V… --to P…,V… [options] [--json]
// LQR closed-loop steering (default) or the exact fixed-final-state connection of the
// d-axis double integrator, d = 1, 2, 3 (from the length of --from: 2d numbers).

#include <cmath>

#include "Command.h"
#include "detail/Json.h"
#include "detail/Parse.h"
#include "detail/SystemDefaults.h"
#include "kinosteer/steering/FixedFinalStateSteering.h"
#include "kinosteer/steering/LqrSteering.h"

namespace kinosteer::cli
{
    namespace
    {
        template <int D>
        DoubleIntegratorVector<D> toVector(const std::vector<double> &v)
        {
            DoubleIntegratorVector<D> x;
            for (int i = 0; i < 2 * D; ++i)
                x(i) = v[static_cast<std::size_t>(i)];
            return x;
        }

        template <int D>
        std::vector<double> toStd(const DoubleIntegratorVector<D> &x)
        {
            return std::vector<double>(x.data(), x.data() + 2 * D);
        }

        template <int D>
        int solve(const Args &args, const std::vector<double> &fromV, const std::vector<double> &toV, std::ostream &out)
        {
            namespace d = defaults::double_integrator;
            const double aMax = args.number("a-max", d::kAMax);  // read in this order: the first bad one is reported
            const double vMax = args.number("v-max", d::kVMax);
            const auto limits = DoubleIntegratorLimits<D>::box(-1e9, 1e9, vMax, aMax);
            const std::string mode = args.get("mode", "lqr");
            // --r is the energy weight of the exact connection and the LQR control weight.
            const double r = args.number("r", mode == "exact" ? d::kEnergyWeight : d::kLqrR);
            const auto from = toVector<D>(fromV), to = toVector<D>(toV);
            kinosteer::detail::JsonWriter json(out);
            const bool asJson = args.has("json");
            if (mode == "exact")
            {
                for (const char *lqrOnly : {"q-pos", "q-vel", "dt", "max-duration", "tolerance"})
                    if (args.has(lqrOnly))
                        throw UsageError(std::string("--") + lqrOnly + " applies to --mode lqr only");
                const FixedFinalStateSteering<D> steering(limits, r);
                const auto path = steering.solve(from, to);
                const auto end = path.stateAt(path.duration);
                const double err = (end - to).norm();
                requireReached("lqr_double_integrator", err, (to - from).norm(), "exact connection");
                if (asJson)
                {
                    json.beginObject();
                    json.member("system", "lqr_double_integrator").member("mode", mode).member("axes", D);
                    json.member("cost", path.cost).member("duration", path.duration).member("end_error", err);
                    json.member("energy_weight", r).member("within_limits", path.withinLimits);
                    json.member("end", toStd<D>(end));
                    json.endObject();
                }
                else
                    out << "fixed-final-state connection (" << D << " axes, r = " << r << "): cost τ + r∫‖a‖² = "
                        << path.cost << ", duration τ* = " << path.duration << " s, end error " << err
                        << (path.withinLimits ? "" : " (violates |a| ≤ a_max or |v| ≤ v_max: rejected by planners)")
                        << "\n";
                return 0;
            }
            if (mode != "lqr")
                throw UsageError("unknown --mode '" + mode + "' (known: lqr, exact)");
            const double qp = args.number("q-pos", d::kQPosition), qv = args.number("q-vel", d::kQVelocity);
            const auto steering = LqrSteering<D>::withWeights(limits, qp, qv, r);
            const double dt = args.number("dt", 0.01);
            const double maxDuration = args.number("max-duration", 60.0);
            const double tolerance = args.number("tolerance", 1e-3);
            if (!(dt > 0.0) || !(maxDuration > 0.0) || !(tolerance > 0.0))
                throw UsageError("--dt, --max-duration and --tolerance must be positive");
            // The rollout takes max-duration / dt steps at most: keep it finite and affordable.
            constexpr double kMaxSteps = 1e7;
            if (!(maxDuration / dt <= kMaxSteps))
                throw UsageError("--max-duration / --dt = " + formatPrecision(maxDuration / dt, 6) +
                                 " steps, more than the limit of 10000000: raise --dt or lower --max-duration");
            const auto roll = steering.rollout(from, to, dt, maxDuration, tolerance);
            if (asJson)
            {
                json.beginObject();
                json.member("system", "lqr_double_integrator").member("mode", mode).member("axes", D);
                json.member("cost", roll.cost).member("duration", roll.duration).member("end_error", roll.endError);
                json.member("reached", roll.reached).member("cost_to_go_start", steering.costToGo(from, to));
                json.member("cost_to_go_end", roll.endCostToGo).member("steps", roll.steps).member("dt", dt);
                json.member("end", toStd<D>(roll.end));
                json.key("K").beginArray();
                for (int i = 0; i < D; ++i)
                {
                    json.beginArray();
                    for (int j = 0; j < 2 * D; ++j)
                        json.value(steering.K()(i, j));
                    json.endArray();
                }
                json.endArray();
                json.endObject();
            }
            else
                out << "LQR steering (" << D << " axes, |a| ≤ " << limits.aMax << ", dt = " << dt
                    << " s): cost ∫(eᵀQe + aᵀRa)dt = " << roll.cost << ", duration " << roll.duration
                    << " s, end error " << roll.endError << (roll.reached ? "" : " (target not reached)") << "\n";
            return 0;
        }

        int run(const Args &args, std::ostream &out)
        {
            const std::vector<double> from = args.numbers("from"), to = args.numbers("to");
            if (from.size() != to.size())
                throw UsageError("--from has " + std::to_string(from.size()) + " numbers but --to has " +
                                 std::to_string(to.size()));
            switch (from.size())
            {
                case 2: return solve<1>(args, from, to, out);
                case 4: return solve<2>(args, from, to, out);
                case 6: return solve<3>(args, from, to, out);
                default:
                    throw UsageError("--from needs 2d numbers P1..Pd,V1..Vd for d = 1, 2 or 3 axes (got " +
                                     std::to_string(from.size()) + ")");
            }
        }

        const RegisterSteerSystem reg(
            "lqr_double_integrator",
            "STATE = P1..Pd,V1..Vd (d = 1, 2, 3); [--mode lqr|exact] [--a-max A] [--v-max V] [--r R] "
            "[--q-pos Q] [--q-vel Q] [--dt S] [--max-duration S] [--tolerance E]; --r is R = r·I in lqr mode, "
            "the energy weight of τ + r∫‖a‖² in exact mode",
            {"mode", "a-max", "v-max", "r", "q-pos", "q-vel", "dt", "max-duration", "tolerance"}, run);
    }  // namespace
}  // namespace kinosteer::cli

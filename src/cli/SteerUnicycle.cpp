// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_analyze steer --system unicycle_sinusoid --from X,Y,THETA --to X,Y,THETA
//     [--v-max V] [--omega-max W] [--samples N] [--json]
// Murray–Sastry sinusoidal steering of the bounded unicycle: the maneuver's two phases,
// its cost (duration), arc length, peak inputs and end error.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <string>
#include <vector>

#include "Command.h"
#include "detail/Json.h"
#include "detail/SystemDefaults.h"
#include "kinosteer/steering/Angle.h"
#include "kinosteer/steering/UnicycleSinusoidSteering.h"

namespace kinosteer::cli
{
    namespace
    {
        /// Inputs are checked against their bounds on this many evenly spaced times.
        constexpr int kBoundCheckSamples = 2000;

        Pose2 poseArg(const Args &args, const std::string &key)
        {
            const std::vector<double> v = args.numbers(key);
            if (v.size() != 3)
                throw UsageError("--" + key + " needs X,Y,THETA (3 numbers), got " + std::to_string(v.size()));
            return Pose2{v[0], v[1], v[2]};
        }

        std::vector<double> asVector(const Pose2 &p) { return {p.x, p.y, p.theta}; }

        int runUnicycle(const Args &args, std::ostream &out)
        {
            const Pose2 from = poseArg(args, "from");
            const Pose2 to = poseArg(args, "to");
            const double vMax = args.number("v-max", defaults::unicycle::kVMax);
            const double omegaMax = args.number("omega-max", defaults::unicycle::kOmegaMax);
            long samples = 0;
            if (args.has("samples"))
            {
                const double s = args.requireNumber("samples");
                if (!(s >= 2.0 && s <= 1e6) || s != std::floor(s))
                    throw UsageError("--samples must be an integer in [2, 1000000], got " + args.require("samples"));
                samples = static_cast<long>(s);
            }
            const UnicycleSinusoidSteering steering(vMax, omegaMax);  // throws on bad bounds
            const SinusoidManeuver m = steering.solve(from, to);
            const Pose2 end = steering.poseAt(from, m, m.duration());
            const double endError =
                std::hypot(end.x - to.x, end.y - to.y) + std::fabs(angleDiff(end.theta, to.theta));
            requireReached("unicycle_sinusoid", endError, std::hypot(to.x - from.x, to.y - from.y) + kPi,
                           "end error in m + rad");
            double peakV = 0.0;
            double peakW = 0.0;
            for (int i = 0; i <= kBoundCheckSamples; ++i)
            {
                const UnicycleInput in = steering.inputsAt(m, m.duration() * i / kBoundCheckSamples);
                peakV = std::max(peakV, std::fabs(in.v));
                peakW = std::max(peakW, std::fabs(in.omega));
            }
            const ChainedInput u = m.phase1Input();
            const double length = steering.length(m);

            if (args.has("json"))
            {
                kinosteer::detail::JsonWriter j(out);
                j.beginObject();
                j.member("system", "unicycle_sinusoid");
                j.member("from", asVector(from));
                j.member("to", asVector(to));
                j.member("v_max", vMax);
                j.member("omega_max", omegaMax);
                j.member("cost", m.duration());
                j.member("duration", m.duration());
                j.member("length", length);
                j.key("segments").beginArray();
                j.beginObject()
                    .member("type", "constant")
                    .member("duration", m.t1)
                    .member("u1", u.u1)
                    .member("u2", u.u2)
                    .endObject();
                j.beginObject()
                    .member("type", "sinusoid")
                    .member("duration", m.t2)
                    .member("frequency", m.frequency())
                    .member("a", m.amplitudeA())
                    .member("b", m.amplitudeB())
                    .member("alpha", m.alpha)
                    .member("beta", m.beta)
                    .endObject();
                j.endArray();
                j.key("maneuver").beginObject();
                j.member("chart_frame", asVector(m.frame));  // chart origin in the start frame
                j.member("z0", std::vector<double>{m.z0.z1, m.z0.z2, m.z0.z3});
                j.member("dz1", m.dz1).member("dz2", m.dz2).member("z3_phase1", m.z3m).member("dz3", m.dz3);
                j.endObject();
                j.member("max_abs_v", peakV);
                j.member("max_abs_omega", peakW);
                j.member("end", asVector(end));
                j.member("end_error", endError);
                if (samples > 0)
                {
                    j.key("samples").beginArray();
                    for (long i = 0; i < samples; ++i)
                    {
                        const double t = m.duration() * static_cast<double>(i) / static_cast<double>(samples - 1);
                        const Pose2 p = steering.poseAt(from, m, t);
                        const UnicycleInput in = steering.inputsAt(m, t);
                        j.value(std::vector<double>{t, p.x, p.y, p.theta, in.v, in.omega});
                    }
                    j.endArray();
                }
                j.endObject();
                return 0;
            }
            out << std::setprecision(12);
            out << "system: unicycle_sinusoid (Murray-Sastry sinusoids in chained form)\n"
                << "from: " << toString(from) << "\nto:   " << toString(to) << "\n"
                << "bounds: |v| <= " << vMax << " m/s, |omega| <= " << omegaMax << " rad/s\n"
                << "cost (duration): " << m.duration() << " s\n"
                << "arc length: " << length << " m\n"
                << "phase 1 (constant): " << m.t1 << " s, u1 = " << u.u1 << " rad/s, u2 = " << u.u2 << " m/s\n"
                << "phase 2 (sinusoid): " << m.t2 << " s, frequency = " << m.frequency() << " rad/s, a = "
                << m.amplitudeA() << ", b = " << m.amplitudeB() << " (alpha = " << m.alpha << " rad, beta = " << m.beta
                << " m)\n"
                << "chained chart origin (start frame): " << toString(m.frame) << "\n"
                << "peak inputs: |v| = " << peakV << " m/s, |omega| = " << peakW << " rad/s\n"
                << "end: " << toString(end) << "\nend error: " << endError << "\n";
            for (long i = 0; i < samples; ++i)
            {
                const double t = m.duration() * static_cast<double>(i) / static_cast<double>(samples - 1);
                const Pose2 p = steering.poseAt(from, m, t);
                const UnicycleInput in = steering.inputsAt(m, t);
                out << "  t = " << t << "  pose " << toString(p) << "  v = " << in.v << "  omega = " << in.omega
                    << "\n";
            }
            return 0;
        }

        const RegisterSteerSystem reg("unicycle_sinusoid",
                                      "[--v-max V=1] [--omega-max W=1] [--samples N]  (Murray-Sastry sinusoids)",
                                      {"v-max", "omega-max", "samples"}, runUnicycle);
    }  // namespace
}  // namespace kinosteer::cli

// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_analyze larc --system NAME [--state X,Y,...] [--depth K] [--samples N] [--seed S]
//     [--tolerance T] [--json]
// The Lie algebra rank condition of a built-in driftless system: its Lyndon bracket basis,
// the rank and growth vector at a state (or at seeded random states of the system's box), and
// Chow's verdict.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "Command.h"
#include "detail/Json.h"
#include "kinosteer/analysis/ControlSystems.h"
#include "kinosteer/analysis/LieBracket.h"

namespace kinosteer::cli
{
    namespace
    {
        using namespace kinosteer::lie;

        std::string usage()
        {
            std::string u =
                "usage: kinosteer_analyze larc --system NAME [--state X1,X2,...] [--depth K] [--samples N=20]\n"
                "                              [--seed S=1] [--tolerance T=1e-10] [--json]\n"
                "  Lie brackets (Lyndon basis up to K fields, default K = state dimension, at most " +
                std::to_string(kMaxBracketLength) +
                "), the rank of the\n"
                "  distribution they span, the growth vector and Chow's verdict. Without --state the analysis\n"
                "  runs at N seeded random states of the system's sampling box.\n  systems:";
            for (const auto &n : controlSystemNames())
                u += " " + n;
            return u + "\n";
        }

        long integerArg(const Args &args, const std::string &key, long fallback, long lo, long hi)
        {
            if (!args.has(key))
                return fallback;
            const double v = args.requireNumber(key);
            if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
                throw UsageError("--" + key + " must be an integer in [" + std::to_string(lo) + ", " +
                                 std::to_string(hi) + "], got " + args.require(key));
            return static_cast<long>(v);
        }

        std::string vecText(const Eigen::VectorXd &v)
        {
            std::ostringstream os;
            os << std::setprecision(10) << '(';
            for (Eigen::Index i = 0; i < v.size(); ++i)
                os << (i ? ", " : "") << v[i];
            return os.str() + ")";
        }

        std::string growthText(const std::vector<int> &g)
        {
            std::string s = "(";
            for (std::size_t i = 0; i < g.size(); ++i)
                s += (i ? ", " : "") + std::to_string(g[i]);
            return s + ")";
        }

        std::vector<double> toStd(const Eigen::VectorXd &v) { return std::vector<double>(v.data(), v.data() + v.size()); }

        void writeReportJson(kinosteer::detail::JsonWriter &j, const LarcReport &r)
        {
            j.beginObject();
            j.member("state", toStd(r.state));
            j.key("brackets").beginArray();
            for (std::size_t b = 0; b < r.brackets.size(); ++b)
            {
                j.beginObject();
                j.member("name", r.brackets[b].field->name());
                j.member("length", r.brackets[b].length());
                j.member("value", toStd(r.values.col(static_cast<Eigen::Index>(b))));
                j.endObject();
            }
            j.endArray();
            j.member("singular_values", toStd(r.rank.singularValues));
            j.member("tolerance", r.rank.tolerance);
            j.member("rank", r.rank.rank);
            j.key("growth").beginArray();
            for (int g : r.growth)
                j.value(g);
            j.endArray();
            j.member("verdict", toString(r.verdict));
            j.member("verdict_text", verdictText(r));
            j.endObject();
        }

        int runLarc(const std::vector<std::string> &argv, std::ostream &out)
        {
            const Args args(argv, {"system", "state", "depth", "samples", "seed", "tolerance"}, {"json"});
            const std::string name = args.require("system");
            ControlSystem sys;
            try
            {
                sys = controlSystem(name);
            }
            catch (const std::invalid_argument &e)
            {
                throw UsageError(e.what());
            }
            const int n = sys.dimension();
            const int depth = static_cast<int>(integerArg(args, "depth", std::min(n, kMaxBracketLength), 1,
                                                          kMaxBracketLength));
            const long samples = integerArg(args, "samples", 20, 1, 100000);
            const long seed = integerArg(args, "seed", 1, 0, 1L << 40);
            const double tol = args.number("tolerance", kRankRelativeTolerance);
            if (!(tol > 0.0 && tol < 1.0))
                throw UsageError("--tolerance must be in (0, 1), got " + args.require("tolerance"));

            std::vector<Eigen::VectorXd> states;
            const bool sampled = !args.has("state");
            if (!sampled)
            {
                const std::vector<double> v = args.numbers("state");
                if (static_cast<int>(v.size()) != n)
                    throw UsageError("--state needs " + std::to_string(n) + " numbers for " + name + ", got " +
                                     std::to_string(v.size()));
                states.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), n));
            }
            else
            {
                std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
                for (long s = 0; s < samples; ++s)
                {
                    Eigen::VectorXd x(n);
                    for (int i = 0; i < n; ++i)
                        x[i] = std::uniform_real_distribution<double>(sys.sampleLow[i], sys.sampleHigh[i])(rng);
                    states.push_back(x);
                }
            }

            const std::vector<BracketTerm> basis = bracketBasis(sys.fields, depth);
            std::vector<LarcReport> reports;
            for (const auto &x : states)
                reports.push_back(analyzeLarc(basis, x, tol));  // throws on non-finite brackets

            int controllable = 0, failing = 0, minRank = n, maxRank = 0;
            for (const auto &r : reports)
            {
                controllable += r.verdict == LarcVerdict::Controllable;
                failing += r.verdict == LarcVerdict::NotControllable;
                minRank = std::min(minRank, r.rank.rank);
                maxRank = std::max(maxRank, r.rank.rank);
            }
            const int count = static_cast<int>(reports.size());
            LarcVerdict overall = LarcVerdict::Undecided;
            if (controllable == count)
                overall = LarcVerdict::Controllable;
            else if (failing > 0)
                overall = LarcVerdict::NotControllable;
            std::string summary;
            if (!sampled)
                summary = verdictText(reports.front());
            else if (overall == LarcVerdict::Controllable)
                summary = "small-time locally controllable at all " + std::to_string(count) +
                          " sampled states (Chow-Rashevskii: the Lie algebra rank condition holds)";
            else if (overall == LarcVerdict::NotControllable)
                summary = "NOT small-time locally controllable: the Lie algebra rank condition fails at " +
                          std::to_string(failing) + " of " + std::to_string(count) +
                          " sampled states and the growth vector stops growing there";
            else
                summary = "undecided at depth " + std::to_string(depth) + ": the rank is below " + std::to_string(n) +
                          " at some sampled states and still growing; try a larger --depth";

            if (args.has("json"))
            {
                kinosteer::detail::JsonWriter j(out);
                j.beginObject();
                j.member("system", sys.name);
                j.member("description", sys.description);
                j.member("dimension", n);
                j.member("depth", depth);
                j.member("bracket_count", static_cast<int>(basis.size()));
                j.member("relative_tolerance", tol);
                j.member("sampled", sampled);
                if (sampled)
                    j.member("seed", seed);
                j.key("states").beginArray();
                for (const auto &r : reports)
                    writeReportJson(j, r);
                j.endArray();
                j.member("min_rank", minRank);
                j.member("max_rank", maxRank);
                j.member("verdict", toString(overall));
                j.member("controllable", overall == LarcVerdict::Controllable);
                j.member("verdict_text", summary);
                j.endObject();
                return 0;
            }
            out << "system: " << sys.name << "  (" << sys.description << ")\n";
            out << "depth: " << depth << " (" << basis.size() << " brackets in the Lyndon basis)\n";
            out << "rank tolerance: " << tol << " x largest singular value (unit-length columns)\n";
            if (!sampled)
            {
                const LarcReport &r = reports.front();
                out << "state: " << vecText(r.state) << "\nbrackets at the state:\n";
                for (std::size_t b = 0; b < basis.size(); ++b)
                    out << "  " << std::left << std::setw(24) << basis[b].field->name() << " = "
                        << vecText(r.values.col(static_cast<Eigen::Index>(b))) << "\n";
                out << "singular values: " << vecText(r.rank.singularValues) << "\n"
                    << "tolerance: " << r.rank.tolerance << "\n"
                    << "rank: " << r.rank.rank << " of " << n << "\n"
                    << "growth vector: " << growthText(r.growth) << "\n";
            }
            else
            {
                out << "brackets:";
                for (const auto &b : basis)
                    out << " " << b.field->name();
                out << "\nsampled " << count << " states (seed " << seed << "):\n";
                for (const auto &r : reports)
                    out << "  state " << vecText(r.state) << ": rank " << r.rank.rank << ", growth "
                        << growthText(r.growth) << ", smallest singular value "
                        << (r.rank.singularValues.size() ? r.rank.singularValues.minCoeff() : 0.0) << "\n";
                out << "rank: min " << minRank << ", max " << maxRank << " of " << n << "\n";
                out << "growth vector: " << growthText(reports.front().growth) << " (first sampled state)\n";
            }
            out << "verdict: " << summary << "\n";
            return 0;
        }

        const RegisterCommand reg("larc", "Lie brackets, growth vector and the Lie algebra rank condition (Chow)",
                                  usage(), runLarc);
    }  // namespace
}  // namespace kinosteer::cli

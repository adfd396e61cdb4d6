// kinosteer_analyze controllability --A '0 1; 0 0' --B '0; 1' [--json]
// Kalman rank test and PBH test of ẋ = Ax + Bu.

#include <cstdio>

#include "Command.h"
#include "detail/Json.h"
#include "MatrixArg.h"
#include "kinosteer/analysis/Controllability.h"

namespace kinosteer::cli
{
    namespace
    {
        std::string complexText(std::complex<double> z)
        {
            char buf[64];
            if (z.imag() == 0.0)
                std::snprintf(buf, sizeof buf, "%.10g", z.real());
            else
                std::snprintf(buf, sizeof buf, "%.10g%+.10gi", z.real(), z.imag());
            return buf;
        }

        int run(const std::vector<std::string> &argv, std::ostream &out)
        {
            const Args args(argv, {"A", "B"}, {"json"});
            const Eigen::MatrixXd A = parseMatrix(args.require("A"), "--A");
            const Eigen::MatrixXd B = parseMatrix(args.require("B"), "--B");
            if (A.rows() != A.cols())
                throw UsageError("--A must be square (got " + std::to_string(A.rows()) + "x" +
                                 std::to_string(A.cols()) + ")");
            if (B.rows() != A.rows())
                throw UsageError("--B must have " + std::to_string(A.rows()) + " rows like --A (got " +
                                 std::to_string(B.rows()) + ")");
            const analysis::KalmanRank k = analysis::kalmanRank(A, B);
            const analysis::PbhResult pbh = analysis::pbhTest(A, B);
            if (args.has("json"))
            {
                kinosteer::detail::JsonWriter json(out);
                json.beginObject();
                json.member("n", static_cast<int>(A.rows())).member("m", static_cast<int>(B.cols()));
                json.key("kalman_matrix");
                writeMatrix(json, k.matrix);
                json.member("singular_values", std::vector<double>(k.singularValues.data(),
                                                                    k.singularValues.data() + k.singularValues.size()));
                json.member("tolerance", k.tolerance).member("rank", k.rank).member("controllable", k.controllable);
                json.member("stabilizable", pbh.stabilizable);
                json.key("modes").beginArray();
                for (const auto &mode : pbh.modes)
                {
                    json.beginObject();
                    json.member("eigenvalue_re", mode.eigenvalue.real()).member("eigenvalue_im", mode.eigenvalue.imag());
                    json.member("multiplicity", mode.multiplicity).member("pbh_rank", mode.rank);
                    json.member("uncontrollable", mode.uncontrollable);
                    if (mode.uncontrollable)
                    {
                        std::vector<double> re, im;
                        for (Eigen::Index i = 0; i < mode.leftVector.size(); ++i)
                        {
                            re.push_back(mode.leftVector(i).real());
                            im.push_back(mode.leftVector(i).imag());
                        }
                        json.member("left_vector_re", re).member("left_vector_im", im);
                    }
                    json.endObject();
                }
                json.endArray();
                json.member("uncontrollable_modes", pbh.describeUncontrollable());
                json.endObject();
                return 0;
            }
            out << "Kalman matrix C = [B AB … A^(n-1)B] (" << k.matrix.rows() << "x" << k.matrix.cols() << "):\n"
                << formatMatrix(k.matrix, "  ");
            out << "singular values:";
            for (Eigen::Index i = 0; i < k.singularValues.size(); ++i)
                out << ' ' << k.singularValues(i);
            out << "\nrank " << k.rank << " of " << A.rows() << " (tolerance " << k.tolerance << "): "
                << (k.controllable ? "controllable" : "NOT controllable") << "\n";
            out << "PBH test, rank [λI − A, B] per eigenvalue:\n";
            for (const auto &mode : pbh.modes)
                out << "  λ = " << complexText(mode.eigenvalue) << " (multiplicity " << mode.multiplicity
                    << "): rank " << mode.rank << (mode.uncontrollable ? "  UNCONTROLLABLE" : "") << "\n";
            if (!pbh.controllable)
                out << "uncontrollable modes: " << pbh.describeUncontrollable() << "\n"
                    << (pbh.stabilizable ? "stabilizable (every uncontrollable mode is stable)\n"
                                         : "NOT stabilizable\n");
            return 0;
        }

        const RegisterCommand reg("controllability", "Kalman rank and PBH controllability test of (A, B)",
                                  "usage: kinosteer_analyze controllability --A MATRIX --B MATRIX [--json]\n"
                                  "  MATRIX: rows separated by ';', entries by spaces, e.g. --A '0 1; 0 0' --B '0; 1'\n",
                                  run);
    }  // namespace
}  // namespace kinosteer::cli

// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_analyze controllability --A '0 1; 0 0' --B '0; 1' [--json]
// Kalman rank test and PBH test of ẋ = Ax + Bu.

#include <cmath>
#include <cstdio>
#include <stdexcept>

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
            const analysis::ControllabilityStaircase st = analysis::controllabilityStaircase(A, B);
            const analysis::PbhResult pbh = analysis::pbhTest(A, B);
            // The staircase decides the rank; PBH must agree with it. If they do not, the system
            // sits on the numerical boundary of controllability and no verdict is printed as fact.
            if (st.controllable != pbh.controllable)
                throw std::runtime_error(
                    std::string("the staircase form (controllable dimension ") + std::to_string(st.dimension) + " of " +
                    std::to_string(A.rows()) + ") and the PBH test (" +
                    (pbh.controllable ? "every mode controllable" : "uncontrollable " + pbh.describeUncontrollable()) +
                    ") disagree: (A, B) is within rounding of an uncontrollable system; rescale or perturb it");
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
                json.member("kalman_matrix_rank", k.matrixRank);
                if (std::isfinite(k.conditionNumber))
                    json.member("kalman_condition_number", k.conditionNumber);
                json.member("staircase_blocks", std::vector<double>(st.blocks.begin(), st.blocks.end()));
                if (std::isfinite(st.margin))
                    json.member("staircase_margin", st.margin);
                json.member("verdict_certain", st.decisive);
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
            out << "\nrank " << k.rank << " of " << A.rows() << " (from the orthogonal staircase form): "
                << (k.controllable ? "controllable" : "NOT controllable") << "\n";
            if (k.matrixRank != k.rank)
                out << "note: the Kalman matrix itself is too ill-conditioned to show this (condition number "
                    << k.conditionNumber << ", numeric rank " << k.matrixRank << " at tolerance " << k.tolerance
                    << ")\n";
            if (!st.decisive)
                out << "warning: the verdict is numerically uncertain: (A, B) is within a relative distance of about "
                    << std::min(st.margin, std::max(st.dropped, st.tolerance))
                    << " of a system with another controllable dimension\n";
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

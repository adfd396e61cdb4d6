// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_analyze lqr --A … --B … --Q … --R … [--json]
// The stabilizing solution of AᵀP + PA − PBR⁻¹BᵀP + Q = 0 and the gain K = R⁻¹BᵀP.

#include <Eigen/Eigenvalues>

#include "Command.h"
#include "detail/Json.h"
#include "MatrixArg.h"
#include "kinosteer/analysis/Riccati.h"

namespace kinosteer::cli
{
    namespace
    {
        int run(const std::vector<std::string> &argv, std::ostream &out)
        {
            const Args args(argv, {"A", "B", "Q", "R"}, {"json"});
            const Eigen::MatrixXd A = parseMatrix(args.require("A"), "--A");
            const Eigen::MatrixXd B = parseMatrix(args.require("B"), "--B");
            const Eigen::MatrixXd Q = parseMatrix(args.require("Q"), "--Q");
            const Eigen::MatrixXd R = parseMatrix(args.require("R"), "--R");
            const analysis::CareSolution s = analysis::solveCare(A, B, Q, R);  // CareError → exit 1
            const Eigen::VectorXcd cl = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * s.K, false).eigenvalues();
            if (args.has("json"))
            {
                kinosteer::detail::JsonWriter json(out);
                json.beginObject();
                json.key("P");
                writeMatrix(json, s.P);
                json.key("K");
                writeMatrix(json, s.K);
                json.member("residual", s.residual).member("relative_residual", s.relativeResidual);
                json.member("sign_iterations", s.signIterations).member("newton_iterations", s.newtonIterations);
                std::vector<double> re, im;
                for (Eigen::Index i = 0; i < cl.size(); ++i)
                {
                    re.push_back(cl(i).real());
                    im.push_back(cl(i).imag());
                }
                json.member("closed_loop_eigenvalues_re", re).member("closed_loop_eigenvalues_im", im);
                json.endObject();
                return 0;
            }
            out << "P (stabilizing CARE solution):\n" << formatMatrix(s.P, "  ");
            out << "K = R⁻¹BᵀP (u = −Kx):\n" << formatMatrix(s.K, "  ");
            out << "residual ‖AᵀP + PA − PBR⁻¹BᵀP + Q‖_F = " << s.residual << " (relative " << s.relativeResidual
                << "), " << s.signIterations << " sign + " << s.newtonIterations << " Newton iterations\n";
            out << "closed-loop eigenvalues of A − BK:";
            for (Eigen::Index i = 0; i < cl.size(); ++i)
                out << ' ' << cl(i).real() << (cl(i).imag() >= 0 ? "+" : "") << cl(i).imag() << "i";
            out << "\n";
            return 0;
        }

        const RegisterCommand reg("lqr", "LQR gain from the continuous algebraic Riccati equation",
                                  "usage: kinosteer_analyze lqr --A MATRIX --B MATRIX --Q MATRIX --R MATRIX [--json]\n"
                                  "  MATRIX: rows separated by ';', e.g. --A '0 1; 0 0' --B '0; 1' --Q '1 0; 0 1' --R 1\n",
                                  run);
    }  // namespace
}  // namespace kinosteer::cli

// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/steering/LqrSteering.h"

#include "kinosteer/analysis/Riccati.h"

namespace kinosteer
{
    Eigen::MatrixXd doubleIntegratorA(int d)
    {
        if (d < 1)
            throw std::invalid_argument("the double integrator needs at least one axis (got " + std::to_string(d) + ")");
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * d, 2 * d);
        A.topRightCorner(d, d).setIdentity();  // ṗ = v
        return A;
    }

    Eigen::MatrixXd doubleIntegratorB(int d)
    {
        if (d < 1)
            throw std::invalid_argument("the double integrator needs at least one axis (got " + std::to_string(d) + ")");
        Eigen::MatrixXd B = Eigen::MatrixXd::Zero(2 * d, d);
        B.bottomRows(d).setIdentity();  // v̇ = a
        return B;
    }

    void doubleIntegratorLqrGains(int d, const Eigen::MatrixXd &Q, const Eigen::MatrixXd &R, Eigen::MatrixXd &P,
                                  Eigen::MatrixXd &K)
    {
        const analysis::CareSolution sol = analysis::solveCare(doubleIntegratorA(d), doubleIntegratorB(d), Q, R);
        P = sol.P;
        K = sol.K;
    }
}  // namespace kinosteer

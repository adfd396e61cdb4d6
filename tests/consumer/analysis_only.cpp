// SPDX-License-Identifier: BSD-3-Clause
// Uses only the analysis component: the double integrator's CARE has the closed form
// P = [[√3, 1], [1, √3]] for Q = I, R = 1.
#include <cmath>
#include <cstdio>

#include <kinosteer/analysis/Riccati.h>

int main()
{
    Eigen::Matrix2d A;
    A << 0, 1, 0, 0;
    Eigen::Vector2d B(0, 1);
    const Eigen::MatrixXd P = kinosteer::analysis::solveCare(A, B, Eigen::Matrix2d::Identity(), Eigen::MatrixXd::Identity(1, 1)).P;
    const double s3 = std::sqrt(3.0);
    const double err = std::fabs(P(0, 0) - s3) + std::fabs(P(0, 1) - 1) + std::fabs(P(1, 0) - 1) + std::fabs(P(1, 1) - s3);
    std::printf("analysis only: CARE error %.3g\n", err);
    return err < 1e-10 ? 0 : 1;
}

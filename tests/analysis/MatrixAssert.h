// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file MatrixAssert.h
/// Matrix comparison for tests: a ::testing::AssertionResult that prints both matrices
/// and the largest difference when they do not match.

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <sstream>

namespace kinosteer::test
{
    /// Succeeds when @p a and @p b have the same size and max|aᵢⱼ − bᵢⱼ| ≤ @p tol.
    template <class A, class B>
    ::testing::AssertionResult matricesNear(const Eigen::MatrixBase<A> &a, const Eigen::MatrixBase<B> &b, double tol)
    {
        std::ostringstream msg;
        msg.precision(17);
        if (a.rows() != b.rows() || a.cols() != b.cols())
        {
            msg << "sizes differ: " << a.rows() << "x" << a.cols() << " vs " << b.rows() << "x" << b.cols();
            return ::testing::AssertionFailure() << msg.str();
        }
        const double diff = (a.template cast<double>() - b.template cast<double>()).cwiseAbs().maxCoeff();
        if (diff <= tol)
            return ::testing::AssertionSuccess();
        msg << "max |difference| " << diff << " > " << tol << "\nfirst:\n" << a << "\nsecond:\n" << b;
        return ::testing::AssertionFailure() << msg.str();
    }
}  // namespace kinosteer::test

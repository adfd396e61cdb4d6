// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file LqrDoubleIntegratorStateSpace.h
/// The double-integrator state space for control planners (control::RRT, EST, PDST,
/// KPIECE1, SST): R^{2d} = (p, v) with the bounds of DoubleIntegratorLimits and the LQR
/// cost-to-go d(x, y) = (x − y)ᵀP(x − y) as distance (P from the CARE of LqrSteering).
/// The quadratic form is symmetric but not a metric (it is a squared norm: the triangle
/// inequality fails), and interpolation stays the straight line of RealVectorStateSpace —
/// control planners move by propagation, not interpolation.

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <Eigen/Eigenvalues>

#include <memory>
#include <optional>
#include <string>

#include "kinosteer/ompl/DoubleIntegratorStateSpace.h"
#include "kinosteer/ompl/SteeringSpaceHooks.h"
#include "kinosteer/steering/LqrSteering.h"

namespace kinosteer
{
    /// Why no informed sampler is admissible on the LQR double integrator.
    inline constexpr const char *kLqrInformedReason =
        "the LQR double integrator's distance (x - y)^T P (x - y) is a squared norm: a chain of n equal steps "
        "costs 1/n of the direct connection, so 0 is the only lower bound of a path's cost and every state may "
        "lie on an improving path";

    template <int D>
    class LqrDoubleIntegratorStateSpace : public ompl::base::RealVectorStateSpace, public SteeringSpaceHooks
    {
    public:
        using Vector = DoubleIntegratorVector<D>;

        /// @param steering supplies P and the bounds.
        explicit LqrDoubleIntegratorStateSpace(const LqrSteering<D> &steering)
          : ompl::base::RealVectorStateSpace(2 * D), P_(steering.P())
        {
            setName("LqrDoubleIntegrator" + std::to_string(D) + "D" + getName());
            type_ = STATE_SPACE_KINOSTEER_LQR_DOUBLE_INTEGRATOR;  // no lower bound at all (type-id rule, SE2SteeringStateSpace.h)
            setBounds(doubleIntegratorBounds(steering.limits()));
            lambdaMax_ = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 2 * D, 2 * D>>(P_).eigenvalues()(2 * D - 1);
        }

        static Vector vectorOf(const ompl::base::State *s)
        {
            return Eigen::Map<const Vector>(s->as<StateType>()->values);
        }

        /// (x − y)ᵀP(x − y), allocation-free.
        double distance(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            const Vector e = vectorOf(s1) - vectorOf(s2);
            return e.dot(P_ * e);
        }

        /// λ_max(P)·‖diagonal of the bounds‖² ≥ every distance inside the bounds.
        double getMaximumExtent() const override
        {
            const double diag = ompl::base::RealVectorStateSpace::getMaximumExtent();
            return lambdaMax_ * diag * diag;
        }

        bool isMetricSpace() const override { return false; }

        /// OMPL's checks at 1e-9 except the triangle inequality (a squared norm breaks it).
        void sanityChecks() const override
        {
            ompl::base::StateSpace::sanityChecks(1e-12, 1e-9,
                                                 ~0u & ~ompl::base::StateSpace::STATESPACE_TRIANGLE_INEQUALITY);
        }
        using ompl::base::RealVectorStateSpace::sanityChecks;

        const Eigen::Matrix<double, 2 * D, 2 * D> &P() const { return P_; }

        // --- SteeringSpaceHooks: no admissible informed bound (kLqrInformedReason), no
        // footprint-mode validator.
        std::shared_ptr<const InformedBoundModel> informedBound() const override { return nullptr; }
        std::optional<std::string> informedUnsupportedReason() const override { return std::string(kLqrInformedReason); }
        std::optional<std::string> defaultObjectiveInformedRefusal() const override
        {
            return std::string(kLqrInformedReason);
        }

    private:
        Eigen::Matrix<double, 2 * D, 2 * D> P_;
        double lambdaMax_{1.0};
    };
}  // namespace kinosteer

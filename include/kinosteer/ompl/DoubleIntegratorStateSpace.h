#pragma once
/// @file DoubleIntegratorStateSpace.h
/// The OMPL state space of the d-axis double integrator for geometric planners:
/// R^{2d} = (p, v) with the bounds of DoubleIntegratorLimits, `distance()` the optimal
/// fixed-final-state cost τ* + r∫‖a‖² (asymmetric, not a metric), `interpolate()` the state
/// at a time fraction of that optimal trajectory — so RRT*, BIT*, PRM*, SST… connect exactly.
/// Pair it with DoubleIntegratorMotionValidator, which rejects connections that break the
/// acceleration/velocity/position bounds.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <memory>
#include <string>

#include "kinosteer/steering/FixedFinalStateSteering.h"
#include "kinosteer/ompl/RealVectorSteeringStateSpace.h"
#include "kinosteer/ompl/SE2SteeringStateSpace.h"

namespace kinosteer
{
    /// OMPL bounds of a double integrator: positions from the limits, velocities ±vMax.
    template <int D>
    ompl::base::RealVectorBounds doubleIntegratorBounds(const DoubleIntegratorLimits<D> &limits)
    {
        ompl::base::RealVectorBounds b(2 * D);
        for (int i = 0; i < D; ++i)
        {
            b.setLow(i, limits.pLow(i));
            b.setHigh(i, limits.pHigh(i));
            b.setLow(D + i, -limits.vMax);
            b.setHigh(D + i, limits.vMax);
        }
        return b;
    }

    /// The fixed-final-state double-integrator space (see the file comment).
    template <int D>
    class DoubleIntegratorStateSpace : public RealVectorSteeringStateSpace<FixedFinalStateSteering<D>>
    {
    public:
        /// @param limits position box, |v| ≤ vMax, |a| ≤ aMax
        /// @param r energy weight of the cost τ + r∫‖a‖²
        /// @throws std::invalid_argument on invalid limits or r ≤ 0.
        explicit DoubleIntegratorStateSpace(const DoubleIntegratorLimits<D> &limits, double r = 1.0)
          : RealVectorSteeringStateSpace<FixedFinalStateSteering<D>>(FixedFinalStateSteering<D>(limits, r))
        {
            this->setName("DoubleIntegrator" + std::to_string(D) + "D" + this->getName());
            this->type_ = STATE_SPACE_KINOSTEER_DOUBLE_INTEGRATOR;  // no Euclidean bound (type-id rule, SE2SteeringStateSpace.h)
            this->setBounds(doubleIntegratorBounds(limits));
        }
    };

    /// Motion validator for DoubleIntegratorStateSpace: a motion is valid when its optimal
    /// connection keeps every bound (FixedFinalStatePath::withinLimits, exact) and every
    /// state at the space's segment resolution passes the state validity checker.
    template <int D>
    class DoubleIntegratorMotionValidator : public ompl::base::MotionValidator
    {
    public:
        using Space = DoubleIntegratorStateSpace<D>;

        /// @throws std::invalid_argument when the space of @p si is not a DoubleIntegratorStateSpace<D>.
        explicit DoubleIntegratorMotionValidator(ompl::base::SpaceInformation *si)
          : ompl::base::MotionValidator(si), space_(dynamic_cast<const Space *>(si->getStateSpace().get()))
        {
            if (!space_)
                throw std::invalid_argument("DoubleIntegratorMotionValidator needs a DoubleIntegratorStateSpace<" +
                                            std::to_string(D) + ">");
        }

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            return check(s1, s2, nullptr);
        }

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override
        {
            return check(s1, s2, &lastValid);
        }

    private:
        bool check(const ompl::base::State *s1, const ompl::base::State *s2,
                   std::pair<ompl::base::State *, double> *lastValid) const
        {
            const auto path = space_->path(s1, s2);
            bool ok = path.withinLimits && si_->isValid(s2);
            const unsigned int n = space_->validSegmentCount(path);
            ompl::base::State *probe = si_->allocState();
            double lastGood = 0.0;
            for (unsigned int k = 1; k < n && ok; ++k)
            {
                const double t = static_cast<double>(k) / n;
                space_->interpolate(path, t, probe);
                if (si_->isValid(probe))
                    lastGood = t;
                else
                    ok = false;
            }
            if (!ok && lastValid)
            {
                lastValid->second = lastGood;
                if (lastValid->first)
                    space_->interpolate(path, lastGood, lastValid->first);
            }
            si_->freeState(probe);
            if (ok)
                ++valid_;
            else
                ++invalid_;
            return ok;
        }

        const Space *space_;
    };
}  // namespace kinosteer

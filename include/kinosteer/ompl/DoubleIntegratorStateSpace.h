// SPDX-License-Identifier: BSD-3-Clause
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

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "kinosteer/steering/FixedFinalStateSteering.h"
#include "kinosteer/ompl/RealVectorSteeringStateSpace.h"
#include "kinosteer/ompl/SE2SteeringStateSpace.h"
#include "kinosteer/ompl/FootprintDisplacement.h"
#include "kinosteer/ompl/SteeringMotionValidator.h"
#include "kinosteer/ompl/SteeringSpaceHooks.h"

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

    /// Double integrator (translation only, r does not enter), sampled uniformly in time
    /// (f = t/τ): each velocity axis vᵢ(t) = v₀ᵢ + 2c₂ᵢt + 3c₃ᵢt² takes its largest |vᵢ| at an
    /// end or at its vertex t = −c₂ᵢ/(3c₃ᵢ), so
    /// @f[ S = \tau\,\sqrt{\textstyle\sum_i \max_{t\in[0,\tau]} v_i(t)^2}\;\ge\;\tau\,\max_t\|v(t)\|. @f]
    template <int D>
    double footprintSpeedBound(const FixedFinalStateSteering<D> &, const FixedFinalStatePath<D> &p, double)
    {
        const double tau = p.duration;
        double sum = 0.0;
        for (int i = 0; i < D; ++i)
        {
            const double v0 = p.start(D + i), c2 = p.c2(i), c3 = p.c3(i);
            auto vel = [&](double t) { return std::fabs(v0 + t * (2.0 * c2 + 3.0 * c3 * t)); };
            double m = std::max(vel(0.0), vel(tau));
            if (c3 != 0.0)
            {
                const double tv = -c2 / (3.0 * c3);
                if (tv > 0.0 && tv < tau)
                    m = std::max(m, vel(tv));
            }
            sum += m * m;
        }
        return tau * std::sqrt(sum) * (1.0 + kFootprintSpeedSlack);
    }
    /// The fixed-final-state double-integrator space (see the file comment). Its knowledge of
    /// the generic layers lives here (SteeringSpaceHooks.h).
    template <int D>
    class DoubleIntegratorStateSpace : public RealVectorSteeringStateSpace<FixedFinalStateSteering<D>>,
                                       public SteeringSpaceHooks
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

        // --- SteeringSpaceHooks
        /// lb = the optimal fixed-final-state cost c* itself (Webb & van den Berg 2013: the
        /// global minimum over τ and all controls, so no chain is cheaper); on the velocities
        /// 2√r‖Δv‖ ≤ c* (Cauchy–Schwarz), so σ = 1/(2√r) and positions are the rest.
        std::shared_ptr<const InformedBoundModel> informedBound() const override
        {
            auto m = std::make_shared<InformedBoundModel>();
            const double r = this->steering().energyWeight();
            m->layout = InformedBoundModel::Layout::Velocity;
            m->dimension = D;
            m->velocityOffset = D;
            m->scale = 1.0 / (2.0 * std::sqrt(r));
            m->absoluteSlack = kInformedAbsoluteSlack;
            m->description = "optimal fixed-final-state cost c* (velocities within 2 sqrt(r) |dv| <= c*)";
            m->raw = [this, r](const ompl::base::State *a, const ompl::base::State *b) {
                try
                {
                    return this->distance(a, b);
                }
                catch (const std::logic_error &)
                {
                    // The quartic solver can miss the positive root (seen with a near-zero
                    // linear coefficient, Σ Δ(v₀ + v₁) ≈ 1e-8 of the others); fall back to the
                    // weaker bound c* ≥ 2√r‖Δv‖, still admissible.
                    const double *x = a->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    const double *y = b->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    double dv2 = 0.0;
                    for (int i = D; i < 2 * D; ++i)
                        dv2 += (y[i] - x[i]) * (y[i] - x[i]);
                    return 2.0 * std::sqrt(r * dv2);
                }
            };
            return m;
        }

        /// A coasting state covers ‖v‖τ metres for a cost ≈ τ: no Euclidean bound.
        std::optional<std::string> defaultObjectiveInformedRefusal() const override
        {
            return std::string("the double integrator's cost tau + r int |u|^2 is not bounded below by the Euclidean "
                               "distance of (p, v) that OMPL's PathLengthDirectInfSampler assumes (a state coasting "
                               "at speed |v| covers |v| tau metres in tau seconds); use "
                               "kinosteer::SteeringPathLengthObjective");
        }

        /// SteeringMotionValidator<DoubleIntegratorStateSpace<D>> (footprint bound τ·max‖v‖).
        ompl::base::MotionValidatorPtr makeFootprintMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                                    const FootprintResolution &res) const override
        {
            return std::make_shared<SteeringMotionValidator<DoubleIntegratorStateSpace<D>>>(si, res);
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

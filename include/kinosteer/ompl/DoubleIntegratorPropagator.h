// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file DoubleIntegratorPropagator.h
/// State propagator of the d-axis double integrator for OMPL's control planners: exact
/// closed-form propagation of a constant acceleration (no ODE stepping), and LQR steering
/// (canSteer() is true), so control::RRT, EST, PDST and SyclopRRT extend toward their
/// samples through OMPL's SteeredControlSampler with one piece of the saturated LQR loop.

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "kinosteer/steering/LqrSteering.h"
#include "kinosteer/ompl/SteeringStatePropagator.h"

namespace kinosteer
{
    /// The control space of the double integrator: R^d, every axis bounded by ±aMax.
    template <int D>
    std::shared_ptr<ompl::control::RealVectorControlSpace> doubleIntegratorControlSpace(
        const ompl::base::StateSpacePtr &space, double aMax)
    {
        auto cs = std::make_shared<ompl::control::RealVectorControlSpace>(space, D);
        ompl::base::RealVectorBounds b(D);
        b.setLow(-aMax);
        b.setHigh(aMax);
        cs->setBounds(b);
        return cs;
    }

    template <int D>
    class DoubleIntegratorPropagator : public SteeringStatePropagator
    {
    public:
        using Vector = DoubleIntegratorVector<D>;
        using Control = AxisVector<D>;

        /// @param si control space information over this system's state space.
        /// @param steering the LQR steering whose trajectories steer() follows.
        /// @param maxPieceSteps longest steering piece, in propagation steps (≥ 1)
        /// @throws std::invalid_argument when maxPieceSteps < 1.
        DoubleIntegratorPropagator(const ompl::control::SpaceInformationPtr &si, LqrSteering<D> steering,
                                   int maxPieceSteps = 10)
          : SteeringStatePropagator(si), steering_(std::move(steering)), maxPieceSteps_(maxPieceSteps)
        {
            if (maxPieceSteps < 1)
                throw std::invalid_argument("maxPieceSteps must be at least 1 (got " + std::to_string(maxPieceSteps) +
                                            ")");
        }

        const LqrSteering<D> &steering() const { return steering_; }

        /// Exact: p + v·t + ½a·t², v + a·t. @p result may alias @p state.
        void propagate(const ompl::base::State *state, const ompl::control::Control *control, double duration,
                       ompl::base::State *result) const override
        {
            const Vector x = vectorOf(state);
            const Control a = Eigen::Map<const Control>(
                control->as<ompl::control::RealVectorControlSpace::ControlType>()->values);
            Eigen::Map<Vector>(result->as<ompl::base::RealVectorStateSpace::StateType>()->values) =
                propagateDoubleIntegrator<D>(x, a, duration);
        }

        static Vector vectorOf(const ompl::base::State *s)
        {
            return Eigen::Map<const Vector>(s->as<ompl::base::RealVectorStateSpace::StateType>()->values);
        }

    protected:
        /// One piece of the saturated LQR loop toward @p to: a whole number of steps.
        bool steerPiece(const ompl::base::State *from, const ompl::base::State *to, ompl::control::Control *result,
                        double &duration) const override
        {
            const Vector x = vectorOf(from), target = vectorOf(to);
            if (x == target || !x.allFinite() || !target.allFinite())
                return false;
            Control a;
            const double step = si_->getPropagationStepSize();
            const int k = steering_.steerPiece(x, target, step, maxPieceSteps_, a);
            Eigen::Map<Control>(result->as<ompl::control::RealVectorControlSpace::ControlType>()->values) = a;
            duration = k * step;
            return true;
        }

        /// A constant acceleration traces a different curve when held longer, so only a
        /// duration that already is the rounded one (steerPiece returns whole steps) is kept.
        bool retime(ompl::control::Control *, double duration, double newDuration) const override
        {
            return std::fabs(newDuration - duration) <= kRetimeSlack * duration;
        }

        /// Relative rounding of k·step that still counts as the same duration.
        static constexpr double kRetimeSlack = 1e-9;

    private:
        LqrSteering<D> steering_;
        int maxPieceSteps_;
    };
}  // namespace kinosteer

// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/ompl/CarPropagator.h"

namespace kinosteer
{
    namespace
    {
        class CarControlSampler : public ompl::control::ControlSampler
        {
        public:
            explicit CarControlSampler(const CarControlSpace *space) : ControlSampler(space), car_(space) {}

            void sample(ompl::control::Control *control) override
            {
                double *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
                const double v = car_->maxSpeed();
                u[0] = (car_->allowReverse() && rng_.uniformBool()) ? -v : v;
                u[1] = rng_.uniformReal(-car_->maxCurvature(), car_->maxCurvature());
            }

        private:
            const CarControlSpace *car_;
        };
    }  // namespace

    CarControlSpace::CarControlSpace(const ompl::base::StateSpacePtr &stateSpace, double maxSpeed, double maxCurvature,
                                     bool allowReverse)
      : RealVectorControlSpace(stateSpace, 2), maxSpeed_(maxSpeed), maxCurvature_(maxCurvature),
        allowReverse_(allowReverse)
    {
        if (!(maxSpeed > 0.0) || !std::isfinite(maxSpeed))
            throw std::invalid_argument("car speed must be finite and > 0, got " + std::to_string(maxSpeed));
        if (!(maxCurvature > 0.0) || !std::isfinite(maxCurvature))
            throw std::invalid_argument("car curvature bound must be finite and > 0, got " +
                                        std::to_string(maxCurvature));
        ompl::base::RealVectorBounds b(2);
        b.setLow(0, allowReverse ? -maxSpeed : 0.0);
        b.setHigh(0, maxSpeed);
        b.setLow(1, -maxCurvature);
        b.setHigh(1, maxCurvature);
        setBounds(b);
        setName(allowReverse ? "ReedsSheppCarControl" : "DubinsCarControl");
    }

    ompl::control::ControlSamplerPtr CarControlSpace::allocDefaultControlSampler() const
    {
        return std::make_shared<CarControlSampler>(this);
    }
}  // namespace kinosteer

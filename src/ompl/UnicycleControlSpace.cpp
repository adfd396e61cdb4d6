// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/ompl/UnicycleControlSpace.h"

#include <cstring>
#include <memory>
#include <ostream>

#include "kinosteer/ompl/UnicycleSinusoidStateSpace.h"

namespace kinosteer
{
    namespace
    {
        using Type = UnicycleControlSpace::ControlType;

        /// Uniform (v, ω) within the bounds; clears any maneuver of the reused control.
        class UnicycleControlSampler : public ompl::control::RealVectorControlUniformSampler
        {
        public:
            using RealVectorControlUniformSampler::RealVectorControlUniformSampler;
            void sample(ompl::control::Control *control) override
            {
                RealVectorControlUniformSampler::sample(control);
                control->as<Type>()->steered = false;
            }
        };

        constexpr unsigned int kSerializedDoubles = 20;

        /// v, ω, steered flag, origin (3), frame (3), z⁰ (3), Δz1, Δz2, z3m, α, β, T1, T2, Δz3.
        void toArray(const Type &c, double *d)
        {
            const SinusoidManeuver &m = c.maneuver;
            const double data[kSerializedDoubles] = {
                c.values[0], c.values[1], c.steered ? 1.0 : 0.0, c.origin.x, c.origin.y, c.origin.theta, m.frame.x,
                m.frame.y,   m.frame.theta, m.z0.z1, m.z0.z2, m.z0.z3, m.dz1, m.dz2, m.z3m, m.alpha, m.beta, m.t1,
                m.t2,        m.dz3};
            std::memcpy(d, data, sizeof data);
        }
    }  // namespace

    UnicycleControlSpace::UnicycleControlSpace(const std::shared_ptr<UnicycleSinusoidStateSpace> &space)
      : RealVectorControlSpace(space, 2), steering_(space->steering())
    {
        setName("UnicycleControl" + getName());
        ompl::base::RealVectorBounds b(2);
        b.setLow(0, -steering_.vMax());
        b.setHigh(0, steering_.vMax());
        b.setLow(1, -steering_.omegaMax());
        b.setHigh(1, steering_.omegaMax());
        setBounds(b);
    }

    void UnicycleControlSpace::setConstant(ompl::control::Control *control, double v, double omega)
    {
        auto *c = control->as<Type>();
        c->values[0] = v;
        c->values[1] = omega;
        c->steered = false;
    }

    void UnicycleControlSpace::setManeuver(ompl::control::Control *control, const Pose2 &origin,
                                           const SinusoidManeuver &maneuver) const
    {
        auto *c = control->as<Type>();
        const UnicycleInput in = steering_.inputsAt(maneuver, 0.0);
        c->values[0] = in.v;
        c->values[1] = in.omega;
        c->steered = true;
        c->origin = origin;
        c->maneuver = maneuver;
    }

    ompl::control::Control *UnicycleControlSpace::allocControl() const
    {
        auto *c = new Type();
        c->values = new double[2]{0.0, 0.0};
        return c;
    }

    void UnicycleControlSpace::freeControl(ompl::control::Control *control) const
    {
        auto *c = static_cast<Type *>(control);
        delete[] c->values;
        delete c;
    }

    void UnicycleControlSpace::copyControl(ompl::control::Control *destination,
                                           const ompl::control::Control *source) const
    {
        auto *d = destination->as<Type>();
        const auto *s = source->as<Type>();
        d->values[0] = s->values[0];
        d->values[1] = s->values[1];
        d->steered = s->steered;
        d->origin = s->origin;
        d->maneuver = s->maneuver;
    }

    bool UnicycleControlSpace::equalControls(const ompl::control::Control *a, const ompl::control::Control *b) const
    {
        const auto *x = a->as<Type>();
        const auto *y = b->as<Type>();
        if (x->values[0] != y->values[0] || x->values[1] != y->values[1] || x->steered != y->steered)
            return false;
        if (!x->steered)
            return true;
        double dx[kSerializedDoubles];
        double dy[kSerializedDoubles];
        toArray(*x, dx);
        toArray(*y, dy);
        for (unsigned int i = 0; i < kSerializedDoubles; ++i)
            if (dx[i] != dy[i])
                return false;
        return true;
    }

    void UnicycleControlSpace::nullControl(ompl::control::Control *control) const { setConstant(control, 0.0, 0.0); }

    void UnicycleControlSpace::printControl(const ompl::control::Control *control, std::ostream &out) const
    {
        const auto *c = control->as<Type>();
        out << "UnicycleControl [v = " << c->values[0] << " m/s, omega = " << c->values[1] << " rad/s";
        if (c->steered)
            out << ", sinusoid maneuver from " << toString(c->origin) << ": T1 = " << c->maneuver.t1
                << " s, T2 = " << c->maneuver.t2 << " s, alpha = " << c->maneuver.alpha
                << " rad, beta = " << c->maneuver.beta << " m";
        out << "]\n";
    }

    ompl::control::ControlSamplerPtr UnicycleControlSpace::allocDefaultControlSampler() const
    {
        return std::make_shared<UnicycleControlSampler>(this);
    }

    unsigned int UnicycleControlSpace::getSerializationLength() const { return kSerializedDoubles * sizeof(double); }

    void UnicycleControlSpace::serialize(void *serialization, const ompl::control::Control *ctrl) const
    {
        double data[kSerializedDoubles];
        toArray(*ctrl->as<Type>(), data);
        std::memcpy(serialization, data, sizeof data);
    }

    void UnicycleControlSpace::deserialize(ompl::control::Control *ctrl, const void *serialization) const
    {
        double d[kSerializedDoubles];
        std::memcpy(d, serialization, sizeof d);
        auto *c = ctrl->as<Type>();
        c->values[0] = d[0];
        c->values[1] = d[1];
        c->steered = d[2] != 0.0;
        c->origin = Pose2{d[3], d[4], d[5]};
        SinusoidManeuver &m = c->maneuver;
        m.frame = Pose2{d[6], d[7], d[8]};
        m.z0 = ChainedState{d[9], d[10], d[11]};
        m.dz1 = d[12];
        m.dz2 = d[13];
        m.z3m = d[14];
        m.alpha = d[15];
        m.beta = d[16];
        m.t1 = d[17];
        m.t2 = d[18];
        m.dz3 = d[19];
    }
}  // namespace kinosteer

// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/ompl/UnicycleSinusoidStateSpace.h"

#include <ompl/util/Exception.h>

#include <cmath>
#include <string>

#include "kinosteer/ompl/SteeringMotionValidator.h"
#include "kinosteer/steering/Angle.h"

namespace kinosteer
{
    UnicycleSinusoidStateSpace::UnicycleSinusoidStateSpace(double vMax, double omegaMax)
      : SE2SteeringStateSpace<UnicycleSinusoidSteering>(UnicycleSinusoidSteering(vMax, omegaMax))
    {
        setName("UnicycleSinusoid" + getName());
        // Type-id rule (SE2SteeringStateSpace.h): the cost T ≥ ‖Δp‖/v_max is ≥ ‖Δp‖ iff v_max ≤ 1 m/s.
        type_ = vMax <= 1.0 ? ompl::base::STATE_SPACE_SE2 : STATE_SPACE_KINOSTEER_UNICYCLE_SINUSOID;
    }

    void UnicycleSinusoidStateSpace::sanityChecks() const
    {
        namespace ob = ompl::base;
        const unsigned int flags = ~0u & ~ob::StateSpace::STATESPACE_DISTANCE_SYMMETRIC &
                                   ~ob::StateSpace::STATESPACE_TRIANGLE_INEQUALITY &
                                   ~ob::StateSpace::STATESPACE_INTERPOLATION;
        ob::StateSpace::sanityChecks(kSanityZero, kSanityEps, flags);

        // Pairs of random states for the interpolation checks OMPL's flag would have made.
        constexpr int kPairs = 1000;
        ob::StateSamplerPtr sampler = allocStateSampler();
        ob::State *s1 = allocState();
        ob::State *s2 = allocState();
        ob::State *s3 = allocState();
        ob::State *s4 = allocState();
        std::string failure;
        for (int i = 0; i < kPairs && failure.empty(); ++i)
        {
            sampler->sampleUniform(s1);
            sampler->sampleUniform(s2);
            interpolate(s1, s2, 0.0, s3);
            if (distance(s1, s3) > kSanityEps)
                failure = "interpolation at t = 0 does not give the start state";
            interpolate(s1, s2, 1.0, s3);
            if (distance(s2, s3) > kSanityEps)
                failure = "interpolation at t = 1 does not give the goal state";
            const double t = 0.37;
            interpolate(s1, s2, t, s3);
            copyState(s4, s1);
            interpolate(s4, s2, t, s4);  // output aliases the start
            if (distance(s3, s4) > kSanityEps)
                failure = "interpolate() does not work when its output aliases its start";
            copyState(s4, s2);
            interpolate(s1, s4, t, s4);  // output aliases the goal
            if (distance(s3, s4) > kSanityEps)
                failure = "interpolate() does not work when its output aliases its goal";
        }
        freeState(s1);
        freeState(s2);
        freeState(s3);
        freeState(s4);
        if (!failure.empty())
            throw ompl::Exception(getName() + " sanity check: " + failure);
    }

    std::shared_ptr<const InformedBoundModel> UnicycleSinusoidStateSpace::informedBound() const
    {
        const double v = steering_.vMax(), w = steering_.omegaMax();
        auto m = std::make_shared<InformedBoundModel>();
        m->scale = v;
        m->headingRate = w;
        m->absoluteSlack = kInformedAbsoluteSlack;
        m->description = "max(|dp| / v_max, |dtheta| / omega_max) (input bounds)";
        m->raw = [v, w](const ompl::base::State *a, const ompl::base::State *b) {
            const Pose2 pa = poseOf(a), pb = poseOf(b);
            return std::max(std::hypot(pb.x - pa.x, pb.y - pa.y) / v, std::fabs(angleDiff(pa.theta, pb.theta)) / w);
        };
        return m;
    }

    std::optional<std::string> UnicycleSinusoidStateSpace::defaultObjectiveInformedRefusal() const
    {
        const double v = steering_.vMax();
        if (v <= 1.0)
            return std::nullopt;
        return "the unicycle's cost is a duration in seconds and v_max = " + std::to_string(v) +
               " m/s > 1 m/s covers more metres than seconds, below the Euclidean distance that OMPL's "
               "PathLengthDirectInfSampler assumes; use kinosteer::SteeringPathLengthObjective";
    }

    ompl::base::MotionValidatorPtr UnicycleSinusoidStateSpace::makeFootprintMotionValidator(
        const ompl::base::SpaceInformationPtr &si, const FootprintResolution &res) const
    {
        return std::make_shared<SteeringMotionValidator<UnicycleSinusoidStateSpace>>(si, res);
    }
}  // namespace kinosteer

// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/ompl/DubinsStateSpace.h"

#include <ompl/util/Exception.h>
#include <ompl/tools/config/MagicConstants.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace kinosteer
{
    DubinsStateSpace::DubinsStateSpace(double turningRadius, bool symmetric)
      : SE2SteeringStateSpace<SymmetricDubinsSteering>(SymmetricDubinsSteering(turningRadius, symmetric))
    {
        setName((symmetric ? "KinosteerSymmetricDubins" : "KinosteerDubins") + getName());
        // cost ≥ Euclidean distance in both modes: min(f(a, b), f(b, a)) of two car paths
        // that each join the positions (type-id rule, SE2SteeringStateSpace.h).
        type_ = ompl::base::STATE_SPACE_SE2;
    }

    void DubinsStateSpace::sanityChecks() const
    {
        if (!isSymmetric())
        {
            SE2SteeringStateSpace<SymmetricDubinsSteering>::sanityChecks();
            return;
        }
        // OMPL's midpoint check d(a, m) + d(m, b) = d(a, b) and its continued interpolation
        // interpolate(m, b, ½) = interpolate(a, b, ¾) both assume that sub-paths of the chosen
        // path are chosen paths, which the symmetrized distance breaks (SymmetricDubinsSteering.h).
        const unsigned int flags = ~0u & ~(ompl::base::StateSpace::STATESPACE_INTERPOLATION |
                                           ompl::base::StateSpace::STATESPACE_TRIANGLE_INEQUALITY);
        ompl::base::StateSpace::sanityChecks(kSanityZero, kSanityEps, flags);

        const double rho = turningRadius();
        auto poseError = [rho](const Pose2 &p, const Pose2 &q) {
            return std::hypot(p.x - q.x, p.y - q.y) + rho * std::fabs(angleDiff(p.theta, q.theta));
        };
        ompl::base::State *s1 = allocState();
        ompl::base::State *s2 = allocState();
        ompl::base::State *s3 = allocState();
        ompl::base::State *s4 = allocState();
        ompl::base::StateSamplerPtr sampler = allocStateSampler();
        auto fail = [&](const std::string &what, double error, double tol) {
            freeState(s1);
            freeState(s2);
            freeState(s3);
            freeState(s4);
            throw ompl::Exception(getName() + " sanity check: " + what + " (pose error " + std::to_string(error) +
                                  " > " + std::to_string(tol) + ")");
        };
        for (unsigned int i = 0; i < ompl::magic::TEST_STATE_COUNT; ++i)
        {
            sampler->sampleUniform(s1);
            sampler->sampleUniform(s2);
            const Pose2 a = poseOf(s1), b = poseOf(s2);
            const double tol = kSanityEps * (rho + std::hypot(b.x - a.x, b.y - a.y));
            const Path p = path(s1, s2);
            const double start = poseError(steering_.sample(a, p, 0.0), a);
            if (start > tol)
                fail("the path does not start at its first state", start, tol);
            const double end = poseError(steering_.sample(a, p, 1.0), b);
            if (end > tol)
                fail("the path does not end at its second state", end, tol);
            for (double t : {0.25, 0.5, 0.75})
            {
                interpolate(s1, s2, t, s3);
                interpolate(s2, s1, 1.0 - t, s4);
                const double e = poseError(poseOf(s3), poseOf(s4));
                if (e > tol)
                    fail("interpolate(a, b, t) differs from interpolate(b, a, 1 - t) at t = " + std::to_string(t), e,
                         tol);
            }
        }
        freeState(s1);
        freeState(s2);
        freeState(s3);
        freeState(s4);
    }

    std::shared_ptr<const InformedBoundModel> DubinsStateSpace::informedBound() const
    {
        auto m = std::make_shared<InformedBoundModel>();
        m->absoluteSlack = kInformedAbsoluteSlack * turningRadius();
        m->description = "Dubins distance (optimal)";
        m->raw = [this](const ompl::base::State *a, const ompl::base::State *b) {
            return steering_.cost(poseOf(a), poseOf(b));
        };
        return m;
    }

    std::optional<std::string> DubinsStateSpace::defaultObjectiveInformedRefusal() const { return std::nullopt; }

    ompl::base::MotionValidatorPtr DubinsStateSpace::makeFootprintMotionValidator(
        const ompl::base::SpaceInformationPtr &si, const FootprintResolution &res) const
    {
        return std::make_shared<SteeringMotionValidator<DubinsStateSpace>>(si, res);
    }

    std::size_t DubinsStateSpace::carPathAlternatives(const Pose2 &from, const Pose2 &to,
                                                      CarPathAlternatives &out) const
    {
        static_assert(2 * DubinsSteering::kMaxCandidates <= kMaxCarPathAlternatives);
        std::array<DubinsPath, DubinsSteering::kMaxCandidates> c;
        std::size_t n = steering_.forward().candidates(from, to, c);
        for (std::size_t i = 0; i < n; ++i)
            out[i] = c[i].path;
        if (!steering_.isSymmetric())
            return n;
        const std::size_t m = steering_.forward().candidates(to, from, c);
        for (std::size_t i = 0; i < m; ++i)
            out[n + i] = SymmetricDubinsSteering::reversed(c[i]).path;
        n += m;
        std::stable_sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n),
                         [](const CarPath &a, const CarPath &b) { return a.length() < b.length(); });
        return n;
    }
}  // namespace kinosteer

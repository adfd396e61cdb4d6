// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/ompl/ReedsSheppStateSpace.h"

#include <algorithm>
#include <array>
#include <limits>
#include <string>

namespace kinosteer
{
    ReedsSheppStateSpace::ReedsSheppStateSpace(double turningRadius, ReedsSheppCost cost)
      : SE2SteeringStateSpace<ReedsSheppSteering>(ReedsSheppSteering(turningRadius, cost))
    {
        setName("KinosteerReedsShepp" + getName());
        // Type-id rule (SE2SteeringStateSpace.h): SE(2) when cost ≥ Euclidean distance, i.e. w_rev ≥ 1.
        type_ = cost.reverseWeight >= 1.0 ? ompl::base::STATE_SPACE_SE2 : STATE_SPACE_KINOSTEER_REEDS_SHEPP;
    }

    std::shared_ptr<const InformedBoundModel> ReedsSheppStateSpace::informedBound() const
    {
        const double k = std::min(1.0, steering_.costWeights().reverseWeight);
        const ReedsSheppSteering plain(turningRadius());
        auto m = std::make_shared<InformedBoundModel>();
        m->scale = k > 0.0 ? 1.0 / k : std::numeric_limits<double>::infinity();
        m->absoluteSlack = kInformedAbsoluteSlack * turningRadius();
        m->description = std::to_string(k) + " x unweighted Reeds-Shepp length";
        m->raw = [plain, k](const ompl::base::State *a, const ompl::base::State *b) {
            return k > 0.0 ? k * plain.distance(poseOf(a), poseOf(b)) : 0.0;
        };
        return m;
    }

    std::optional<std::string> ReedsSheppStateSpace::defaultObjectiveInformedRefusal() const
    {
        const double w = steering_.costWeights().reverseWeight;
        if (w >= 1.0)
            return std::nullopt;
        return "Reeds-Shepp with reverse_weight " + std::to_string(w) +
               " < 1 costs less than the Euclidean distance that OMPL's PathLengthDirectInfSampler assumes (a "
               "straight reverse move of length L costs w L); use kinosteer::SteeringPathLengthObjective";
    }

    ompl::base::MotionValidatorPtr ReedsSheppStateSpace::makeFootprintMotionValidator(
        const ompl::base::SpaceInformationPtr &si, const FootprintResolution &res) const
    {
        return std::make_shared<SteeringMotionValidator<ReedsSheppStateSpace>>(si, res);
    }

    std::size_t ReedsSheppStateSpace::carPathAlternatives(const Pose2 &from, const Pose2 &to,
                                                          CarPathAlternatives &out) const
    {
        static_assert(ReedsSheppSteering::kMaxCandidates <= kMaxCarPathAlternatives);
        std::array<ReedsSheppPath, ReedsSheppSteering::kMaxCandidates> c;
        const std::size_t n = steering_.candidates(from, to, c);
        for (std::size_t i = 0; i < n; ++i)
            out[i] = c[i].path;
        return n;
    }
}  // namespace kinosteer

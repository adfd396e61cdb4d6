#pragma once
/// @file SteeringMotionValidator.h
/// A motion validator that checks the exact steering path between two states: the path is
/// solved once per motion (not once per checked state, as a DiscreteMotionValidator over
/// interpolate() would) and sampled at the space's valid-segment resolution.
/// Continuous (clearance-based) checking comes with the FCL adapter.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <queue>
#include <stdexcept>
#include <utility>

namespace kinosteer
{
    /// @tparam Space an SE2SteeringStateSpace (or any space with path(), validSegmentCount(Path)
    ///         and interpolate(from, Path, t, state)).
    template <class Space>
    class SteeringMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /// @throws std::invalid_argument when the space information's state space is not a Space.
        explicit SteeringMotionValidator(ompl::base::SpaceInformation *si) : MotionValidator(si)
        {
            space_ = dynamic_cast<const Space *>(si->getStateSpace().get());
            if (!space_)
                throw std::invalid_argument("SteeringMotionValidator: the state space is not of the expected type");
        }
        explicit SteeringMotionValidator(const ompl::base::SpaceInformationPtr &si)
          : SteeringMotionValidator(si.get())
        {
        }

        /// Checks s2 and the states along the path in bisection order (collisions are found
        /// early). s1 is assumed valid, as OMPL's validators assume.
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            if (!si_->isValid(s2))
                return record(false);
            const auto path = space_->path(s1, s2);
            const unsigned int nd = space_->validSegmentCount(path);
            if (nd < 2)
                return record(true);
            ompl::base::State *test = si_->allocState();
            std::queue<std::pair<unsigned int, unsigned int>> pos;
            pos.emplace(1u, nd - 1);
            bool ok = true;
            while (!pos.empty() && ok)
            {
                const auto [lo, hi] = pos.front();
                pos.pop();
                const unsigned int mid = (lo + hi) / 2;
                space_->interpolate(s1, path, static_cast<double>(mid) / nd, test);
                if (!si_->isValid(test))
                    ok = false;
                else
                {
                    if (lo < mid)
                        pos.emplace(lo, mid - 1);
                    if (hi > mid)
                        pos.emplace(mid + 1, hi);
                }
            }
            si_->freeState(test);
            return record(ok);
        }

        /// Checks along the path in order; on failure reports the last valid state and its
        /// fraction of the path.
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override
        {
            const auto path = space_->path(s1, s2);
            const unsigned int nd = std::max(1u, space_->validSegmentCount(path));
            ompl::base::State *test = si_->allocState();
            bool ok = true;
            for (unsigned int j = 1; j <= nd && ok; ++j)
            {
                if (j == nd)
                    si_->copyState(test, s2);
                else
                    space_->interpolate(s1, path, static_cast<double>(j) / nd, test);
                if (!si_->isValid(test))
                {
                    lastValid.second = static_cast<double>(j - 1) / nd;
                    if (lastValid.first)
                        space_->interpolate(s1, path, lastValid.second, lastValid.first);
                    ok = false;
                }
            }
            si_->freeState(test);
            return record(ok);
        }

    private:
        bool record(bool ok) const
        {
            if (ok)
                ++valid_;
            else
                ++invalid_;
            return ok;
        }

        const Space *space_{nullptr};
    };
}  // namespace kinosteer

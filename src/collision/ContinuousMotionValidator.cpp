#include "kinosteer/collision/ContinuousMotionValidator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinosteer/dubins/DubinsSteering.h"
#include "kinosteer/reeds_shepp/ReedsSheppSteering.h"

namespace kinosteer::collision
{
    namespace
    {
        void requireMargin(double margin, const char *who)
        {
            if (!std::isfinite(margin) || !(margin > 0.0))
                throw std::invalid_argument(std::string(who) + ": the contact margin must be finite and positive, got " +
                                            std::to_string(margin));
        }
    }  // namespace

    namespace
    {
        /// The largest footprint point speed over [a, b], from the traversal's pieces.
        double maxPointSpeed(const PathTraversal &tr, double a, double b, double r)
        {
            double v = 0.0;
            for (double t = a;;)
            {
                const SpeedBound s = tr.speedBound(t);
                v = std::max(v, s.pointSpeed(r));
                if (!(s.end > t))
                    throw std::logic_error("checkTraversal: the traversal's speed bound at t = " + std::to_string(t) +
                                           " ends where it starts (it must hold on an interval)");
                if (s.end >= b)
                    return v;
                t = s.end;
            }
        }

        struct Gap
        {
            double a, ca, b, cb;
        };

        ContinuousCheckResult bisect(const CollisionChecker &checker, const PathTraversal &tr, double margin)
        {
            ContinuousCheckResult out;
            const double T = tr.duration();
            const double r = checker.footprint().radius();
            auto query = [&](double t) {
                ++out.queries;
                return checker.clearance(tr.pose(t));
            };
            auto fail = [&](double t) {
                out.valid = false;
                out.lastValid = 0.0;
                out.collision = t;
                return out;
            };
            const double c0 = query(0.0);
            if (!(c0 >= margin))
                return fail(0.0);
            if (!(T > 0.0))
                return out;
            const double cT = query(T);
            if (!(cT >= margin))
                return fail(T);
            std::vector<Gap> level{{0.0, c0, T, cT}}, next;
            while (!level.empty())
            {
                next.clear();
                for (const Gap &g : level)
                {
                    const double v = maxPointSpeed(tr, g.a, g.b, r);
                    if (!(v > 0.0) || g.ca + g.cb >= v * (g.b - g.a))
                        continue;  // every t ∈ [a, b] is cleared from one of the ends
                    // sample the middle of the part neither end clears
                    const double lo = g.a + g.ca / v, hi = g.b - g.cb / v;
                    const double m = 0.5 * (lo + hi);
                    const double cm = query(m);
                    if (!(cm >= margin))
                        return fail(m);
                    next.push_back({g.a, g.ca, m, cm});
                    next.push_back({m, cm, g.b, g.cb});
                }
                level.swap(next);
            }
            out.lastValid = T;
            return out;
        }
    }  // namespace

    ContinuousCheckResult checkTraversal(const CollisionChecker &checker, const PathTraversal &traversal,
                                         double margin, CheckOrder order)
    {
        requireMargin(margin, "checkTraversal");
        if (order == CheckOrder::Bisection)
            return bisect(checker, traversal, margin);
        const double T = traversal.duration();
        const double r = checker.footprint().radius();
        ContinuousCheckResult out;
        double t = 0.0;
        while (true)
        {
            const double c = checker.clearance(traversal.pose(t));
            ++out.queries;
            if (!(c >= margin))
            {
                out.valid = false;
                out.collision = t;
                return out;
            }
            out.lastValid = t;
            if (t >= T)
                return out;
            // Spend the travel budget c over the pieces: Σ (v_i + ω_i·r)·Δt_i ≤ c.
            double budget = c;
            while (budget > 0.0 && t < T)
            {
                const SpeedBound b = traversal.speedBound(t);
                const double end = std::min(std::max(b.end, t), T);
                const double speed = b.pointSpeed(r);
                if (end <= t)
                    throw std::logic_error("checkTraversal: the traversal's speed bound at t = " + std::to_string(t) +
                                           " ends where it starts (it must hold on an interval)");
                if (!(speed > 0.0))
                {
                    t = end;  // standing still: the whole piece is safe
                    continue;
                }
                const double dt = budget / speed;
                if (t + dt < end)
                {
                    t += dt;
                    budget = 0.0;
                }
                else
                {
                    budget -= speed * (end - t);
                    t = end;
                }
            }
            t = std::min(t, T);
        }
    }

    ContinuousMotionValidator::ContinuousMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                         std::shared_ptr<const CollisionChecker> checker,
                                                         TraversalFactory factory, double margin)
      : ompl::base::MotionValidator(si), checker_(std::move(checker)), factory_(std::move(factory)), margin_(margin)
    {
        if (!checker_)
            throw std::invalid_argument("ContinuousMotionValidator: no collision checker");
        if (!factory_)
            throw std::invalid_argument("ContinuousMotionValidator: no traversal factory");
        requireMargin(margin, "ContinuousMotionValidator");
    }

    namespace
    {
        TraversalFactory carFactoryFor(const ompl::base::SpaceInformationPtr &si)
        {
            const auto *space = si->getStateSpace().get();
            if (const auto *d = dynamic_cast<const SE2SteeringStateSpace<DubinsSteering> *>(space))
                return carTraversalFactory(d);
            if (const auto *rs = dynamic_cast<const SE2SteeringStateSpace<ReedsSheppSteering> *>(space))
                return carTraversalFactory(rs);
            throw std::invalid_argument("ContinuousMotionValidator: state space '" + space->getName() +
                                        "' is not a kinosteer Dubins or Reeds–Shepp space; pass a TraversalFactory");
        }
    }  // namespace

    ContinuousMotionValidator::ContinuousMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                         std::shared_ptr<const CollisionChecker> checker,
                                                         double margin)
      : ContinuousMotionValidator(si, std::move(checker), carFactoryFor(si), margin)
    {
    }

    ContinuousCheckResult ContinuousMotionValidator::run(const ompl::base::State *s1,
                                                         const ompl::base::State *s2) const
    {
        const auto traversal = factory_(s1, s2);
        const ContinuousCheckResult r = checkTraversal(*checker_, *traversal, margin_, CheckOrder::Bisection);
        queries_ += r.queries;
        if (r.valid)
            ++validCount_;
        else
            ++invalidCount_;
        return r;
    }

    bool ContinuousMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        return run(s1, s2).valid;
    }

    bool ContinuousMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                                std::pair<ompl::base::State *, double> &lastValid) const
    {
        const auto traversal = factory_(s1, s2);
        const ContinuousCheckResult r = checkTraversal(*checker_, *traversal, margin_);
        queries_ += r.queries;
        if (r.valid)
        {
            ++validCount_;
            return true;
        }
        ++invalidCount_;
        const double T = traversal->duration();
        lastValid.second = T > 0.0 ? std::clamp(r.lastValid / T, 0.0, 1.0) : 0.0;
        if (lastValid.first)
            si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
        return false;
    }

    void ContinuousMotionValidator::resetCounters()
    {
        validCount_ = 0;
        invalidCount_ = 0;
        queries_ = 0;
    }
}  // namespace kinosteer::collision

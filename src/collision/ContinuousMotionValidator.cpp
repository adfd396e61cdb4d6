// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/collision/ContinuousMotionValidator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinosteer/ompl/SteeringSpaceHooks.h"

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

        /// A span [a, b] of the traversal, with its constant twist when it has one.
        struct Span
        {
            double a, b;
            std::optional<TwistPiece> twist;
        };

        /// One run of checkTraversal: the spans, the samplers and the counters.
        class Run
        {
        public:
            Run(const CollisionChecker &checker, const PathTraversal &tr, double margin, PieceTest test)
              : checker_(checker), tr_(tr), margin_(margin), test_(test), r_(checker.footprint().radius())
            {
            }

            ContinuousCheckResult bisection()
            {
                const double T = tr_.duration();
                std::vector<Span> spans = split(T);
                // Rigid spans first (one query each, most often decisive), the longest sweep
                // first (the likeliest to collide), then the spans without structure.
                std::stable_sort(spans.begin(), spans.end(), [this](const Span &x, const Span &y) {
                    if (x.twist.has_value() != y.twist.has_value())
                        return x.twist.has_value();
                    return sweepLength(x) > sweepLength(y);
                });
                for (const Span &s : spans)
                    if (!(s.twist ? rigidAnyOrder(s.a, s.b, *s.twist, 0) : bisectSpan(s.a, s.b)))
                        return finish();
                out_.lastValid = T;
                return finish();
            }

            ContinuousCheckResult forward()
            {
                for (const Span &s : split(tr_.duration()))
                    if (!(s.twist ? rigidForward(s.a, s.b, *s.twist, 0) : advanceSpan(s.a, s.b)))
                        return finish();
                return finish();
            }

        private:
            ContinuousCheckResult finish()
            {
                out_.queries = out_.distanceQueries + out_.sweepQueries;
                return out_;
            }

            /// [0, T] cut into rigid spans (twistPiece) and spans without structure (merged).
            std::vector<Span> split(double T)
            {
                std::vector<Span> spans;
                if (test_ == PieceTest::Advancement || !(T > 0.0))
                {
                    spans.push_back({0.0, T, std::nullopt});
                    return spans;
                }
                for (double t = 0.0; t < T;)
                {
                    const std::optional<TwistPiece> p = tr_.twistPiece(t);
                    double end = p ? p->end : tr_.speedBound(t).end;
                    if (!(end > t))
                        throw std::logic_error("checkTraversal: the traversal's piece at t = " + std::to_string(t) +
                                               " ends where it starts (it must hold on an interval)");
                    end = std::min(end, T);
                    if (!p && !spans.empty() && !spans.back().twist)
                        spans.back().b = end;
                    else
                        spans.push_back({t, end, p});
                    t = end;
                }
                return spans;
            }

            double sweepLength(const Span &s) const
            {
                const TwistPiece &w = *s.twist;
                return (s.b - s.a) * (std::hypot(w.vx, w.vy) + std::fabs(w.omega) * r_);
            }

            double clearance(double t)
            {
                ++out_.distanceQueries;
                return checker_.clearance(tr_.pose(t));
            }

            SweepVerdict sweep(double a, double b, const TwistPiece &w)
            {
                ++out_.sweepQueries;
                const RigidSweep2 m{tr_.pose(a), w.vx, w.vy, w.omega, b - a};
                return checker_.sweep(m, margin_, test_ == PieceTest::Sweep ? SweepTest::Exact : SweepTest::HullOnly);
            }

            bool fail(double t)
            {
                out_.valid = false;
                out_.collision = t;
                return false;
            }

            /// Any-order check of a rigid span: its sweep; undecided halves are split
            /// (HullSplit) or checked by bisection on clearances.
            bool rigidAnyOrder(double a, double b, const TwistPiece &w, int depth)
            {
                const SweepVerdict v = sweep(a, b, w);
                if (v == SweepVerdict::Clear)
                    return true;
                if (v == SweepVerdict::Blocked)
                {
                    out_.lastValid = 0.0;
                    return fail(a);
                }
                if (test_ == PieceTest::HullSplit && depth < kHullSplitDepth)
                {
                    const double m = 0.5 * (a + b);
                    return rigidAnyOrder(a, m, w, depth + 1) && rigidAnyOrder(m, b, w, depth + 1);
                }
                return bisectSpan(a, b);
            }

            /// Forward check of a rigid span: a clear sweep clears it; otherwise conservative
            /// advancement on it finds the first sample below the margin.
            bool rigidForward(double a, double b, const TwistPiece &w, int depth)
            {
                const SweepVerdict v = sweep(a, b, w);
                if (v == SweepVerdict::Clear)
                {
                    out_.lastValid = b;
                    return true;
                }
                if (v == SweepVerdict::Unknown && test_ == PieceTest::HullSplit && depth < kHullSplitDepth)
                {
                    const double m = 0.5 * (a + b);
                    return rigidForward(a, m, w, depth + 1) && rigidForward(m, b, w, depth + 1);
                }
                return advanceSpan(a, b);
            }

            /// Clearance bisection on [a, b]: both ends, then the gaps neither end clears.
            bool bisectSpan(double a, double b)
            {
                const double ca = clearance(a);
                if (!(ca >= margin_))
                {
                    out_.lastValid = 0.0;
                    return fail(a);
                }
                if (!(b > a))
                    return true;
                const double cb = clearance(b);
                if (!(cb >= margin_))
                {
                    out_.lastValid = 0.0;
                    return fail(b);
                }
                std::vector<Gap> level{{a, ca, b, cb}}, next;
                while (!level.empty())
                {
                    next.clear();
                    for (const Gap &g : level)
                    {
                        const double v = maxPointSpeed(tr_, g.a, g.b, r_);
                        if (!(v > 0.0) || g.ca + g.cb >= v * (g.b - g.a))
                            continue;  // every t ∈ [a, b] is cleared from one of the ends
                        // sample the middle of the part neither end clears
                        const double lo = g.a + g.ca / v, hi = g.b - g.cb / v;
                        const double m = 0.5 * (lo + hi);
                        const double cm = clearance(m);
                        if (!(cm >= margin_))
                        {
                            out_.lastValid = 0.0;
                            return fail(m);
                        }
                        next.push_back({g.a, g.ca, m, cm});
                        next.push_back({m, cm, g.b, g.cb});
                    }
                    level.swap(next);
                }
                return true;
            }

            /// Conservative advancement from a to b (the first sample below the margin).
            bool advanceSpan(double a, double b)
            {
                double t = a;
                while (true)
                {
                    const double c = clearance(t);
                    if (!(c >= margin_))
                        return fail(t);
                    out_.lastValid = t;
                    if (t >= b)
                        return true;
                    // Spend the travel budget c over the pieces: Σ (v_i + ω_i·r)·Δt_i ≤ c.
                    double budget = c;
                    while (budget > 0.0 && t < b)
                    {
                        const SpeedBound sb = tr_.speedBound(t);
                        const double end = std::min(std::max(sb.end, t), b);
                        const double speed = sb.pointSpeed(r_);
                        if (end <= t)
                            throw std::logic_error("checkTraversal: the traversal's speed bound at t = " +
                                                   std::to_string(t) +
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
                    t = std::min(t, b);
                }
            }

            const CollisionChecker &checker_;
            const PathTraversal &tr_;
            double margin_;
            PieceTest test_;
            double r_;
            ContinuousCheckResult out_;
        };
    }  // namespace

    ContinuousCheckResult checkTraversal(const CollisionChecker &checker, const PathTraversal &traversal,
                                         double margin, CheckOrder order, PieceTest test)
    {
        requireMargin(margin, "checkTraversal");
        Run run(checker, traversal, margin, test);
        return order == CheckOrder::Bisection ? run.bisection() : run.forward();
    }

    ContinuousMotionValidator::ContinuousMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                         std::shared_ptr<const CollisionChecker> checker,
                                                         TraversalFactory factory, double margin, PieceTest test)
      : ompl::base::MotionValidator(si)
      , checker_(std::move(checker))
      , factory_(std::move(factory))
      , margin_(margin)
      , test_(test)
    {
        if (!checker_)
            throw std::invalid_argument("ContinuousMotionValidator: no collision checker");
        if (!factory_)
            throw std::invalid_argument("ContinuousMotionValidator: no traversal factory");
        requireMargin(margin, "ContinuousMotionValidator");
    }

    namespace
    {
        /// The exact car-path traversals of a space that has car paths (CarPathSpace: every
        /// car space implements it in its own file; a symmetric Dubins path may be a b→a path
        /// driven in reverse, a CarPath with negative lengths that the traversal follows as it is).
        TraversalFactory carFactoryFor(const ompl::base::SpaceInformationPtr &si)
        {
            const auto *space = si->getStateSpace().get();
            if (const auto *car = dynamic_cast<const CarPathSpace *>(space))
                return [car](const ompl::base::State *a, const ompl::base::State *b) -> std::unique_ptr<PathTraversal> {
                    return std::make_unique<CarPathTraversal>(poseOf(a), car->carPath(a, b));
                };
            throw std::invalid_argument("ContinuousMotionValidator: state space '" + space->getName() +
                                        "' has no car paths (kinosteer::CarPathSpace: the Dubins and Reeds–Shepp "
                                        "spaces); pass a TraversalFactory");
        }
    }  // namespace

    ContinuousMotionValidator::ContinuousMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                         std::shared_ptr<const CollisionChecker> checker,
                                                         double margin, PieceTest test)
      : ContinuousMotionValidator(si, std::move(checker), carFactoryFor(si), margin, test)
    {
    }

    ContinuousCheckResult ContinuousMotionValidator::run(const ompl::base::State *s1,
                                                         const ompl::base::State *s2) const
    {
        const auto traversal = factory_(s1, s2);
        const ContinuousCheckResult r = checkTraversal(*checker_, *traversal, margin_, CheckOrder::Bisection, test_);
        count(r);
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
        const ContinuousCheckResult r = checkTraversal(*checker_, *traversal, margin_, CheckOrder::Forward, test_);
        count(r);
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

    void ContinuousMotionValidator::count(const ContinuousCheckResult &r) const
    {
        distanceQueries_ += r.distanceQueries;
        sweepQueries_ += r.sweepQueries;
    }

    void ContinuousMotionValidator::resetCounters()
    {
        validCount_ = 0;
        invalidCount_ = 0;
        distanceQueries_ = 0;
        sweepQueries_ = 0;
    }
}  // namespace kinosteer::collision

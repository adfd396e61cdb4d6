// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/ompl/SteeringInformedSampler.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <utility>

#include "kinosteer/ompl/SE2SteeringStateSpace.h"
#include "kinosteer/ompl/SteeringSpaceHooks.h"
#include "kinosteer/steering/Angle.h"

// Derivations of the lower bounds (the table of SteeringInformedSampler.h). Each space
// builds its own bound (SteeringSpaceHooks::informedBound(), in the space's own file); this
// file only samples with it.
//
// Chains. A planner's path s → x₁ → … → g is a chain of steering connections; each is a
// feasible motion of the system, so the chain is one too, and its cost is Σ distance(xₖ, xₖ₊₁).
// lb(a, b) must be ≤ that sum for every chain from a to b.
//
// Dubins. distance = the length of the shortest forward path of curvature ≤ 1/ρ (Dubins 1957).
// A chain is such a path (curvature bounded, forward, C¹ headings at the joints since the
// states carry the heading), so its length is ≥ D_ρ(a, b). Euclidean part: D_ρ ≥ ‖Δp‖, σ = 1.
//
// Reeds–Shepp. The steering cost is L_f + w·L_r + w_c·n (forward and reverse lengths, n cusps),
// minimised over the Reeds–Shepp words. Every chain is a path of the Reeds–Shepp car, so
//   cost = L_f + w·L_r + w_c·n ≥ min(1, w)·(L_f + L_r) ≥ min(1, w)·RS_ρ(a, b),
// RS_ρ the unweighted shortest length (Reeds & Shepp 1990: optimal over all paths). With the
// default weights this is the steering cost itself (tight). The weighted steering value is not
// a bound (its minimum over the word set can exceed the weighted optimum over all paths).
// Euclidean part: RS_ρ ≥ ‖Δp‖, σ = 1/min(1, w) (∞ for w = 0: then lb = 0 and X_c is the space).
//
// Unicycle sinusoids. The cost is a duration T (s); every maneuver keeps |v| ≤ v_max and
// |ω| ≤ ω_max (UnicycleSinusoidSteering.h: T1 is the exact smallest phase-1 time, T2 is
// conservative). A chain of total duration T therefore moves ‖Δp‖ ≤ ∫|v| ≤ v_max·T and turns by
// at least the shorter angle |Δθ| ≤ ∫|ω| ≤ ω_max·T, so T ≥ max(‖Δp‖/v_max, |Δθ|/ω_max). The
// maneuver's own duration is no bound: it is not time-optimal (sub-maneuvers and detours through
// other states can be faster). σ = v_max; the heading term confines θ to an arc (below).
//
// Fixed-final-state double integrator. c*(a, b) = min over τ > 0 and all controls of
// τ + r∫‖u‖² (Webb & van den Berg 2013); the solver takes the best positive root of the
// stationarity quartic, and c(τ) → ∞ at τ → 0⁺ and τ → ∞, so that is the global minimum. A
// chain is a trajectory with additive cost, hence ≥ c*. (The acceleration/velocity limits only
// remove trajectories, so they do not invalidate the bound.) Velocity part: Δv = ∫u, so by
// Cauchy–Schwarz ‖Δv‖² ≤ τ∫‖u‖², and τ + r∫‖u‖² ≥ τ + r‖Δv‖²/τ ≥ 2√r‖Δv‖: σ = 1/(2√r) on
// the velocities; positions are sampled uniformly in their box.
//
// LQR double integrator. distance = eᵀPe (e = x − y), a squared norm: splitting e into n equal
// steps costs n·(e/n)ᵀP(e/n) = eᵀPe/n → 0, so the only bound valid for every chain is 0.
//
// Consistency (goal threshold). Every lb above satisfies lb(a, b) ≤ lb(a, m) + distance(m, b):
// k·RS and D_ρ and c* by their own triangle inequality and distance ≥ lb; the unicycle's by the
// triangle inequality of ‖·‖ and of the shorter angle. So a state y with distance(y, g) < ε_g
// has lb(x, y) > lb(x, g) − ε_g, and max(0, lb(x, g) − ε_g) bounds the cost to the goal region.
//
// Heading arc (unicycle). For headings θ_s, θ_g with shorter gap δ, the sum
// f(θ) = |Δθ(θ_s, θ)| + |Δθ(θ, θ_g)| is δ on the shorter arc, grows as δ + 2t at a distance
// t ≤ π − δ outside it, and stays at 2π − δ on the rest. So {f < C} is the arc of length C
// centred on the shorter arc's middle when δ < C ≤ 2π − δ, and the whole circle when C > 2π − δ.

namespace ob = ompl::base;

namespace kinosteer
{
    void InformedBoundModel::coordinates(const ob::State *s, double *q) const
    {
        if (layout == Layout::Planar)
        {
            const auto *se2 = s->as<ob::SE2StateSpace::StateType>();
            q[0] = se2->getX();
            q[1] = se2->getY();
        }
        else
        {
            const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values + velocityOffset;
            std::copy(v, v + dimension, q);
        }
    }

    namespace
    {
        using Model = InformedBoundModel;

        /// The hooks of a Kinosteer space, null for other spaces.
        const SteeringSpaceHooks *hooksOf(const ob::StateSpace &space)
        {
            return dynamic_cast<const SteeringSpaceHooks *>(&space);
        }

        /// What OMPL 1.5.2's PathLengthDirectInfSampler refuses: types other than R^n or unknown
        /// (non-compound) and SE(2) or SE(3) (compound).
        std::optional<std::string> omplDirectSamplerRefusal(const ob::StateSpace &space)
        {
            const int t = space.getType();
            const bool accepted = space.isCompound()
                                      ? (t == ob::STATE_SPACE_SE2 || t == ob::STATE_SPACE_SE3)
                                      : (t == ob::STATE_SPACE_REAL_VECTOR || t == ob::STATE_SPACE_UNKNOWN);
            if (accepted)
                return std::nullopt;
            return "OMPL's PathLengthDirectInfSampler supports only R^n, SE(2) and SE(3) spaces; " + space.getName() +
                   " has type id " + std::to_string(t);
        }

        /// max(0, min_j lb(x, g_j) − ε_g) for GoalState/GoalStates goals, 0 otherwise.
        double costToGoalBound(const SteeringLowerBound &lb, const ob::State *x, const ob::Goal *goal)
        {
            double best = std::numeric_limits<double>::infinity();
            if (const auto *one = dynamic_cast<const ob::GoalState *>(goal))
            {
                if (one->getState())
                    best = lb(x, one->getState());
            }
            else if (const auto *many = dynamic_cast<const ob::GoalStates *>(goal))
            {
                for (unsigned int i = 0; i < many->getStateCount(); ++i)
                    best = std::min(best, lb(x, many->getState(i)));
            }
            if (!std::isfinite(best))
                return 0.0;
            const double threshold = goal->as<ob::GoalRegion>()->getThreshold();
            return std::max(0.0, best - threshold);
        }
    }  // namespace

    // ------------------------------------------------------------------ free functions

    std::optional<std::string> informedSamplingUnsupported(const ob::StateSpace &space)
    {
        if (const SteeringSpaceHooks *h = hooksOf(space))
            return h->informedBound() ? std::nullopt : h->informedUnsupportedReason();
        return omplDirectSamplerRefusal(space);
    }

    std::optional<std::string> informedSamplingUnsupportedWithDefaultObjective(const ob::StateSpace &space)
    {
        if (const SteeringSpaceHooks *h = hooksOf(space))
            return h->defaultObjectiveInformedRefusal();
        return omplDirectSamplerRefusal(space);
    }

    // ------------------------------------------------------------------ SteeringLowerBound

    SteeringLowerBound::SteeringLowerBound(ob::StateSpacePtr space) : space_(std::move(space))
    {
        if (!space_)
            throw ompl::Exception("SteeringLowerBound: no state space");
        const SteeringSpaceHooks *hooks = hooksOf(*space_);
        if (!hooks)
            throw ompl::Exception("SteeringLowerBound: " + space_->getName() + " is not a Kinosteer steering space");
        model_ = hooks->informedBound();
        if (!model_)
            throw ompl::Exception("SteeringLowerBound: informed sampling is not supported on " + space_->getName() +
                                  ": " + hooks->informedUnsupportedReason().value_or("the space has no bound"));
    }

    SteeringLowerBound::~SteeringLowerBound() = default;

    double SteeringLowerBound::operator()(const ob::State *from, const ob::State *to) const
    {
        const double raw = model_->raw(from, to);
        return std::max(0.0, (1.0 - kRelativeSlack) * raw - model_->absoluteSlack);
    }

    double SteeringLowerBound::informedScale() const { return model_->scale; }
    double SteeringLowerBound::headingRate() const { return model_->headingRate; }
    const std::string &SteeringLowerBound::description() const { return model_->description; }

    // ------------------------------------------------------------------ SteeringInformedSampler

    SteeringInformedSampler::SteeringInformedSampler(const ob::ProblemDefinitionPtr &probDefn,
                                                     unsigned int maxNumberCalls)
      : ob::InformedSampler(probDefn, maxNumberCalls)
      , bound_(space_)
      , maxDraws_(std::max(1u, std::min(maxNumberCalls, kMaxDrawsPerCall)))
    {
        if (!std::dynamic_pointer_cast<ob::PathLengthOptimizationObjective>(opt_))
            throw ompl::Exception("SteeringInformedSampler: the objective must be a path-length objective (a path "
                                  "costs the sum of distance()), got \"" +
                                  opt_->getDescription() + "\"");
        const ob::Goal *goal = probDefn_->getGoal().get();
        if (const auto *one = dynamic_cast<const ob::GoalState *>(goal))
        {
            if (one->getState())
                goals_.push_back(space_->cloneState(one->getState()));
        }
        else if (const auto *many = dynamic_cast<const ob::GoalStates *>(goal))
        {
            for (unsigned int i = 0; i < many->getStateCount(); ++i)
                goals_.push_back(space_->cloneState(many->getState(i)));
        }
        else
            throw ompl::Exception("SteeringInformedSampler: the goal must be a GoalState or GoalStates (the heuristic "
                                  "is built on the goal states)");
        if (goals_.empty())
            throw ompl::Exception("SteeringInformedSampler: the goal has no state yet");
        goalThreshold_ = goal->as<ob::GoalRegion>()->getThreshold();
        for (unsigned int i = 0; i < probDefn_->getStartStateCount(); ++i)
            starts_.push_back(space_->cloneState(probDefn_->getStartState(i)));

        const Model &m = bound_.model();
        if (m.layout == Model::Layout::Planar)
            restMeasure_ = kTwoPi;
        else
        {
            const auto &b = space_->as<ob::RealVectorStateSpace>()->getBounds();
            restMeasure_ = 1.0;
            for (unsigned int i = 0; i < m.velocityOffset; ++i)
                restMeasure_ *= b.high[i] - b.low[i];
        }
        q_.resize(m.dimension);
        std::vector<double> qs(m.dimension), qg(m.dimension);
        for (const ob::State *s : starts_)
            for (const ob::State *g : goals_)
            {
                Pair p;
                m.coordinates(s, qs.data());
                m.coordinates(g, qg.data());
                if (std::isfinite(m.scale))
                {
                    p.phs = std::make_shared<ompl::ProlateHyperspheroid>(m.dimension, qs.data(), qg.data());
                    p.focalDistance = p.phs->getMinTransverseDiameter();
                }
                if (m.headingRate > 0.0)
                {
                    p.headingStart = poseOf(s).theta;
                    p.headingGoal = poseOf(g).theta;
                    const double gap = angleDiff(p.headingStart, p.headingGoal);
                    p.headingGap = std::fabs(gap);
                    p.headingMid = wrapPi(p.headingStart + 0.5 * gap);
                }
                p.bound = bound_(s, g);
                pairs_.push_back(std::move(p));
            }
        baseSampler_ = space_->allocDefaultStateSampler();
    }

    SteeringInformedSampler::~SteeringInformedSampler()
    {
        for (ob::State *s : starts_)
            space_->freeState(s);
        for (ob::State *g : goals_)
            space_->freeState(g);
    }

    double SteeringInformedSampler::regionCost(double cost) const
    {
        return (cost + goalThreshold_ + 2.0 * bound_.model().absoluteSlack) / (1.0 - SteeringLowerBound::kRelativeSlack);
    }

    bool SteeringInformedSampler::pairActive(const Pair &p, double cost, double region) const
    {
        const Model &m = bound_.model();
        // lb(s, x) + lb(x, g) ≥ lb(s, g) − absolute slack (consistency), so the pair holds no state
        // with h < c when lb(s, g) is that far above c + ε_g (one more relative slack for rounding).
        if ((1.0 - SteeringLowerBound::kRelativeSlack) * p.bound >= cost + goalThreshold_ + m.absoluteSlack)
            return false;
        if (p.phs && !(m.scale * region > p.focalDistance))
            return false;
        if (m.headingRate > 0.0 && !(m.headingRate * region > p.headingGap))
            return false;
        return true;
    }

    double SteeringInformedSampler::pairMeasure(const Pair &p, double region) const
    {
        const Model &m = bound_.model();
        if (!p.phs)
            return space_->getMeasure();
        double rest = restMeasure_;
        if (m.headingRate > 0.0)
        {
            const double arc = m.headingRate * region;
            rest = arc > kTwoPi - p.headingGap ? kTwoPi : arc;
        }
        return p.phs->getPhsMeasure(m.scale * region) * rest;
    }

    void SteeringInformedSampler::prepare(double cost)
    {
        if (cost == preparedCost_)
            return;
        const Model &m = bound_.model();
        preparedCost_ = cost;
        preparedRegion_ = regionCost(cost);
        totalMeasure_ = 0.0;
        anyActive_ = false;
        for (Pair &p : pairs_)
        {
            p.active = pairActive(p, cost, preparedRegion_);
            p.measure = 0.0;
            if (!p.active)
                continue;
            anyActive_ = true;
            if (p.phs)
                p.phs->setTransverseDiameter(m.scale * preparedRegion_);
            p.measure = pairMeasure(p, preparedRegion_);
            totalMeasure_ += p.measure;
        }
        uniformMode_ = !std::isfinite(m.scale) || !(totalMeasure_ < space_->getMeasure());
    }

    bool SteeringInformedSampler::inRegion(const Pair &p, const std::vector<double> &q, double theta) const
    {
        const Model &m = bound_.model();
        if (!p.active || (p.phs && !p.phs->isInPhs(q.data())))
            return false;
        if (m.headingRate > 0.0)
        {
            const double f = std::fabs(angleDiff(p.headingStart, theta)) + std::fabs(angleDiff(theta, p.headingGoal));
            return f < m.headingRate * preparedRegion_;
        }
        return true;
    }

    bool SteeringInformedSampler::drawCandidate(ob::State *statePtr)
    {
        const Model &m = bound_.model();
        // A pair, with probability proportional to its region's measure.
        const Pair *chosen = nullptr;
        double u = rng_.uniform01() * totalMeasure_;
        for (const Pair &p : pairs_)
            if (p.active)
            {
                chosen = &p;
                if (u < p.measure)
                    break;
                u -= p.measure;
            }
        rng_.uniformProlateHyperspheroid(chosen->phs, q_.data());
        double theta = 0.0;
        if (m.layout == Model::Layout::Planar)
        {
            const double arc = m.headingRate * preparedRegion_;
            if (m.headingRate > 0.0 && arc <= kTwoPi - chosen->headingGap)
                theta = wrapPi(chosen->headingMid + (rng_.uniform01() - 0.5) * arc);
            else
                theta = rng_.uniformReal(-kPi, kPi);
        }
        // A state in k regions is drawn k times as often: keep it with probability 1/k.
        unsigned int k = 0;
        for (const Pair &p : pairs_)
            if (inRegion(p, q_, theta))
                ++k;
        if (k > 1 && rng_.uniform01() * k > 1.0)
            return false;
        if (m.layout == Model::Layout::Planar)
        {
            auto *se2 = statePtr->as<ob::SE2StateSpace::StateType>();
            se2->setXY(q_[0], q_[1]);
            se2->setYaw(theta);
        }
        else
        {
            double *x = statePtr->as<ob::RealVectorStateSpace::StateType>()->values;
            const auto &b = space_->as<ob::RealVectorStateSpace>()->getBounds();
            for (unsigned int i = 0; i < m.velocityOffset; ++i)
                x[i] = rng_.uniformReal(b.low[i], b.high[i]);
            std::copy(q_.begin(), q_.end(), x + m.velocityOffset);
        }
        return space_->satisfiesBounds(statePtr);
    }

    double SteeringInformedSampler::heuristic(const ob::State *statePtr) const
    {
        double fromStart = std::numeric_limits<double>::infinity();
        for (const ob::State *s : starts_)
            fromStart = std::min(fromStart, bound_(s, statePtr));
        double toGoal = std::numeric_limits<double>::infinity();
        for (const ob::State *g : goals_)
            toGoal = std::min(toGoal, bound_(statePtr, g));
        return fromStart + std::max(0.0, toGoal - goalThreshold_);
    }

    bool SteeringInformedSampler::sampleBetween(ob::State *statePtr, double minCost, double maxCost)
    {
        if (!(maxCost < std::numeric_limits<double>::infinity()))
        {
            // No solution yet: every state is informed (h ≥ 0 ≥ minCost unless a shell is asked).
            for (unsigned int draw = 0; draw < maxDraws_; ++draw)
            {
                baseSampler_->sampleUniform(statePtr);
                if (!(minCost > 0.0) || heuristic(statePtr) >= minCost)
                    return true;
            }
            baseSampler_->sampleUniform(statePtr);
            return false;
        }
        prepare(maxCost);
        if (anyActive_)
            for (unsigned int draw = 0; draw < maxDraws_; ++draw)
            {
                if (uniformMode_)
                    baseSampler_->sampleUniform(statePtr);
                else if (!drawCandidate(statePtr))
                    continue;
                const double h = heuristic(statePtr);
                if (h < maxCost && h >= minCost)
                    return true;
            }
        baseSampler_->sampleUniform(statePtr);
        return false;
    }

    bool SteeringInformedSampler::sampleUniform(ob::State *statePtr, const ob::Cost &maxCost)
    {
        return sampleBetween(statePtr, -std::numeric_limits<double>::infinity(), maxCost.value());
    }

    bool SteeringInformedSampler::sampleUniform(ob::State *statePtr, const ob::Cost &minCost, const ob::Cost &maxCost)
    {
        return sampleBetween(statePtr, minCost.value(), maxCost.value());
    }

    double SteeringInformedSampler::getInformedMeasure(const ob::Cost &currentCost) const
    {
        const double full = space_->getMeasure();
        const double cost = currentCost.value();
        if (!(cost < std::numeric_limits<double>::infinity()))
            return full;
        const double region = regionCost(cost);
        double total = 0.0;
        for (const Pair &p : pairs_)
            if (pairActive(p, cost, region))
                total += pairMeasure(p, region);
        return std::min(full, total);
    }

    double SteeringInformedSampler::getInformedMeasure(const ob::Cost & /*minCost*/, const ob::Cost &maxCost) const
    {
        return getInformedMeasure(maxCost);
    }

    ob::Cost SteeringInformedSampler::heuristicSolnCost(const ob::State *statePtr) const
    {
        return ob::Cost(heuristic(statePtr));
    }

    // ------------------------------------------------------------------ SteeringPathLengthObjective

    SteeringPathLengthObjective::SteeringPathLengthObjective(const ob::SpaceInformationPtr &si)
      : ob::PathLengthOptimizationObjective(si)
    {
        const ob::StateSpacePtr &space = si->getStateSpace();
        if (!hooksOf(*space))
            return;  // OMPL's objective, heuristics and sampler
        unsupported_ = informedSamplingUnsupported(*space);
        if (unsupported_)
        {
            setCostToGoHeuristic([](const ob::State *, const ob::Goal *) { return ob::Cost(0.0); });
            return;
        }
        bound_ = std::make_shared<const SteeringLowerBound>(space);
        setCostToGoHeuristic([bound = bound_](const ob::State *x, const ob::Goal *goal) {
            return ob::Cost(costToGoalBound(*bound, x, goal));
        });
    }

    ob::Cost SteeringPathLengthObjective::motionCostHeuristic(const ob::State *s1, const ob::State *s2) const
    {
        if (bound_)
            return ob::Cost((*bound_)(s1, s2));
        if (unsupported_)
            return identityCost();
        return ob::PathLengthOptimizationObjective::motionCostHeuristic(s1, s2);
    }

    ob::InformedSamplerPtr SteeringPathLengthObjective::allocInformedStateSampler(
        const ob::ProblemDefinitionPtr &probDefn, unsigned int maxNumberCalls) const
    {
        if (bound_)
            return std::make_shared<SteeringInformedSampler>(probDefn, maxNumberCalls);
        if (unsupported_)
            throw ompl::Exception("SteeringPathLengthObjective: informed sampling is not supported on " +
                                  si_->getStateSpace()->getName() + ": " + *unsupported_);
        return ob::PathLengthOptimizationObjective::allocInformedStateSampler(probDefn, maxNumberCalls);
    }
}  // namespace kinosteer

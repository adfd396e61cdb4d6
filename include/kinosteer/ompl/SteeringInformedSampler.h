// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file SteeringInformedSampler.h
/// Informed sampling (Gammell, Barfoot & Srinivasa 2018, "Informed sampling for asymptotically
/// optimal path planning", IEEE T-RO 34(4)) on Kinosteer's steering spaces, for BIT*, ABIT*,
/// AIT*, InformedRRT*, SORRT* and RRT*/RRTXstatic with informed sampling on.
///
/// A planner's path from a start s to a goal g is a chain of steering connections, and its cost
/// is the sum of their distance() values. An informed sampler may only discard states x whose
/// every such chain through x costs at least the current solution cost c. With a lower bound
/// lb(a, b) ≤ (cost of every chain a → … → b), the *informed set* is
/// @f[ X_c = \{x : h(x) < c\},\qquad h(x) = \min_i lb(s_i, x) + \max\bigl(0, \min_j lb(x, g_j) - \varepsilon_g\bigr) @f]
/// (starts s_i, goal states g_j, goal threshold ε_g), and every state off X_c lies on no
/// improving path. The bound per space (SteeringLowerBound, derivations in
/// SteeringInformedSampler.cpp); each space builds its own (SteeringSpaceHooks::informedBound(),
/// in the space's own file), and a space without the hooks is not Kinosteer's:
///
/// | space | lb(a, b) | why it bounds every chain |
/// |---|---|---|
/// | Dubins (ρ) | the Dubins distance D_ρ(a, b) | Dubins paths are optimal among all forward paths of curvature ≤ 1/ρ, and a chain is one |
/// | Reeds–Shepp (ρ, w_rev, w_cusp) | min(1, w_rev)·RS_ρ(a, b), RS_ρ the *unweighted* Reeds–Shepp length | a chain costing L_f + w_rev·L_r + w_cusp·n ≥ min(1, w_rev)·(L_f + L_r) is a car path, whose length is ≥ the optimum RS_ρ |
/// | unicycle sinusoid (v_max, ω_max) | max(‖Δp‖/v_max, \|Δθ\|/ω_max) (Δθ the shorter turn) | every maneuver keeps \|v\| ≤ v_max, \|ω\| ≤ ω_max, so a chain of total duration T moves ≤ v_max·T and turns ≤ ω_max·T (its own cost is *not* a bound: the steering is not optimal) |
/// | double integrator, fixed final state (r) | the optimal cost c*(a, b) = min_τ τ + r∫‖u‖² | c* is the minimum over all trajectories, and a chain is one (its cost is additive) |
/// | LQR double integrator | none: unsupported | its distance (x − y)ᵀP(x − y) is a squared norm: n equal steps cost 1/n of the direct one, so chains are arbitrarily cheap and every state may improve |
///
/// Each bound is taken with a relative slack (SteeringLowerBound::kRelativeSlack) below the
/// computed value, which covers the solvers' rounding. All of them also satisfy
/// lb(a, b) ≤ lb(a, m) + distance(m, b), which makes subtracting the goal threshold admissible
/// (a state within ε_g of g costs at least lb(x, g) − ε_g to reach).
///
/// **Direct sampling.** Each bound also dominates a Euclidean term: lb(a, b) ≥ ‖q(a) − q(b)‖/σ
/// with q the positions (SE(2) spaces; σ = 1 for Dubins, 1/min(1, w_rev) for Reeds–Shepp, v_max
/// for the unicycle) or the velocities (double integrator: c* ≥ 2√r‖Δv‖ by Cauchy–Schwarz,
/// ‖Δv‖² ≤ τ∫‖u‖², and τ + rE ≥ 2√(rE τ), so σ = 1/(2√r)). X_c therefore lies in the union
/// over start/goal pairs of the prolate hyperspheroids (PHS) with foci q(s_i), q(g_j) and
/// transverse diameter σ(c + ε_g)/(1 − slack), times the rest of the state: the heading
/// uniform (cars), the heading arc {θ : |Δθ(s, θ)| + |Δθ(θ, g)| < ω_max(c + ε_g)/(1 − slack)}
/// (unicycle), or the position box (double integrator). The sampler draws uniformly from that
/// union (a pair chosen by measure, a sample in k pairs kept with probability 1/k, as OMPL's
/// PathLengthDirectInfSampler does), rejects states outside the bounds, and then rejects
/// states with h ≥ c: the result is uniform on X_c ∩ bounds. When the union's measure exceeds
/// the space's (or σ = ∞, Reeds–Shepp with w_rev = 0), it samples the whole space and rejects.
///
/// **Measure.** getInformedMeasure(c) is the union's measure bound Σ_pairs |PHS|·|rest|, capped
/// at the space's measure: an upper bound of |X_c|, which is what the planners' connection
/// radii need (a larger measure only connects more).
///
/// Use SteeringPathLengthObjective: it returns this sampler on Kinosteer spaces and also makes
/// the planners' edge and cost-to-go heuristics (motionCostHeuristic, costToGo) the admissible
/// lb instead of distance(), which is not a lower bound for the unicycle or weighted
/// Reeds–Shepp. With OMPL's default PathLengthOptimizationObjective, OMPL's Euclidean
/// PathLengthDirectInfSampler is used where the space reports STATE_SPACE_SE2 (see the type-id
/// rule in SE2SteeringStateSpace.h) and refuses otherwise.

#include <ompl/base/Goal.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/util/ProlateHyperspheroid.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kinosteer/ompl/SteeringSpaceHooks.h"

namespace kinosteer
{
    /// Whether informed sampling with SteeringPathLengthObjective is admissible on @p space.
    /// Returns std::nullopt on the Dubins, Reeds–Shepp (any weights), unicycle-sinusoid and
    /// fixed-final-state double-integrator spaces, and the reason on the LQR double integrator.
    /// On spaces that are not Kinosteer's the objective behaves as OMPL's, and this returns
    /// what OMPL's PathLengthDirectInfSampler accepts (R^n / unknown, SE(2), SE(3) types; its
    /// admissibility there is OMPL's assumption that distance() ≥ the Euclidean distance).
    std::optional<std::string> informedSamplingUnsupported(const ompl::base::StateSpace &space);

    /// The same question for OMPL's default PathLengthOptimizationObjective (the drop-in case,
    /// where OMPL's Euclidean PathLengthDirectInfSampler is used): std::nullopt where every
    /// connection costs at least the Euclidean position distance (Dubins; Reeds–Shepp with
    /// w_rev ≥ 1; the unicycle with v_max ≤ 1 m/s), which are exactly the Kinosteer spaces that
    /// report ompl::base::STATE_SPACE_SE2; otherwise the reason (OMPL then throws).
    std::optional<std::string> informedSamplingUnsupportedWithDefaultObjective(const ompl::base::StateSpace &space);

    /// The admissible lower bound lb(a, b) of the cost of every chain of steering connections
    /// from a to b on one Kinosteer space (table in the file comment). Thread-safe (const).
    class SteeringLowerBound
    {
    public:
        /// Relative slack below the computed bound, (1 − 1e-9): the steering solvers are tested
        /// to 1e-9 relative, and rounding in the costs (~1e-15) must never make lb exceed a
        /// chain's cost.
        static constexpr double kRelativeSlack = 1e-9;

        /// @param space a Kinosteer steering space (kept alive by this object).
        /// @throws ompl::Exception when informedSamplingUnsupported(*space) gives a reason, or
        ///         the space is not Kinosteer's.
        explicit SteeringLowerBound(ompl::base::StateSpacePtr space);
        ~SteeringLowerBound();

        /// lb(from, to) in the space's cost units (metres for the cars, seconds for the unicycle
        /// and the double integrator); ≥ 0, ≤ distance(from, to).
        double operator()(const ompl::base::State *from, const ompl::base::State *to) const;

        /// σ: ‖q(a) − q(b)‖ ≤ σ·lb(a, b)/(1 − kRelativeSlack) for the sampled coordinates q
        /// (positions, or velocities for the double integrator); +∞ when there is no such bound
        /// (Reeds–Shepp with w_rev = 0).
        double informedScale() const;

        /// ω_max for the unicycle (|Δθ| ≤ ω_max·lb/(1 − slack)), 0 when headings are not bounded.
        double headingRate() const;

        /// A one-line statement of the bound used, e.g. "0.5 x unweighted Reeds-Shepp length".
        const std::string &description() const;

        /// The space this bound is for.
        const ompl::base::StateSpacePtr &space() const { return space_; }

        /// The model (geometry of the direct sampler); internal.
        const InformedBoundModel &model() const { return *model_; }

    private:
        ompl::base::StateSpacePtr space_;
        std::shared_ptr<const InformedBoundModel> model_;
    };

    /// Informed sampler of Kinosteer's steering spaces (see the file comment): uniform on
    /// X_c ∩ bounds, by direct PHS sampling of positions (or velocities) and rejection on the
    /// exact heuristic h.
    ///
    /// The goal must be a GoalState or GoalStates (its states are read at construction, as
    /// OMPL's PathLengthDirectInfSampler does); the objective must be a path-length objective
    /// (a path's cost is the sum of distance()).
    class SteeringInformedSampler : public ompl::base::InformedSampler
    {
    public:
        /// Candidate draws per sampleUniform() call at most (also bounded by the planner's
        /// maxNumberCalls). BIT* and AIT* pass UINT_MAX, and once the solution is (near) optimal
        /// X_c is (near) empty: a call then gives up after this many draws (~0.1–1 ms) and
        /// returns false, leaving a uniform sample of the space in the state.
        static constexpr unsigned int kMaxDrawsPerCall = 1000;

        /// @throws ompl::Exception when the space is unsupported (informedSamplingUnsupported),
        ///         the objective is not a path-length objective, or the goal has no states.
        SteeringInformedSampler(const ompl::base::ProblemDefinitionPtr &probDefn, unsigned int maxNumberCalls);
        ~SteeringInformedSampler() override;

        /// A uniform sample of {x : h(x) < maxCost} within the bounds; any state when maxCost is
        /// infinite. Returns false when none was found in the allowed draws (the state then
        /// holds a uniform sample of the space).
        bool sampleUniform(ompl::base::State *statePtr, const ompl::base::Cost &maxCost) override;

        /// The same on {x : minCost ≤ h(x) < maxCost}.
        bool sampleUniform(ompl::base::State *statePtr, const ompl::base::Cost &minCost,
                           const ompl::base::Cost &maxCost) override;

        /// True: getInformedMeasure() is a closed-form upper bound of |X_c|.
        bool hasInformedMeasure() const override { return true; }

        /// An upper bound of the measure of X_c ∩ bounds: Σ_pairs |PHS|·|rest|, capped at the
        /// space's measure; the space's measure when @p currentCost is infinite; 0 when no state
        /// can have h < c.
        double getInformedMeasure(const ompl::base::Cost &currentCost) const override;

        /// An upper bound of the measure of {minCost ≤ h < maxCost}: getInformedMeasure(maxCost)
        /// (OMPL's default, a difference of two measures, is no upper bound when they are bounds).
        double getInformedMeasure(const ompl::base::Cost &minCost, const ompl::base::Cost &maxCost) const override;

        /// h(x) (file comment), the quantity the sampler compares with the cost.
        ompl::base::Cost heuristicSolnCost(const ompl::base::State *statePtr) const override;

        /// The lower bound lb this sampler uses.
        const SteeringLowerBound &lowerBound() const { return bound_; }

    private:
        /// One start/goal pair: its PHS over the sampled coordinates and its heading arc.
        struct Pair
        {
            ompl::ProlateHyperspheroidPtr phs;  ///< null when σ = ∞
            double focalDistance{0.0};          ///< ‖q(s) − q(g)‖
            double headingStart{0.0};           ///< θ_s (unicycle)
            double headingGoal{0.0};            ///< θ_g (unicycle)
            double headingMid{0.0};             ///< middle of the shorter arc from θ_s to θ_g
            double headingGap{0.0};             ///< |Δθ(θ_s, θ_g)|
            double bound{0.0};                  ///< lb(s, g)
            double measure{0.0};                ///< of the current region (prepare())
            bool active{false};                 ///< the region can hold a state with h < c
        };

        /// Region "radius" (c + ε_g + 2·absolute slack)/(1 − relative slack), cost units.
        double regionCost(double cost) const;
        bool pairActive(const Pair &p, double cost, double regionCostValue) const;
        double pairMeasure(const Pair &p, double regionCostValue) const;
        /// Sets the PHS diameters and measures for @p cost (cached for repeated calls).
        void prepare(double cost);
        /// One draw from the union of the active regions; false if rejected (1/k, bounds).
        bool drawCandidate(ompl::base::State *statePtr);
        bool inRegion(const Pair &p, const std::vector<double> &q, double theta) const;
        bool sampleBetween(ompl::base::State *statePtr, double minCost, double maxCost);
        double heuristic(const ompl::base::State *statePtr) const;

        SteeringLowerBound bound_;
        std::vector<ompl::base::State *> starts_, goals_;
        std::vector<Pair> pairs_;
        double goalThreshold_{0.0};
        /// Measure of the unsampled part of a region: 2π (car headings) or the position box
        /// (double integrator); the unicycle's heading arc depends on the pair instead.
        double restMeasure_{0.0};
        unsigned int maxDraws_;
        ompl::base::StateSamplerPtr baseSampler_;
        ompl::RNG rng_;
        // prepare() cache
        double preparedCost_{-1.0};
        double preparedRegion_{0.0};
        double totalMeasure_{0.0};
        bool uniformMode_{true};
        bool anyActive_{false};
        std::vector<double> q_;  ///< scratch: sampled coordinates
    };

    /// PathLengthOptimizationObjective with Kinosteer's admissible bounds: on a Kinosteer space
    /// allocInformedStateSampler() returns a SteeringInformedSampler, motionCostHeuristic(a, b)
    /// is lb(a, b) and costToGo(x) is max(0, min_j lb(x, g_j) − ε_g) for GoalState/GoalStates
    /// goals (0 for other goals). On the LQR double integrator the heuristics are 0 (the only
    /// admissible bound) and allocInformedStateSampler() throws. On other spaces it is OMPL's
    /// PathLengthOptimizationObjective unchanged. Costs themselves are distance(), as in OMPL.
    class SteeringPathLengthObjective : public ompl::base::PathLengthOptimizationObjective
    {
    public:
        explicit SteeringPathLengthObjective(const ompl::base::SpaceInformationPtr &si);

        ompl::base::Cost motionCostHeuristic(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /// @throws ompl::Exception on a Kinosteer space where informed sampling is unsupported,
        ///         with the reason of informedSamplingUnsupported().
        ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                 unsigned int maxNumberCalls) const override;

        /// The bound used on a supported Kinosteer space, else null.
        const std::shared_ptr<const SteeringLowerBound> &lowerBound() const { return bound_; }

    private:
        std::shared_ptr<const SteeringLowerBound> bound_;
        std::optional<std::string> unsupported_;  ///< set on a Kinosteer space without a bound
    };
}  // namespace kinosteer

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file UnicycleSinusoidSteering.h
/// Exact steering of the bounded unicycle ẋ = v cosθ, ẏ = v sinθ, θ̇ = ω, |v| ≤ v_max,
/// |ω| ≤ ω_max, by Murray–Sastry sinusoids in chained form (Murray & Sastry 1993, IEEE TAC
/// 38(5), §III-A, Algorithm 1; LaValle, Planning Algorithms, §15.5.3).
///
/// **Method.** The chained chart (ChainedForm.h) is taken in a frame F (a pose expressed in
/// the start frame), so that the maneuver is invariant under rigid motions of the plane;
/// z⁰ and z^g are the start and the goal in that chart. The heading change is the shorter
/// turn, Δz1 = angleDiff(θ_start, θ_goal) ∈ [−π, π). Two phases follow:
///  1. *Constant inputs* u1 = Δz1/T1, u2 = Δz2/T1 (Δz2 = z2^g − z2⁰) for T1 seconds bring z1
///     and z2 to their goal values. With s = t/T1: z1 = z1⁰ + Δz1·s, z2 = z2⁰ + Δz2·s,
///     z3 = z3⁰ + Δz1·z2⁰·s + Δz1·Δz2·s²/2, ending at z3m = z3⁰ + Δz1(z2⁰ + Δz2/2). The
///     unicycle inputs are ω = Δz1/T1 and v = u2 + z3·u1 = (Δz2 + Δz1·z3(s))/T1.
///  2. *One period of sinusoids* u1 = a sin ωt, u2 = b cos ωt, ω = 2π/T2, leaves z1 and z2
///     unchanged and moves z3 by π·a·b/ω² = Δz3 = z3^g − z3m. Written with the phase
///     φ = ωt and the normalised amplitudes α = a/ω (rad) and β = b/ω (m), the closed form is
///     @f[ z_1 = z_1^g + \alpha(1-\cos\varphi),\quad z_2 = z_2^g + \beta\sin\varphi, @f]
///     @f[ z_3 = z_{3m} + z_2^g\,\alpha(1-\cos\varphi) + \alpha\beta(\varphi/2 - \sin 2\varphi/4), @f]
///     and the inputs are ω(t) = (2π/T2)·α sinφ, v(t) = (2π/T2)·(β cosφ + α sinφ·z3(φ)).
///
/// Every integral is elementary: the pose and the inputs are evaluated in closed form at any
/// time (no ODE solver).
///
/// **Durations (bounds).** The geometry of each phase does not depend on its duration; the
/// duration only scales the inputs. T1 = max(|Δz1|/ω_max, max_s |Δz2 + Δz1·z3(s)|/v_max) (the
/// maximum of a quadratic on [0, 1], in closed form) is the exact smallest phase-1 time.
/// T2 = 2π·max(|α|/ω_max, √(β² + α²·Z²)/v_max), where Z bounds |z3| over phase 2
/// (Cauchy–Schwarz on β cosφ + α z3 sinφ): the inputs never exceed the bounds, and T2 is
/// conservative by at most the ratio of that bound to the true maximum.
///
/// **Amplitude rule (excursion).** The heading excursion is 2|α| rad and the z2 excursion
/// 2|β| m; their product is fixed, |α·β| = |Δz3|/π. The rule balances the two terms of the
/// input bounds, |β| = L_eff·|α| with L_eff = max(v_max/ω_max, Z), i.e.
/// |α| = √(|Δz3|/(π L_eff)): L_eff starts at v_max/ω_max and is refined twice with the Z of
/// the previous split (Z grows with α). |α| is capped at kMaxHeadingAmplitude (π/2: the
/// heading never swings more than half a turn), |β| = |Δz3|/(π|α|) then takes the rest. Each
/// split, with either sign of α (the side the heading swings to), is scored by T2 and the
/// shortest wins.
///
/// **Frame rule.** z3 = x sinθ − y cosθ is the lateral offset of the chart origin seen from
/// the body, and v = u2 + z3·u1 grows with it: the chart is best placed near the motion.
/// Three frames are tried — the start, the goal, and the midpoint of the two positions with
/// the mean heading θ_start + Δz1/2 — and the shortest maneuver wins (start on ties).
///
/// **Honest limits.** The maneuver is exact (it ends at the goal up to rounding, ~1e-15
/// relative) but it is *not* optimal: it is not the time-optimal or shortest unicycle path,
/// costs are not symmetric, the triangle inequality fails, and a sub-maneuver between two of
/// its points is not the maneuver between them. Its excursions grow like √|Δz3| (Δz3 is the
/// lateral offset left after phase 1): the heading swings by ~2√(|Δz3|/(πL)) and the body by
/// ~2√(|Δz3|L/π); past the heading cap the z2 excursion grows linearly in |Δz3|. For large
/// moves with large heading changes the chained-form phase 1 is a slow spiral (v grows with
/// Δz1²), so costs are several times the straight-line time. Near the start, cost ∝
/// √(lateral offset): the steering cost is continuous but not Lipschitz, as for every
/// steering of a nonholonomic system (ball-box theorem).

#include <cmath>
#include <cstdint>

#include "kinosteer/steering/Angle.h"
#include "kinosteer/steering/Pose2.h"
#include "kinosteer/steering/ChainedForm.h"

namespace kinosteer
{
    /// The maneuver from a start pose to a goal pose: the `Path` of UnicycleSinusoidSteering.
    /// All quantities are relative to the start frame (the maneuver does not store the start);
    /// trivially copyable, 112 bytes.
    struct SinusoidManeuver
    {
        Pose2 frame{};      ///< origin of the chained chart, as a pose in the start frame
        ChainedState z0{};  ///< the start in the chart (z1⁰ = −frame.theta)
        double dz1{0.0};    ///< phase-1 increment of z1 = heading change, rad, in [−π, π)
        double dz2{0.0};    ///< phase-1 increment of z2, m
        double z3m{0.0};    ///< z3 at the end of phase 1, z3⁰ + Δz1(z2⁰ + Δz2/2), m
        double alpha{0.0};  ///< normalised phase-2 amplitude α = a/ω, rad
        double beta{0.0};   ///< normalised phase-2 amplitude β = b/ω, m
        double t1{0.0};     ///< phase-1 duration, s
        double t2{0.0};     ///< phase-2 duration (one period 2π/ω), s
        double dz3{0.0};    ///< z3 moved by phase 2, π·α·β, m

        /// Total duration T1 + T2, seconds (the steering cost).
        double duration() const { return t1 + t2; }
        /// The chart coordinates at the end of phase 1 (= the goal's z1, z2).
        ChainedState phase1End() const { return ChainedState{z0.z1 + dz1, z0.z2 + dz2, z3m}; }
        /// Phase-1 inputs u1 = Δz1/T1 (rad/s) and u2 = Δz2/T1 (m/s); zero when T1 = 0.
        ChainedInput phase1Input() const;
        /// Phase-2 angular frequency ω = 2π/T2 (rad/s); zero when T2 = 0.
        double frequency() const;
        /// Phase-2 amplitude a = α·ω of u1 (rad/s).
        double amplitudeA() const { return alpha * frequency(); }
        /// Phase-2 amplitude b = β·ω of u2 (m/s).
        double amplitudeB() const { return beta * frequency(); }
    };

    /// Murray–Sastry sinusoidal steering of the bounded unicycle. Implements the Steering
    /// concept of SE2SteeringStateSpace. All members are const, allocation-free and
    /// thread-safe.
    class UnicycleSinusoidSteering
    {
    public:
        using Path = SinusoidManeuver;

        /// Largest normalised heading amplitude |α| in rad (the heading swings by 2|α| ≤ π).
        static constexpr double kMaxHeadingAmplitude = kHalfPi;

        /// Poses within this distance (m, plus rad for the heading) of the maneuver count as
        /// on it when the phase of a pose is recovered (timeOf): 1e-9 is six orders above the
        /// ~1e-15 rounding of the closed form and below the 1e-6 arrival tolerance of OMPL
        /// extensions.
        static constexpr double kOnManeuverTolerance = 1e-9;

        /// @param vMax    forward speed bound v_max, m/s
        /// @param omegaMax turn rate bound ω_max, rad/s
        /// @throws std::invalid_argument when a bound is not finite or not > 0, e.g.
        ///         "v_max must be > 0, got -1".
        explicit UnicycleSinusoidSteering(double vMax = 1.0, double omegaMax = 1.0);

        /// Forward speed bound v_max, m/s.
        double vMax() const { return vMax_; }
        /// Turn rate bound ω_max, rad/s.
        double omegaMax() const { return omegaMax_; }
        /// L = v_max/ω_max, metres: the length scale of the amplitude rule.
        double lengthScale() const { return vMax_ / omegaMax_; }

        /// The maneuver from @p from to @p to (three frames tried, see the file comment).
        /// About 0.4 µs (benchmarks/README.md); no allocation.
        /// @throws std::invalid_argument when a pose has a NaN or infinite entry.
        Path solve(const Pose2 &from, const Pose2 &to) const;

        /// Cost = duration T1 + T2, seconds.
        double cost(const Path &p) const { return p.duration(); }

        /// Workspace arc length ∫|v| dt, metres. Phase 1 in closed form (∫|quadratic| between
        /// its roots); phase 2 as Σ|G(φ_{k+1}) − G(φ_k)| with the closed-form antiderivative G of
        /// v·dt/dφ between its sign changes φ_k, which are bracketed on 32 samples and bisected;
        /// a local minimum of |v| between samples is searched (golden section) for a pair of
        /// close sign changes. About 3 µs.
        double length(const Path &p) const;

        /// Total absolute turning ∫|ω| dt, radians, exact: the heading is z1 (+ a constant),
        /// which phase 1 moves monotonically by Δz1 and phase 2 moves by α(1 − cos φ),
        /// φ ∈ [0, 2π] — out to 2α at φ = π and back:
        /// @f[ \Theta = |\Delta z_1| + 4|\alpha|. @f]
        double turning(const Path &p) const { return std::fabs(p.dz1) + 4.0 * std::fabs(p.alpha); }

        /// Pose at time @p t seconds (clamped to [0, T]) of the maneuver started at @p from.
        /// Closed form; the heading is not wrapped.
        Pose2 poseAt(const Pose2 &from, const Path &p, double t) const;

        /// Chained coordinates at time @p t (clamped to [0, T]) in the maneuver's chart.
        ChainedState chainedAt(const Path &p, double t) const;

        /// Unicycle inputs (v, ω) at time @p t (clamped to [0, T]); (0, 0) when T = 0.
        UnicycleInput inputsAt(const Path &p, double t) const;

        /// Pose at @p fraction ∈ [0, 1] (clamped) of the duration.
        Pose2 sample(const Pose2 &from, const Path &p, double fraction) const;

        /// The time (s, in [0, T]) at which the maneuver started at @p from passes closest to
        /// @p pose. Candidates are the closed-form inverses of each phase (phase 1: the
        /// least-squares s from z1, z2; phase 2: φ = atan2 of the ellipse (z1, z2)) and both
        /// ends; among those within kOnManeuverTolerance of @p pose the latest is returned, so
        /// a pose the maneuver visits twice continues from its later visit. @p error receives
        /// the distance (m + rad) from @p pose to the maneuver at that time.
        double timeOf(const Pose2 &from, const Path &p, const Pose2 &pose, double *error = nullptr) const;

        /// The same maneuver driven in @p newDuration seconds (> 0): phase durations scale by
        /// newDuration/T, and so do all inputs (a driftless system is time-reparametrisable),
        /// so the geometric path is unchanged.
        /// @throws std::invalid_argument when newDuration is not finite and > 0.
        Path retimed(const Path &p, double newDuration) const;

        /// Upper bound of the cost between any two poses whose positions lie in a box with
        /// diagonal @p diagonal metres (any headings).
        double costBound(double diagonal) const;

        /// Costs are not symmetric: cost(a→b) ≠ cost(b→a) in general.
        bool symmetric() const { return false; }
        /// Not a metric (not symmetric, and the triangle inequality fails).
        bool metric() const { return false; }
        /// Maneuvers are not optimal, so a sub-maneuver is not the maneuver between its ends.
        bool geodesic() const { return false; }

    private:
        /// The maneuver to @p goal (in the start frame) with the chart at @p frame;
        /// (cf, sf) and (cg, sg) are the cos/sin of the frame's and the goal's headings.
        Path solveInFrame(const Pose2 &frame, double cf, double sf, const Pose2 &goal, double cg, double sg) const;
        /// Bound Z of |z3| over phase 2 for amplitude α (z2g = goal z2 in the chart).
        static double phase2Z3Bound(double alpha, double z2g, double z3m, double dz3);
        /// Phase-2 period for amplitudes (α, β), from the input bounds (see file comment).
        double phase2Duration(double alpha, double beta, double z2g, double z3m, double dz3) const;

        double vMax_;
        double omegaMax_;
    };
}  // namespace kinosteer

// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/steering/DubinsSteering.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "kinosteer/steering/Angle.h"
#include "detail/FastMath.h"
#include "detail/Pose2Fast.h"

namespace kinosteer
{
    const char *toString(DubinsWord w)
    {
        switch (w)
        {
            case DubinsWord::LSL: return "LSL";
            case DubinsWord::RSR: return "RSR";
            case DubinsWord::LSR: return "LSR";
            case DubinsWord::RSL: return "RSL";
            case DubinsWord::RLR: return "RLR";
            case DubinsWord::LRL: return "LRL";
        }
        return "?";
    }

    namespace
    {
        constexpr SegmentType L = SegmentType::Left;
        constexpr SegmentType S = SegmentType::Straight;
        constexpr SegmentType R = SegmentType::Right;

        /// Squared-distance slack (units of ρ²) for tangent existence tests: circles that
        /// touch to rounding still get their (zero-length) tangent. Rounding of |B|² is
        /// ~1e-15·|B|², so 1e-12 admits it for |B| up to ~30ρ; beyond, touching is exact.
        constexpr double kTangentSlack = 1e-12;

        /// The size of a goal (x, y, φ), |x| + |y| + |φ| in units of ρ, capped at 1. The tangent
        /// slack is kTangentSlack times it (the arc and tiny-straight snaps too, down to
        /// kSnapFloor), so the slacks shrink with problems smaller than ρ. Admitting circles 1e-12·ρ² from touching admits a zero-length
        /// tangent that misses the goal by ~1e-12·ρ; on a problem of 3.4e-8 m at ρ = 25 that is
        /// 3e-5 of the problem, and that "path" is shorter than any path that reaches the goal
        /// (by ~√(miss·ρ)). Scaled, the miss is at most ~1e-12 of the problem's own size, while
        /// the rounding of |B|² (a few ulp of terms of the problem's size there) stays far below.
        inline double problemScale(double x, double y, double phi)
        {
            return std::min(1.0, std::fabs(x) + std::fabs(y) + std::fabs(phi));
        }

        /// The inner tangent's length √u² (for u² ≥ −innerSlack), 0 for u² ≤ @p slack
        /// (Snaps::tangent): circles that touch to within the slack touch. The root amplifies rounding: u² is known to ~1e-15
        /// (a state on a path, 2ρ from the origin, is ~4e-16 off it), so a contact comes out
        /// as u ~ 3e-8, which turns both arcs by −u/2 and makes a last arc of a few 1e-9 a
        /// full loop (seen: d(m, b) from a state m on an LRL loop of a near pair). With u = 0
        /// the word's length changes by O(u³) and its end by ~u²/4 ≤ slack/4.
        inline double innerStraight(double u2, double slack) { return u2 <= slack ? 0.0 : std::sqrt(u2); }

        /// Relative rounding of u² = B_x² + w(w − 4) and of the goal it is formed from: 8 ulp
        /// of the magnitude of its terms (innerSlack).
        constexpr double kInnerRound = 8.0 * std::numeric_limits<double>::epsilon();

        /// The slack of the inner tangents' existence test u² ≥ −slack (ρ² units): the rounding
        /// bound of u², kInnerRound·T with T = (|x| + |sin φ|)² + (|y| + 1 − cos φ)(|y| + 1 − cos φ
        /// + 4) ≥ the magnitude of its terms (the same for LSR and RSL). Near contact T ≤ ~13
        /// for goals up to 2ρ out, so the slack (≤ 2.3e-14) covers the ~4·(1e-16·|goal|) that
        /// the goal's own rounding moves u² (a state on a path 2ρ out is ~4e-16 off it).
        ///
        /// Only rounding, not kTangentSlack · problemScale: the existence of an inner tangent
        /// must not change along its own path. From a state m on the first arc of an LSR (RSL)
        /// the two circles are the same, so u² is the same to rounding, while the problem is
        /// smaller; a slack scaled with the problem admitted a contact from the start that m
        /// refused, and from m the rest was a loop (seen: u² = −9.5e-19 of a 2.0e-6·ρ goal
        /// ending a forward L R built 0.3 m out: slack 2.0e-18 from a, 8.1e-19 from m at half
        /// the path, 3.9e-19 at three quarters). A goal with u² < 0 beyond rounding is inside
        /// the overlap of the circles and needs a loop from a and from every state on the way.
        /// (A floor, 1e-15 below 1e-3·ρ as the snaps', was consistent but admitted overlaps
        /// whose zero-length tangent then took its first arc from B's direction and missed a
        /// 1.8e-9·ρ goal by 7.9e-13·ρ, 1.6× what its end may miss.) Goals whose inputs carry
        /// more rounding than their own magnitude (built far out, then moved near the
        /// origin) are taken as given.
        inline double innerSlack(double x, double y, double sphi, double omc)
        {
            const double a = std::fabs(x) + std::fabs(sphi), b = std::fabs(y) + omc;
            return kInnerRound * (a * a + b * (b + 4.0));
        }

        /// Arcs within a snap angle of a full turn are taken as empty. The Dubins distance
        /// is discontinuous: a goal a rounding error "behind" the end of a short straight
        /// needs a full loop. Inputs carry rounding (an interpolated state is ~1e-16·|x| off
        /// the exact path), so the solver accepts a word whose arc misses "empty" by ε when
        /// the end error that causes is far inside the 1e-9 guarantee:
        /// - snapping the last arc by ε turns the end heading by ε: ε ≤ kArcSnap;
        /// - snapping the first arc of a CSC word by ε moves the end by u·ε·ρ:
        ///   ε ≤ kArcSnap / max(1, u); for CCC words (arcs of radius ρ, chord ≤ 4ρ), ε ≤ kArcSnap / 4.
        /// Both together move the end by at most 8·10⁻¹⁰·ρ. Scaled by the problem's size
        /// (Snaps): 4e-10 rad is no rounding on a 1e-10·ρ problem but its whole heading
        /// change, and an LSL "reached" a goal 1.9e-10 m behind the start (ρ = 1) by missing it
        /// by 3.8e-10 m, where every path that reaches it is a loop (issue 17's regime).
        constexpr double kArcSnap = 4e-10;

        /// A straight part shorter than this (normalized) has no reliable direction: its
        /// circles coincide, and the word is taken as a single arc (scaled by the problem's
        /// size as kArcSnap, down to kSnapFloor·kTinyStraight = 1e-14). The single arc has no
        /// straight: t = u = 0, v = φ. The goal is then off the arc's end by exactly the
        /// centre offset A (|A| = u < the threshold), and a state m on the arc has the same
        /// circle, so from m the goal is off by |A| + the rounding of m: below the threshold
        /// again, and the rest is the same single arc. Keeping u as a straight driven forward
        /// (t = 0) moved the end by u along the start's heading, whatever A's direction, so it
        /// missed by |A − u·e| ≤ 2|A|, and from m the offset was that: above the threshold for
        /// |A| > threshold/2, where d(m, b) is a full loop. Seen on goals at the end of short
        /// arcs built 1e3 m from the origin, which lie ~1e-14·ρ off the arc (their
        /// coordinates' rounding): |A| = 5.7e-15 (ρ = 1), the LSL(0, 5.7e-15, 1.7e-9) ended
        /// 1.07e-14 from b, and from m at a quarter of it d(m, b) was RSR(2π − 5e-7, …) where
        /// the rest is an arc of 1.3e-9. Dropping u shortens the word by u ≤ 1e-11·ρ, as
        /// much as the straight could lengthen or shorten the true path.
        /// The margin of that consistency: A is formed without cancellation (1 − cos φ is
        /// computed as such), so from m it carries ~2.2e-16 of the problem's size s (in ρ),
        /// against a threshold of 1e-11·s (1e-14 below s = 1e-3, 1e-11 above s = 1): 2e-5 of
        /// the threshold, or 2e-5·s for s > 1 (a goal within 2e-5 of the threshold of it may
        /// still flip).
        constexpr double kTinyStraight = 1e-11;

        /// A snapped word is not a path to the goal: it ends up to ~(1 + u)·ε·ρ away, and near
        /// the Dubins distance's discontinuities its length can undercut the exact optimum by
        /// a few ε (seen: 1.05e-9 = 2.6 ε for an LRL whose last arc was snapped by 4e-10, which
        /// broke d(a, s) + d(s, b) = d(a, b) on a near pair). So a snapped word ranks as if it
        /// were kSnapPenalty·ε longer: an exact word within that margin is preferred, while a
        /// snap that saves a full loop (2π) still wins. Its reported length is unchanged.
        constexpr double kSnapPenalty = 8.0;

        /// The arc and tiny-straight snaps scale with the problem down to this size (in ρ), and
        /// no further. Inputs are often built in the world frame: a goal put on the start's
        /// turning circle 10ρ from the origin is off it by ~2e-15·ρ (the rounding of its
        /// coordinates), whatever the problem's size, and Dubins turns that into a full loop
        /// unless the snap covers it: kTinyStraight·1e-3 = 1e-14 does (seen without the floor:
        /// a 1.3e-4·ρ arc on the turning circle split into an arc and a loop). The smallest
        /// problems then keep snaps of 1e-14·ρ and 4e-13 rad, far below the 1e-10 m and
        /// 1e-10 rad pairs that the old 1e-11·ρ and 4e-10 rad faked paths for.
        constexpr double kSnapFloor = 1e-3;

        /// The tangent slack (CCC's middle circle and innerStraight's contact; the inner
        /// tangents' existence test takes innerSlack), arc snap and tiny-straight threshold of
        /// one goal.
        struct Snaps
        {
            double tangent, arc, tinyStraight;
            explicit Snaps(double scale)
              : tangent(kTangentSlack * scale), arc(kArcSnap * std::max(kSnapFloor, scale)),
                tinyStraight(kTinyStraight * std::max(kSnapFloor, scale))
            {
            }
        };

        /// wrapTwoPi(a, snap), adding to @p snapped the amount (2π − r, times @p weight) by
        /// which a result r within @p snap of 2π was set to 0.
        inline double snapArc(double a, double snap, double weight, double &snapped)
        {
            const double r = wrapTwoPi(a, 0.0);
            if (r >= kTwoPi - snap)
            {
                snapped += weight * (kTwoPi - r);
                return 0.0;
            }
            return r;
        }

        /// Lower bounds on t + v, from t ± v ≡ φ (mod 2π) with t, v ≥ 0, minus a margin that
        /// keeps them below any snapped (kArcSnap) solution. Used only to skip words.
        constexpr double kBoundMargin = 1e-9;

        /// Relative margin of the sign tests in outerLengthBySigns: outside it no angle of the
        /// LSL/RSR word is within 1e-9 rad of a wrap boundary, so no arc is snapped (kArcSnap
        /// = 4e-10) and the sign tests decide what the arctangent would.
        constexpr double kSignMargin = 1e-9;

        /// Length of an outer-tangent word (LSL, or RSR in its mirrored frame) without an
        /// arctangent: t = ∠A mod 2π and v = (φ − t) mod 2π sum to W = φ mod 2π when t ≤ W
        /// and to W + 2π otherwise. t ≤ W is decided by the half planes of A and e^{iφ} and,
        /// within one half plane, by the sign of A × e^{iφ}. Returns a negative value when
        /// an angle is too close to a boundary for the signs to be trusted (the caller then
        /// computes the arcs exactly).
        inline double outerLengthBySigns(double ax, double ay, double u, double phi, double sphi, double omc)
        {
            const double cphi = 1.0 - omc;
            const double cross = ax * sphi - ay * cphi;
            const double tol = kSignMargin * u;
            if (u < 1e-6 || std::fabs(ay) <= tol || std::fabs(sphi) <= kSignMargin || std::fabs(cross) <= tol)
                return -1.0;
            const bool tUpper = ay > 0.0;    // t ∈ (0, π)
            const bool wUpper = sphi > 0.0;  // W ∈ (0, π)
            const bool tFirst = tUpper == wUpper ? cross > 0.0 : tUpper;
            const double w = phi < 0.0 ? phi + kTwoPi : phi;
            return u + (tFirst ? w : w + kTwoPi);
        }

        /// The winning word of shortestWord(), when the caller wants the path (solve()).
        struct Winner
        {
            DubinsWord word{DubinsWord::LSL};
            double t = 0, u = 0, v = 0;
            /// An outer word whose length came from sign tests: t and v are computed from
            /// (cx, cy) and φ only if it wins (outerArcs).
            bool deferred = false;
            double cx = 0, cy = 0, phi = 0;
            double scale = 1.0;  ///< problemScale of the goal, for outerArcs' snaps
        };

        /// The arcs t, v of an outer-tangent word from its centre vector (cx, cy), straight @p u
        /// and goal heading @p ph (a straight below the tiny-straight threshold is dropped: see
        /// kTinyStraight, then u = 0 and t = 0). Returns how far the arcs were snapped (snapArc).
        inline double outerArcs(double cx, double cy, double &u, double ph, const Snaps &sn, double &t, double &v)
        {
            double snapped = 0.0;
            const bool tiny = u < sn.tinyStraight;
            t = tiny ? 0.0 : snapArc(fastAtan2(cy, cx), sn.arc / std::max(1.0, u), std::max(1.0, u), snapped);
            if (tiny)
                u = 0.0;
            v = snapArc(ph - t, sn.arc, 1.0, snapped);
            return snapped;
        }

        /// The one evaluation of the six Dubins words (Dubins 1957; Shkel & Lumelsky 2001 for
        /// the closed forms) for a goal (x, y, φ) in the start's frame, normalized by ρ, with
        /// sphi = sin φ and omc = 1 − cos φ = 2 sin²(φ/2) (computed without cancellation). Each
        /// word's length (t + u + v, its arcs snapped by snapArc) is handed to @p sink:
        /// - `double rank() const`: a word whose cheap lower bound is not below it is skipped
        ///   (+∞: every word is evaluated);
        /// - `void add(DubinsWord, double t, double u, double v, double snapped)`;
        /// - `static constexpr bool kDeferOuter` and, when it is true,
        ///   `void addOuter(DubinsWord, double length, double u, double cx, double cy, double ph,
        ///   double scale)`: an outer word (LSL, RSR) whose length came from the sign tests of
        ///   outerLengthBySigns, without arctangents; its arcs are outerArcs(cx, cy, u, ph).
        /// LSL and RSR come first: with deferral their lengths need no arctangent and are exact,
        /// so they are the tightest bound against which the inner-tangent words (one arctangent
        /// each, lower bound u + |φ|) and the CCC words (middle arc > π) are pruned.
        template <class Sink>
        inline void evaluateWords(double x, double y, double phi, double sphi, double omc, Sink &sink)
        {
            const double scale = problemScale(x, y, phi);
            const Snaps sn(scale);
            const double slack = sn.tangent;
            // Outer tangents: A (LSL) and A' (RSR, mirrored goal (x, −y, −φ)).
            const double ax = x - sphi, ay = y - omc;
            const double rax = x + sphi, ray = -y - omc;
            const double a = std::sqrt(ax * ax + ay * ay);
            const double ra = std::sqrt(rax * rax + ray * ray);
            const auto outer = [&](DubinsWord w, double cx, double cy, double u, double ph, double sph) {
                if constexpr (Sink::kDeferOuter)
                {
                    const double l = outerLengthBySigns(cx, cy, u, ph, sph, omc);
                    if (l >= 0.0)
                    {
                        sink.addOuter(w, l, u, cx, cy, ph, scale);
                        return;
                    }
                }
                double t, s = u, v;
                const double snapped = outerArcs(cx, cy, s, ph, sn, t, v);
                sink.add(w, t, s, v, snapped);
            };
            outer(DubinsWord::LSL, ax, ay, a, phi, sphi);
            outer(DubinsWord::RSR, rax, ray, ra, -phi, -sphi);
            // Inner tangents: B = (x + sin φ, w − 2), w = y + 1 − cos φ, u² = B_x² + w(w − 4)
            // (free of the cancellation in |B|² − 4). The first arc is ∠B + atan2(2, u) =
            // ∠(B·(u + 2i)), one arctangent; u + |φ| bounds the length from below.
            const double absPhi = std::max(0.0, std::fabs(phi) - kBoundMargin);
            const auto inner = [&](DubinsWord w, double bx, double wl, double ph) {
                const double u2 = bx * bx + wl * (wl - 4.0);
                // u² ≥ −innerSlack, the slack computed only when u² < 0 (NaN fails both).
                if (!(u2 >= 0.0) && !(u2 >= -innerSlack(x, y, sphi, omc)))
                    return;
                const double u = innerStraight(u2, slack);
                if (!(u + absPhi < sink.rank()))
                    return;
                const double by = wl - 2.0;
                double snapped = 0.0;
                const double t = snapArc(fastAtan2(by * u + 2.0 * bx, bx * u - 2.0 * by), sn.arc / std::max(1.0, u),
                                         std::max(1.0, u), snapped);
                const double v = snapArc(t - ph, sn.arc, 1.0, snapped);
                sink.add(w, t, u, v, snapped);
            };
            inner(DubinsWord::LSR, x + sphi, y + omc, phi);
            inner(DubinsWord::RSL, x - sphi, -y + omc, -phi);
            // CCC: a middle circle touching both end circles; its arc p = π + 2δ ≥ π,
            // δ = atan2(√(4 − |A|²/4), |A|/2); t = ∠A + δ + π/2 = ∠(A·(|A|/2 + i h)) + π/2.
            if (!(kPi < sink.rank()))
                return;
            const auto ccc = [&](DubinsWord w, double cx, double cy, double d, double ph) {
                if (d > 4.0 + slack)
                    return;
                const double h = std::sqrt(std::max(0.0, 4.0 - 0.25 * d * d));
                const double p = kPi + 2.0 * fastAtan2(h, 0.5 * d);
                if (!(p < sink.rank()))
                    return;
                const double re = cx * 0.5 * d - cy * h, im = cy * 0.5 * d + cx * h;
                double snapped = 0.0;
                const double t = snapArc(fastAtan2(re, -im), 0.25 * sn.arc, 4.0, snapped);
                const double v = snapArc(ph - t + p, sn.arc, 1.0, snapped);
                sink.add(w, t, p, v, snapped);
            };
            ccc(DubinsWord::LRL, ax, ay, a, phi);
            ccc(DubinsWord::RLR, rax, ray, ra, -phi);
        }

        /// The sink of candidates(): every word that exists.
        struct AllSink
        {
            static constexpr bool kDeferOuter = false;
            struct Item
            {
                DubinsWord word;
                double t, u, v;
            };
            std::array<Item, 6> items{};
            std::size_t n = 0;

            double rank() const { return std::numeric_limits<double>::infinity(); }
            void add(DubinsWord w, double t, double u, double v, double) { items[n++] = Item{w, t, u, v}; }
            void addOuter(DubinsWord, double, double, double, double, double, double) {}
        };

        /// The sink of shortestWord(): keeps the best word. A snapped word is ranked
        /// kSnapPenalty·snapped longer (its reported length is unchanged).
        template <bool kTrack>
        struct ShortestSink
        {
            static constexpr bool kDeferOuter = true;
            double best = std::numeric_limits<double>::infinity();
            double rank_ = std::numeric_limits<double>::infinity();  ///< best + its snap penalty
            Winner *win = nullptr;

            double rank() const { return rank_; }
            void add(DubinsWord w, double t, double u, double v, double snapped)
            {
                const double l = t + u + v;
                const double r = l + kSnapPenalty * snapped;
                if (r < rank_)
                {
                    best = l;
                    rank_ = r;
                    if constexpr (kTrack)
                    {
                        win->word = w;
                        win->t = t;
                        win->u = u;
                        win->v = v;
                        win->deferred = false;
                    }
                }
            }
            void addOuter(DubinsWord w, double l, double u, double cx, double cy, double ph, double scale)
            {
                if (l < rank_)
                {
                    best = rank_ = l;
                    if constexpr (kTrack)
                    {
                        win->word = w;
                        win->u = u;
                        win->deferred = true;
                        win->cx = cx;
                        win->cy = cy;
                        win->phi = ph;
                        win->scale = scale;
                    }
                }
            }
        };

        /// The shortest word (evaluateWords with ShortestSink). Returns the length; with
        /// @p win (solve()) also the word and its arcs (one more arctangent if an outer word
        /// won on its sign-test length).
        template <bool kTrack>
        inline double shortestWord(double x, double y, double phi, double sphi, double omc, Winner *win)
        {
            ShortestSink<kTrack> sink;
            sink.win = win;
            evaluateWords(x, y, phi, sphi, omc, sink);
            if constexpr (kTrack)
                if (win->deferred)
                    outerArcs(win->cx, win->cy, win->u, win->phi, Snaps(win->scale), win->t, win->v);
            return sink.best;
        }

        CarPath makePath(DubinsWord w, double t, double u, double v, double rho)
        {
            CarPath p;
            p.radius = rho;
            p.count = 3;
            SegmentType a = L, b = S, c = L;
            switch (w)
            {
                case DubinsWord::LSL: a = L; b = S; c = L; break;
                case DubinsWord::RSR: a = R; b = S; c = R; break;
                case DubinsWord::LSR: a = L; b = S; c = R; break;
                case DubinsWord::RSL: a = R; b = S; c = L; break;
                case DubinsWord::RLR: a = R; b = L; c = R; break;
                case DubinsWord::LRL: a = L; b = R; c = L; break;
            }
            p.segments[0] = CarSegment{a, t * rho};
            p.segments[1] = CarSegment{b, u * rho};
            p.segments[2] = CarSegment{c, v * rho};
            return p;
        }

        struct Local
        {
            double x, y, phi, sphi, omc;
            bool coincident;
        };

        /// @p invRho = 1/ρ: a multiplication instead of two divisions on the critical path
        /// (1/ρ itself does not depend on the poses, so it overlaps the frame change).
        Local normalize(const Pose2 &from, const Pose2 &to, double invRho)
        {
            if (!isFinite(from) || !isFinite(to))
            {
                requireFinite(from, "Dubins start");
                requireFinite(to, "Dubins goal");
            }
            const detail::LocalGoal l = detail::toLocalGoal(from, to);
            Local out{l.x * invRho, l.y * invRho, l.phi, l.sphi, l.omc, false};
            out.coincident = std::fabs(out.x) <= DubinsSteering::kCoincident &&
                             std::fabs(out.y) <= DubinsSteering::kCoincident &&
                             std::fabs(out.phi) <= DubinsSteering::kCoincident;
            return out;
        }
    }  // namespace

    DubinsSteering::DubinsSteering(double turningRadius) : rho_(turningRadius)
    {
        if (!(turningRadius > 0.0) || !std::isfinite(turningRadius))
            throw std::invalid_argument("Dubins turning radius must be finite and > 0, got " +
                                        std::to_string(turningRadius));
    }

    DubinsPath DubinsSteering::solve(const Pose2 &from, const Pose2 &to) const
    {
        const Local l = normalize(from, to, 1.0 / rho_);
        DubinsPath out;
        out.path.radius = rho_;
        if (l.coincident)
            return out;
        Winner win;
        shortestWord<true>(l.x, l.y, l.phi, l.sphi, l.omc, &win);
        out.word = win.word;
        out.path = makePath(win.word, win.t, win.u, win.v, rho_);
        return out;
    }

    double DubinsSteering::distance(const Pose2 &from, const Pose2 &to) const
    {
        const Local l = normalize(from, to, 1.0 / rho_);
        if (l.coincident)
            return 0.0;
        return shortestWord<false>(l.x, l.y, l.phi, l.sphi, l.omc, nullptr) * rho_;
    }

    std::size_t DubinsSteering::candidates(const Pose2 &from, const Pose2 &to, std::array<DubinsPath, 6> &out) const
    {
        const Local l = normalize(from, to, 1.0 / rho_);
        if (l.coincident)
        {
            out[0] = DubinsPath{};
            out[0].path.radius = rho_;
            return 1;
        }
        AllSink sink;
        evaluateWords(l.x, l.y, l.phi, l.sphi, l.omc, sink);
        for (std::size_t i = 0; i < sink.n; ++i)
        {
            const auto &it = sink.items[i];
            out[i] = DubinsPath{it.word, makePath(it.word, it.t, it.u, it.v, rho_)};
        }
        std::sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(sink.n),
                  [](const DubinsPath &a, const DubinsPath &b) { return a.length() < b.length(); });
        return sink.n;
    }

    double DubinsSteering::costBound(double diagonal) const { return diagonal + (2.0 + 4.0 * kPi) * rho_; }
}  // namespace kinosteer

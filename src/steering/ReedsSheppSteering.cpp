// SPDX-License-Identifier: BSD-3-Clause
// Reeds–Shepp candidate formulas (Reeds & Shepp 1990, §8) in the start frame scaled by
// 1/ρ: the goal is (x, y, φ), s = sin φ, c = cos φ. Two circle-centre vectors recur:
//   A = (x − s, y − 1 + c)   start's left circle → goal's left circle
//   B = (x + s, y − 1 − c)   start's left circle → goal's right circle
// Each formula returns the normalized signed segment lengths of one word, or rejects.

#include "detail/Pose2Fast.h"
#include "kinosteer/steering/ReedsSheppSteering.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "kinosteer/steering/Angle.h"
#include "detail/FastMath.h"

namespace kinosteer
{
    namespace
    {
        constexpr SegmentType L = SegmentType::Left;
        constexpr SegmentType S = SegmentType::Straight;
        constexpr SegmentType R = SegmentType::Right;
        constexpr double Z = ReedsSheppSteering::kSignSlack;

        /// Squared-norm slack (ρ² units) for circle-contact tests: |B|² − 4 is computed
        /// without cancellation, so only its last-bit rounding is admitted. A larger slack
        /// admits circles that nearly touch, whose zero-length tangent misses the goal by
        /// ~slack but is shorter than any real path by up to ~√slack (near pairs). 8.2 and
        /// 8.11 scale it by problemScale: on a 2.4e-7·ρ goal, |B|² − 4 = −8e-19 (circles
        /// 2e-19 apart, no rounding) passed 1e-15 and L+R+ undercut L+R+L− by 1.2e-9·ρ.
        constexpr double kContactSlack = 1e-15;

        /// Below this normalized length a straight's direction is rounding noise (see the
        /// Dubins solver); the LSL word is then taken as a single arc, which misses the goal
        /// by about that length. Scaled by problemScale (issue 17): fixed at 1e-11, it took a
        /// goal 4.4e-12·ρ off the circle of a 1.5e-6·ρ problem as on it, and the one-arc R−
        /// of 5.47e-6 m (ρ = 3.7) missed it by 2.1e-11 m while every path that reaches it is
        /// 3× longer (R+L+R−L− of 1.64e-5 m), so d(a, m) + d(m, b) < d(a, b).
        constexpr double kTinyStraight = 1e-11;

        struct Candidate
        {
            std::array<SegmentType, 5> types{};
            std::array<double, 5> len{};  // normalized, signed
            std::uint8_t n{0};
            ReedsSheppFamily family{};
        };

        /// Common part of the sinks: the normalized cost of a candidate.
        struct CostModel
        {
            double reverseWeight = 1.0;
            double cuspCost = 0.0;  // normalized by ρ
            double minWeight = 1.0;
            bool plain = true;

            double cost(const double *len, std::uint8_t n) const
            {
                double fwd = 0.0, rev = 0.0;
                for (std::uint8_t i = 0; i < n; ++i)
                {
                    if (len[i] >= 0.0)
                        fwd += len[i];
                    else
                        rev -= len[i];
                }
                if (plain)
                    return fwd + rev;
                CuspCounter counter;  // normalized lengths: as CarPath::cusps() at ρ = 1
                for (std::uint8_t i = 0; i < n; ++i)
                    counter.add(len[i], kEmptySegment);
                return fwd + reverseWeight * rev + cuspCost * counter.cusps;
            }
        };

        /// Relative cost difference below which two candidates are the same length.
        constexpr double kTie = 1e-14;

        /// Relative margin taken off the lower bounds used to skip words, so rounding in a
        /// bound never skips the optimum.
        constexpr double kBoundMargin = 1e-9;

        struct BestSink
        {
            static constexpr bool kCostOnly = false;
            static constexpr bool kExhaustive = false;
            CostModel model;
            double best = std::numeric_limits<double>::infinity();
            Candidate cand;

            /// Could a word whose normalized length is at least @p lowerBound still win? (No
            /// floor such as the Euclidean distance: see CostSink.)
            bool worth(double lowerBound) const { return lowerBound * model.minWeight < best; }
            /// Cheap pre-check before a candidate is copied: can it win or tie?
            template <class T>
            bool promising(const T *len, std::uint8_t n) const
            {
                if (!model.plain)
                    return true;
                T l = 0;
                for (std::uint8_t i = 0; i < n; ++i)
                    l += len[i] < 0 ? -len[i] : len[i];
                return static_cast<double>(l) <= best * (1.0 + kTie) + kTie;
            }

            /// With the plain cost: true when add() would not take the candidate, decided on the
            /// formula's lengths before they are mirrored, negated and reordered (the sum is
            /// taken in the emitted order, so it is the cost add() would compute, bit for bit).
            template <class T>
            bool surelyNotBetter(const T *len, std::uint8_t n, bool backwards) const
            {
                if (!model.plain || cand.n == 0)
                    return false;
                double fwd = 0.0, rev = 0.0;
                for (std::uint8_t i = 0; i < n; ++i)
                {
                    const double l = static_cast<double>(len[backwards ? n - 1 - i : i]);
                    if (l >= 0.0)
                        fwd += l;
                    else
                        rev -= l;
                }
                const double c = fwd + rev;
                const double tie = kTie * (1.0 + best);
                const double last = std::fabs(static_cast<double>(len[backwards ? 0 : n - 1]));
                return !(c < best - tie || (c <= best + tie && last > std::fabs(cand.len[cand.n - 1])));
            }

            /// Ties (cost within kTie relative) go to the word with the longer last segment.
            /// Reeds–Shepp has distinct optimal paths of equal length (C|C|C words and their
            /// duals). A rule that looks at the end of the path is unchanged when the path's
            /// start is cut off, so the rest of an optimal path, seen from a point on it, is
            /// chosen again and interpolate() continued from an interpolated state follows
            /// the same path (OMPL's "continued interpolation" check).
            void add(const SegmentType *types, const double *len, std::uint8_t n, ReedsSheppFamily family)
            {
                const double c = model.cost(len, n);
                bool better = cand.n == 0;
                if (!better)
                {
                    const double tie = kTie * (1.0 + best);
                    better = c < best - tie ||
                             (c <= best + tie && std::fabs(len[n - 1]) > std::fabs(cand.len[cand.n - 1]));
                }
                if (better)
                {
                    best = std::min(best, c);
                    for (std::uint8_t i = 0; i < n; ++i)
                    {
                        cand.types[i] = types[i];
                        cand.len[i] = len[i];
                    }
                    cand.n = n;
                    cand.family = family;
                }
            }
        };

        /// The least cost only (distance()): no candidate is stored, mirrored or reordered.
        /// Its minimum is the minimum of the candidates' costs; BestSink's can be above it by
        /// at most its tie margin kTie·(1 + best) (a near-tie with a shorter last segment is
        /// not taken), ~1e-14 relative. @p Plain: the weights are the defaults (the plain
        /// length), known at compile time so the cost is Σ|l| with no weight or branch.
        ///
        /// The sinks keep no floor (a lower bound of every word, such as the Euclidean distance
        /// or the total turning |φ|): a floor is below the optimum, hence below every best cost
        /// found, so it skips a word only once the best found equals it, and testing it on
        /// every bound costs more than it saves.
        template <bool Plain>
        struct CostSink
        {
            static constexpr bool kCostOnly = true;
            static constexpr bool kExhaustive = false;
            CostModel model;
            double best = std::numeric_limits<double>::infinity();
            bool worth(double lowerBound) const
            {
                if constexpr (Plain)
                    return lowerBound < best;
                else
                    return lowerBound * model.minWeight < best;
            }
            bool plain() const { return Plain; }

            /// A formula's lengths in its image: time-flip negates them; reflection and
            /// reversal change neither Σ|l|, the forward/reverse split nor the cusp count.
            template <class T>
            [[gnu::always_inline]] inline void take(const T *len, std::uint8_t n, bool flip)
            {
                double c;
                if constexpr (Plain)
                {
                    T l = 0;
                    for (std::uint8_t i = 0; i < n; ++i)
                        l += std::fabs(len[i]);
                    c = static_cast<double>(l);
                }
                else
                {
                    double l[5];
                    for (std::uint8_t i = 0; i < n; ++i)
                        l[i] = static_cast<double>(flip ? -len[i] : len[i]);
                    c = model.cost(l, n);
                }
                best = std::min(best, c);
            }
        };

        struct AllSink
        {
            static constexpr bool kCostOnly = false;
            /// candidates() is the brute force the tests compare the pruned sinks with: the
            /// sign pre-tests that only skip arctangents for rejected words (kExhaustive =
            /// false) do not apply to it.
            static constexpr bool kExhaustive = true;
            CostModel model;
            std::array<Candidate, kReedsSheppMaxCandidates> items;
            std::array<double, kReedsSheppMaxCandidates> costs{};
            std::size_t count = 0;

            bool worth(double) const { return true; }
            template <class T>
            bool promising(const T *, std::uint8_t) const
            {
                return true;
            }
            template <class T>
            bool surelyNotBetter(const T *, std::uint8_t, bool) const
            {
                return false;
            }
            void add(const SegmentType *types, const double *len, std::uint8_t n, ReedsSheppFamily family)
            {
                Candidate &c = items[count];
                for (std::uint8_t i = 0; i < n; ++i)
                {
                    c.types[i] = types[i];
                    c.len[i] = len[i];
                }
                c.n = n;
                c.family = family;
                costs[count] = model.cost(len, n);
                ++count;
            }
        };

        /// π for the working precision of the formulas.
        template <class T>
        struct RealPi;
        template <>
        struct RealPi<double>
        {
            static constexpr double pi = kPi, half = kHalfPi, two = kTwoPi;
        };
        template <>
        struct RealPi<long double>
        {
            static constexpr long double pi = 3.141592653589793238462643383279502884L;
            static constexpr long double half = pi / 2, two = 2 * pi;
        };

        inline double atan2T(double y, double x) { return fastAtan2(y, x); }
        inline long double atan2T(long double y, long double x) { return std::atan2(y, x); }
        inline double asinT(double v) { return fastAsin(v); }
        inline long double asinT(long double v) { return std::asin(std::max(-1.0L, std::min(1.0L, v))); }
        inline double wrapPiT(double a) { return wrapPi(a); }
        inline long double wrapPiT(long double a)
        {
            using P = RealPi<long double>;
            long double r = std::fmod(a + P::pi, P::two);
            if (r < 0)
                r += P::two;
            return r - P::pi;
        }

        /// A goal in one of the four symmetric images: s = sin φ and m = 1 − cos φ
        /// (= 2 sin²(φ/2), kept separately so y − 1 + cos φ = y − m has no cancellation).
        template <class T>
        struct Goal
        {
            T x, y, phi, s, m;
        };

        /// |B|² − 4 for B = (x + s, y − 1 − cos φ) = (x + s, w − 2), w = y + m:
        /// (x + s)² + w(w − 4), free of the cancellation in |B|² − 4 near contact.
        template <class T>
        inline T bNormSqMinus4(T bx, T w)
        {
            return bx * bx + w * (w - 4.0);
        }

        /// The size of a goal, |x| + |y| + |φ| in units of ρ, capped at 1. The snap of 8.1 and
        /// the contact slack of 8.2 and 8.11 are this times kTinyStraight and kContactSlack:
        /// the rounding they admit is relative to the numbers of the problem, and fixed
        /// slacks of 1e-11·ρ and 1e-15·ρ² admitted, on problems of 1e-9·ρ, goals that are off
        /// the circle by far more than rounding (issue 17; see kTinyStraight).
        template <class T>
        inline T problemScale(const Goal<T> &g)
        {
            return std::min(T(1), std::fabs(g.x) + std::fabs(g.y) + std::fabs(g.phi));
        }

        /// Heading terms of the lower bounds, for one image heading φ'.
        template <class T>
        struct HeadingTerms
        {
            T absPhi;       ///< |wrapPi φ'|: t ± v ≡ φ' gives |t| + |v| ≥ this
            T lslTurn;      ///< 8.1: t, v ∈ [0, π], t + v ≡ φ', so t + v = wrapTwoPi(φ') (minus margin)
            T quarter;      ///< |wrapPi(φ' − π/2)|
            T quarterTurn;  ///< 8.10: t ≥ 0 ≥ v, t − v ≡ φ' − π/2, so t − v = wrapTwoPi(φ' − π/2) (minus margin)
        };

        template <class T>
        inline T turnBound(T a)  // wrapTwoPi(a) − margin, 0 within the margin of 2π; a ∈ [−π, π)
        {
            const T w = a < 0 ? a + RealPi<T>::two : a;
            return w > RealPi<T>::two - kBoundMargin ? T(0) : w - kBoundMargin;
        }

        template <class T>
        inline HeadingTerms<T> headingTerms(T phi)
        {
            const T q = wrapPiT(phi - RealPi<T>::half);
            const T w = wrapPiT(phi);
            return HeadingTerms<T>{std::fabs(w), turnBound(w), std::fabs(q), turnBound(q)};
        }

        /// A goal image with the quantities it shares with the other images. The images
        /// (x, y, φ), (−x, y, −φ), (x, −y, −φ), (−x, −y, φ) change only signs, so the squared
        /// norms of their circle-centre vectors A = (x − s, y − m), B = (x + s, y + m − 2) come
        /// in two pairs, bitwise equal within a pair; they and the heading terms (which depend
        /// on ±φ only) are computed once per goal, not once per formula and image.
        /// The middle arc u of the CCC (8.3) or CCCC (8.7, 8.8) formula being evaluated, per pair
        /// of images (it depends on |A| or |B| only), and for CCC cos(u/2): taken by the first
        /// image of a pair that gets past the bounds before it, so the arctangent is computed once
        /// per pair, and not at all when every image is rejected first (for CCC once for the goal
        /// and the backwards goal, whose |A| are equal).
        template <class T>
        struct PairArcs
        {
            T u[2] = {T(0), T(0)}, c[2] = {T(0), T(0)};
            bool set[2] = {false, false};
        };

        template <class T>
        struct Image
        {
            Goal<T> g;
            T a2;   ///< |A|²
            T b4;   ///< |B|² − 4 (bNormSqMinus4)
            T bb2;  ///< |B|², summed directly
            T ua;   ///< √(|A|²)
            T ra;   ///< √max(0, |A|² − 4)
            T ub;   ///< √max(0, |B|² − 4)
            T rb;   ///< √(|B|²)
            PairArcs<T> *arcs;  ///< the middle arcs of the CCC / CCCC formula being evaluated
            int pair;           ///< this image's index in them: 0 as is and time-flip, 1 reflect and both
            const HeadingTerms<T> *h;
            T tinyStraight;     ///< kTinyStraight · problemScale (8.1)
            T contactSlack;     ///< kContactSlack · problemScale (8.2, 8.11)
        };

        /// The shared quantities of the four images of one goal ([0]: as is and time-flip;
        /// [1]: reflect and both; heading terms [0] for φ, [1] for −φ).
        template <class T>
        struct Shared
        {
            T a2[2], b4[2], bb2[2];
            T ua[2], ra[2], ub[2], rb[2];  // their square roots, as the formulas use them
            /// Set by evaluateAll before the CCC and CCCC formulas (see PairArcs).
            PairArcs<T> *arcs = nullptr;
            const HeadingTerms<T> *h;      // [0] for φ, [1] for −φ (the same for every goal)
            /// The snap and slack of 8.1, 8.2, 8.11 for this goal's size (the same in every image).
            T tinyStraight, contactSlack;

            Shared(const Goal<T> &g, const HeadingTerms<T> *heading)
              : h(heading), tinyStraight(kTinyStraight * problemScale(g)), contactSlack(kContactSlack * problemScale(g))
            {
                for (int k = 0; k < 2; ++k)
                {
                    const T sy = k == 0 ? g.y : -g.y, ss = k == 0 ? g.s : -g.s;
                    const T ax = g.x - ss, ay = sy - g.m;
                    a2[k] = ax * ax + ay * ay;
                    const T bx = g.x + ss, eta = sy + g.m - 2.0;
                    b4[k] = bNormSqMinus4(bx, sy + g.m);
                    bb2[k] = bx * bx + eta * eta;
                    ua[k] = std::sqrt(a2[k]);
                    ra[k] = std::sqrt(std::max(T(0), a2[k] - 4.0));
                    ub[k] = std::sqrt(std::max(T(0), b4[k]));
                    rb[k] = std::sqrt(bb2[k]);
                }
            }

            /// The backwards goal's. Its position (x', y') = (x c + y s, x s − y c) keeps x² + y²
            /// and x·s + y·m, and |A|² = x² + y² + s² + m² ∓ 2(x·s + y·m) in the pairs [0]/[1],
            /// so |A|² is the goal's in the same pair; |B|² = x² + y² + s² + (m − 2)² ±
            /// 2(x·s + y·m) ∓ 4y, and y' = x·s + y·m − y, so |B|² is the goal's in the other
            /// pair. Equal to rounding to what the constructor computes for the backwards goal,
            /// without its square roots. Its formulas (8.3, 8.9, 8.10) do not use |B|² − 4.
            static Shared backwards(const Shared &goal)
            {
                Shared b = goal;
                for (int k = 0; k < 2; ++k)
                {
                    b.bb2[k] = goal.bb2[1 - k];
                    b.rb[k] = goal.rb[1 - k];
                    b.b4[k] = T(-16);
                    b.ub[k] = T(0);
                }
                return b;
            }
        };

        /// Slack of the sign pre-tests below: an angle whose sine is below −kPreSlack is
        /// below −Z = −1e-10 by far (also after the ~1e-15 rounding of the vectors), so the
        /// formula's own test after the arctangent would reject it too. The pre-tests only
        /// skip arctangents; which candidates are accepted is decided exactly as before.
        constexpr double kPreSlack = 1e-8;
        /// py < −kPreSlack·(|px| + |py|) is py < −kPreRatio·|px| (for py < 0, |py| = −py; for
        /// py ≥ 0 both are false): one absolute value fewer.
        constexpr double kPreRatio = kPreSlack / (1.0 - kPreSlack);

        /// False when the angle of (px, py) is surely < −Z: py < −kPreSlack·(|px| + |py|).
        template <class T>
        inline bool angleMaybeNonNegative(T px, T py)
        {
            return !(py < -kPreRatio * std::fabs(px));
        }

        /// False when the angle of (px, py) is surely > Z (and below π − Z).
        template <class T>
        inline bool angleMaybeNonPositive(T px, T py)
        {
            return !(py > kPreRatio * std::fabs(px));
        }

        /// A lower bound of |∠(x, y)| for an angle known to lie in [−Z, π] or [−π, Z], from the
        /// vector's norm |(x, y)| = 1/@p invNorm: |sin| ≤ |angle| when x ≥ 0, and
        /// |angle| − π/2 ≥ |cos| when x < 0 (no arctangent).
        template <class T>
        inline T angleFloor(T x, T y, T invNorm)
        {
            return x < 0 ? RealPi<T>::half - x * invNorm : std::fabs(y) * invNorm;
        }

        inline SegmentType mirror(SegmentType t) { return t == L ? R : (t == R ? L : S); }

        /// Emits a formula's result in the image it was computed for: time-flip negates the
        /// lengths, reflection swaps left and right, backwards reverses the order.
        template <class T, class Sink>
        [[gnu::always_inline]] inline void emit(Sink &sink, const SegmentType *types, const T *len, std::uint8_t n,
                         ReedsSheppFamily family, bool flip, bool reflect, bool backwards)
        {
            if constexpr (Sink::kCostOnly)
                sink.take(len, n, flip);
            else
            {
                if (!sink.promising(len, n) || sink.surelyNotBetter(len, n, backwards))
                    return;
                SegmentType ty[5];
                double l[5];
                for (std::uint8_t i = 0; i < n; ++i)
                {
                    const std::uint8_t j = backwards ? static_cast<std::uint8_t>(n - 1 - i) : i;
                    ty[i] = reflect ? mirror(types[j]) : types[j];
                    l[i] = static_cast<double>(flip ? -len[j] : len[j]);
                }
                sink.add(ty, l, n, family);
            }
        }

        // ---------------------------------------------------------------- formulas
        // Each takes the image goal and writes lengths in the order of its base word.
        // c = cos φ' = 1 − m is the same in every image; s = sin φ' changes sign with φ'.

        /// 8.1  L+ S+ L+
        template <class T, class Sink>
        [[gnu::always_inline]] inline bool lpSpLp(const Image<T> &im, const Sink &sink, T *out)
        {
            const Goal<T> &g = im.g;
            const T ax = g.x - g.s, ay = g.y - g.m;
            const T u = im.ua;
            // t, v ∈ [0, π] and t + v ≡ φ: the arcs sum to wrapTwoPi(φ) (or 0/2π at φ ≡ 0).
            if (!sink.worth(u + im.h->lslTurn))
                return false;
            // Coincident circles: the straight has no direction; the word is one arc.
            if (u < im.tinyStraight)
            {
                out[0] = 0.0, out[1] = u, out[2] = wrapPiT(g.phi);
                return out[2] >= -Z;
            }
            // t = ∠A ≥ 0 and v = ∠(e^{iφ}·Ā) ≥ 0, tested on signs before the arctangent.
            const T c = 1.0 - g.m;
            const T vx = c * ax + g.s * ay, vy = g.s * ax - c * ay;
            if (!angleMaybeNonNegative(ax, ay) || !angleMaybeNonNegative(vx, vy))
                return false;
            if constexpr (Sink::kCostOnly)
            {
                // Only the cost is wanted. When both sines are surely positive, t, v ∈ (0, π)
                // (by more than 1e-8), both are accepted below, and t + v ∈ (0, 2π) with
                // t + v ≡ φ is φ mod 2π: the length needs no arctangent. The word is one
                // gear, so writing the turning as one arc changes no cost term.
                if (!angleMaybeNonPositive(ax, ay) && !angleMaybeNonPositive(vx, vy))
                {
                    out[0] = g.phi < 0 ? g.phi + RealPi<T>::two : g.phi, out[1] = u, out[2] = 0;
                    return true;
                }
            }
            const T t = atan2T(ay, ax);
            if (t < -Z)
                return false;
            const T v = wrapPiT(g.phi - t);
            if (v < -Z)
                return false;
            out[0] = t, out[1] = u, out[2] = v;
            return true;
        }

        /// 8.2  L+ S+ R+
        template <class T, class Sink>
        [[gnu::always_inline]] inline bool lpSpRp(const Image<T> &im, const Sink &sink, T *out)
        {
            const Goal<T> &g = im.g;
            const T u2 = im.b4;
            if (u2 < -im.contactSlack)
                return false;
            const T u = im.ub;
            // t − v ≡ φ: t + v ≥ |wrapPi φ|.
            if (!sink.worth(u + im.h->absPhi - kBoundMargin))
                return false;
            const T bx = g.x + g.s, by = g.y + g.m - 2.0;
            // ∠B + atan2(2, u) = ∠(B·(u + 2i)): one arctangent.
            const T px = bx * u - 2 * by, py = by * u + 2 * bx;
            // t = ∠P ≥ 0 and v = ∠(P·e^{−iφ}) ≥ 0.
            const T c = 1.0 - g.m;
            const T qx = px * c + py * g.s, qy = py * c - px * g.s;
            if (!angleMaybeNonNegative(px, py) || !angleMaybeNonNegative(qx, qy))
                return false;
            // Accepted t, v lie in [−Z, π], and |P| = |B|·√(u² + 4) = |B|² (as |Q|): the
            // angles' floors (angleFloor) bound t + v before the arctangent, beside the heading.
            const T inv = 1.0 / im.bb2;
            if (!sink.worth(u + std::max(im.h->absPhi, angleFloor(px, py, inv) + angleFloor(qx, qy, inv)) - kBoundMargin))
                return false;
            const T t = atan2T(py, px);
            if (t < -Z)
                return false;
            const T v = wrapPiT(t - g.phi);
            if (v < -Z)
                return false;
            out[0] = t, out[1] = u, out[2] = v;
            return true;
        }

        /// 8.3  L+ R− L±  (C|C|C and C|CC)
        template <class T, class Sink>
        [[gnu::always_inline]] inline bool lpRmL(const Image<T> &im, const Sink &sink, T *out)
        {
            const Goal<T> &g = im.g;
            const T a2 = im.a2;
            if (a2 > 16.0 + kContactSlack)
                return false;
            const T a = im.ua;
            // |u| = 2 asin(a/4) ≥ w₀ = a/2 + a³/192 (the series of asin has positive terms).
            // With t + v ≡ φ + u = φ − |u| (below), |t| + |u| + |v| ≥ w + |wrapPi(φ − w)| at
            // w = |u|, a function of w with slope 0 or 2, so at least its value at w₀.
            const T w0 = 0.5 * a + a * a * a * (1.0 / 192.0);
            if (!sink.worth(w0 + std::max(T(0), std::fabs(wrapPiT(g.phi - w0)) - kBoundMargin)))
                return false;
            const T ax = g.x - g.s, ay = g.y - g.m;
            PairArcs<T> &arcs = *im.arcs;
            if (!arcs.set[im.pair])
            {
                const T q = std::min(T(1), T(0.25) * a);
                arcs.u[im.pair] = -2.0 * asinT(0.25 * a);
                arcs.c[im.pair] = std::sqrt((1.0 - q) * (1.0 + q));
                arcs.set[im.pair] = true;
            }
            const T u = arcs.u[im.pair];  // −2 asin(a/4)
            // Heading: v = φ − t + u, so t + v ≡ φ + u and |t| + |v| ≥ |wrapPi(φ + u)|.
            if (!sink.worth(-u + std::max(T(0), std::fabs(wrapPiT(g.phi + u)) - kBoundMargin)))
                return false;
            if constexpr (!Sink::kExhaustive)
            {
                // t = ∠(−A·e^{iu/2}) ≥ 0, e^{iu/2} = (cos(u/2), −a/4): tested on signs first.
                const T sh = -std::min(T(1), T(0.25) * a), ch = arcs.c[im.pair];
                if (!angleMaybeNonNegative(ay * sh - ax * ch, -(ax * sh + ay * ch)))
                    return false;
            }
            const T t = wrapPiT(atan2T(ay, ax) + 0.5 * u + RealPi<T>::pi);
            if (t < -Z || u > Z)
                return false;
            const T v = wrapPiT(g.phi - t + u);
            out[0] = t, out[1] = u, out[2] = v;
            return true;
        }

        /// Reeds & Shepp's τω helper for the CCCC words, with sin/cos of u, v and
        /// δ = u − v supplied (they follow from ρ without trigonometric calls).
        template <class T>
        inline void tauOmega(T u, T v, T su, T cu, T sd, T cd, T cv,
                             T xi, T eta, T phi, T &tau, T &omega)
        {
            const T a = su - sd;
            const T b = cu - cd - 1.0;
            const T t1 = atan2T(eta * a - xi * b, xi * a + eta * b);
            const T t2 = 2.0 * (cd - cv - cu) + 3.0;
            tau = (t2 < 0.0) ? wrapPiT(t1 + RealPi<T>::pi) : wrapPiT(t1);
            omega = wrapPiT(tau - u + v - phi);
        }

        /// 8.7  L+ R+ L− R−  (CC|CC)
        template <class T, class Sink>
        [[gnu::always_inline]] inline bool lpRupLumRm(const Image<T> &im, const Sink &sink, T *out)
        {
            // ρ = (2 + |B|)/4 ≤ 1 needs |B| ≤ 2 (the slack leaves the rounding-level
            // boundary cases to the test on 1 − ρ below).
            if (im.bb2 > 4.0 + 1e-9)
                return false;
            const Goal<T> &g = im.g;
            const T xi = g.x + g.s, eta = g.y + g.m - 2.0;
            // 1 − ρ = (2 − |B|)/4 = −(|B|² − 4)/(4(|B| + 2)), from the cancellation-free
            // |B|² − 4 (bNormSqMinus4): |B|² summed directly is known to ~4e-16 only, and
            // ρ = (2 + √|B|²)/4 then came out as 1 for near goals with |B| = 2 − 5e-19, so
            // u = acos ρ = 0 where it is 4.9e-10, and the "path" L+R− missed its goal and
            // undercut the real L+R+L−R− (of a 5.3e-10·ρ problem) by 60 %.
            const T omr = -im.b4 / (4.0 * (im.rb + 2.0));
            if (omr < 0.0)
                return false;
            const T cu = 1.0 - omr, su = std::sqrt(omr * (2.0 - omr));
            PairArcs<T> &arcs = *im.arcs;
            if (!arcs.set[im.pair])
            {
                arcs.u[im.pair] = atan2T(su, cu);
                arcs.set[im.pair] = true;
            }
            const T u = arcs.u[im.pair];  // acos ρ ∈ [0, π/3]
            // Heading (tauOmega): v ≡ t − 2u − φ, so |t| + |v| ≥ |wrapPi(φ + 2u)|.
            if (!sink.worth(2.0 * u + std::max(T(0), std::fabs(wrapPiT(g.phi + 2.0 * u)) - kBoundMargin)))
                return false;
            // v = −u, δ = u − v = 2u < π.
            const T sd = 2.0 * su * cu, cd = 2.0 * cu * cu - 1.0;
            if constexpr (!Sink::kExhaustive)
            {
                // τ = ∠(±P) ≥ 0 and ω = ∠(±P·e^{−i(2u + φ)}) ≤ 0 (tauOmega), tested on signs first.
                const T a = su - sd, b = cu - cd - 1.0;
                const T sign = 2.0 * (cd - 2.0 * cu) + 3.0 < 0.0 ? T(-1) : T(1);
                const T px = sign * (xi * a + eta * b), py = sign * (eta * a - xi * b);
                const T c = 1.0 - g.m;
                const T c2 = cd * c - sd * g.s, s2 = sd * c + cd * g.s;  // cos, sin of 2u + φ
                if (!angleMaybeNonNegative(px, py) || !angleMaybeNonPositive(px * c2 + py * s2, py * c2 - px * s2))
                    return false;
            }
            T t, v;
            tauOmega(u, -u, su, cu, sd, cd, cu, xi, eta, g.phi, t, v);
            if (t < -Z || v > Z)
                return false;
            out[0] = t, out[1] = u, out[2] = -u, out[3] = v;
            return true;
        }

        /// 8.8  L+ R− L− R+  (C|CC|C)
        template <class T, class Sink>
        [[gnu::always_inline]] inline bool lpRumLumRp(const Image<T> &im, const Sink &sink, T *out)
        {
            const Goal<T> &g = im.g;
            const T rho = 1.0 - im.b4 / 16.0;  // (20 − |B|²)/16
            if (rho < 0.0 || rho > 1.0)
                return false;
            const T xi = g.x + g.s, eta = g.y + g.m - 2.0;
            const T cu = rho, su = -std::sqrt(std::max(T(0), (1.0 - rho) * (1.0 + rho)));
            PairArcs<T> &arcs = *im.arcs;
            if (!arcs.set[im.pair])
            {
                arcs.u[im.pair] = atan2T(su, cu);
                arcs.set[im.pair] = true;
            }
            const T u = arcs.u[im.pair];  // −acos ρ ∈ [−π/2, 0]
            // Heading (tauOmega): v ≡ t − φ, so |t| + |v| ≥ |wrapPi φ|.
            if (u < -RealPi<T>::half || !sink.worth(-2.0 * u + std::max(T(0), im.h->absPhi - kBoundMargin)))
                return false;
            if constexpr (!Sink::kExhaustive)
            {
                // τ = ∠(±P) ≥ 0 and ω = ∠(±P·e^{−iφ}) ≥ 0 (tauOmega with sin δ = 0, cos δ = 1),
                // tested on signs first.
                const T a = su, b = cu - 2.0;
                const T sign = 5.0 - 4.0 * cu < 0.0 ? T(-1) : T(1);
                const T px = sign * (xi * a + eta * b), py = sign * (eta * a - xi * b);
                const T c = 1.0 - g.m;
                if (!angleMaybeNonNegative(px, py) || !angleMaybeNonNegative(px * c + py * g.s, py * c - px * g.s))
                    return false;
            }
            T t, v;
            tauOmega(u, u, su, cu, T(0), T(1), cu, xi, eta, g.phi, t, v);
            if (t < -Z || v < -Z)
                return false;
            out[0] = t, out[1] = u, out[2] = u, out[3] = v;
            return true;
        }

        /// 8.9  L+ R−(π/2) S− L−  (C|C[π/2]SC)
        template <class T, class Sink>
        [[gnu::always_inline]] inline bool lpRmSmLm(const Image<T> &im, const Sink &sink, T *out)
        {
            const T rho2 = im.a2;
            if (rho2 < 4.0 - kContactSlack)
                return false;
            const T r = im.ra;
            const T u = 2.0 - r;
            // Heading: t + π/2 ± v ≡ φ, so |t| + |v| ≥ |wrapPi(φ − π/2)|.
            if (u > Z || !sink.worth(RealPi<T>::half - u + im.h->quarter - kBoundMargin))
                return false;
            const Goal<T> &g = im.g;
            const T xi = g.x - g.s, eta = g.y - g.m;
            // ∠(ξ, η) + atan2(r, −2) = ∠((ξ + iη)(−2 + ir)): one arctangent.
            const T px = -2 * xi - r * eta, py = xi * r - 2 * eta;
            // t = ∠P ≥ 0; v = ∠(e^{i(φ − π/2)}·P̄) ≤ 0, e^{i(φ − π/2)} = s − ic.
            const T c = 1.0 - g.m;
            const T vx = g.s * px - c * py;
            if (!angleMaybeNonNegative(px, py) || !angleMaybeNonPositive(vx, -g.s * py - c * px))
                return false;
            // Accepted t ∈ [−Z, π], v ∈ [−π, Z], and |P| = |A|·√(4 + r²) = |A|² (as |V|):
            // |t| ≥ |sin t| = |py|/|P| when px ≥ 0, and |t| ≥ π/2 + |cos t| when px < 0 (the
            // same for v), a bound on |t| + |v| before the arctangent beside the heading's.
            const T vy = -g.s * py - c * px;
            const T inv = 1.0 / rho2;
            if (!sink.worth(RealPi<T>::half - u +
                            std::max(im.h->quarter, angleFloor(px, py, inv) + angleFloor(vx, vy, inv)) - kBoundMargin))
                return false;
            const T t = atan2T(py, px);
            if (t < -Z)
                return false;
            const T v = wrapPiT(g.phi - RealPi<T>::half - t);
            if (v > Z)
                return false;
            out[0] = t, out[1] = -RealPi<T>::half, out[2] = u, out[3] = v;
            return true;
        }

        /// 8.10  L+ R−(π/2) S− R−
        template <class T, class Sink>
        [[gnu::always_inline]] inline bool lpRmSmRm(const Image<T> &im, const Sink &sink, T *out)
        {
            const T rho2 = im.bb2;
            if (rho2 < 4.0 - kContactSlack)
                return false;
            const T u = 2.0 - im.rb;
            // Heading: t ≥ 0 ≥ v and t − v ≡ φ − π/2, so |t| + |v| = wrapTwoPi(φ − π/2).
            if (u > Z || !sink.worth(RealPi<T>::half - u + im.h->quarterTurn))
                return false;
            const Goal<T> &g = im.g;
            const T xi = g.x + g.s, eta = g.y + g.m - 2.0;
            // t = ∠(−η, ξ) ≥ 0; v = ∠(P·e^{i(π/2 − φ)}) ≤ 0, e^{i(π/2 − φ)} = s + ic.
            const T c = 1.0 - g.m;
            const T vx = -eta * g.s - xi * c, vy = -eta * c + xi * g.s;
            if (!angleMaybeNonNegative(-eta, xi) || !angleMaybeNonPositive(vx, vy))
                return false;
            if constexpr (Sink::kCostOnly)
            {
                // Plain cost only: when both sines are surely nonzero, t ∈ (0, π) and
                // v ∈ (−π, 0) (by more than 1e-8), both are accepted below, and t − v ∈ (0, 2π)
                // with t − v ≡ φ − π/2 is wrapTwoPi(φ − π/2): the length π/2 + |u| + t − v
                // needs no arctangent. (A weighted cost needs t and v apart: they are driven
                // in different gears.)
                if (sink.plain() && !angleMaybeNonPositive(-eta, xi) && !angleMaybeNonNegative(vx, vy))
                {
                    const T q = wrapPiT(g.phi - RealPi<T>::half);
                    out[0] = q < 0 ? q + RealPi<T>::two : q, out[1] = -RealPi<T>::half, out[2] = u, out[3] = 0;
                    return true;
                }
            }
            const T t = atan2T(xi, -eta);
            if (t < -Z)
                return false;
            const T v = wrapPiT(t + RealPi<T>::half - g.phi);
            if (v > Z)
                return false;
            out[0] = t, out[1] = -RealPi<T>::half, out[2] = u, out[3] = v;
            return true;
        }

        /// 8.11  L+ R−(π/2) S− L−(π/2) R+  (C|C[π/2]SC[π/2]|C)
        template <class T, class Sink>
        [[gnu::always_inline]] inline bool lpRmSLmRp(const Image<T> &im, const Sink &sink, T *out)
        {
            const T r2 = im.b4;  // ρ² − 4
            if (r2 < -im.contactSlack)
                return false;
            const T u = 4.0 - im.ub;
            // Heading: t − v ≡ φ, so |t| + |v| ≥ |wrapPi φ|.
            if (u > Z || !sink.worth(RealPi<T>::pi - u + im.h->absPhi - kBoundMargin))
                return false;
            const Goal<T> &g = im.g;
            const T xi = g.x + g.s, eta = g.y + g.m - 2.0;
            const T px = -2.0 * xi + (u - 4.0) * eta, py = (4.0 - u) * xi - 2.0 * eta;
            // t = ∠P ≥ 0 and v = ∠(P·e^{−iφ}) ≥ 0.
            const T c = 1.0 - g.m;
            const T qx = px * c + py * g.s, qy = py * c - px * g.s;
            if (!angleMaybeNonNegative(px, py) || !angleMaybeNonNegative(qx, qy))
                return false;
            // As in 8.2: accepted t, v ∈ [−Z, π], and |P| = |B|·√(4 + (4 − u)²) = |B|².
            const T inv = 1.0 / im.bb2;
            if (!sink.worth(RealPi<T>::pi - u + std::max(im.h->absPhi, angleFloor(px, py, inv) + angleFloor(qx, qy, inv)) -
                            kBoundMargin))
                return false;
            const T t = wrapPiT(atan2T(py, px));
            if (t < -Z)
                return false;
            const T v = wrapPiT(t - g.phi);
            if (v < -Z)
                return false;
            out[0] = t, out[1] = -RealPi<T>::half, out[2] = u, out[3] = -RealPi<T>::half, out[4] = v;
            return true;
        }

        /// Applies formula @p F to the four images of @p g and emits what is valid.
        template <class T, class Sink, bool (*F)(const Image<T> &, const Sink &, T *)>
        [[gnu::always_inline]] inline void fourWays(Sink &sink, const Goal<T> &g, const Shared<T> &sh, const SegmentType *types,
                             std::uint8_t n, ReedsSheppFamily family, bool backwards)
        {
            T out[5];
            // as is
            if (F(Image<T>{{g.x, g.y, g.phi, g.s, g.m}, sh.a2[0], sh.b4[0], sh.bb2[0], sh.ua[0], sh.ra[0], sh.ub[0], sh.rb[0], sh.arcs, 0, &sh.h[0], sh.tinyStraight, sh.contactSlack}, sink, out))
                emit(sink, types, out, n, family, false, false, backwards);
            // time-flip
            if (F(Image<T>{{-g.x, g.y, -g.phi, -g.s, g.m}, sh.a2[0], sh.b4[0], sh.bb2[0], sh.ua[0], sh.ra[0], sh.ub[0], sh.rb[0], sh.arcs, 0, &sh.h[1], sh.tinyStraight, sh.contactSlack}, sink, out))
                emit(sink, types, out, n, family, true, false, backwards);
            // reflect
            if (F(Image<T>{{g.x, -g.y, -g.phi, -g.s, g.m}, sh.a2[1], sh.b4[1], sh.bb2[1], sh.ua[1], sh.ra[1], sh.ub[1], sh.rb[1], sh.arcs, 1, &sh.h[1], sh.tinyStraight, sh.contactSlack}, sink, out))
                emit(sink, types, out, n, family, false, true, backwards);
            // both
            if (F(Image<T>{{-g.x, -g.y, g.phi, g.s, g.m}, sh.a2[1], sh.b4[1], sh.bb2[1], sh.ua[1], sh.ra[1], sh.ub[1], sh.rb[1], sh.arcs, 1, &sh.h[0], sh.tinyStraight, sh.contactSlack}, sink, out))
                emit(sink, types, out, n, family, true, true, backwards);
        }

        template <class T, class Sink>
        void evaluateAll(const Goal<T> &g, Sink &sink)
        {
            static constexpr SegmentType tLSL[] = {L, S, L};
            static constexpr SegmentType tLSR[] = {L, S, R};
            static constexpr SegmentType tLRL[] = {L, R, L};
            static constexpr SegmentType tLRLR[] = {L, R, L, R};
            static constexpr SegmentType tLRSL[] = {L, R, S, L};
            static constexpr SegmentType tLRSR[] = {L, R, S, R};
            static constexpr SegmentType tLRSLR[] = {L, R, S, L, R};
            using F = ReedsSheppFamily;
            const HeadingTerms<T> heading[2] = {headingTerms(g.phi), headingTerms(-g.phi)};
            Shared<T> sg(g, heading);
            const T c = 1.0 - g.m;
            const Goal<T> b{g.x * c + g.y * g.s, g.x * g.s - g.y * c, g.phi, g.s, g.m};
            Shared<T> sb = Shared<T>::backwards(sg);
            // Cheap and often optimal first, so the bounds prune the rest: 8.1 and 8.10 take
            // their cost-only lengths without an arctangent when their arcs' signs are clear.
            fourWays<T, Sink, lpSpLp<T, Sink>>(sink, g, sg, tLSL, 3, F::CSC, false);
            fourWays<T, Sink, lpRmSmRm<T, Sink>>(sink, g, sg, tLRSR, 4, F::CCSC, false);
            fourWays<T, Sink, lpRmSmRm<T, Sink>>(sink, b, sb, tLRSR, 4, F::CCSC, true);
            fourWays<T, Sink, lpSpRp<T, Sink>>(sink, g, sg, tLSR, 3, F::CSC, false);
            // The CCC and CCCC formulas reject every image at their first test when the goal
            // is far (|A| > 4, |B| > 2, |B|² > 20 in both pairs of images); the same tests on
            // the shared quantities skip the four images at once (exactly the same decisions;
            // the backwards goal's |A|² are the goal's).
            const auto anyBelow = [](const T *v, double lim) { return v[0] <= lim || v[1] <= lim; };
            if (anyBelow(sg.a2, 16.0 + kContactSlack))
            {
                PairArcs<T> ccc;  // the same for the goal and the backwards goal
                sg.arcs = sb.arcs = &ccc;
                fourWays<T, Sink, lpRmL<T, Sink>>(sink, g, sg, tLRL, 3, F::CCC, false);
                fourWays<T, Sink, lpRmL<T, Sink>>(sink, b, sb, tLRL, 3, F::CCC, true);
            }
            if (anyBelow(sg.bb2, 4.0 + 1e-9))
            {
                PairArcs<T> cccc;
                sg.arcs = &cccc;
                fourWays<T, Sink, lpRupLumRm<T, Sink>>(sink, g, sg, tLRLR, 4, F::CCCC, false);
            }
            if (anyBelow(sg.b4, 16.0))
            {
                PairArcs<T> cccc;
                sg.arcs = &cccc;
                fourWays<T, Sink, lpRumLumRp<T, Sink>>(sink, g, sg, tLRLR, 4, F::CCCC, false);
            }
            fourWays<T, Sink, lpRmSmLm<T, Sink>>(sink, g, sg, tLRSL, 4, F::CCSC, false);
            fourWays<T, Sink, lpRmSmLm<T, Sink>>(sink, b, sb, tLRSL, 4, F::CCSC, true);
            fourWays<T, Sink, lpRmSLmRp<T, Sink>>(sink, g, sg, tLRSLR, 5, F::CCSCC, false);
        }

        /// Goals within this normalized size of the start (|x| + |y| + |φ|) are solved in
        /// long double. Their optimal words have lengths ~√size, computed from differences
        /// of nearly equal numbers: in double a 1e-9 problem loses ~1e-9 of absolute length
        /// accuracy, in long double (64-bit mantissa) ~2000× less. Only such rare near
        /// pairs pay for the slower arithmetic.
        constexpr double kTinyProblem = 1e-3;

        template <class Sink>
        void evaluate(const Goal<double> &g, Sink &sink)
        {
            if (std::fabs(g.x) + std::fabs(g.y) + std::fabs(g.phi) < kTinyProblem)
            {
                const long double phi = g.phi;
                const long double sh = std::sin(0.5L * phi);
                const Goal<long double> gl{g.x, g.y, phi, std::sin(phi), 2.0L * sh * sh};
                evaluateAll(gl, sink);
            }
            else
                evaluateAll(g, sink);
        }

        ReedsSheppPath toPath(const Candidate &c, double normalizedCost, double rho)
        {
            ReedsSheppPath p;
            p.path.radius = rho;
            p.path.count = c.n;
            for (std::uint8_t i = 0; i < c.n; ++i)
                p.path.segments[i] = CarSegment{c.types[i], c.len[i] * rho};
            p.cost = normalizedCost * rho;
            p.family = c.family;
            return p;
        }

        CostModel model(const ReedsSheppCost &w, double rho)
        {
            CostModel m;
            m.reverseWeight = w.reverseWeight;
            m.cuspCost = w.cuspCost / rho;
            m.minWeight = std::min(1.0, w.reverseWeight);
            m.plain = w.isDefault();
            return m;
        }

        struct Local
        {
            Goal<double> goal;
            bool coincident;
        };

        /// @p invRho = 1/ρ: a multiplication instead of two divisions on the critical path
        /// (1/ρ itself does not depend on the poses, so it overlaps the frame change).
        Local normalize(const Pose2 &from, const Pose2 &to, double invRho)
        {
            if (!isFinite(from) || !isFinite(to))
            {
                requireFinite(from, "Reeds-Shepp start");
                requireFinite(to, "Reeds-Shepp goal");
            }
            const detail::LocalGoal l = detail::toLocalGoal(from, to);
            const double phi = l.phi;
            Local out{Goal<double>{l.x * invRho, l.y * invRho, phi, l.sphi, l.omc}, false};
            out.coincident = std::fabs(out.goal.x) <= ReedsSheppSteering::kCoincident &&
                             std::fabs(out.goal.y) <= ReedsSheppSteering::kCoincident &&
                             std::fabs(phi) <= ReedsSheppSteering::kCoincident;
            return out;
        }

    }  // namespace

    ReedsSheppSteering::ReedsSheppSteering(double turningRadius, ReedsSheppCost cost)
      : rho_(turningRadius), weights_(cost)
    {
        if (!(turningRadius > 0.0) || !std::isfinite(turningRadius))
            throw std::invalid_argument("Reeds-Shepp turning radius must be finite and > 0, got " +
                                        std::to_string(turningRadius));
        if (!(cost.reverseWeight >= 0.0) || !std::isfinite(cost.reverseWeight))
            throw std::invalid_argument("Reeds-Shepp reverse weight must be finite and >= 0, got " +
                                        std::to_string(cost.reverseWeight));
        if (!(cost.cuspCost >= 0.0) || !std::isfinite(cost.cuspCost))
            throw std::invalid_argument("Reeds-Shepp cusp cost must be finite and >= 0, got " +
                                        std::to_string(cost.cuspCost));
    }

    ReedsSheppPath ReedsSheppSteering::solve(const Pose2 &from, const Pose2 &to) const
    {
        const Local l = normalize(from, to, 1.0 / rho_);
        if (l.coincident)
        {
            ReedsSheppPath p;
            p.path.radius = rho_;
            return p;
        }
        BestSink sink;
        sink.model = model(weights_, rho_);
        evaluate(l.goal, sink);
        return toPath(sink.cand, sink.best, rho_);
    }

    double ReedsSheppSteering::distance(const Pose2 &from, const Pose2 &to) const
    {
        const Local l = normalize(from, to, 1.0 / rho_);
        if (l.coincident)
            return 0.0;
        if (weights_.isDefault())
        {
            CostSink<true> sink;
            sink.model = model(weights_, rho_);
            evaluate(l.goal, sink);
            return sink.best * rho_;
        }
        CostSink<false> sink;
        sink.model = model(weights_, rho_);
        evaluate(l.goal, sink);
        return sink.best * rho_;
    }

    std::size_t ReedsSheppSteering::candidates(const Pose2 &from, const Pose2 &to,
                                               std::array<ReedsSheppPath, kReedsSheppMaxCandidates> &out) const
    {
        const Local l = normalize(from, to, 1.0 / rho_);
        if (l.coincident)
        {
            out[0] = ReedsSheppPath{};
            out[0].path.radius = rho_;
            return 1;
        }
        AllSink sink;
        sink.model = model(weights_, rho_);
        evaluate(l.goal, sink);
        for (std::size_t i = 0; i < sink.count; ++i)
            out[i] = toPath(sink.items[i], sink.costs[i], rho_);
        std::stable_sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(sink.count),
                         [](const ReedsSheppPath &a, const ReedsSheppPath &b) { return a.cost < b.cost; });
        return sink.count;
    }

    double ReedsSheppSteering::pathCost(const CarPath &p) const
    {
        if (weights_.isDefault())
            return p.length();
        return p.forwardLength() + weights_.reverseWeight * p.reverseLength() + weights_.cuspCost * p.cusps();
    }

    double ReedsSheppSteering::costBound(double diagonal) const
    {
        return std::max(1.0, weights_.reverseWeight) * (diagonal + (2.0 + 4.0 * kPi) * rho_) +
               4.0 * weights_.cuspCost;
    }
}  // namespace kinosteer

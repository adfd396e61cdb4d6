#include "kinosteer/dubins/DubinsSteering.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "kinosteer/core/Angle.h"
#include "kinosteer/core/FastMath.h"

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

        /// Arcs within a snap angle of a full turn are taken as empty. The Dubins distance
        /// is discontinuous: a goal a rounding error "behind" the end of a short straight
        /// needs a full loop. Inputs carry rounding (an interpolated state is ~1e-16·|x| off
        /// the exact path), so the solver accepts a word whose arc misses "empty" by ε when
        /// the end error that causes is far inside the 1e-9 guarantee:
        /// - snapping the last arc by ε turns the end heading by ε: ε ≤ kArcSnap;
        /// - snapping the first arc of a CSC word by ε moves the end by u·ε·ρ:
        ///   ε ≤ kArcSnap / max(1, u); for CCC words (arcs of radius ρ, chord ≤ 4ρ), ε ≤ kArcSnap / 4.
        /// Both together move the end by at most 8·10⁻¹⁰·ρ.
        constexpr double kArcSnap = 4e-10;

        /// A straight part shorter than this (normalized) has no reliable direction: its
        /// circles coincide, and the word is taken as a single arc (end moved ≤ 2π·1e-11·ρ).
        constexpr double kTinyStraight = 1e-11;

        /// Receives candidate words (normalized lengths t, u, v ≥ 0) and keeps the best.
        struct BestSink
        {
            double best = std::numeric_limits<double>::infinity();
            DubinsWord word{};
            double t = 0, u = 0, v = 0;

            bool worth(double lowerBound) const { return lowerBound < best; }
            void add(DubinsWord w, double t_, double u_, double v_)
            {
                const double l = t_ + u_ + v_;
                if (l < best)
                {
                    best = l;
                    word = w;
                    t = t_;
                    u = u_;
                    v = v_;
                }
            }
        };

        /// Collects every candidate.
        struct AllSink
        {
            struct Item
            {
                DubinsWord word;
                double t, u, v;
            };
            std::array<Item, 6> items{};
            std::size_t n = 0;

            bool worth(double) const { return true; }
            void add(DubinsWord w, double t, double u, double v) { items[n++] = Item{w, t, u, v}; }
        };

        /// CSC and CCC words on one side: @p left true evaluates LSL, LSR, LRL for the goal
        /// (x, y, φ); false evaluates RSR, RSL, RLR on the mirrored goal (x, −y, −φ).
        /// CSC and CCC words on one side: @p left true evaluates LSL, LSR, LRL for the goal
        /// (x, y, φ); false evaluates RSR, RSL, RLR on the mirrored goal (x, −y, −φ).
        /// @p omc = 1 − cos φ = 2 sin²(φ/2), computed without cancellation.
        template <class Sink>
        inline void evaluateSide(double x, double y, double phi, double sphi, double omc, bool left, Sink &sink)
        {
            // A: from the start's left circle centre to the goal's left circle centre.
            const double ax = x - sphi;
            const double ay = y - omc;
            const double a2 = ax * ax + ay * ay;
            const double a = std::sqrt(a2);
            double thetaA = 0.0;
            bool haveThetaA = false;
            if (sink.worth(a))
            {
                thetaA = fastAtan2(ay, ax);
                haveThetaA = true;
                const double t = a < kTinyStraight ? 0.0 : wrapTwoPi(thetaA, kArcSnap / std::max(1.0, a));
                const double v = wrapTwoPi(phi - t, kArcSnap);
                sink.add(left ? DubinsWord::LSL : DubinsWord::RSR, t, a, v);
            }
            // B: from the start's left circle centre to the goal's right circle centre,
            // B = (x + sin φ, −(2 − w)) with w = y + 1 − cos φ; the inner tangent length is
            // u² = |B|² − 4 = B_x² + w(w − 4), free of the cancellation in |B|² − 4.
            const double bx = x + sphi;
            const double w = y + omc;
            const double by = w - 2.0;
            const double u2 = bx * bx + w * (w - 4.0);
            if (u2 >= -kTangentSlack)
            {
                const double u = std::sqrt(std::max(0.0, u2));
                if (sink.worth(u))
                {
                    const double t = wrapTwoPi(fastAtan2(by, bx) + fastAtan2(2.0, u), kArcSnap / std::max(1.0, u));
                    const double v = wrapTwoPi(t - phi, kArcSnap);
                    sink.add(left ? DubinsWord::LSR : DubinsWord::RSL, t, u, v);
                }
            }
            // CCC: the middle circle touches both, its arc p = π + 2δ ≥ π.
            if (a2 <= 16.0 + kTangentSlack && sink.worth(kPi))
            {
                const double h = std::sqrt(std::max(0.0, 4.0 - 0.25 * a2));
                const double delta = fastAtan2(h, 0.5 * a);
                const double p = kPi + 2.0 * delta;
                if (sink.worth(p))
                {
                    if (!haveThetaA)
                        thetaA = fastAtan2(ay, ax);
                    const double t = wrapTwoPi(thetaA + delta + kHalfPi, 0.25 * kArcSnap);
                    const double v = wrapTwoPi(phi - t + p, kArcSnap);
                    sink.add(left ? DubinsWord::LRL : DubinsWord::RLR, t, p, v);
                }
            }
        }

        template <class Sink>
        inline void evaluateAll(double x, double y, double phi, Sink &sink)
        {
            const double sphi = std::sin(phi);
            const double sh = std::sin(0.5 * phi);
            const double omc = 2.0 * sh * sh;
            evaluateSide(x, y, phi, sphi, omc, true, sink);
            evaluateSide(x, -y, -phi, -sphi, omc, false, sink);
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
            double x, y, phi;
            bool coincident;
        };

        Local normalize(const Pose2 &from, const Pose2 &to, double rho)
        {
            requireFinite(from, "Dubins start");
            requireFinite(to, "Dubins goal");
            const Pose2 l = toLocalFrame(from, to);
            Local out{l.x / rho, l.y / rho, wrapPi(l.theta), false};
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
        const Local l = normalize(from, to, rho_);
        DubinsPath out;
        out.path.radius = rho_;
        if (l.coincident)
            return out;
        BestSink sink;
        evaluateAll(l.x, l.y, l.phi, sink);
        out.word = sink.word;
        out.path = makePath(sink.word, sink.t, sink.u, sink.v, rho_);
        return out;
    }

    std::size_t DubinsSteering::candidates(const Pose2 &from, const Pose2 &to, std::array<DubinsPath, 6> &out) const
    {
        const Local l = normalize(from, to, rho_);
        if (l.coincident)
        {
            out[0] = DubinsPath{};
            out[0].path.radius = rho_;
            return 1;
        }
        AllSink sink;
        evaluateAll(l.x, l.y, l.phi, sink);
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

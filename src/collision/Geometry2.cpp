// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/collision/Geometry2.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "kinosteer/steering/Angle.h"
#include "detail/Pose2Fast.h"

namespace kinosteer::collision
{
    void requireValid(const Bounds2 &b, const std::string &what)
    {
        if (!(std::isfinite(b.xmin) && std::isfinite(b.ymin) && std::isfinite(b.xmax) && std::isfinite(b.ymax)))
            throw GeometryError(what + ": bounds must be finite");
        if (!(b.xmin < b.xmax && b.ymin < b.ymax))
        {
            std::ostringstream os;
            os.precision(17);
            os << what << ": bounds must satisfy min < max, got x ∈ [" << b.xmin << ", " << b.xmax << "], y ∈ ["
               << b.ymin << ", " << b.ymax << "]";
            throw GeometryError(os.str());
        }
    }

    double signedArea(const std::vector<Vec2> &v)
    {
        double a = 0.0;
        for (std::size_t i = 0, n = v.size(); i < n; ++i)
            a += cross(v[i], v[(i + 1) % n]);
        return 0.5 * a;
    }

    std::vector<Vec2> convexHull(std::vector<Vec2> p)
    {
        std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
        p.erase(std::unique(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }), p.end());
        if (p.size() < 3)
            return p;
        std::vector<Vec2> h(2 * p.size());
        std::size_t k = 0;
        // Lower hull, then upper hull; a point is dropped unless it makes a strict left turn.
        for (const Vec2 &q : p)
        {
            while (k >= 2 && cross(h[k - 1] - h[k - 2], q - h[k - 2]) <= 0.0)
                --k;
            h[k++] = q;
        }
        for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;)
        {
            while (k >= t && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0.0)
                --k;
            h[k++] = p[i];
        }
        h.resize(k - 1);
        return h;
    }

    std::vector<Vec2> makeConvexPolygon(const std::vector<Vec2> &in, const std::string &what)
    {
        for (const Vec2 &p : in)
            if (!std::isfinite(p.x) || !std::isfinite(p.y))
                throw GeometryError(what + ": polygon vertex is not finite");
        // Drop repeated consecutive vertices (and a closing vertex equal to the first).
        std::vector<Vec2> v;
        for (const Vec2 &p : in)
            if (v.empty() || p.x != v.back().x || p.y != v.back().y)
                v.push_back(p);
        while (v.size() > 1 && v.front().x == v.back().x && v.front().y == v.back().y)
            v.pop_back();
        if (v.size() < 3)
            throw GeometryError(what + ": a polygon needs at least 3 distinct vertices, got " +
                                std::to_string(v.size()));
        double diam2 = 0.0;
        for (const Vec2 &a : v)
            for (const Vec2 &b : v)
                diam2 = std::max(diam2, dot(a - b, a - b));
        const double area = signedArea(v);
        if (std::fabs(area) <= kDegenerateArea * diam2)
            throw GeometryError(what + ": polygon is degenerate (zero area)");
        if (area < 0.0)
            std::reverse(v.begin(), v.end());
        // Remove collinear vertices, then require strict left turns and one full turn in total
        // (a pentagram turns left everywhere but twice around).
        bool changed = true;
        while (changed && v.size() >= 3)
        {
            changed = false;
            for (std::size_t i = 0, n = v.size(); i < n; ++i)
            {
                const Vec2 e0 = v[i] - v[(i + n - 1) % n], e1 = v[(i + 1) % n] - v[i];
                const double c = cross(e0, e1);
                if (std::fabs(c) <= kConvexitySlack * norm(e0) * norm(e1) && dot(e0, e1) > 0.0)
                {
                    v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
                    changed = true;
                    break;
                }
            }
        }
        double turning = 0.0;
        for (std::size_t i = 0, n = v.size(); i < n; ++i)
        {
            const Vec2 e0 = v[i] - v[(i + n - 1) % n], e1 = v[(i + 1) % n] - v[i];
            const double c = cross(e0, e1);
            if (c <= kConvexitySlack * norm(e0) * norm(e1))
            {
                std::ostringstream os;
                os.precision(17);
                os << what << ": polygon is not convex (reflex or folded vertex " << i << " at (" << v[i].x << ", "
                   << v[i].y << "))";
                throw GeometryError(os.str());
            }
            turning += std::atan2(c, dot(e0, e1));
        }
        if (std::fabs(turning - kTwoPi) > 1e-6)
            throw GeometryError(what + ": polygon is not convex (its boundary winds more than once)");
        return v;
    }

    double pointSegmentDistance2(Vec2 p, Vec2 a, Vec2 b)
    {
        const Vec2 ab = b - a, ap = p - a;
        const double l2 = dot(ab, ab);
        double t = l2 > 0.0 ? dot(ap, ab) / l2 : 0.0;
        t = std::clamp(t, 0.0, 1.0);
        const Vec2 d = ap - t * ab;
        return dot(d, d);
    }

    double signedDistance(Vec2 p, const std::vector<Vec2> &poly)
    {
        bool inside = true;
        double d2 = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0, n = poly.size(); i < n; ++i)
        {
            const Vec2 a = poly[i], b = poly[(i + 1) % n];
            if (cross(b - a, p - a) < 0.0)
                inside = false;
            d2 = std::min(d2, pointSegmentDistance2(p, a, b));
        }
        const double d = std::sqrt(d2);
        return inside ? -d : d;
    }

    namespace
    {
        /// min over the edge normals of @p a of the overlap of a and b along the normal
        /// (negative = separated by that much along it).
        double minOverlapAlongEdges(const std::vector<Vec2> &a, const std::vector<Vec2> &b)
        {
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0, n = a.size(); i < n; ++i)
            {
                const Vec2 e = a[(i + 1) % n] - a[i];
                const double len = norm(e);
                const Vec2 nrm{e.y / len, -e.x / len};  // outward for a CCW polygon
                const double aMax = dot(nrm, a[i]);
                double bMin = std::numeric_limits<double>::infinity();
                for (const Vec2 &q : b)
                    bMin = std::min(bMin, dot(nrm, q));
                // a spans (…, aMax] along nrm (aMax is its support), b starts at bMin.
                best = std::min(best, aMax - bMin);
            }
            return best;
        }

        /// Exact distance of two disjoint convex polygons (vertex–edge minimum).
        double apartDistance(const std::vector<Vec2> &a, const std::vector<Vec2> &b)
        {
            double d2 = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0, n = a.size(), m = b.size(); i < n; ++i)
                for (std::size_t j = 0; j < m; ++j)
                {
                    d2 = std::min(d2, pointSegmentDistance2(a[i], b[j], b[(j + 1) % m]));
                    d2 = std::min(d2, pointSegmentDistance2(b[j], a[i], a[(i + 1) % n]));
                }
            return std::sqrt(d2);
        }
    }  // namespace

    double penetrationDepth(const std::vector<Vec2> &a, const std::vector<Vec2> &b)
    {
        return std::min(minOverlapAlongEdges(a, b), minOverlapAlongEdges(b, a));
    }

    double penetrationDepth(const std::vector<Vec2> &a, Vec2 c, double r)
    {
        return r - signedDistance(c, a);
    }

    double signedDistance(const std::vector<Vec2> &a, const std::vector<Vec2> &b)
    {
        const double depth = penetrationDepth(a, b);
        if (depth > 0.0)
            return -depth;
        // Apart (or touching): for disjoint convex polygons the closest pair of points has a
        // vertex on one side, so the minimum of the vertex–edge distances is the distance.
        return apartDistance(a, b);
    }

    double signedDistance(const std::vector<Vec2> &a, Vec2 c, double r)
    {
        return signedDistance(c, a) - r;
    }
    // ---------------------------------------------------------------------------------------
    // Swept regions

    namespace
    {
        /// J·v: @p v turned by +90°.
        Vec2 perp(Vec2 v) { return {-v.y, v.x}; }
        /// @p v turned by the angle whose cosine and sine are @p c, @p s.
        Vec2 turn(Vec2 v, double c, double s) { return {c * v.x - s * v.y, s * v.x + c * v.y}; }
        /// tan(x/2)/x, robust as x → 0 (= 1/2 + x²/24 + …); |x| < π.
        double tanHalfOver(double x)
        {
            if (std::fabs(x) < 1e-4)
                return 0.5 + x * x / 24.0;
            return std::tan(0.5 * x) / x;
        }
        /// (1 − cos(x/2))/|x| = 2 sin²(x/4)/|x|, robust as x → 0 (= |x|/8 − …).
        double sagittaOver(double x)
        {
            const double ax = std::fabs(x);
            if (ax < 1e-4)
                return ax / 8.0;
            const double s = std::sin(0.25 * ax);
            return 2.0 * s * s / ax;
        }
        /// The turning angle used for geometry: beyond one full turn every point has swept its
        /// whole circle, so |ψ| is capped at 2π.
        double effectiveAngle(const RigidSweep2 &m)
        {
            const double psi = m.angle();
            return std::fabs(psi) > kTwoPi ? std::copysign(kTwoPi, psi) : psi;
        }
        /// Number of sub-arcs of at most kMaxHullArc.
        int subArcs(double psi)
        {
            return std::max(1, static_cast<int>(std::ceil(std::fabs(psi) / kMaxHullArc - 1e-12)));
        }
        /// The fixed centre of a turning motion: C = p + J·ṗ/ω for the reference point.
        Vec2 turnCentre(const RigidSweep2 &m)
        {
            const Vec2 v = m.velocityAt({0.0, 0.0}, 0.0);
            return Vec2{m.start.x, m.start.y} + (1.0 / m.omega) * perp(v);
        }
        /// Largest distance of a body vertex from the turning centre: max |ẋ|/|ω|.
        double turnRadius(const std::vector<Vec2> &body, const RigidSweep2 &m)
        {
            double v = 0.0;
            for (const Vec2 &b : body)
                v = std::max(v, norm(Vec2{m.vx - m.omega * b.y, m.vy + m.omega * b.x}));  // |ẋ| is frame-free
            return v / std::fabs(m.omega);
        }
        bool isTurning(const RigidSweep2 &m) { return m.omega != 0.0 && m.duration > 0.0; }

        /// Appends the body points placed at @p pose (one sine and cosine for all).
        void placeAll(const Pose2 &pose, const std::vector<Vec2> &body, std::vector<Vec2> &out)
        {
            const double c = std::cos(pose.theta), s = std::sin(pose.theta);
            for (const Vec2 &v : body)
                out.push_back({pose.x + c * v.x - s * v.y, pose.y + s * v.x + c * v.y});
        }

        /// How two convex CCW polygons lie along the edge normals of both.
        enum class Separation
        {
            Overlap,  ///< no edge normal separates them
            Near,     ///< some normal separates them, none by ≥ d
            Far       ///< some normal separates them by ≥ d (distance ≥ d)
        };

        Separation edgeSeparation(const std::vector<Vec2> &a, const std::vector<Vec2> &b, double d, bool &apart)
        {
            for (std::size_t i = 0, n = a.size(); i < n; ++i)
            {
                const Vec2 e = a[(i + 1) % n] - a[i];
                const Vec2 nrm{e.y, -e.x};  // outward for a CCW polygon, unnormalized
                const double aMax = dot(nrm, a[i]);
                double bMin = std::numeric_limits<double>::infinity();
                for (const Vec2 &q : b)
                    bMin = std::min(bMin, dot(nrm, q));
                const double g = bMin - aMax;
                if (g >= 0.0)
                {
                    apart = true;
                    if (g * g >= d * d * dot(nrm, nrm))
                        return Separation::Far;
                }
            }
            return apart ? Separation::Near : Separation::Overlap;
        }

        /// The separation of @p a and @p b with respect to the distance @p d ≥ 0 (square-root
        /// free; stops at the first normal that separates them by ≥ d).
        Separation separation(const std::vector<Vec2> &a, const std::vector<Vec2> &b, double d)
        {
            bool apart = false;
            if (edgeSeparation(a, b, d, apart) == Separation::Far || edgeSeparation(b, a, d, apart) == Separation::Far)
                return Separation::Far;
            return apart ? Separation::Near : Separation::Overlap;
        }

        /// True when the distance of two convex polygons is ≥ d.
        bool distanceAtLeast(const std::vector<Vec2> &a, const std::vector<Vec2> &b, double d)
        {
            switch (separation(a, b, d))
            {
                case Separation::Far:
                    return true;
                case Separation::Overlap:
                    return false;
                case Separation::Near:
                    break;
            }
            return apartDistance(a, b) >= d;
        }

        /// True when the direction @p d (from the centre) lies in the sweep from @p u0 by
        /// @p psi, |ψ| ≤ π (two half-plane tests).
        bool inSweepHalf(Vec2 u0, Vec2 u1, double psi, Vec2 d)
        {
            return psi >= 0.0 ? cross(u0, d) >= 0.0 && cross(d, u1) >= 0.0
                              : cross(u0, d) <= 0.0 && cross(d, u1) <= 0.0;
        }
        /// The same for any |ψ| ≤ 2π (by the angle from u0).
        bool inSweep(Vec2 u0, double psi, Vec2 d)
        {
            if (std::fabs(psi) >= kTwoPi)
                return true;
            double a = std::atan2(cross(u0, d), dot(u0, d));
            if (psi >= 0.0)
                return (a < 0.0 ? a + kTwoPi : a) <= psi;
            return (a > 0.0 ? a - kTwoPi : a) >= psi;
        }
    }  // namespace

    Pose2 RigidSweep2::poseAt(double tau) const
    {
        // The twist (vx, vy, ω) held for τ: detail::advanceTwist, the library's one arc form.
        return detail::advanceTwist(start, vx * tau, vy * tau, omega * tau);
    }

    Vec2 RigidSweep2::velocityAt(Vec2 body, double tau) const
    {
        const double th = start.theta + omega * tau;
        // body-frame velocity of a body point: (vx, vy) + ω·J·b
        return turn(Vec2{vx - omega * body.y, vy + omega * body.x}, std::cos(th), std::sin(th));
    }

    void sweptPoints(const std::vector<Vec2> &body, const RigidSweep2 &m, std::vector<Vec2> &out)
    {
        if (!isTurning(m))
        {
            placeAll(m.start, body, out);
            placeAll(m.poseAt(m.duration), body, out);
            return;
        }
        const double psi = effectiveAngle(m);
        const int k = subArcs(psi);
        const double dtau = psi / m.omega / k;              // parameter length of one sub-arc (≥ 0)
        const double lever = dtau * tanHalfOver(psi / k);  // tan(ψₖ/2)/ω
        out.reserve(out.size() + body.size() * (2 * k + 1));
        for (int j = 0; j <= k; ++j)
        {
            const double tau = j * dtau;
            const Pose2 p = m.poseAt(tau);
            const double c = std::cos(p.theta), sn = std::sin(p.theta);
            for (const Vec2 &v : body)
            {
                const Vec2 x{p.x + c * v.x - sn * v.y, p.y + sn * v.x + c * v.y};
                out.push_back(x);
                if (j < k)  // the end tangents' intersection x + tan(ψₖ/2)/ω · ẋ
                    out.push_back(x + lever * turn(Vec2{m.vx - m.omega * v.y, m.vy + m.omega * v.x}, c, sn));
            }
        }
    }

    std::vector<Vec2> sweptHull(const std::vector<Vec2> &body, const RigidSweep2 &m)
    {
        std::vector<Vec2> pts;
        sweptPoints(body, m, pts);
        return convexHull(std::move(pts));
    }

    double sweptSagitta(const std::vector<Vec2> &body, const RigidSweep2 &m)
    {
        if (!isTurning(m))
            return 0.0;
        // R·(1 − cos(ψ/2)) = |ẋ|·τ·(1 − cos(ψ/2))/|ψ|
        const double psi = effectiveAngle(m);
        const double tau = psi / m.omega;
        double v = 0.0;
        for (const Vec2 &b : body)
            v = std::max(v, norm(Vec2{m.vx - m.omega * b.y, m.vy + m.omega * b.x}));
        return v * tau * sagittaOver(psi);
    }

    Bounds2 sweptBox(const std::vector<Vec2> &body, const RigidSweep2 &m, bool *exact)
    {
        constexpr double inf = std::numeric_limits<double>::infinity();
        Bounds2 box{inf, inf, -inf, -inf};
        auto grow = [&box](Vec2 p, double r) {
            box.xmin = std::min(box.xmin, p.x - r);
            box.ymin = std::min(box.ymin, p.y - r);
            box.xmax = std::max(box.xmax, p.x + r);
            box.ymax = std::max(box.ymax, p.y + r);
        };
        const Pose2 end = m.poseAt(m.duration);
        const bool turning = isTurning(m);
        const double psi = turning ? effectiveAngle(m) : 0.0;
        const bool arcs = turning && turnRadius(body, m) <= kMaxArcRadius;
        const Vec2 c = arcs ? turnCentre(m) : Vec2{};
        const double sag = turning && !arcs ? sweptSagitta(body, m) : 0.0;
        if (exact)
            *exact = !turning || arcs;
        for (const Vec2 &b : body)
        {
            const Vec2 x0 = transformPoint(m.start, b), x1 = transformPoint(end, b);
            grow(x0, sag);
            grow(x1, sag);
            if (!arcs)
                continue;
            const Vec2 u0 = x0 - c;
            const double r = norm(u0);
            for (const Vec2 e : {Vec2{1, 0}, Vec2{-1, 0}, Vec2{0, 1}, Vec2{0, -1}})
                if (inSweep(u0, psi, e))
                    grow(c + r * e, 0.0);
        }
        return box;
    }

    namespace
    {
        /// arcSegmentDistance with the arc's end radius vector u1 = R(ψ)·u0 and radius given.
        double arcSegment(Vec2 c, Vec2 u0, Vec2 u1, double r, double psi, Vec2 a, Vec2 b)
        {
            const Vec2 a0 = c + u0, a1 = c + u1;
            // 1. the arc's end points against the segment
            double d2 = std::min(pointSegmentDistance2(a0, a, b), pointSegmentDistance2(a1, a, b));
            double best = std::sqrt(d2);
            if (!(r > 0.0))
                return best;
            // 2. the segment's end points projected radially onto the arc
            for (const Vec2 e : {a, b})
            {
                const Vec2 d = e - c;
                if (inSweepHalf(u0, u1, psi, d))
                    best = std::min(best, std::fabs(norm(d) - r));
            }
            const Vec2 ab = b - a;
            const double len = norm(ab);
            if (!(len > 0.0))
                return best;
            const Vec2 dir = (1.0 / len) * ab, n = perp(dir);
            const double h = dot(n, c - a);  // signed distance of the centre from the line
            // 3. the circle points whose normal is the segment's normal (interior critical points)
            for (const double sgn : {1.0, -1.0})
            {
                const Vec2 d = (sgn * r) * n;
                const double s = dot(dir, c + d - a);
                if (s >= 0.0 && s <= len && inSweepHalf(u0, u1, psi, d))
                    best = std::min(best, std::fabs(h + sgn * r));
            }
            // 4. crossings of the circle and the segment
            if (std::fabs(h) <= r)
            {
                const double w = std::sqrt(std::max(0.0, (r - h) * (r + h)));
                const Vec2 foot = c - h * n;
                for (const double sgn : {1.0, -1.0})
                {
                    const Vec2 x = foot + (sgn * w) * dir;
                    const double s = dot(dir, x - a);
                    if (s >= 0.0 && s <= len && inSweepHalf(u0, u1, psi, x - c))
                        return 0.0;
                }
            }
            return best;
        }
    }  // namespace

    double arcSegmentDistance(Vec2 c, Vec2 u0, double psi, Vec2 a, Vec2 b)
    {
        return arcSegment(c, u0, turn(u0, std::cos(psi), std::sin(psi)), norm(u0), psi, a, b);
    }

    namespace
    {
        /// Rounding allowance of the exact arc tests: coordinates of magnitude |C| + R carry
        /// relative errors of a few ulps through a handful of operations.
        double arcRounding(Vec2 c, double r)
        {
            return 1e-14 * (std::fabs(c.x) + std::fabs(c.y) + r);
        }

        /// True when the segment [a, b] may come within @p d of the arc C + (u → u1) of angle
        /// |ψ| ≤ π/2: the arc lies in the triangle of its end points and the tangents'
        /// intersection C + (u + u1)/(1 + cos ψ), so boxes apart by more than d settle it.
        bool arcMayReach(Vec2 c, Vec2 u, Vec2 u1, double onePlusCos, Vec2 a, Vec2 b, double d)
        {
            const Vec2 q = (1.0 / onePlusCos) * (u + u1);
            const double xmin = c.x + std::min({u.x, u1.x, q.x}), xmax = c.x + std::max({u.x, u1.x, q.x});
            const double ymin = c.y + std::min({u.y, u1.y, q.y}), ymax = c.y + std::max({u.y, u1.y, q.y});
            return !(std::min(a.x, b.x) > xmax + d || std::max(a.x, b.x) < xmin - d || std::min(a.y, b.y) > ymax + d ||
                     std::max(a.y, b.y) < ymin - d);
        }

        /// The part of the verdict both obstacle kinds share: turning geometry and limits.
        struct ArcSetup
        {
            bool ok{false};
            Vec2 centre;
            double radius{0.0}, psi{0.0}, cosStep{1.0}, sinStep{0.0}, psiStep{0.0};
            int k{1};
            std::vector<Vec2> start;  // the body polygon at the start, world frame
        };

        ArcSetup arcSetup(const std::vector<Vec2> &body, const RigidSweep2 &m)
        {
            ArcSetup a;
            a.radius = turnRadius(body, m);
            if (!(a.radius <= kMaxArcRadius))
                return a;
            a.ok = true;
            a.centre = turnCentre(m);
            a.psi = effectiveAngle(m);
            a.k = subArcs(a.psi);
            a.psiStep = a.psi / a.k;
            a.cosStep = std::cos(a.psiStep);
            a.sinStep = std::sin(a.psiStep);
            a.start.reserve(body.size());
            placeAll(m.start, body, a.start);
            return a;
        }
        /// The steps both sweptVerdict overloads take before the exact arc tests.
        /// @p atLeast(polygon, d): the obstacle is at least d from the polygon. Returns the
        /// verdict when these steps decide it; otherwise fills @p a and @p lim (the distance the
        /// arcs must keep) for the arc tests.
        template <class AtLeast>
        std::optional<SweepVerdict> verdictBeforeArcs(const std::vector<Vec2> &body, const std::vector<Vec2> &hull,
                                                      const RigidSweep2 &m, double thr, bool exactArcs,
                                                      AtLeast atLeast, ArcSetup &a, double &lim)
        {
            if (atLeast(hull, thr))
                return SweepVerdict::Clear;
            if (!isTurning(m))
                return SweepVerdict::Blocked;  // the hull is the swept region
            if (!exactArcs)
                return SweepVerdict::Unknown;
            a = arcSetup(body, m);
            if (!a.ok)
                return SweepVerdict::Unknown;
            lim = thr + arcRounding(a.centre, a.radius);
            if (!atLeast(a.start, lim))
                return SweepVerdict::Blocked;
            return std::nullopt;
        }
    }  // namespace

    SweepVerdict sweptVerdict(const std::vector<Vec2> &body, const std::vector<Vec2> &hull, const RigidSweep2 &m,
                              const std::vector<Vec2> &obstacle, double threshold, double tolerance, bool exactArcs)
    {
        ArcSetup a;
        double lim = 0.0;
        const auto atLeast = [&](const std::vector<Vec2> &poly, double d) { return distanceAtLeast(poly, obstacle, d); };
        if (const auto v = verdictBeforeArcs(body, hull, m, threshold + tolerance, exactArcs, atLeast, a, lim))
            return *v;
        const std::size_t n = a.start.size(), o = obstacle.size();
        // robot-vertex arcs against obstacle edges
        for (std::size_t i = 0; i < n; ++i)
        {
            Vec2 u = a.start[i] - a.centre;
            const double r = norm(u);
            for (int j = 0; j < a.k; ++j)
            {
                const Vec2 u1 = turn(u, a.cosStep, a.sinStep);
                for (std::size_t e = 0; e < o; ++e)
                {
                    const Vec2 p = obstacle[e], q = obstacle[(e + 1) % o];
                    if (arcMayReach(a.centre, u, u1, 1.0 + a.cosStep, p, q, lim) &&
                        arcSegment(a.centre, u, u1, r, a.psiStep, p, q) < lim)
                        return SweepVerdict::Blocked;
                }
                u = u1;
            }
        }
        // obstacle-vertex counter-arcs (the obstacle seen from the turning body) against start edges
        for (std::size_t i = 0; i < o; ++i)
        {
            Vec2 u = obstacle[i] - a.centre;
            const double r = norm(u);
            for (int j = 0; j < a.k; ++j)
            {
                const Vec2 u1 = turn(u, a.cosStep, -a.sinStep);
                for (std::size_t e = 0; e < n; ++e)
                {
                    const Vec2 p = a.start[e], q = a.start[(e + 1) % n];
                    if (arcMayReach(a.centre, u, u1, 1.0 + a.cosStep, p, q, lim) &&
                        arcSegment(a.centre, u, u1, r, -a.psiStep, p, q) < lim)
                        return SweepVerdict::Blocked;
                }
                u = u1;
            }
        }
        return SweepVerdict::Clear;
    }

    SweepVerdict sweptVerdict(const std::vector<Vec2> &body, const std::vector<Vec2> &hull, const RigidSweep2 &m,
                              Vec2 c, double r, double threshold, double tolerance, bool exactArcs)
    {
        ArcSetup a;
        double lim = 0.0;
        const auto atLeast = [&](const std::vector<Vec2> &poly, double d) { return signedDistance(c, poly) - r >= d; };
        if (const auto v = verdictBeforeArcs(body, hull, m, threshold + tolerance, exactArcs, atLeast, a, lim))
            return *v;
        const std::size_t n = a.start.size();
        Vec2 u = c - a.centre;
        const double ru = norm(u);
        for (int j = 0; j < a.k; ++j)
        {
            const Vec2 u1 = turn(u, a.cosStep, -a.sinStep);
            for (std::size_t e = 0; e < n; ++e)
            {
                const Vec2 p = a.start[e], q = a.start[(e + 1) % n];
                if (arcMayReach(a.centre, u, u1, 1.0 + a.cosStep, p, q, r + lim) &&
                    arcSegment(a.centre, u, u1, ru, -a.psiStep, p, q) < r + lim)
                    return SweepVerdict::Blocked;
            }
            u = u1;
        }
        return SweepVerdict::Clear;
    }

    bool separatedBy(const std::vector<Vec2> &a, const std::vector<Vec2> &b, double d)
    {
        return separation(a, b, d) == Separation::Far;
    }
}  // namespace kinosteer::collision

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Reference2d.h
/// An exact 2-D reference for the collision tests, written independently of the library's
/// Geometry2: rectangles and discs, overlap by brute-force edge tests, distances by
/// vertex–edge minima, penetration depths from the Minkowski difference.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace kinosteer::test::ref
{
    struct P
    {
        double x, y;
    };
    inline P sub(P a, P b) { return {a.x - b.x, a.y - b.y}; }
    inline double crs(P a, P b) { return a.x * b.y - a.y * b.x; }
    inline double dt(P a, P b) { return a.x * b.x + a.y * b.y; }

    /// A rectangle with centre, half extents and orientation; its corners CCW.
    struct Rect
    {
        double cx, cy, hl, hw, yaw;
        std::vector<P> corners() const
        {
            const double c = std::cos(yaw), s = std::sin(yaw);
            std::vector<P> out;
            for (auto [u, v] : {std::pair{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}})
                out.push_back({cx + c * u - s * v, cy + s * u + c * v});
            return out;
        }
    };
    struct Disc
    {
        double cx, cy, r;
    };

    inline double segDist(P p, P a, P b)
    {
        const P ab = sub(b, a), ap = sub(p, a);
        const double l2 = dt(ab, ab);
        const double t = l2 > 0 ? std::clamp(dt(ap, ab) / l2, 0.0, 1.0) : 0.0;
        return std::hypot(ap.x - t * ab.x, ap.y - t * ab.y);
    }
    /// Strict-interior or boundary test of p in a CCW convex polygon.
    inline bool inside(P p, const std::vector<P> &poly)
    {
        for (std::size_t i = 0; i < poly.size(); ++i)
            if (crs(sub(poly[(i + 1) % poly.size()], poly[i]), sub(p, poly[i])) < 0)
                return false;
        return true;
    }
    inline bool segmentsIntersect(P a, P b, P c, P d)
    {
        const double d1 = crs(sub(b, a), sub(c, a)), d2 = crs(sub(b, a), sub(d, a));
        const double d3 = crs(sub(d, c), sub(a, c)), d4 = crs(sub(d, c), sub(b, c));
        return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
    }
    /// Distance between two convex polygons (0 when they overlap).
    inline double polyDist(const std::vector<P> &a, const std::vector<P> &b)
    {
        for (std::size_t i = 0; i < a.size(); ++i)
            for (std::size_t j = 0; j < b.size(); ++j)
                if (segmentsIntersect(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()]))
                    return 0.0;
        if (inside(a[0], b) || inside(b[0], a))
            return 0.0;
        double d = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < a.size(); ++i)
            for (std::size_t j = 0; j < b.size(); ++j)
            {
                d = std::min(d, segDist(a[i], b[j], b[(j + 1) % b.size()]));
                d = std::min(d, segDist(b[j], a[i], a[(i + 1) % a.size()]));
            }
        return d;
    }
    /// Distance from a point to the boundary of a polygon.
    inline double boundaryDist(P p, const std::vector<P> &a)
    {
        double d = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < a.size(); ++i)
            d = std::min(d, segDist(p, a[i], a[(i + 1) % a.size()]));
        return d;
    }
    /// Convex hull (gift wrapping, CCW) of a point set.
    inline std::vector<P> hull(std::vector<P> pts)
    {
        std::vector<P> h;
        std::size_t start = 0;
        for (std::size_t i = 1; i < pts.size(); ++i)
            if (pts[i].x < pts[start].x || (pts[i].x == pts[start].x && pts[i].y < pts[start].y))
                start = i;
        std::size_t cur = start;
        do
        {
            h.push_back(pts[cur]);
            std::size_t next = (cur + 1) % pts.size();
            for (std::size_t i = 0; i < pts.size(); ++i)
            {
                const double c = crs(sub(pts[next], pts[cur]), sub(pts[i], pts[cur]));
                if (c < 0 || (c == 0 && dt(sub(pts[i], pts[cur]), sub(pts[i], pts[cur])) >
                                            dt(sub(pts[next], pts[cur]), sub(pts[next], pts[cur]))))
                    next = i;
            }
            cur = next;
        } while (cur != start && h.size() <= pts.size());
        return h;
    }
    /// Signed distance of two convex polygons: distance when apart, minus the penetration
    /// depth (distance from the origin to the boundary of the Minkowski difference A − B).
    inline double polySigned(const std::vector<P> &a, const std::vector<P> &b)
    {
        const double d = polyDist(a, b);
        if (d > 0)
            return d;
        std::vector<P> m;
        for (P p : a)
            for (P q : b)
                m.push_back(sub(p, q));
        return -boundaryDist({0, 0}, hull(m));
    }
    /// Signed distance of a convex polygon and a disc.
    inline double discSigned(const std::vector<P> &a, const Disc &c)
    {
        const P p{c.cx, c.cy};
        const double bd = boundaryDist(p, a);
        const double sdCentre = inside(p, a) ? -bd : bd;
        return sdCentre - c.r;
    }
}  // namespace kinosteer::test::ref

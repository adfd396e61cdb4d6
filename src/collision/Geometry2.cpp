#include "kinosteer/collision/Geometry2.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "kinosteer/core/Angle.h"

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
        double d2 = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0, n = a.size(), m = b.size(); i < n; ++i)
            for (std::size_t j = 0; j < m; ++j)
            {
                d2 = std::min(d2, pointSegmentDistance2(a[i], b[j], b[(j + 1) % m]));
                d2 = std::min(d2, pointSegmentDistance2(b[j], a[i], a[(i + 1) % n]));
            }
        return std::sqrt(d2);
    }

    double signedDistance(const std::vector<Vec2> &a, Vec2 c, double r)
    {
        return signedDistance(c, a) - r;
    }
}  // namespace kinosteer::collision

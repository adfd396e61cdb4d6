#pragma once
/// @file Geometry2.h
/// Plain 2-D geometry of the collision area: points, axis-aligned boxes, convex polygons
/// and discs, and the exact (closed-form) predicates the FCL adapter is checked against and
/// falls back on for penetration depths. No FCL, no OMPL.

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinosteer/core/Pose2.h"

namespace kinosteer::collision
{
    /// A point or vector in the plane, metres.
    struct Vec2
    {
        double x{0.0};
        double y{0.0};
    };

    /// Component-wise sum.
    inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
    /// Component-wise difference.
    inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
    /// Scaling by @p s.
    inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
    /// Dot product, m².
    inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
    /// z component of the 3-D cross product (a, 0) × (b, 0).
    inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
    /// Euclidean length (sqrt of the dot product: coordinates here are far from overflow).
    inline double norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }

    /// The point @p p (given in the frame of @p pose) expressed in the world frame.
    inline Vec2 transformPoint(const Pose2 &pose, Vec2 p)
    {
        const double c = std::cos(pose.theta), s = std::sin(pose.theta);
        return {pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y};
    }

    /// The error thrown for bad geometry (degenerate, non-convex, non-finite or empty input).
    /// It is a std::invalid_argument, so argument checks can be caught uniformly.
    class GeometryError : public std::invalid_argument
    {
    public:
        using std::invalid_argument::invalid_argument;  ///< constructs from the message
    };

    /// An axis-aligned rectangle [xmin, xmax] × [ymin, ymax] in metres (the planning bounds).
    struct Bounds2
    {
        double xmin{0.0}, ymin{0.0}, xmax{0.0}, ymax{0.0};
    };

    /// Throws GeometryError naming @p what unless all bounds are finite and xmin < xmax, ymin < ymax.
    void requireValid(const Bounds2 &b, const std::string &what);

    /// Relative tolerance of the convexity and degeneracy tests: a polygon is degenerate when
    /// its area is below kDegenerateArea·(diameter)², and a vertex is a reflex vertex when
    /// its turn cross product is below −kConvexitySlack·(edge lengths product). 1e-12 lets
    /// rounding of coordinates typed with 15 digits pass and rejects every real dent.
    inline constexpr double kDegenerateArea = 1e-12;
    inline constexpr double kConvexitySlack = 1e-12;

    /// Signed area of the closed polygon @p v (positive when counter-clockwise), m².
    double signedArea(const std::vector<Vec2> &v);

    /// The convex hull of @p points, counter-clockwise, without collinear points (Andrew's
    /// monotone chain). Fewer than three points, or collinear points, give fewer than three
    /// hull vertices.
    std::vector<Vec2> convexHull(std::vector<Vec2> points);

    /// Validates @p v as a convex polygon and returns it counter-clockwise with collinear
    /// vertices removed.
    /// @throws GeometryError naming @p what if a coordinate is not finite, there are fewer than
    ///         three distinct vertices, the area is degenerate, the boundary self-intersects or
    ///         a vertex is reflex (the polygon is not convex).
    std::vector<Vec2> makeConvexPolygon(const std::vector<Vec2> &v, const std::string &what);

    /// Squared distance from @p p to the segment [a, b], m².
    double pointSegmentDistance2(Vec2 p, Vec2 a, Vec2 b);

    /// Distance from @p p to the segment [a, b], metres.
    inline double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) { return std::sqrt(pointSegmentDistance2(p, a, b)); }

    /// Signed distance from @p p to the convex CCW polygon @p poly: positive outside (the
    /// Euclidean distance), negative inside (minus the distance to the boundary).
    double signedDistance(Vec2 p, const std::vector<Vec2> &poly);

    /// Penetration depth of two convex CCW polygons: the length of the shortest translation
    /// that separates them (separating-axis theorem over both polygons' edge normals, exact
    /// for convex polygons), or a value ≤ 0 when they do not overlap (then minus the largest
    /// separation along an edge normal, which is ≤ the distance).
    double penetrationDepth(const std::vector<Vec2> &a, const std::vector<Vec2> &b);

    /// Penetration depth of the convex CCW polygon @p a and the disc (c, r): r − sd(c, a),
    /// exact; ≤ 0 when they do not overlap.
    double penetrationDepth(const std::vector<Vec2> &a, Vec2 c, double r);

    /// Exact signed distance of two convex CCW polygons, metres: their distance when apart
    /// (minimum over vertex–edge pairs), minus the penetration depth when they overlap.
    double signedDistance(const std::vector<Vec2> &a, const std::vector<Vec2> &b);

    /// Exact signed distance of a convex CCW polygon and the disc (c, r): sd(c, a) − r.
    double signedDistance(const std::vector<Vec2> &a, Vec2 c, double r);

    /// True when two convex CCW polygons overlap (share a point of positive measure or touch
    /// along the separating axis within rounding): the separating-axis test.
    inline bool overlaps(const std::vector<Vec2> &a, const std::vector<Vec2> &b) { return penetrationDepth(a, b) > 0.0; }
}  // namespace kinosteer::collision

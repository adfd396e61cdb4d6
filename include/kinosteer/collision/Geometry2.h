// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Geometry2.h
/// Plain 2-D geometry of the collision area: points, axis-aligned boxes, convex polygons
/// and discs, and the exact (closed-form) predicates the FCL adapter is checked against and
/// falls back on for penetration depths. No FCL, no OMPL.

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinosteer/steering/Pose2.h"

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

    /// True when an edge normal of one of the convex CCW polygons @p a, @p b separates them by
    /// at least @p d ≥ 0 (then their distance is ≥ d; the converse may fail at corners).
    /// Stops at the first such axis.
    bool separatedBy(const std::vector<Vec2> &a, const std::vector<Vec2> &b, double d);

    /// True when two convex CCW polygons overlap (share a point of positive measure or touch
    /// along the separating axis within rounding): the separating-axis test.
    inline bool overlaps(const std::vector<Vec2> &a, const std::vector<Vec2> &b) { return penetrationDepth(a, b) > 0.0; }

    // ---------------------------------------------------------------------------------------
    // Swept regions of rigid motions of constant twist (the pieces of car paths and of
    // propagated constant controls). A body point b moves as x(τ) = p(τ) + R(θ(τ))·b; over a
    // piece of constant body twist (vx, vy, ω) every point either translates by one vector
    // (ω = 0) or turns by the angle ψ = ω·τ about one fixed centre C.

    /// One rigid motion piece: from @p start the body moves with the constant body-frame
    /// velocity (vx, vy) (metres per unit parameter) and angular velocity ω (radians per unit
    /// parameter) for @p duration ≥ 0 parameter units:
    /// @f[ θ(τ) = θ₀ + ωτ,\quad p(τ) = p₀ + R(θ₀)\int_0^τ R(ωs)\,(v_x, v_y)\,ds. @f]
    struct RigidSweep2
    {
        Pose2 start;
        double vx{0.0}, vy{0.0}, omega{0.0};
        double duration{0.0};

        /// The turning angle ψ = ω·duration, radians.
        double angle() const { return omega * duration; }
        /// The pose after τ parameter units (closed form, robust as ω → 0).
        Pose2 poseAt(double tau) const;
        /// The world velocity (per unit parameter) at τ of the body point @p body.
        Vec2 velocityAt(Vec2 body, double tau) const;
    };

    /// Largest turning angle of one sub-arc of the swept-hull construction, radians (π/2).
    /// Each vertex arc of at most π/2 lies in the triangle of its end points and the
    /// intersection of its end tangents.
    inline constexpr double kMaxHullArc = 1.5707963267948966;

    /// Radius above which an arc counts as numerically straight, metres: for centres farther
    /// than this (curvatures below 1e-6 1/m) the arcs are enclosed by their chords inflated by
    /// the sagitta instead (sweptSagitta) and the exact arc tests are not used.
    inline constexpr double kMaxArcRadius = 1e6;

    /// A convex polygon (CCW) that contains the region swept by the convex body polygon
    /// @p body (robot frame) over @p motion:
    /// - ω = 0: conv(P₀ ∪ P₁), which is exactly the swept region;
    /// - ω ≠ 0: the angle is cut into k = ⌈|ψ|/kMaxHullArc⌉ equal sub-arcs; for each vertex
    ///   the hull takes its k + 1 positions and, per sub-arc of angle ψₖ, the intersection of
    ///   the two end tangents q = x(τⱼ) + tan(ψₖ/2)/ω · ẋ(τⱼ). Every vertex arc lies in the
    ///   triangles (x(τⱼ), x(τⱼ₊₁), qⱼ), and the body at any τ is the hull of its vertices.
    /// The excess over the swept region is at most R·(1/cos(ψₖ/2) − 1) for a vertex at
    /// distance R from the centre, plus the gap between the hull and a non-convex sweep.
    std::vector<Vec2> sweptHull(const std::vector<Vec2> &body, const RigidSweep2 &motion);

    /// Appends to @p out the points whose convex hull is sweptHull(@p body, @p motion) (every
    /// vertex's sub-arc end points and tangent intersections; their bounding box contains
    /// the paths of the points of @p body).
    void sweptPoints(const std::vector<Vec2> &body, const RigidSweep2 &motion, std::vector<Vec2> &out);

    /// The largest distance between a vertex arc of @p body over @p motion and its chord,
    /// metres: max R·(1 − cos(ψ/2)) (0 for a translation). With it, the chord hull
    /// conv(P₀ ∪ P₁) inflated by this value contains the swept region (used for nearly
    /// straight arcs, see kMaxArcRadius).
    double sweptSagitta(const std::vector<Vec2> &body, const RigidSweep2 &motion);

    /// The axis-aligned box of the paths of the body points @p body over @p motion: exact
    /// (arc end points and the arc points where a coordinate is extreme) for translations and
    /// for arcs of radius ≤ kMaxArcRadius; chord end points inflated by the sagitta otherwise.
    /// @p exact (if not null) receives whether the box is exact.
    Bounds2 sweptBox(const std::vector<Vec2> &body, const RigidSweep2 &motion, bool *exact = nullptr);

    /// Exact distance, metres, between the circular arc that starts at @p centre + @p u0 and
    /// turns by @p psi (|ψ| ≤ π, positive = counter-clockwise) about @p centre, and the segment
    /// [@p a, @p b]: the minimum over the arc's end points, the radial projections of the
    /// segment's end points, the two circle points whose normal is the segment's normal, and
    /// 0 when they intersect.
    double arcSegmentDistance(Vec2 centre, Vec2 u0, double psi, Vec2 a, Vec2 b);

    /// What a swept-region test could decide.
    enum class SweepVerdict
    {
        Clear,    ///< the minimum distance over the whole piece is ≥ the threshold
        Blocked,  ///< it is below the threshold (for a translation, or exactly for an arc)
        Unknown   ///< not decided (nearly straight arcs in contact, or hull-only tests)
    };

    /// The convex body part @p body (robot frame), placed by @p motion, against the convex
    /// CCW obstacle polygon @p obstacle (world): Clear when min over τ of the exact distance
    /// is ≥ @p threshold + @p tolerance (never Clear when it is below @p threshold),
    /// Blocked when it is < @p threshold + @p tolerance.
    /// @p hull must be sweptHull(body, motion) (passed in, it is shared across obstacles).
    /// Method: distance(hull, obstacle) ≥ threshold proves Clear (one separating-axis test
    /// in the common case); for a translation the hull is exact, so otherwise Blocked. For an
    /// arc with exactArcs, the exact test: the start pose is at distance ≥ threshold and every
    /// robot-vertex arc against every obstacle edge and every obstacle-vertex counter-arc
    /// against every start edge keeps arcSegmentDistance ≥ threshold (at the first time the
    /// distance drops below the threshold, two disjoint convex polygons realize it between a
    /// vertex of one and an edge of the other). Without exactArcs, or for radii beyond
    /// kMaxArcRadius, an arc in contact with the hull is Unknown.
    SweepVerdict sweptVerdict(const std::vector<Vec2> &body, const std::vector<Vec2> &hull, const RigidSweep2 &motion,
                              const std::vector<Vec2> &obstacle, double threshold, double tolerance, bool exactArcs);

    /// As above against the disc (@p c, @p r): the disc centre's counter-arc against the start
    /// polygon's edges (distance ≥ r + threshold) and the start pose.
    SweepVerdict sweptVerdict(const std::vector<Vec2> &body, const std::vector<Vec2> &hull, const RigidSweep2 &motion,
                              Vec2 c, double r, double threshold, double tolerance, bool exactArcs);
}  // namespace kinosteer::collision

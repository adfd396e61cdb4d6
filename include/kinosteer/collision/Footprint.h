// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Footprint.h
/// The planar shape of a robot in its own frame: the reference point (the point whose pose
/// is the SE(2) state: a car's rear axle) is the origin and the heading is +x.

#include <string>
#include <vector>

#include "kinosteer/collision/Geometry2.h"
#include "kinosteer/collision/ResourceResolver.h"

namespace kinosteer::collision
{
    /// A robot footprint: a union of convex parts (one for a box or a convex polygon).
    class Footprint
    {
    public:
        /// One convex part, CCW vertices in the robot frame. Boxes also keep their centre and
        /// half extents (the checker uses an exact box shape for them).
        struct Part
        {
            std::vector<Vec2> vertices;
            bool isBox{false};
            Vec2 boxCenter;
            double halfLength{0.0}, halfWidth{0.0};
        };

        /// How a mesh becomes a footprint.
        enum class MeshMode
        {
            ConvexHull,  ///< one part: the convex hull of the projected vertices (covers the mesh)
            Triangles    ///< one part per projected triangle with area (exact for non-convex robots)
        };

        /// A length × width rectangle aligned with the heading whose centre is @p centerOffset
        /// metres ahead of the reference point (and @p lateralOffset to its left). A car of
        /// wheelbase b and overhangs f, r with the rear axle as reference: length = b + f + r,
        /// centerOffset = (b + f − r)/2.
        /// @throws GeometryError if a value is not finite or an extent is not positive.
        static Footprint box(double length, double width, double centerOffset = 0.0, double lateralOffset = 0.0);

        /// A convex polygon in the robot frame.
        /// @throws GeometryError if it is degenerate, not convex or not finite.
        static Footprint polygon(const std::vector<Vec2> &vertices);

        /// A robot mesh, placed as OMPL.app places planar robots: the mean of its vertices
        /// (x, y only; z = 0) becomes the reference point, the x–y projection is the shape.
        /// @throws ResourceNotFoundError naming the path if it is missing or unreadable.
        /// @throws GeometryError naming the path if it has no triangles or its projection is degenerate.
        static Footprint fromMesh(const std::string &path, MeshMode mode = MeshMode::ConvexHull);

        /// Parses "box length width [centerOffset [lateralOffset]]" or "polygon x1 y1 x2 y2 …"
        /// or "mesh file" (resolved with @p resolver).
        /// @throws GeometryError naming @p text for a syntax or value error.
        static Footprint fromString(const std::string &text, const ResourceResolver &resolver = ResourceResolver());

        /// The convex parts, robot frame.
        const std::vector<Part> &parts() const { return parts_; }

        /// r_max: the largest distance of a footprint point from the reference point, metres.
        /// A rotation at ω rad/s moves no footprint point faster than ω·r_max.
        double radius() const { return radius_; }

        /// Every vertex of every part (robot frame).
        std::vector<Vec2> allVertices() const;

    private:
        explicit Footprint(std::vector<Part> parts);
        std::vector<Part> parts_;
        double radius_{0.0};
    };
}  // namespace kinosteer::collision

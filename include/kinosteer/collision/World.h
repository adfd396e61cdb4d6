// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file World.h
/// A planar obstacle world: boxes, discs, convex polygons and projected mesh triangles, all
/// extruded along z (the planar problems of OMPL.app use the x–y plane), plus optional
/// planning bounds.
///
/// ## The world text format (".world" files, or embedded in a config)
/// One primitive per line; '#' starts a comment; numbers are metres and radians:
/// @code
///   bounds  xmin ymin xmax ymax          # optional: the planning volume
///   box     cx cy length width [yaw]     # rectangle centred at (cx, cy), length along yaw
///   circle  cx cy radius                 # disc (a cylinder along z)
///   polygon x1 y1 x2 y2 x3 y3 ...        # convex polygon, any orientation
///   mesh    file.dae                     # mesh triangles projected onto x–y (resolved by
///                                        # the ResourceResolver, relative to the world file)
/// @endcode
/// In an embedded form lines may also be separated by ';'. Every error names the source and
/// the line.

#include <optional>
#include <string>
#include <vector>

#include "kinosteer/collision/Geometry2.h"
#include "kinosteer/collision/ResourceResolver.h"

namespace kinosteer::collision
{
    /// One obstacle. Boxes keep their parameters (the checker uses an exact box shape); every
    /// kind except Circle also has its CCW vertices.
    struct Obstacle
    {
        enum class Kind
        {
            Box,
            Circle,
            Polygon
        };
        Kind kind{Kind::Polygon};
        std::vector<Vec2> vertices;  ///< CCW; the four corners for a box; empty for a circle
        Vec2 center;                 ///< box or circle centre
        double radius{0.0};          ///< circle radius
        double length{0.0};          ///< box extent along yaw
        double width{0.0};           ///< box extent across yaw
        double yaw{0.0};             ///< box orientation, radians
    };

    /// A set of planar obstacles and optional bounds. Adding checks every value.
    class World
    {
    public:
        /// An empty, unbounded world.
        World() = default;

        /// Adds a rectangle centred at (@p cx, @p cy) with extent @p length along @p yaw and
        /// @p width across it.
        /// @throws GeometryError if a value is not finite or an extent is not positive.
        void addBox(double cx, double cy, double length, double width, double yaw = 0.0);

        /// Adds a disc of radius @p r centred at (@p cx, @p cy).
        /// @throws GeometryError if a value is not finite or r ≤ 0.
        void addCircle(double cx, double cy, double r);

        /// Adds a convex polygon (any orientation; collinear vertices are removed).
        /// @throws GeometryError if it is degenerate, not convex or not finite.
        void addPolygon(const std::vector<Vec2> &vertices);

        /// Adds the triangles of a mesh file projected onto the x–y plane (the union of the
        /// projections of a closed mesh's faces is its footprint, so the interior of every
        /// extruded obstacle is covered, not only its surface). Triangles that are degenerate
        /// after projection (vertical faces) and duplicates (top and bottom faces) are dropped,
        /// and pairs of triangles that form a convex quadrilateral are merged.
        /// @throws ResourceNotFoundError naming the path if it is missing or unreadable.
        /// @throws GeometryError naming the path if it has no triangle with area in x–y.
        /// @return the number of obstacles added.
        std::size_t addMesh(const std::string &path);

        /// Sets the planning bounds. @throws GeometryError unless finite with min < max.
        void setBounds(const Bounds2 &b);
        /// The planning bounds, if set.
        const std::optional<Bounds2> &bounds() const { return bounds_; }

        /// All obstacles in the order added.
        const std::vector<Obstacle> &obstacles() const { return obstacles_; }
        /// True without obstacles.
        bool empty() const { return obstacles_.empty(); }

        /// The axis-aligned box around every obstacle (nullopt when empty).
        std::optional<Bounds2> extent() const;

        /// Parses the world text format. @p source names the text in messages; mesh lines
        /// are resolved with @p resolver.
        /// @throws GeometryError naming @p source and the line for a syntax or value error.
        /// @throws ResourceNotFoundError for a missing mesh.
        static World fromString(const std::string &text, const ResourceResolver &resolver = ResourceResolver(),
                                const std::string &source = "<world text>");

        /// Reads a world: a mesh file (by extension: .dae, .stl, .obj, .ply, .3ds, .off) or a
        /// file in the world text format (any other extension). @p name is resolved with
        /// @p resolver; mesh lines inside a text world are resolved relative to its folder first.
        /// @throws ResourceNotFoundError naming the file if it is missing or unreadable.
        /// @throws GeometryError naming the file for bad content.
        static World fromFile(const std::string &name, const ResourceResolver &resolver = ResourceResolver());

        /// True when @p path has a mesh extension that fromFile() hands to assimp.
        static bool isMeshFile(const std::string &path);

    private:
        std::vector<Obstacle> obstacles_;
        std::optional<Bounds2> bounds_;
    };
}  // namespace kinosteer::collision

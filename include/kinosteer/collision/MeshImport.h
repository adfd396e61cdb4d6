// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file MeshImport.h
/// Reads triangle meshes (.dae, .stl, .obj and every other format assimp knows) the way
/// OMPL.app does: triangulated, identical vertices joined, every node's transformation
/// applied from the root down. The only file that includes assimp is MeshImport.cpp.

#include <array>
#include <string>
#include <vector>

namespace kinosteer::collision
{
    /// A point in 3-D, metres.
    using Point3 = std::array<double, 3>;

    /// The triangles of a mesh file in the file's world frame (node transforms applied).
    struct MeshData
    {
        std::string path;                          ///< the file read
        std::vector<Point3> vertices;              ///< all vertices of all meshes, each once per mesh
        std::vector<std::array<Point3, 3>> triangles;

        /// The mean of the vertices: OMPL.app's "robot center" (scene::sceneCenter), which
        /// OMPL.app subtracts from robot meshes (with z = 0 for planar problems).
        Point3 vertexMean() const;
    };

    /// Imports @p path with assimp using OMPL.app's post-processing flags (GenNormals,
    /// Triangulate, JoinIdenticalVertices, SortByPType, OptimizeGraph), so vertexMean() is
    /// the centre OMPL.app computes.
    /// @throws ResourceNotFoundError naming the path if the file does not exist or is not readable.
    /// @throws GeometryError naming the path if assimp cannot parse it, it holds no mesh or no
    ///         triangle, or a coordinate is not finite.
    MeshData importMesh(const std::string &path);
}  // namespace kinosteer::collision

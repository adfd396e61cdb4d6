// SPDX-License-Identifier: BSD-3-Clause
// The one file of Kinosteer that includes assimp.
#include "kinosteer/collision/MeshImport.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "kinosteer/collision/Geometry2.h"
#include "kinosteer/collision/ResourceResolver.h"

namespace kinosteer::collision
{
    Point3 MeshData::vertexMean() const
    {
        Point3 c{0.0, 0.0, 0.0};
        if (vertices.empty())
            return c;
        for (const auto &v : vertices)
            for (int k = 0; k < 3; ++k)
                c[k] += v[k];
        for (int k = 0; k < 3; ++k)
            c[k] /= static_cast<double>(vertices.size());
        return c;
    }

    namespace
    {
        Point3 apply(const aiMatrix4x4 &m, const aiVector3D &v)
        {
            // Row-major 4×4 affine transform, in double (assimp stores float).
            const double x = v.x, y = v.y, z = v.z;
            return {m.a1 * x + m.a2 * y + m.a3 * z + m.a4, m.b1 * x + m.b2 * y + m.b3 * z + m.b4,
                    m.c1 * x + m.c2 * y + m.c3 * z + m.c4};
        }

        void collect(const aiScene *scene, const aiNode *node, aiMatrix4x4 transform, MeshData &out)
        {
            transform *= node->mTransformation;  // parent · child, as OMPL.app's extractTriangles
            for (unsigned int i = 0; i < node->mNumMeshes; ++i)
            {
                const aiMesh *mesh = scene->mMeshes[node->mMeshes[i]];
                for (unsigned int k = 0; k < mesh->mNumVertices; ++k)
                    out.vertices.push_back(apply(transform, mesh->mVertices[k]));
                for (unsigned int f = 0; f < mesh->mNumFaces; ++f)
                {
                    const aiFace &face = mesh->mFaces[f];
                    if (face.mNumIndices != 3)
                        continue;  // points and lines (SortByPType keeps them apart)
                    out.triangles.push_back({apply(transform, mesh->mVertices[face.mIndices[0]]),
                                             apply(transform, mesh->mVertices[face.mIndices[1]]),
                                             apply(transform, mesh->mVertices[face.mIndices[2]])});
                }
            }
            for (unsigned int c = 0; c < node->mNumChildren; ++c)
                collect(scene, node->mChildren[c], transform, out);
        }
    }  // namespace

    MeshData importMesh(const std::string &path)
    {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path, ec))
            throw ResourceNotFoundError("mesh '" + path + "' does not exist or is not a regular file");
        {
            std::ifstream in(path, std::ios::binary);
            if (!in)
                throw ResourceNotFoundError("mesh '" + path + "' cannot be opened for reading");
        }
        Assimp::Importer importer;
        const aiScene *scene = importer.ReadFile(
            path, aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                      aiProcess_SortByPType | aiProcess_OptimizeGraph);
        if (scene == nullptr)
            throw GeometryError("mesh '" + path + "' cannot be read: " + importer.GetErrorString());
        if (!scene->HasMeshes() || scene->mRootNode == nullptr)
            throw GeometryError("mesh '" + path + "' contains no mesh");
        MeshData out;
        out.path = path;
        collect(scene, scene->mRootNode, aiMatrix4x4(), out);
        if (out.triangles.empty())
            throw GeometryError("mesh '" + path + "' contains no triangles");
        for (const auto &v : out.vertices)
            for (double c : v)
                if (!std::isfinite(c))
                    throw GeometryError("mesh '" + path + "' has a non-finite vertex coordinate");
        return out;
    }
}  // namespace kinosteer::collision

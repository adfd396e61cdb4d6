// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/collision/Footprint.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "kinosteer/collision/MeshImport.h"
#include "detail/Parse.h"

namespace kinosteer::collision
{
    Footprint::Footprint(std::vector<Part> parts) : parts_(std::move(parts))
    {
        for (const auto &p : parts_)
            for (const Vec2 &v : p.vertices)
                radius_ = std::max(radius_, norm(v));
    }

    std::vector<Vec2> Footprint::allVertices() const
    {
        std::vector<Vec2> out;
        for (const auto &p : parts_)
            out.insert(out.end(), p.vertices.begin(), p.vertices.end());
        return out;
    }

    Footprint Footprint::box(double length, double width, double centerOffset, double lateralOffset)
    {
        auto num = [](double v) {
            std::ostringstream os;
            os.precision(17);
            os << v;
            return os.str();
        };
        for (double v : {length, width, centerOffset, lateralOffset})
            if (!std::isfinite(v))
                throw GeometryError("Footprint::box: value is not finite (" + num(v) + ")");
        if (!(length > 0.0) || !(width > 0.0))
            throw GeometryError("Footprint::box: degenerate footprint, length and width must be positive (got " +
                                num(length) + " × " + num(width) + ")");
        Part p;
        p.isBox = true;
        p.boxCenter = {centerOffset, lateralOffset};
        p.halfLength = 0.5 * length;
        p.halfWidth = 0.5 * width;
        const double x0 = centerOffset - p.halfLength, x1 = centerOffset + p.halfLength;
        const double y0 = lateralOffset - p.halfWidth, y1 = lateralOffset + p.halfWidth;
        p.vertices = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
        return Footprint({p});
    }

    Footprint Footprint::polygon(const std::vector<Vec2> &vertices)
    {
        Part p;
        p.vertices = makeConvexPolygon(vertices, "Footprint::polygon");
        return Footprint({p});
    }

    Footprint Footprint::fromMesh(const std::string &path, MeshMode mode)
    {
        const MeshData mesh = importMesh(path);
        const Point3 c = mesh.vertexMean();
        auto local = [&c](const Point3 &q) { return Vec2{q[0] - c[0], q[1] - c[1]}; };
        std::vector<Part> parts;
        if (mode == MeshMode::ConvexHull)
        {
            std::vector<Vec2> pts;
            for (const auto &t : mesh.triangles)
                for (const auto &q : t)
                    pts.push_back(local(q));
            Part p;
            try
            {
                p.vertices = makeConvexPolygon(convexHull(pts), "robot mesh '" + path + "'");
            }
            catch (const GeometryError &e)
            {
                throw GeometryError(std::string(e.what()) + " (its x–y projection is degenerate)");
            }
            parts.push_back(std::move(p));
        }
        else
        {
            for (const auto &t : mesh.triangles)
            {
                std::vector<Vec2> tri{local(t[0]), local(t[1]), local(t[2])};
                double diam2 = 0.0;
                for (int i = 0; i < 3; ++i)
                    diam2 = std::max(diam2, dot(tri[i] - tri[(i + 1) % 3], tri[i] - tri[(i + 1) % 3]));
                if (diam2 == 0.0 || std::fabs(signedArea(tri)) <= kDegenerateArea * diam2)
                    continue;
                Part p;
                p.vertices = makeConvexPolygon(tri, "robot mesh '" + path + "'");
                parts.push_back(std::move(p));
            }
            if (parts.empty())
                throw GeometryError("robot mesh '" + path + "' has no triangle with area in the x–y plane");
        }
        return Footprint(std::move(parts));
    }

    Footprint Footprint::fromString(const std::string &text, const ResourceResolver &resolver)
    {
        std::istringstream in(text);
        std::string kw;
        if (!(in >> kw))
            throw GeometryError("footprint '" + text + "': empty description");
        std::vector<double> v;
        if (kw == "mesh")
        {
            std::string file, mode;
            if (!(in >> file))
                throw GeometryError("footprint '" + text + "': 'mesh' needs a file name");
            in >> mode;
            return fromMesh(resolver.resolve(file), mode == "triangles" ? MeshMode::Triangles : MeshMode::ConvexHull);
        }
        std::string tok;
        while (in >> tok)
        {
            double d = 0.0;
            const ParsedNumber parsed = parseDouble(tok, d);
            if (parsed == ParsedNumber::NotANumber)
                throw GeometryError("footprint '" + text + "': '" + tok + "' is not a number");
            if (parsed == ParsedNumber::NotFinite)
                throw GeometryError("footprint '" + text + "': non-finite number '" + tok + "'");
            v.push_back(d);
        }
        if (kw == "box")
        {
            if (v.size() < 2 || v.size() > 4)
                throw GeometryError("footprint '" + text + "': 'box' takes length width [centerOffset [lateralOffset]]");
            return box(v[0], v[1], v.size() > 2 ? v[2] : 0.0, v.size() > 3 ? v[3] : 0.0);
        }
        if (kw == "polygon")
        {
            if (v.size() < 6 || v.size() % 2 != 0)
                throw GeometryError("footprint '" + text + "': 'polygon' needs at least 3 coordinate pairs");
            std::vector<Vec2> pts;
            for (std::size_t i = 0; i < v.size(); i += 2)
                pts.push_back({v[i], v[i + 1]});
            return polygon(pts);
        }
        throw GeometryError("footprint '" + text + "': unknown kind '" + kw + "' (expected box, polygon or mesh)");
    }
}  // namespace kinosteer::collision

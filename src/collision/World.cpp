// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/collision/World.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "kinosteer/collision/MeshImport.h"
#include "detail/Parse.h"

namespace kinosteer::collision
{
    namespace
    {
        std::string num(double v)
        {
            std::ostringstream os;
            os.precision(17);
            os << v;
            return os.str();
        }

        void requireFiniteValue(double v, const char *what, const char *fn)
        {
            if (!std::isfinite(v))
                throw GeometryError(std::string(fn) + ": " + what + " is not finite (" + num(v) + ")");
        }

        void requirePositive(double v, const char *what, const char *fn)
        {
            requireFiniteValue(v, what, fn);
            if (!(v > 0.0))
                throw GeometryError(std::string(fn) + ": " + what + " must be positive, got " + num(v));
        }

        std::string lower(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            return s;
        }
    }  // namespace

    void World::addBox(double cx, double cy, double length, double width, double yaw)
    {
        requireFiniteValue(cx, "box centre x", "World::addBox");
        requireFiniteValue(cy, "box centre y", "World::addBox");
        requireFiniteValue(yaw, "box yaw", "World::addBox");
        requirePositive(length, "box length", "World::addBox");
        requirePositive(width, "box width", "World::addBox");
        Obstacle o;
        o.kind = Obstacle::Kind::Box;
        o.center = {cx, cy};
        o.length = length;
        o.width = width;
        o.yaw = yaw;
        const Pose2 frame{cx, cy, yaw};
        const double hl = 0.5 * length, hw = 0.5 * width;
        o.vertices = {transformPoint(frame, {-hl, -hw}), transformPoint(frame, {hl, -hw}),
                      transformPoint(frame, {hl, hw}), transformPoint(frame, {-hl, hw})};
        obstacles_.push_back(std::move(o));
    }

    void World::addCircle(double cx, double cy, double r)
    {
        requireFiniteValue(cx, "circle centre x", "World::addCircle");
        requireFiniteValue(cy, "circle centre y", "World::addCircle");
        requirePositive(r, "circle radius", "World::addCircle");
        Obstacle o;
        o.kind = Obstacle::Kind::Circle;
        o.center = {cx, cy};
        o.radius = r;
        obstacles_.push_back(std::move(o));
    }

    void World::addPolygon(const std::vector<Vec2> &vertices)
    {
        Obstacle o;
        o.kind = Obstacle::Kind::Polygon;
        o.vertices = makeConvexPolygon(vertices, "World::addPolygon");
        for (const Vec2 &v : o.vertices)
            o.center = o.center + (1.0 / static_cast<double>(o.vertices.size())) * v;
        obstacles_.push_back(std::move(o));
    }

    namespace
    {
        using Tri = std::array<Vec2, 3>;

        bool sameVertex(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }

        /// A 4-gon with strictly left turns at every vertex.
        bool strictlyConvex(const std::vector<Vec2> &q)
        {
            for (std::size_t i = 0, n = q.size(); i < n; ++i)
            {
                const Vec2 e0 = q[i] - q[(i + n - 1) % n], e1 = q[(i + 1) % n] - q[i];
                if (cross(e0, e1) <= kConvexitySlack * norm(e0) * norm(e1))
                    return false;
            }
            return true;
        }

        /// Merges pairs of CCW triangles that share an edge and lie on its two sides into
        /// convex quadrilaterals (the union is unchanged); others stay triangles. Projected
        /// meshes are mostly pairs of triangles forming rectangles, which the checker turns
        /// into exact boxes with tight AABBs.
        std::vector<std::vector<Vec2>> mergePairs(const std::vector<Tri> &tris)
        {
            std::map<std::array<double, 4>, std::vector<std::size_t>> byEdge;
            auto key = [](Vec2 a, Vec2 b) {
                if (b.x < a.x || (b.x == a.x && b.y < a.y))
                    std::swap(a, b);
                return std::array<double, 4>{a.x, a.y, b.x, b.y};
            };
            for (std::size_t i = 0; i < tris.size(); ++i)
                for (int k = 0; k < 3; ++k)
                    byEdge[key(tris[i][k], tris[i][(k + 1) % 3])].push_back(i);
            std::vector<char> used(tris.size(), 0);
            std::vector<std::vector<Vec2>> out;
            for (std::size_t i = 0; i < tris.size(); ++i)
            {
                if (used[i])
                    continue;
                const Tri &t = tris[i];
                bool merged = false;
                for (int k = 0; k < 3 && !merged; ++k)
                {
                    const Vec2 a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
                    for (std::size_t j : byEdge[key(a, b)])
                    {
                        if (j == i || used[j])
                            continue;
                        Vec2 q{};
                        bool found = false;
                        for (const Vec2 &v : tris[j])
                            if (!sameVertex(v, a) && !sameVertex(v, b))
                            {
                                q = v;
                                found = true;
                            }
                        if (!found || !(cross(b - a, q - a) < 0.0))
                            continue;  // the neighbour is not across the edge
                        std::vector<Vec2> quad{a, q, b, c};
                        if (!strictlyConvex(quad))
                            continue;
                        used[i] = used[j] = 1;
                        out.push_back(std::move(quad));
                        merged = true;
                        break;
                    }
                }
                if (!merged)
                {
                    used[i] = 1;
                    out.push_back({t[0], t[1], t[2]});
                }
            }
            return out;
        }
    }  // namespace

    std::size_t World::addMesh(const std::string &path)
    {
        const MeshData mesh = importMesh(path);
        std::set<std::array<double, 6>> seen;
        std::vector<Tri> tris;
        for (const auto &t : mesh.triangles)
        {
            Tri p{Vec2{t[0][0], t[0][1]}, Vec2{t[1][0], t[1][1]}, Vec2{t[2][0], t[2][1]}};
            double diam2 = 0.0;
            for (int i = 0; i < 3; ++i)
                diam2 = std::max(diam2, dot(p[i] - p[(i + 1) % 3], p[i] - p[(i + 1) % 3]));
            const double area2 = cross(p[1] - p[0], p[2] - p[0]);
            if (diam2 == 0.0 || std::fabs(area2) <= 2.0 * kDegenerateArea * diam2)
                continue;  // a vertical face: its projection is a segment inside the footprint
            if (area2 < 0.0)
                std::swap(p[1], p[2]);  // counter-clockwise
            Tri sorted = p;
            std::sort(sorted.begin(), sorted.end(),
                      [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
            if (!seen.insert({sorted[0].x, sorted[0].y, sorted[1].x, sorted[1].y, sorted[2].x, sorted[2].y}).second)
                continue;  // the bottom face under an identical top face
            tris.push_back(p);
        }
        if (tris.empty())
            throw GeometryError("mesh '" + path + "' has no triangle with area in the x–y plane");
        const auto polys = mergePairs(tris);
        for (const auto &poly : polys)
        {
            Obstacle o;
            o.kind = Obstacle::Kind::Polygon;
            o.vertices = poly;
            for (const Vec2 &v : poly)
                o.center = o.center + (1.0 / static_cast<double>(poly.size())) * v;
            obstacles_.push_back(std::move(o));
        }
        return polys.size();
    }

    void World::setBounds(const Bounds2 &b)
    {
        requireValid(b, "World::setBounds");
        bounds_ = b;
    }

    std::optional<Bounds2> World::extent() const
    {
        if (obstacles_.empty())
            return std::nullopt;
        Bounds2 b{INFINITY, INFINITY, -INFINITY, -INFINITY};
        auto grow = [&b](Vec2 p) {
            b.xmin = std::min(b.xmin, p.x);
            b.ymin = std::min(b.ymin, p.y);
            b.xmax = std::max(b.xmax, p.x);
            b.ymax = std::max(b.ymax, p.y);
        };
        for (const auto &o : obstacles_)
        {
            if (o.kind == Obstacle::Kind::Circle)
            {
                grow(o.center - Vec2{o.radius, o.radius});
                grow(o.center + Vec2{o.radius, o.radius});
            }
            else
                for (const Vec2 &v : o.vertices)
                    grow(v);
        }
        return b;
    }

    bool World::isMeshFile(const std::string &path)
    {
        const std::string ext = lower(std::filesystem::path(path).extension().string());
        return ext == ".dae" || ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".3ds" || ext == ".off";
    }

    World World::fromString(const std::string &text, const ResourceResolver &resolver, const std::string &source)
    {
        World w;
        std::string normalized = text;
        std::replace(normalized.begin(), normalized.end(), ';', '\n');
        std::istringstream in(normalized);
        std::string line;
        int lineNo = 0;
        while (std::getline(in, line))
        {
            ++lineNo;
            const auto hash = line.find('#');
            if (hash != std::string::npos)
                line.erase(hash);
            std::istringstream ls(line);
            std::string kw;
            if (!(ls >> kw))
                continue;
            kw = lower(kw);
            const std::string where = source + ":" + std::to_string(lineNo);
            auto numbers = [&](std::size_t minCount, std::size_t maxCount) {
                std::vector<double> v;
                std::string tok;
                while (ls >> tok)
                {
                    double d = 0.0;
                    const ParsedNumber parsed = parseDouble(tok, d);
                    if (parsed == ParsedNumber::NotANumber)
                        throw GeometryError(where + ": '" + tok + "' is not a number in '" + kw + "'");
                    if (parsed == ParsedNumber::NotFinite)
                        throw GeometryError(where + ": non-finite number '" + tok + "' in '" + kw + "'");
                    v.push_back(d);
                }
                if (v.size() < minCount || v.size() > maxCount)
                    throw GeometryError(where + ": '" + kw + "' takes " + std::to_string(minCount) +
                                        (maxCount != minCount ? " to " + std::to_string(maxCount) : std::string()) +
                                        " numbers, got " + std::to_string(v.size()));
                return v;
            };
            try
            {
                if (kw == "bounds")
                {
                    const auto v = numbers(4, 4);
                    w.setBounds({v[0], v[1], v[2], v[3]});
                }
                else if (kw == "box")
                {
                    const auto v = numbers(4, 5);
                    w.addBox(v[0], v[1], v[2], v[3], v.size() > 4 ? v[4] : 0.0);
                }
                else if (kw == "circle")
                {
                    const auto v = numbers(3, 3);
                    w.addCircle(v[0], v[1], v[2]);
                }
                else if (kw == "polygon")
                {
                    const auto v = numbers(6, 100000);
                    if (v.size() % 2 != 0)
                        throw GeometryError(where + ": 'polygon' needs pairs of coordinates, got " +
                                            std::to_string(v.size()) + " numbers");
                    std::vector<Vec2> pts;
                    for (std::size_t i = 0; i < v.size(); i += 2)
                        pts.push_back({v[i], v[i + 1]});
                    w.addPolygon(pts);
                }
                else if (kw == "mesh")
                {
                    std::string file;
                    if (!(ls >> file))
                        throw GeometryError(where + ": 'mesh' needs a file name");
                    w.addMesh(resolver.resolve(file));
                }
                else
                    throw GeometryError(where + ": unknown primitive '" + kw +
                                        "' (expected bounds, box, circle, polygon or mesh)");
            }
            catch (const ResourceNotFoundError &e)
            {
                throw ResourceNotFoundError(where + ": " + e.what());
            }
            catch (const GeometryError &e)
            {
                const std::string msg = e.what();
                if (msg.rfind(where, 0) == 0)
                    throw;
                throw GeometryError(where + ": " + msg);
            }
        }
        return w;
    }

    World World::fromFile(const std::string &name, const ResourceResolver &resolver)
    {
        const std::string path = resolver.resolve(name);
        World w;
        if (isMeshFile(path))
        {
            w.addMesh(path);
            return w;
        }
        std::ifstream in(path);
        if (!in)
            throw ResourceNotFoundError("world '" + path + "' cannot be opened for reading");
        std::stringstream ss;
        ss << in.rdbuf();
        // Meshes named inside a world file are looked up next to it first.
        ResourceResolver inner = ResourceResolver::forConfig(path, resolver.searchPath());
        return fromString(ss.str(), inner, path);
    }
}  // namespace kinosteer::collision

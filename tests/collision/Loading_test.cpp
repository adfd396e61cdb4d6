// SPDX-License-Identifier: BSD-3-Clause
// Worlds, footprints, configs and resources: the text format, OMPL.app's meshes and
// configs (Maze, BugTrap, RandomPolygons) with their planar conventions, and bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "kinosteer/collision/CollisionChecker.h"
#include "kinosteer/collision/Footprint.h"
#include "kinosteer/collision/MeshImport.h"
#include "kinosteer/collision/PlanarProblem.h"
#include "kinosteer/collision/ResourceResolver.h"
#include "kinosteer/collision/World.h"
#include "harness/IniConfig.h"
#include "harness/ProblemBuilder.h"

using namespace kinosteer;
using namespace kinosteer::collision;
using kinosteer::harness::ConfigError;
using kinosteer::harness::IniConfig;
using kinosteer::harness::readPlanarProblem;

namespace
{
    std::string dataDir() { return std::string(KINOSTEER_COLLISION_TEST_DATA); }

    /// OMPL.app's folder: the first KINOSTEER_RESOURCE_PATH entry holding Maze_planar.cfg.
    std::string omplappDir()
    {
        try
        {
            const std::string cfg = ResourceResolver().resolve("Maze_planar.cfg");
            return std::filesystem::path(cfg).parent_path().string();
        }
        catch (const ResourceNotFoundError &)
        {
            return "/work/shared/data/omplapp";
        }
    }

    template <class E, class F>
    std::string messageOf(F &&f)
    {
        try
        {
            f();
        }
        catch (const E &e)
        {
            return e.what();
        }
        catch (const std::exception &e)
        {
            return std::string("WRONG TYPE: ") + e.what();
        }
        return "NO THROW";
    }

    bool contains(const std::string &s, const std::string &part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(WorldText, ParsesEveryPrimitive)
{
    const World w = World::fromFile(dataDir() + "/cluttered.world");
    ASSERT_EQ(w.obstacles().size(), 5u);
    ASSERT_TRUE(w.bounds().has_value());
    EXPECT_EQ(w.bounds()->xmin, -10.0);
    EXPECT_EQ(w.bounds()->ymax, 10.0);
    const Obstacle &box = w.obstacles()[0];
    EXPECT_EQ(box.kind, Obstacle::Kind::Box);
    EXPECT_DOUBLE_EQ(box.vertices[0].x, -5.5);
    EXPECT_DOUBLE_EQ(box.vertices[0].y, 2.5);
    EXPECT_DOUBLE_EQ(box.vertices[2].x, -2.5);
    EXPECT_DOUBLE_EQ(box.vertices[2].y, 3.5);
    const Obstacle &rot = w.obstacles()[1];
    EXPECT_NEAR(rot.yaw, kPi / 6.0, 1e-15);
    // the corner (+1, +2) of the 2×4 box rotated by 30° about (3, −2)
    EXPECT_NEAR(rot.vertices[2].x, 3.0 + std::cos(kPi / 6) * 1.0 - std::sin(kPi / 6) * 2.0, 1e-14);
    EXPECT_NEAR(rot.vertices[2].y, -2.0 + std::sin(kPi / 6) * 1.0 + std::cos(kPi / 6) * 2.0, 1e-14);
    EXPECT_EQ(w.obstacles()[2].kind, Obstacle::Kind::Circle);
    EXPECT_EQ(w.obstacles()[2].radius, 1.5);
    const Obstacle &poly = w.obstacles()[4];
    EXPECT_EQ(poly.kind, Obstacle::Kind::Polygon);
    EXPECT_EQ(poly.vertices.size(), 4u);
    EXPECT_GT(signedArea(poly.vertices), 0.0);  // stored counter-clockwise
}

TEST(WorldText, EmbeddedWithSemicolonsAndComments)
{
    const World w = World::fromString("box 0 0 1 1 ; circle 3 3 0.5 # a disc\n# only a comment\n\npolygon 0 0 1 0 0 1");
    EXPECT_EQ(w.obstacles().size(), 3u);
    EXPECT_FALSE(w.bounds().has_value());
}

TEST(WorldText, ErrorsNameSourceLineAndValue)
{
    EXPECT_TRUE(contains(messageOf<GeometryError>([] { World::fromString("box 0 0 1", {}, "w.world"); }),
                         "w.world:1"));
    const std::string bad = messageOf<GeometryError>([] { World::fromString("circle 0 0 1\nbox 0 0 x 1", {}, "w"); });
    EXPECT_TRUE(contains(bad, "w:2")) << bad;
    EXPECT_TRUE(contains(bad, "'x'")) << bad;
    EXPECT_TRUE(contains(messageOf<GeometryError>([] { World::fromString("circle 0 0 nan"); }), "non-finite"));
    EXPECT_TRUE(contains(messageOf<GeometryError>([] { World::fromString("circle 0 0 inf"); }), "non-finite"));
    EXPECT_TRUE(contains(messageOf<GeometryError>([] { World::fromString("circle 0 0 -1"); }), "positive"));
    EXPECT_TRUE(contains(messageOf<GeometryError>([] { World::fromString("sphere 0 0 1"); }), "unknown primitive"));
    EXPECT_TRUE(contains(messageOf<GeometryError>([] { World::fromString("bounds 0 0 -1 1"); }), "min < max"));
    EXPECT_TRUE(contains(messageOf<GeometryError>([] { World::fromString("polygon 0 0 1 1 2 2"); }), "degenerate"));
}

TEST(WorldText, NonConvexPolygonRejected)
{
    const std::string file = dataDir() + "/nonconvex.world";
    const std::string msg = messageOf<GeometryError>([&] { World::fromFile(file); });
    EXPECT_TRUE(contains(msg, "not convex")) << msg;
    EXPECT_TRUE(contains(msg, "nonconvex.world:2")) << msg;
    // a pentagram turns left at every vertex but winds twice
    std::vector<Vec2> star;
    for (int k = 0; k < 5; ++k)
        star.push_back({std::cos(4.0 * kPi * k / 5.0), std::sin(4.0 * kPi * k / 5.0)});
    EXPECT_TRUE(contains(messageOf<GeometryError>([&] { World().addPolygon(star); }), "not convex"));
    EXPECT_TRUE(contains(messageOf<GeometryError>([&] { Footprint::polygon({{0, 0}, {2, 0}, {1, 0.2}, {2, 1}, {0, 1}}); }),
                         "not convex"));
}

TEST(Polygon, CollinearAndRepeatedVerticesAreRemovedClockwiseIsReversed)
{
    const auto p = makeConvexPolygon({{0, 0}, {0, 1}, {0, 2}, {2, 2}, {2, 2}, {2, 0}, {1, 0}, {0, 0}}, "t");
    ASSERT_EQ(p.size(), 4u);
    EXPECT_NEAR(signedArea(p), 4.0, 1e-15);
    const auto h = convexHull({{0, 0}, {1, 0}, {2, 0}, {1, 1}, {1, 0.5}, {0, 0}});
    ASSERT_EQ(h.size(), 3u);
}

TEST(Footprint, BoxWithRearAxleReference)
{
    // a 4.5 m × 1.8 m car whose centre is 1.2 m ahead of the rear axle
    const Footprint f = Footprint::box(4.5, 1.8, 1.2);
    ASSERT_EQ(f.parts().size(), 1u);
    const auto &v = f.parts()[0].vertices;
    EXPECT_DOUBLE_EQ(v[0].x, -1.05);
    EXPECT_DOUBLE_EQ(v[1].x, 3.45);
    EXPECT_DOUBLE_EQ(v[2].y, 0.9);
    EXPECT_DOUBLE_EQ(f.radius(), std::hypot(3.45, 0.9));
    EXPECT_TRUE(contains(messageOf<GeometryError>([] { Footprint::box(0.0, 1.0); }), "degenerate"));
    EXPECT_TRUE(contains(messageOf<GeometryError>([] { Footprint::box(1.0, NAN); }), "not finite"));
    EXPECT_TRUE(contains(messageOf<GeometryError>([] { Footprint::box(1.0, 1.0, INFINITY); }), "not finite"));
    EXPECT_TRUE(contains(messageOf<GeometryError>([] { Footprint::polygon({{0, 0}, {1, 1}, {2, 2}}); }),
                         "degenerate"));
    const Footprint s = Footprint::fromString("box 2 1 0.5");
    EXPECT_DOUBLE_EQ(s.parts()[0].vertices[1].x, 1.5);
    EXPECT_TRUE(contains(messageOf<GeometryError>([] { Footprint::fromString("disc 1"); }), "unknown kind"));
}

TEST(Resources, SearchOrderAndMessages)
{
    // the config folder first, then the explicit list, then KINOSTEER_RESOURCE_PATH
    const ResourceResolver r(dataDir(), {"/nonexistent-dir"});
    EXPECT_EQ(r.resolve("cluttered.world"), dataDir() + "/cluttered.world");
    const auto path = r.searchPath();
    ASSERT_GE(path.size(), 2u);
    EXPECT_EQ(path[0], dataDir());
    EXPECT_EQ(path[1], "/nonexistent-dir");
    const std::string msg = messageOf<ResourceNotFoundError>([&] { r.resolve("missing_robot.dae"); });
    EXPECT_TRUE(contains(msg, "missing_robot.dae")) << msg;
    EXPECT_TRUE(contains(msg, dataDir())) << msg;
    EXPECT_TRUE(contains(msg, "/nonexistent-dir")) << msg;
    // resources of the environment path (colon-separated, empty entries skipped) are found by name
    const char *old = std::getenv(ResourceResolver::kEnvironmentVariable);
    const std::string saved = old ? old : "";
    setenv(ResourceResolver::kEnvironmentVariable, ("/nonexistent-env::" + dataDir()).c_str(), 1);
    EXPECT_EQ(ResourceResolver().resolve("cluttered.world"), dataDir() + "/cluttered.world");
    EXPECT_EQ(ResourceResolver("/nonexistent-base").searchPath().back(), dataDir());
    if (old)
        setenv(ResourceResolver::kEnvironmentVariable, saved.c_str(), 1);
    else
        unsetenv(ResourceResolver::kEnvironmentVariable);
    EXPECT_THROW(r.resolve(""), std::invalid_argument);
    // OMPL.app's names inside its resource tree ("2D/…") are served by file name from a folder
    // that holds the files themselves, after the name as given.
    EXPECT_EQ(r.resolve("2D/cluttered.world"), dataDir() + "/cluttered.world");
    EXPECT_TRUE(contains(messageOf<ResourceNotFoundError>([&] { r.resolve("2D/missing_robot.dae"); }),
                         "2D/missing_robot.dae"));
}

TEST(Meshes, MissingUnreadableAndEmptyMeshesNameThePath)
{
    const std::string missing = dataDir() + "/does_not_exist.dae";
    std::string msg = messageOf<ResourceNotFoundError>([&] { World().addMesh(missing); });
    EXPECT_TRUE(contains(msg, missing)) << msg;
    msg = messageOf<ResourceNotFoundError>([&] { Footprint::fromMesh(missing); });
    EXPECT_TRUE(contains(msg, missing)) << msg;
    // a directory is not a readable mesh
    msg = messageOf<ResourceNotFoundError>([&] { importMesh(dataDir()); });
    EXPECT_TRUE(contains(msg, dataDir())) << msg;
    const std::string garbage = dataDir() + "/garbage.dae";
    msg = messageOf<GeometryError>([&] { World().addMesh(garbage); });
    EXPECT_TRUE(contains(msg, garbage)) << msg;
    const std::string empty = dataDir() + "/no_triangles.obj";
    msg = messageOf<GeometryError>([&] { World().addMesh(empty); });
    EXPECT_TRUE(contains(msg, empty)) << msg;
    // a mesh of vertical faces only has no area in the plane
    const std::string vertical = dataDir() + "/vertical_only.stl";
    msg = messageOf<GeometryError>([&] { World().addMesh(vertical); });
    EXPECT_TRUE(contains(msg, "no triangle with area")) << msg;
    msg = messageOf<GeometryError>([&] { Footprint::fromMesh(vertical); });
    EXPECT_TRUE(contains(msg, "degenerate")) << msg;
    // a missing mesh named inside a world file names the world file, its line and the mesh
    msg = messageOf<ResourceNotFoundError>([] { World::fromString("mesh nothing_here.stl", {}, "inline"); });
    EXPECT_TRUE(contains(msg, "inline:1")) << msg;
    EXPECT_TRUE(contains(msg, "nothing_here.stl")) << msg;
}

TEST(OmplApp, RobotMeshesArePlacedAsOmplAppPlacesThem)
{
    // OMPL.app subtracts the vertex mean (z = 0) from the robot and uses the x–y projection.
    const std::string dir = omplappDir();
    const MeshData car2 = importMesh(dir + "/car2_planar_robot.dae");
    const Point3 c = car2.vertexMean();
    EXPECT_NEAR(c[0], 0.01, 1e-5);
    EXPECT_NEAR(c[1], -0.15, 1e-5);
    const Footprint f2 = Footprint::fromMesh(dir + "/car2_planar_robot.dae");
    ASSERT_EQ(f2.parts().size(), 1u);
    double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
    for (const Vec2 &v : f2.parts()[0].vertices)
    {
        xmin = std::min(xmin, v.x);
        xmax = std::max(xmax, v.x);
        ymin = std::min(ymin, v.y);
        ymax = std::max(ymax, v.y);
    }
    // car2 spans x ∈ [−1.99, 2.01], y ∈ [−2, 2] in the file; centred: [−2, 2] × [−1.85, 2.15]
    EXPECT_NEAR(xmin, -2.0, 1e-5);
    EXPECT_NEAR(xmax, 2.0, 1e-5);
    EXPECT_NEAR(ymin, -1.85, 1e-5);
    EXPECT_NEAR(ymax, 2.15, 1e-5);
    const Footprint f1 = Footprint::fromMesh(dir + "/car1_planar_robot.dae");
    EXPECT_EQ(f1.parts()[0].vertices.size(), 4u);  // car1 is a 5 × 2.5 rectangle
    EXPECT_NEAR(f1.radius(), std::hypot(2.5, 1.25), 1e-5);
    // the triangle mode covers the same area as the hull for this convex robot
    const Footprint t1 = Footprint::fromMesh(dir + "/car1_planar_robot.dae", Footprint::MeshMode::Triangles);
    double area = 0.0;
    for (const auto &p : t1.parts())
        area += signedArea(p.vertices);
    EXPECT_GT(area, 5.0 * 2.5 - 1e-6);  // top and bottom faces both count: ≥ the rectangle
}

TEST(OmplApp, MazeAndBugTrapLoadAndTheirStartAndGoalAreValid)
{
    const std::string dir = omplappDir();
    for (const char *name : {"Maze_planar.cfg", "Maze_kcar.cfg", "BugTrap_planar.cfg", "BugTrap_dcar.cfg",
                             "RandomPolygons_planar.cfg"})
    {
        SCOPED_TRACE(name);
        const PlanarProblem p = readPlanarProblem(dir + "/" + name);
        ASSERT_TRUE(p.bounds.has_value());
        EXPECT_EQ(p.bounds->xmin, -55.0);
        const ResourceResolver r = p.resolver();
        const World w = loadWorld(p, r);
        EXPECT_GT(w.obstacles().size(), 50u);
        const auto ext = w.extent();
        ASSERT_TRUE(ext.has_value());
        EXPECT_NEAR(ext->xmin, -55.0, 0.02);  // the outer walls sit on the volume
        EXPECT_NEAR(ext->xmax, 55.0, 0.02);
        const Footprint f = loadFootprint(p, r);
        const CollisionChecker checker(w, f);
        EXPECT_TRUE(checker.isValid(p.start));
        EXPECT_TRUE(checker.isValid(p.goal));
        EXPECT_GT(checker.clearance(p.start), 0.0);
        EXPECT_GT(checker.clearance(p.goal), 0.0);
        // and the states are not trivially valid: moved onto a wall they are not
        bool someInvalid = false;
        for (double x = -50.0; x <= 50.0 && !someInvalid; x += 0.5)
            someInvalid = !checker.isValid(Pose2{x, p.start.y, 0.0});
        EXPECT_TRUE(someInvalid);
    }
}

TEST(Config, EmbeddedWorldAndFootprint)
{
    const PlanarProblem p = readPlanarProblem(dataDir() + "/embedded.cfg");
    EXPECT_EQ(p.name, "embedded");
    const World w = loadWorld(p, p.resolver());
    EXPECT_EQ(w.obstacles().size(), 3u);
    ASSERT_TRUE(w.bounds().has_value());
    EXPECT_EQ(w.bounds()->ymin, -5.0);
    const Footprint f = loadFootprint(p, p.resolver());
    const CollisionChecker checker(w, f);
    EXPECT_TRUE(checker.isValid(p.start));
    EXPECT_TRUE(checker.isValid(p.goal));
    EXPECT_FALSE(checker.isValid(Pose2{0.0, 0.0, 0.0}));
    // bad numbers name the file, the line and the key (the harness's one ini parser reads configs)
    const std::string msg = messageOf<ConfigError>(
        [] { readPlanarProblem(IniConfig::parse("[problem]\nstart.x = 1\nstart.y = abc\n", "c.cfg")); });
    EXPECT_TRUE(contains(msg, "c.cfg:3")) << msg;
    EXPECT_TRUE(contains(msg, "start.y")) << msg;
    EXPECT_THROW(readPlanarProblem(IniConfig::parse("[problem]\nstart.x=1\nstart.y=1\nstart.theta=nan\n", "c")),
                 ConfigError);
    // a missing start or goal key is named too
    const std::string missing = messageOf<ConfigError>(
        [] { readPlanarProblem(IniConfig::parse("[problem]\nstart.x=1\nstart.y=1\n", "m.cfg")); });
    EXPECT_TRUE(contains(missing, "m.cfg")) << missing;
    EXPECT_TRUE(contains(missing, "start.theta")) << missing;
    EXPECT_THROW(readPlanarProblem(dataDir() + "/missing.cfg"), ResourceNotFoundError);
}

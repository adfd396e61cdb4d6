// SPDX-License-Identifier: BSD-3-Clause
// The FCL adapter: the one file of Kinosteer that includes FCL headers.
#include "kinosteer/collision/CollisionChecker.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinosteer::collision
{
    namespace
    {
        using Geometry = fcl::CollisionGeometryd;
        using GeometryPtr = std::shared_ptr<Geometry>;

        /// Planar pose (x, y, yaw) as an FCL transform: yaw about z, z = 0.
        fcl::Transform3d planarTransform(double x, double y, double yaw)
        {
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            tf.translation() = Eigen::Vector3d(x, y, 0.0);
            return tf;
        }

        /// A vertical prism over a convex CCW polygon, z ∈ [−h, h].
        GeometryPtr makePrism(const std::vector<Vec2> &poly, double h)
        {
            const int n = static_cast<int>(poly.size());
            auto verts = std::make_shared<std::vector<fcl::Vector3d>>();
            for (const Vec2 &p : poly)
                verts->emplace_back(p.x, p.y, -h);
            for (const Vec2 &p : poly)
                verts->emplace_back(p.x, p.y, h);
            auto faces = std::make_shared<std::vector<int>>();
            faces->push_back(n);  // bottom, clockwise seen from above (outward normal −z)
            for (int i = n - 1; i >= 0; --i)
                faces->push_back(i);
            faces->push_back(n);  // top
            for (int i = 0; i < n; ++i)
                faces->push_back(n + i);
            for (int i = 0; i < n; ++i)
            {
                const int j = (i + 1) % n;
                faces->insert(faces->end(), {4, i, j, n + j, n + i});
            }
            return std::make_shared<fcl::Convexd>(verts, n + 2, faces);
        }

        /// True when a CCW 4-gon is a rectangle (to use FCL's exact box shape for it).
        bool isRectangle(const std::vector<Vec2> &v, Vec2 &center, double &halfLength, double &halfWidth, double &yaw)
        {
            if (v.size() != 4)
                return false;
            const Vec2 e0 = v[1] - v[0], e1 = v[2] - v[1], e2 = v[3] - v[2], e3 = v[0] - v[3];
            const double l0 = norm(e0), l1 = norm(e1);
            const double tol = 1e-12 * (l0 + l1);
            if (std::fabs(dot(e0, e1)) > tol * (l0 + l1) || norm(e0 + e2) > tol || norm(e1 + e3) > tol)
                return false;
            center = 0.25 * (v[0] + v[1] + v[2] + v[3]);
            halfLength = 0.5 * l0;
            halfWidth = 0.5 * l1;
            yaw = std::atan2(e0.y, e0.x);
            return true;
        }

        /// One robot part: its geometry and its placement in the robot frame.
        struct PartShape
        {
            GeometryPtr geometry;
            fcl::Transform3d inRobot;
        };

        /// The robot objects of one query (each thread uses its own while querying).
        struct RobotQuery
        {
            std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
            // the axis-aligned query box of swept-region queries (resized per query)
            std::shared_ptr<fcl::Boxd> sweepBox;
            std::unique_ptr<fcl::CollisionObjectd> sweepObject;
        };

        /// What a broadphase query needs to test pairs: the world's planar shapes, the robot
        /// part being queried (in world coordinates) and the narrow phase.
        struct QueryContext
        {
            const World *world{nullptr};
            const std::vector<Vec2> *part{nullptr};
            NarrowPhase narrow{NarrowPhase::Exact};
        };

        std::size_t obstacleIndex(const fcl::CollisionObjectd *o1, const fcl::CollisionObjectd *o2)
        {
            const void *u = o1->getUserData() != nullptr ? o1->getUserData() : o2->getUserData();
            return reinterpret_cast<std::uintptr_t>(u) - 1;
        }

        /// Exact planar signed distance of the queried part and one obstacle.
        double exactPair(const QueryContext &q, std::size_t idx)
        {
            const Obstacle &o = q.world->obstacles()[idx];
            return o.kind == Obstacle::Kind::Circle ? signedDistance(*q.part, o.center, o.radius)
                                                    : signedDistance(*q.part, o.vertices);
        }

        struct CollideData
        {
            QueryContext ctx;
            fcl::CollisionRequestd request;
            bool collision{false};
        };

        bool collideCallback(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *cdata)
        {
            auto *d = static_cast<CollideData *>(cdata);
            if (d->collision)
                return true;
            if (d->ctx.narrow == NarrowPhase::Exact)
            {
                const std::size_t idx = obstacleIndex(o1, o2);
                const Obstacle &o = d->ctx.world->obstacles()[idx];
                d->collision = o.kind == Obstacle::Kind::Circle
                                   ? penetrationDepth(*d->ctx.part, o.center, o.radius) > 0.0
                                   : overlaps(*d->ctx.part, o.vertices);
            }
            else
            {
                fcl::CollisionResultd result;
                fcl::collide(o1, o2, d->request, result);
                d->collision = result.isCollision();
            }
            return d->collision;
        }

        /// The smallest positive double: the broadphase descends into AABBs closer than the
        /// current minimum, so an overlap must not report 0 or other overlapping obstacles
        /// (AABB distance 0) would be skipped.
        constexpr double kTinyPositive = std::numeric_limits<double>::min();

        struct DistanceData
        {
            QueryContext ctx;
            fcl::DistanceRequestd request;
            double minDistance{std::numeric_limits<double>::infinity()};
        };

        bool distanceCallback(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *cdata, double &dist)
        {
            auto *d = static_cast<DistanceData *>(cdata);
            const std::size_t idx = obstacleIndex(o1, o2);
            double pair = 0.0;
            if (d->ctx.narrow == NarrowPhase::Exact)
                pair = exactPair(d->ctx, idx);
            else
            {
                fcl::DistanceResultd result;
                fcl::distance(o1, o2, d->request, result);
                // GJK reports an overlap (or a touch below its tolerance) as −1: use the exact depth.
                pair = result.min_distance > 0.0
                           ? (1.0 - kGjkRelativeTolerance) * result.min_distance - kGjkMargin + kDistanceMargin
                           : std::min(0.0, exactPair(d->ctx, idx));
            }
            d->minDistance = std::min(d->minDistance, pair);
            dist = std::max(d->minDistance, kTinyPositive);
            return false;
        }
        /// A swept-region query: the footprint parts (robot frame), the points of their swept
        /// hulls (world; the hulls themselves are built at the first candidate obstacle) and
        /// the motion; the verdict so far.
        struct SweepData
        {
            const World *world{nullptr};
            const std::vector<Footprint::Part> *parts{nullptr};
            const std::vector<std::vector<Vec2>> *points{nullptr};  // sweptPoints of each part
            std::vector<std::vector<Vec2>> hulls;                   // their hulls, built on first need
            const RigidSweep2 *motion{nullptr};
            double margin{0.0};
            bool exactArcs{true};
            SweepVerdict verdict{SweepVerdict::Clear};
        };

        bool sweepCallback(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *cdata)
        {
            auto *d = static_cast<SweepData *>(cdata);
            const Obstacle &o = d->world->obstacles()[obstacleIndex(o1, o2)];
            if (d->hulls.empty())
                for (const auto &p : *d->points)
                    d->hulls.push_back(convexHull(p));
            for (std::size_t i = 0; i < d->parts->size(); ++i)
            {
                const auto &body = (*d->parts)[i].vertices;
                const auto &hull = d->hulls[i];
                const SweepVerdict v =
                    o.kind == Obstacle::Kind::Circle
                        ? sweptVerdict(body, hull, *d->motion, o.center, o.radius, d->margin, kDistanceMargin,
                                       d->exactArcs)
                        : sweptVerdict(body, hull, *d->motion, o.vertices, d->margin, kDistanceMargin, d->exactArcs);
                if (v != SweepVerdict::Clear)
                {
                    d->verdict = v;  // Blocked is final; Unknown is left to the caller's fallback
                    return true;
                }
            }
            return false;
        }
    }  // namespace

    struct CollisionChecker::Impl
    {
        World world;
        Footprint footprint;
        std::optional<Bounds2> bounds;
        std::vector<Vec2> boundsPoints;  // footprint vertices and the reference point
        std::vector<PartShape> parts;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacleObjects;
        fcl::DynamicAABBTreeCollisionManagerd manager;

        std::mutex poolMutex;
        std::vector<std::unique_ptr<RobotQuery>> pool;

        NarrowPhase narrow;

        Impl(World w, Footprint f, std::optional<Bounds2> b, NarrowPhase n)
          : world(std::move(w)), footprint(std::move(f)), bounds(std::move(b)), narrow(n)
        {
            if (bounds)
                requireValid(*bounds, "CollisionChecker");
            boundsPoints = footprint.allVertices();
            boundsPoints.push_back({0.0, 0.0});
            buildRobot();
            buildWorld();
        }

        void buildRobot()
        {
            for (const auto &part : footprint.parts())
            {
                PartShape s;
                Vec2 c;
                double hl = 0.0, hw = 0.0, yaw = 0.0;
                if (part.isBox)
                {
                    s.geometry = std::make_shared<fcl::Boxd>(2.0 * part.halfLength, 2.0 * part.halfWidth,
                                                             2.0 * kRobotHalfHeight);
                    s.inRobot = planarTransform(part.boxCenter.x, part.boxCenter.y, 0.0);
                }
                else if (isRectangle(part.vertices, c, hl, hw, yaw))
                {
                    s.geometry = std::make_shared<fcl::Boxd>(2.0 * hl, 2.0 * hw, 2.0 * kRobotHalfHeight);
                    s.inRobot = planarTransform(c.x, c.y, yaw);
                }
                else
                {
                    s.geometry = makePrism(part.vertices, kRobotHalfHeight);
                    s.inRobot = fcl::Transform3d::Identity();
                }
                s.geometry->computeLocalAABB();
                parts.push_back(std::move(s));
            }
        }

        void add(GeometryPtr g, const fcl::Transform3d &tf, std::size_t obstacleIndex)
        {
            g->computeLocalAABB();
            auto obj = std::make_unique<fcl::CollisionObjectd>(g, tf);
            obj->computeAABB();
            obj->setUserData(reinterpret_cast<void *>(static_cast<std::uintptr_t>(obstacleIndex + 1)));
            obstacleObjects.push_back(std::move(obj));
        }

        void buildWorld()
        {
            const auto &obs = world.obstacles();
            for (std::size_t i = 0; i < obs.size(); ++i)
            {
                const Obstacle &o = obs[i];
                switch (o.kind)
                {
                    case Obstacle::Kind::Box:
                        add(std::make_shared<fcl::Boxd>(o.length, o.width, 2.0 * kObstacleHalfHeight),
                            planarTransform(o.center.x, o.center.y, o.yaw), i);
                        break;
                    case Obstacle::Kind::Circle:
                        add(std::make_shared<fcl::Cylinderd>(o.radius, 2.0 * kObstacleHalfHeight),
                            planarTransform(o.center.x, o.center.y, 0.0), i);
                        break;
                    case Obstacle::Kind::Polygon:
                    {
                        // FCL 0.7 has no distance function for TriangleP, so polygons and mesh
                        // triangles are prisms (rectangles use the exact box shape).
                        Vec2 c;
                        double hl = 0.0, hw = 0.0, yaw = 0.0;
                        if (isRectangle(o.vertices, c, hl, hw, yaw))
                            add(std::make_shared<fcl::Boxd>(2.0 * hl, 2.0 * hw, 2.0 * kObstacleHalfHeight),
                                planarTransform(c.x, c.y, yaw), i);
                        else
                            add(makePrism(o.vertices, kObstacleHalfHeight), fcl::Transform3d::Identity(), i);
                        break;
                    }
                }
            }
            std::vector<fcl::CollisionObjectd *> raw;
            for (auto &o : obstacleObjects)
                raw.push_back(o.get());
            if (!raw.empty())
                manager.registerObjects(raw);
            manager.setup();
        }

        std::unique_ptr<RobotQuery> acquire()
        {
            {
                std::lock_guard<std::mutex> lock(poolMutex);
                if (!pool.empty())
                {
                    auto q = std::move(pool.back());
                    pool.pop_back();
                    return q;
                }
            }
            // Each query object gets its own geometry copy: FCL's CollisionObject constructor
            // writes the geometry's local AABB, which must not be shared between threads.
            auto q = std::make_unique<RobotQuery>();
            for (const auto &p : parts)
            {
                GeometryPtr g;
                if (auto *box = dynamic_cast<const fcl::Boxd *>(p.geometry.get()))
                    g = std::make_shared<fcl::Boxd>(*box);
                else
                    g = std::make_shared<fcl::Convexd>(*static_cast<const fcl::Convexd *>(p.geometry.get()));
                q->objects.push_back(std::make_unique<fcl::CollisionObjectd>(g, fcl::Transform3d::Identity()));
            }
            q->sweepBox = std::make_shared<fcl::Boxd>(1.0, 1.0, 2.0 * kRobotHalfHeight);
            q->sweepBox->computeLocalAABB();
            q->sweepObject = std::make_unique<fcl::CollisionObjectd>(q->sweepBox, fcl::Transform3d::Identity());
            return q;
        }

        void release(std::unique_ptr<RobotQuery> q)
        {
            std::lock_guard<std::mutex> lock(poolMutex);
            pool.push_back(std::move(q));
        }

        /// Places the robot objects of @p q at @p pose (transform, then AABB: FCL 0.7 does
        /// not update the AABB in setTransform()).
        void place(RobotQuery &q, const Pose2 &pose) const
        {
            const fcl::Transform3d robot = planarTransform(pose.x, pose.y, pose.theta);
            for (std::size_t i = 0; i < parts.size(); ++i)
            {
                q.objects[i]->setTransform(robot * parts[i].inRobot);
                q.objects[i]->computeAABB();
            }
        }

        /// RAII borrow of a pooled query.
        struct Borrow
        {
            Impl &impl;
            std::unique_ptr<RobotQuery> q;
            explicit Borrow(Impl &i) : impl(i), q(i.acquire()) {}
            ~Borrow() { impl.release(std::move(q)); }
        };

        /// The footprint parts at @p pose in world coordinates.
        std::vector<std::vector<Vec2>> placedParts(const Pose2 &pose) const
        {
            std::vector<std::vector<Vec2>> out;
            out.reserve(footprint.parts().size());
            for (const auto &part : footprint.parts())
            {
                std::vector<Vec2> w;
                w.reserve(part.vertices.size());
                for (const Vec2 &v : part.vertices)
                    w.push_back(transformPoint(pose, v));
                out.push_back(std::move(w));
            }
            return out;
        }

        bool overlaps(const Pose2 &pose)
        {
            if (obstacleObjects.empty())
                return false;
            Borrow b(*this);
            place(*b.q, pose);
            const auto placed = placedParts(pose);
            CollideData data;
            data.ctx = {&world, nullptr, narrow};
            data.request.gjk_solver_type = fcl::GST_INDEP;
            data.request.num_max_contacts = 1;
            for (std::size_t i = 0; i < b.q->objects.size(); ++i)
            {
                data.ctx.part = &placed[i];
                manager.collide(b.q->objects[i].get(), &data, collideCallback);
                if (data.collision)
                    return true;
            }
            return false;
        }

        double obstacleDistance(const Pose2 &pose)
        {
            if (obstacleObjects.empty())
                return std::numeric_limits<double>::infinity();
            Borrow b(*this);
            place(*b.q, pose);
            const auto placed = placedParts(pose);
            DistanceData data;
            data.ctx = {&world, nullptr, narrow};
            data.request.gjk_solver_type = fcl::GST_INDEP;
            data.request.distance_tolerance = kGjkRelativeTolerance;
            for (std::size_t i = 0; i < b.q->objects.size(); ++i)
            {
                data.ctx.part = &placed[i];
                manager.distance(b.q->objects[i].get(), &data, distanceCallback);
            }
            return data.minDistance - kDistanceMargin;
        }

        SweepVerdict sweep(const RigidSweep2 &m, double margin, bool exactArcs)
        {
            constexpr double inf = std::numeric_limits<double>::infinity();
            auto boxOf = [](const std::vector<Vec2> &pts, Bounds2 box) {
                for (const Vec2 &p : pts)
                    box = {std::min(box.xmin, p.x), std::min(box.ymin, p.y), std::max(box.xmax, p.x),
                           std::max(box.ymax, p.y)};
                return box;
            };
            auto inside = [&](const Bounds2 &box) {
                return std::min({box.xmin - bounds->xmin, bounds->xmax - box.xmax, box.ymin - bounds->ymin,
                                 bounds->ymax - box.ymax}) >= margin;
            };
            const auto &fp = footprint.parts();
            // the points whose hulls contain the parts' sweeps; the hulls are built only when
            // the broadphase reports a candidate
            std::vector<std::vector<Vec2>> partPoints(fp.size());
            Bounds2 box{inf, inf, -inf, -inf};
            for (std::size_t i = 0; i < fp.size(); ++i)
            {
                sweptPoints(fp[i].vertices, m, partPoints[i]);
                box = boxOf(partPoints[i], box);
            }
            std::vector<Vec2> pts;
            if (bounds)
            {
                // the hulls' box (and the reference point's) first; the exact box of the
                // vertex paths only when that comes near the bounds
                pts.clear();
                sweptPoints(std::vector<Vec2>{{0.0, 0.0}}, m, pts);
                if (!inside(boxOf(pts, box)))
                {
                    bool exactBox = true;
                    if (!inside(sweptBox(boundsPoints, m, &exactBox)))
                        return exactBox ? SweepVerdict::Blocked : SweepVerdict::Unknown;
                }
            }
            if (obstacleObjects.empty())
                return SweepVerdict::Clear;
            // The broadphase box: the box of the hulls' points, inflated by the margin (and a
            // little more, so that a pair at distance margin + kDistanceMargin is seen).
            const double grow = margin + 2.0 * kDistanceMargin;
            Borrow b(*this);
            RobotQuery &q = *b.q;
            q.sweepBox->side = fcl::Vector3d(box.xmax - box.xmin + 2.0 * grow, box.ymax - box.ymin + 2.0 * grow,
                                             2.0 * kRobotHalfHeight);
            q.sweepBox->computeLocalAABB();
            q.sweepObject->setTransform(
                planarTransform(0.5 * (box.xmin + box.xmax), 0.5 * (box.ymin + box.ymax), 0.0));
            q.sweepObject->computeAABB();
            SweepData data;
            data.world = &world;
            data.parts = &fp;
            data.points = &partPoints;
            data.motion = &m;
            data.margin = margin;
            data.exactArcs = exactArcs;
            manager.collide(q.sweepObject.get(), &data, sweepCallback);
            return data.verdict;
        }

        double boundsClearance(const Pose2 &pose) const
        {
            if (!bounds)
                return std::numeric_limits<double>::infinity();
            double c = std::numeric_limits<double>::infinity();
            for (const Vec2 &v : boundsPoints)
            {
                const Vec2 p = transformPoint(pose, v);
                c = std::min({c, p.x - bounds->xmin, bounds->xmax - p.x, p.y - bounds->ymin, bounds->ymax - p.y});
            }
            return c;
        }
    };

    CollisionChecker::CollisionChecker(World world, Footprint footprint, std::optional<Bounds2> bounds,
                                       NarrowPhase narrowPhase)
      : impl_(std::make_unique<Impl>(std::move(world), std::move(footprint), std::move(bounds), narrowPhase))
    {
    }

    CollisionChecker::CollisionChecker(World world, Footprint footprint)
      : CollisionChecker(world, std::move(footprint), world.bounds())
    {
    }

    CollisionChecker::~CollisionChecker() = default;

    bool CollisionChecker::isValid(const Pose2 &pose) const
    {
        if (!isFinite(pose))
            return false;
        if (impl_->boundsClearance(pose) < 0.0)
            return false;
        return !impl_->overlaps(pose);
    }

    double CollisionChecker::clearance(const Pose2 &pose) const
    {
        if (!isFinite(pose))
            return -std::numeric_limits<double>::infinity();
        const double b = impl_->boundsClearance(pose);
        return std::min(b, impl_->obstacleDistance(pose));
    }

    double CollisionChecker::obstacleDistance(const Pose2 &pose) const
    {
        if (!isFinite(pose))
            return -std::numeric_limits<double>::infinity();
        return impl_->obstacleDistance(pose);
    }

    double CollisionChecker::boundsClearance(const Pose2 &pose) const
    {
        if (!isFinite(pose))
            return -std::numeric_limits<double>::infinity();
        return impl_->boundsClearance(pose);
    }

    SweepVerdict CollisionChecker::sweep(const RigidSweep2 &motion, double margin, SweepTest test) const
    {
        if (!std::isfinite(margin) || margin < 0.0)
            throw std::invalid_argument("CollisionChecker::sweep: the margin must be finite and ≥ 0, got " +
                                        std::to_string(margin));
        if (!(motion.duration >= 0.0))
            throw std::invalid_argument("CollisionChecker::sweep: the duration must be ≥ 0, got " +
                                        std::to_string(motion.duration));
        if (!isFinite(motion.start) || !std::isfinite(motion.vx) || !std::isfinite(motion.vy) ||
            !std::isfinite(motion.omega) || !std::isfinite(motion.duration) ||
            !std::isfinite(motion.omega * motion.duration))
            return SweepVerdict::Blocked;
        return impl_->sweep(motion, margin, test == SweepTest::Exact);
    }

    const World &CollisionChecker::world() const { return impl_->world; }
    const Footprint &CollisionChecker::footprint() const { return impl_->footprint; }
    const std::optional<Bounds2> &CollisionChecker::bounds() const { return impl_->bounds; }
    NarrowPhase CollisionChecker::narrowPhase() const { return impl_->narrow; }
    std::size_t CollisionChecker::objectCount() const { return impl_->obstacleObjects.size(); }
}  // namespace kinosteer::collision

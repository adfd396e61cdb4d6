// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file WorldFixtures.h
/// Seeded random cluttered worlds kept twice: as a kinosteer World and as the exact
/// reference shapes of Reference2d.h, with the reference validity and signed clearance.

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "Reference2d.h"
#include "kinosteer/collision/Footprint.h"
#include "kinosteer/collision/PathTraversal.h"
#include "kinosteer/collision/World.h"
#include "kinosteer/steering/Angle.h"

namespace kinosteer::test
{
    struct RefWorld
    {
        collision::World world;
        std::vector<ref::Rect> rects;
        std::vector<ref::Disc> discs;
        collision::Bounds2 bounds;
        // bounding circles for culling
        std::vector<ref::P> centres;
        std::vector<double> radii;
        std::vector<bool> isDisc;
        std::vector<std::size_t> index;
    };

    /// @p nRects rectangles (half of them axis-aligned: the case libccd gets wrong) and
    /// @p nDiscs discs in [−half, half]².
    /// Adds a rectangle to both the world and its exact reference.
    inline void addRect(RefWorld &w, const ref::Rect &r)
    {
        w.world.addBox(r.cx, r.cy, 2 * r.hl, 2 * r.hw, r.yaw);
        w.rects.push_back(r);
        w.centres.push_back({r.cx, r.cy});
        w.radii.push_back(std::hypot(r.hl, r.hw));
        w.isDisc.push_back(false);
        w.index.push_back(w.rects.size() - 1);
    }

    /// Adds a disc to both the world and its exact reference.
    inline void addDisc(RefWorld &w, const ref::Disc &d)
    {
        w.world.addCircle(d.cx, d.cy, d.r);
        w.discs.push_back(d);
        w.centres.push_back({d.cx, d.cy});
        w.radii.push_back(d.r);
        w.isDisc.push_back(true);
        w.index.push_back(w.discs.size() - 1);
    }

    inline RefWorld randomWorld(std::mt19937_64 &rng, int nRects, int nDiscs, double half)
    {
        RefWorld w;
        w.bounds = {-half, -half, half, half};
        w.world.setBounds(w.bounds);
        std::uniform_real_distribution<double> pos(-half, half), ext(0.2, 2.5), ang(-kPi, kPi), rad(0.15, 1.5);
        for (int i = 0; i < nRects; ++i)
            addRect(w, ref::Rect{pos(rng), pos(rng), 0.5 * ext(rng), 0.5 * ext(rng), i % 2 == 0 ? 0.0 : ang(rng)});
        for (int i = 0; i < nDiscs; ++i)
            addDisc(w, ref::Disc{pos(rng), pos(rng), rad(rng)});
        return w;
    }

    /// The footprint's parts placed at @p pose, as reference polygons.
    inline std::vector<std::vector<ref::P>> placed(const collision::Footprint &f, const Pose2 &pose)
    {
        std::vector<std::vector<ref::P>> out;
        const double c = std::cos(pose.theta), s = std::sin(pose.theta);
        for (const auto &part : f.parts())
        {
            std::vector<ref::P> poly;
            for (const auto &v : part.vertices)
                poly.push_back({pose.x + c * v.x - s * v.y, pose.y + s * v.x + c * v.y});
            out.push_back(poly);
        }
        return out;
    }

    /// Exact signed clearance of the footprint at @p pose: min of the bounds margin (over
    /// the vertices and the reference point) and the signed distance to every obstacle.
    /// Obstacles farther than @p cull from the footprint's bounding circle are skipped (their
    /// distance is larger than cull).
    inline double refClearance(const RefWorld &w, const collision::Footprint &f, const Pose2 &pose,
                               double cull = std::numeric_limits<double>::infinity())
    {
        double best = std::numeric_limits<double>::infinity();
        const auto parts = placed(f, pose);
        for (const auto &poly : parts)
            for (const auto &p : poly)
                best = std::min({best, p.x - w.bounds.xmin, w.bounds.xmax - p.x, p.y - w.bounds.ymin,
                                 w.bounds.ymax - p.y});
        best = std::min({best, pose.x - w.bounds.xmin, w.bounds.xmax - pose.x, pose.y - w.bounds.ymin,
                         w.bounds.ymax - pose.y});
        const double r = f.radius();
        for (std::size_t i = 0; i < w.centres.size(); ++i)
        {
            const double gap = std::hypot(w.centres[i].x - pose.x, w.centres[i].y - pose.y) - r - w.radii[i];
            if (gap > cull || gap > best)
                continue;
            for (const auto &poly : parts)
            {
                const double d = w.isDisc[i] ? ref::discSigned(poly, w.discs[w.index[i]])
                                             : ref::polySigned(poly, w.rects[w.index[i]].corners());
                best = std::min(best, d);
            }
        }
        return best;
    }

    /// Exact validity: inside the bounds and no overlap (signed clearance > 0).
    inline bool refValid(const RefWorld &w, const collision::Footprint &f, const Pose2 &pose)
    {
        return refClearance(w, f, pose, 0.0) > 0.0;
    }

    /// Ground-truth resolution: 1 mm of motion of the fastest footprint point.
    constexpr double kTruthStep = 1e-3;

    struct Truth
    {
        bool collides{false};
        double firstCollision{0.0};  ///< parameter of the first colliding sample
        double minClearance{INFINITY};
    };

    /// Dense sampling: the parameter step moves no footprint point more than kTruthStep.
    inline Truth denseTruth(const RefWorld &w, const collision::Footprint &f, const collision::PathTraversal &tr,
                            bool full)
    {
        Truth out;
        const double T = tr.duration();
        double t = 0.0;
        while (true)
        {
            const double c = refClearance(w, f, tr.pose(t), full ? INFINITY : 0.0);
            out.minClearance = std::min(out.minClearance, c);
            if (c <= 0.0 && !out.collides)
            {
                out.collides = true;
                out.firstCollision = t;
                if (!full)
                    return out;
            }
            if (t >= T)
                return out;
            const double v = tr.speedBound(t).pointSpeed(f.radius());
            t = std::min(T, t + (v > 0.0 ? kTruthStep / v : T));
        }
    }

    inline Pose2 randomValidPose(std::mt19937_64 &rng, const RefWorld &w, const collision::Footprint &f, double half)
    {
        std::uniform_real_distribution<double> pos(-half, half), ang(-kPi, kPi);
        while (true)
        {
            const Pose2 p{pos(rng), pos(rng), ang(rng)};
            if (refValid(w, f, p))
                return p;
        }
    }
}  // namespace kinosteer::test

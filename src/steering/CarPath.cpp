#include "kinosteer/steering/CarPath.h"

#include "detail/FastMath.h"

#include <cmath>

namespace kinosteer
{
    char segmentLetter(SegmentType type)
    {
        switch (type)
        {
            case SegmentType::Left:
                return 'L';
            case SegmentType::Right:
                return 'R';
            case SegmentType::Straight:
                break;
        }
        return 'S';
    }

    double CarPath::length() const
    {
        double l = 0.0;
        for (std::size_t i = 0; i < count; ++i)
            l += std::fabs(segments[i].length);
        return l;
    }

    double CarPath::forwardLength() const
    {
        double l = 0.0;
        for (std::size_t i = 0; i < count; ++i)
            if (segments[i].length > 0.0)
                l += segments[i].length;
        return l;
    }

    double CarPath::reverseLength() const
    {
        double l = 0.0;
        for (std::size_t i = 0; i < count; ++i)
            if (segments[i].length < 0.0)
                l -= segments[i].length;
        return l;
    }

    int CarPath::cusps() const
    {
        const double empty = kEmptySegment * radius;
        CuspCounter counter;
        for (std::size_t i = 0; i < count; ++i)
            counter.add(segments[i].length, empty);
        return counter.cusps;
    }

    double CarPath::curvature(std::size_t i) const
    {
        switch (segments[i].type)
        {
            case SegmentType::Left:
                return 1.0 / radius;
            case SegmentType::Right:
                return -1.0 / radius;
            case SegmentType::Straight:
                break;
        }
        return 0.0;
    }

    std::string CarPath::word() const
    {
        std::string w;
        const double empty = kEmptySegment * radius;
        for (std::size_t i = 0; i < count; ++i)
        {
            if (std::fabs(segments[i].length) <= empty)
                continue;
            w += segmentLetter(segments[i].type);
            w += segments[i].length < 0.0 ? '-' : '+';
        }
        return w;
    }

    Pose2 poseAlong(const Pose2 &start, const CarPath &path, double s)
    {
        if (!(s > 0.0))
            return start;
        // The heading's cos/sin are carried from segment to segment, so each arc costs one
        // sin/(1 − cos) of its turning angle d instead of two sin/cos (advanceArc): an arc of
        // signed radius r = ±ρ moves the car by r·(c·sin d − s·(1 − cos d), s·sin d + c·(1 − cos d))
        // and rotates (c, s) by d. 1 − cos d is computed without cancellation, so short arcs
        // keep full relative accuracy.
        double x = start.x, y = start.y, theta = start.theta, sn, cs;
        fastSinCos(theta, sn, cs);
        for (std::size_t i = 0; i < path.count; ++i)
        {
            const double l = path.segments[i].length;
            const double al = std::fabs(l);
            const bool last = s < al;
            const double ls = last ? (l < 0.0 ? -s : s) : l;
            const SegmentType type = path.segments[i].type;
            if (type == SegmentType::Straight)
            {
                x += ls * cs;
                y += ls * sn;
            }
            else
            {
                const double r = type == SegmentType::Left ? path.radius : -path.radius;
                const double d = ls / r;
                double sd, od;
                sinOmcAny(d, sd, od);
                const double dc = cs * od + sn * sd;  // cos θ − cos(θ + d)
                const double ds = cs * sd - sn * od;  // sin(θ + d) − sin θ
                x += r * ds;
                y += r * dc;
                theta += d;
                cs -= dc;
                sn += ds;
            }
            if (last)
                return Pose2{x, y, theta};
            s -= al;
        }
        return Pose2{x, y, theta};
    }
}  // namespace kinosteer

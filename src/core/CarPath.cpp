#include "kinosteer/core/CarPath.h"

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
        int n = 0;
        int gear = 0;
        for (std::size_t i = 0; i < count; ++i)
        {
            const double l = segments[i].length;
            if (std::fabs(l) <= empty)
                continue;
            const int g = l > 0.0 ? 1 : -1;
            if (gear != 0 && g != gear)
                ++n;
            gear = g;
        }
        return n;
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
        Pose2 p = start;
        if (!(s > 0.0))
            return p;
        for (std::size_t i = 0; i < path.count; ++i)
        {
            const double l = path.segments[i].length;
            const double al = std::fabs(l);
            if (s < al)
            {
                p = advanceArc(p, path.curvature(i), l < 0.0 ? -s : s);
                return p;
            }
            p = advanceArc(p, path.curvature(i), l);
            s -= al;
        }
        return p;
    }
}  // namespace kinosteer

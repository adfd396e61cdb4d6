// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/steering/CarPath.h"

#include "detail/Pose2Fast.h"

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
        // The frame (the heading's cos/sin) is carried from segment to segment, so each arc
        // costs one sin/(1 − cos) of its turning angle (detail::advanceTwist).
        detail::Frame2 f = detail::frameOf(start);
        const double kappa = 1.0 / path.radius;  // curvature(i) without a division per segment
        for (std::size_t i = 0; i < path.count; ++i)
        {
            const double l = path.segments[i].length;
            const double al = std::fabs(l);
            const bool last = s < al;
            const double ls = last ? (l < 0.0 ? -s : s) : l;
            const SegmentType type = path.segments[i].type;
            const double k = type == SegmentType::Left ? kappa : (type == SegmentType::Right ? -kappa : 0.0);
            detail::advanceTwist(f, ls, 0.0, k * ls);
            if (last)
                return f.pose();
            s -= al;
        }
        return f.pose();
    }
}  // namespace kinosteer

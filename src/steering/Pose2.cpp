// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/steering/Pose2.h"

#include "detail/Pose2Fast.h"

#include <sstream>

namespace kinosteer
{
    double sinc(double h) { return detail::sinc(h); }

    Pose2 advanceArc(const Pose2 &p, double kappa, double s) { return detail::advanceArc(p, kappa, s); }

    Pose2 toLocalFrame(const Pose2 &start, const Pose2 &goal) { return detail::toLocalFrame(start, goal); }

    void requireFinite(const Pose2 &p, const char *what)
    {
        if (!isFinite(p))
            throw std::invalid_argument(std::string(what) + " pose " + toString(p) +
                                        " has a non-finite coordinate");
    }

    std::string toString(const Pose2 &p)
    {
        std::ostringstream os;
        os.precision(17);
        os << '(' << p.x << ", " << p.y << ", " << p.theta << ')';
        return os.str();
    }
}  // namespace kinosteer

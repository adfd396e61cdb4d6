#include "kinosteer/core/Pose2.h"

#include <sstream>

namespace kinosteer
{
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

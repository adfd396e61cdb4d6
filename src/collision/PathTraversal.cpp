// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/collision/PathTraversal.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "detail/Pose2Fast.h"

namespace kinosteer::collision
{
    CarPathTraversal::CarPathTraversal(const Pose2 &start, const CarPath &path)
      : start_(start), path_(path), length_(path.length())
    {
        requireFinite(start, "CarPathTraversal start");
        if (!std::isfinite(length_))
            throw std::invalid_argument("CarPathTraversal: path length is not finite");
        Pose2 p = start;
        cumulative_[0] = 0.0;
        for (std::size_t i = 0; i < path_.count; ++i)
        {
            segmentStart_[i] = p;
            const double l = path_.segments[i].length;
            p = detail::advanceArc(p, path_.curvature(i), l);
            cumulative_[i + 1] = cumulative_[i] + std::fabs(l);
        }
    }

    Pose2 CarPathTraversal::pose(double s) const
    {
        s = std::clamp(s, 0.0, length_);
        for (std::size_t i = 0; i < path_.count; ++i)
        {
            if (s <= cumulative_[i + 1] || i + 1 == path_.count)
            {
                const double l = path_.segments[i].length;
                const double local = std::min(s - cumulative_[i], std::fabs(l));
                return detail::advanceArc(segmentStart_[i], path_.curvature(i), l < 0.0 ? -local : local);
            }
        }
        return start_;
    }

    SpeedBound CarPathTraversal::speedBound(double s) const
    {
        for (std::size_t i = 0; i < path_.count; ++i)
            if (s < cumulative_[i + 1] || i + 1 == path_.count)
                return SpeedBound{1.0, std::fabs(path_.curvature(i)), cumulative_[i + 1]};
        return SpeedBound{0.0, 0.0, length_};
    }

    std::optional<TwistPiece> CarPathTraversal::twistPiece(double s) const
    {
        for (std::size_t i = 0; i < path_.count; ++i)
            if (s < cumulative_[i + 1] || i + 1 == path_.count)
            {
                // parameter = |arc length|: driving in reverse moves backwards and turns by −κ per metre
                const double gear = path_.segments[i].length < 0.0 ? -1.0 : 1.0;
                return TwistPiece{gear, 0.0, gear * path_.curvature(i), cumulative_[i + 1]};
            }
        return TwistPiece{0.0, 0.0, 0.0, length_};
    }

    TwistTraversal::TwistTraversal(const Pose2 &start, double v, double omega, double duration)
      : start_(start), v_(v), omega_(omega), duration_(duration)
    {
        requireFinite(start, "TwistTraversal start");
        if (!std::isfinite(v) || !std::isfinite(omega) || !std::isfinite(duration) || duration < 0.0)
            throw std::invalid_argument("TwistTraversal: v, ω must be finite and the duration finite and ≥ 0 (v = " +
                                        std::to_string(v) + ", ω = " + std::to_string(omega) +
                                        ", duration = " + std::to_string(duration) + ")");
    }

    Pose2 TwistTraversal::pose(double t) const
    {
        t = std::clamp(t, 0.0, duration_);
        return detail::advanceTwist(start_, v_ * t, 0.0, omega_ * t);
    }

    SpeedBound TwistTraversal::speedBound(double) const
    {
        return SpeedBound{std::fabs(v_), std::fabs(omega_), duration_};
    }

    std::optional<TwistPiece> TwistTraversal::twistPiece(double) const
    {
        return TwistPiece{v_, 0.0, omega_, duration_};
    }

    FunctionTraversal::FunctionTraversal(double duration, std::function<Pose2(double)> pose, double linearBound,
                                         double angularBound)
      : duration_(duration), pose_(std::move(pose)), linear_(linearBound), angular_(angularBound)
    {
        if (!std::isfinite(duration) || duration < 0.0)
            throw std::invalid_argument("FunctionTraversal: duration must be finite and ≥ 0, got " +
                                        std::to_string(duration));
        if (!std::isfinite(linearBound) || linearBound < 0.0 || !std::isfinite(angularBound) || angularBound < 0.0)
            throw std::invalid_argument("FunctionTraversal: speed bounds must be finite and ≥ 0 (linear " +
                                        std::to_string(linearBound) + ", angular " + std::to_string(angularBound) +
                                        ")");
        if (!pose_)
            throw std::invalid_argument("FunctionTraversal: empty pose function");
    }

    Pose2 FunctionTraversal::pose(double t) const { return pose_(std::clamp(t, 0.0, duration_)); }

    SpeedBound FunctionTraversal::speedBound(double) const { return SpeedBound{linear_, angular_, duration_}; }
}  // namespace kinosteer::collision

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file OmplCompat.h
/// The one place where Kinosteer's code differs between the OMPL versions it builds against
/// (Debian 12's 1.5.2 and 2.0.x; 1.6 and 1.7 have 1.5's interfaces). Nothing else in the
/// library, its tools or its tests tests `OMPL_MAJOR_VERSION`.
///
/// What differs:
/// - `StatePropagator::steer`: 1.x has `bool steer(from, to, Control *, double &duration)`;
///   2.0 has `double steer(from, to, Control *)` returning the duration, a value below
///   machine epsilon (OMPL's default returns −1) meaning "no control". Kinosteer's
///   propagators derive from StatePropagatorBase, which overrides whichever one the OMPL
///   found declares and forwards it to one version-independent hook; callers use
///   compat::steer().
/// - The reference paths of OMPL's car spaces: 1.x `DubinsStateSpace::dubins()` /
///   `ReedsSheppStateSpace::reedsShepp()` with an array of segment types; 2.0 `getPath()`
///   with a pointer to the types, and a Dubins path of a symmetric space may run from the
///   second state to the first (`reverse_`). compat::dubinsPath() / reedsSheppPath() return
///   both in one form (used to compare with OMPL, e.g. by the tests).

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/config.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>

#include <cstddef>
#include <limits>

/// 1 when OMPL's StatePropagator::steer returns the duration (OMPL ≥ 2.0), else 0.
#if OMPL_MAJOR_VERSION >= 2
#define KINOSTEER_OMPL_STEER_RETURNS_DURATION 1
#else
#define KINOSTEER_OMPL_STEER_RETURNS_DURATION 0
#endif

namespace kinosteer::compat
{
    /// A StatePropagator whose steering is written once, against steerFor(), whatever the
    /// OMPL version's `steer` signature is.
    class StatePropagatorBase : public ompl::control::StatePropagator
    {
    public:
        using ompl::control::StatePropagator::StatePropagator;

        /// The version-independent steering hook: one control in @p result and its
        /// duration in @p duration (> 0); false when there is none (the content of
        /// @p result then means nothing).
        virtual bool steerFor(const ompl::base::State *from, const ompl::base::State *to,
                              ompl::control::Control *result, double &duration) const = 0;

#if KINOSTEER_OMPL_STEER_RETURNS_DURATION
        /// OMPL 2.0's steering: the duration, or −1 when there is no control.
        double steer(const ompl::base::State *from, const ompl::base::State *to,
                     ompl::control::Control *result) const override
        {
            double duration = 0.0;
            return steerFor(from, to, result, duration) ? duration : -1.0;
        }
#else
        /// OMPL 1.x's steering: forwards to steerFor().
        bool steer(const ompl::base::State *from, const ompl::base::State *to, ompl::control::Control *result,
                   double &duration) const override
        {
            return steerFor(from, to, result, duration);
        }
#endif
    };

    /// Calls @p propagator's steering in the form of the OMPL version built against: true
    /// and the duration in @p duration when it produced a control.
    inline bool steer(const ompl::control::StatePropagator &propagator, const ompl::base::State *from,
                      const ompl::base::State *to, ompl::control::Control *result, double &duration)
    {
#if KINOSTEER_OMPL_STEER_RETURNS_DURATION
        duration = propagator.steer(from, to, result);
        return duration >= std::numeric_limits<double>::epsilon();
#else
        return propagator.steer(from, to, result, duration);
#endif
    }

#if OMPL_MAJOR_VERSION >= 2
    /// OMPL's Dubins path type (1.x `DubinsPath`, 2.0 `PathType`).
    using OmplDubinsPathType = ompl::base::DubinsStateSpace::PathType;
    /// OMPL's Reeds–Shepp path type (1.x `ReedsSheppPath`, 2.0 `PathType`).
    using OmplReedsSheppPathType = ompl::base::ReedsSheppStateSpace::PathType;
#else
    using OmplDubinsPathType = ompl::base::DubinsStateSpace::DubinsPath;
    using OmplReedsSheppPathType = ompl::base::ReedsSheppStateSpace::ReedsSheppPath;
#endif

    /// OMPL's own Dubins path object from @p a to @p b (1.x `dubins()`, 2.0 `getPath()`).
    /// Sample it with the `interpolate(from, to, t, firstTime, path, state)` overload, the
    /// one both versions have publicly.
    inline OmplDubinsPathType omplDubins(const ompl::base::DubinsStateSpace &space, const ompl::base::State *a,
                                         const ompl::base::State *b)
    {
#if OMPL_MAJOR_VERSION >= 2
        return space.getPath(a, b);
#else
        return space.dubins(a, b);
#endif
    }

    /// OMPL's own Reeds–Shepp path object from @p a to @p b (1.x `reedsShepp()`, 2.0 `getPath()`).
    inline OmplReedsSheppPathType omplReedsShepp(const ompl::base::ReedsSheppStateSpace &space,
                                                 const ompl::base::State *a, const ompl::base::State *b)
    {
#if OMPL_MAJOR_VERSION >= 2
        return space.getPath(a, b);
#else
        return space.reedsShepp(a, b);
#endif
    }

    /// An OMPL reference path in one form: segment kinds and lengths (in units of the
    /// turning radius, as OMPL stores them).
    struct OmplCarPath
    {
        /// Segment kind: −1 none, 0 left, 1 straight, 2 right.
        int kind[5]{-1, -1, -1, -1, -1};
        double length[5]{0.0, 0.0, 0.0, 0.0, 0.0};
        std::size_t count{0};
        /// True when the path runs from the second state to the first (OMPL 2.0's symmetric
        /// Dubins space takes the shorter direction).
        bool reversed{false};
    };

    /// OMPL's Dubins path from @p a to @p b on @p space.
    inline OmplCarPath dubinsPath(const ompl::base::DubinsStateSpace &space, const ompl::base::State *a,
                                  const ompl::base::State *b)
    {
        using DS = ompl::base::DubinsStateSpace;
        OmplCarPath out;
        const OmplDubinsPathType p = omplDubins(space, a, b);
#if OMPL_MAJOR_VERSION >= 2
        const auto &types = *p.type_;  // a vector of the three kinds
#else
        const auto &types = p.type_;  // an array of the three kinds
#endif
        out.reversed = p.reverse_;
        out.count = 3;
        for (std::size_t i = 0; i < 3; ++i)
        {
            out.kind[i] = types[i] == DS::DUBINS_LEFT ? 0 : types[i] == DS::DUBINS_STRAIGHT ? 1 : 2;
            out.length[i] = p.length_[i];
        }
        return out;
    }

    /// OMPL's Reeds–Shepp path from @p a to @p b on @p space (segment lengths signed:
    /// negative is reverse); RS_NOP segments are dropped.
    inline OmplCarPath reedsSheppPath(const ompl::base::ReedsSheppStateSpace &space, const ompl::base::State *a,
                                      const ompl::base::State *b)
    {
        using RS = ompl::base::ReedsSheppStateSpace;
        const OmplReedsSheppPathType p = omplReedsShepp(space, a, b);
        OmplCarPath out;
        for (std::size_t i = 0; i < 5 && p.type_[i] != RS::RS_NOP; ++i, ++out.count)
        {
            out.kind[i] = p.type_[i] == RS::RS_LEFT ? 0 : p.type_[i] == RS::RS_STRAIGHT ? 1 : 2;
            out.length[i] = p.length_[i];
        }
        return out;
    }
}  // namespace kinosteer::compat

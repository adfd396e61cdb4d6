// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file SystemPlugin.h
/// The interface of a Kinosteer system plugin: a shared module, found by name, that builds
/// one system's OMPL objects from config keys. The benchmark harness loads plugins at run
/// time (Boost.DLL), so adding a system never means editing the harness.
///
/// A plugin is one translation unit:
/// @code
///   #include <kinosteer/plugin/SystemPlugin.h>
///   class MySystem : public kinosteer::plugin::System { ... };
///   KINOSTEER_SYSTEM_PLUGIN(MySystem)
/// @endcode
/// built as a MODULE library named `kinosteer_system_<name>` (see the `kinosteer_add_plugin()`
/// CMake function installed with the package).

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/control/ControlSpace.h>
#include <ompl/control/StatePropagator.h>

#include <boost/config.hpp>

#include <atomic>
#include <charconv>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "kinosteer/collision/CollisionChecker.h"
#include "kinosteer/collision/PathTraversal.h"
#include "kinosteer/plugin/PluginDescriptor.h"
#include "kinosteer/steering/Pose2.h"

namespace kinosteer::plugin
{

    /// Typed read access to the config keys of the [problem] section for a plugin. Every
    /// key read counts as used; errors name the config file, line and key.
    class Keys
    {
    public:
        virtual ~Keys() = default;
        virtual bool has(const std::string &key) const = 0;
        /// @throws std::runtime_error "FILE:LINE: key 'k': 'text' is not a number".
        virtual double number(const std::string &key, double fallback) const = 0;
        virtual std::string string(const std::string &key, const std::string &fallback) const = 0;
        /// Throws std::runtime_error naming the key's location and @p message.
        [[noreturn]] virtual void fail(const std::string &key, const std::string &message) const = 0;
    };

    /// A key a system reads, with its meaning (for `--list-keys` and suggestions).
    struct KeyDoc
    {
        std::string key;
        std::string help;
    };

    /// What a system contributes to a benchmark problem.
    struct SystemSetup
    {
        /// Analytical connections: the state space whose distance() and interpolate() are
        /// the steering function (geometric planners), and a motion validator along it.
        ompl::base::StateSpacePtr steeringSpace;
        std::function<ompl::base::MotionValidatorPtr(const ompl::base::SpaceInformationPtr &)> steeringValidator;
        /// The exact steering curve between two states with bounds on its speeds, for the
        /// continuous (clearance-based) collision check of analytical connections.
        std::function<std::unique_ptr<collision::PathTraversal>(const ompl::base::State *, const ompl::base::State *)>
            traversal;
        /// Sampled connections: the state space of the control planners, its controls, and
        /// a propagator; @p steer asks for one whose canSteer() is true.
        ompl::base::StateSpacePtr controlStateSpace;
        ompl::control::ControlSpacePtr controlSpace;
        std::function<ompl::control::StatePropagatorPtr(ompl::control::SpaceInformation *, bool steer)> propagator;
        /// The exact motion of one propagation step — from a state under a control for a
        /// duration — for the continuous collision check of sampled (and steered)
        /// connections. Empty: only the propagated states themselves are checked. The
        /// traversal must copy what it needs of the state (OMPL propagates in place, so the
        /// state may be overwritten while the traversal is in use); it may refer to the
        /// control, which outlives it.
        std::function<std::unique_ptr<collision::PathTraversal>(const ompl::base::State *,
                                                                const ompl::control::Control *, double)>
            controlTraversal;
        /// Optional: an obstacle-aware steering propagator for the steered control planners
        /// (the cars steer along the cheapest collision-free word instead of the shortest
        /// one). It counts its collision queries into @p queries. Empty: steer() ignores
        /// obstacles and propagation stops at the first invalid step.
        std::function<ompl::control::StatePropagatorPtr(ompl::control::SpaceInformation *,
                                                        std::shared_ptr<const collision::CollisionChecker> checker,
                                                        std::shared_ptr<std::atomic<std::size_t>> queries)>
            avoidingPropagator;
        double propagationStep{0.1};
        unsigned int minControlSteps{1};
        unsigned int maxControlSteps{50};
        /// The workspace pose of a state (SE(2) systems), for path length, drawing and collision.
        std::function<Pose2(const ompl::base::State *)> pose;
        /// Writes a pose into a state of either space (start and goal come as poses).
        std::function<void(ompl::base::State *, const Pose2 &)> setPose;
        /// Whether the steering distance is symmetric (bidirectional planners need it).
        bool symmetric{true};
        /// Whether the system moves along its pose's heading (cars, unicycle): then a path's
        /// cusps (reversals of the motion along the heading) are counted. False for a body
        /// without a driving direction (the rigid body, the double integrator).
        bool drivesAlongHeading{true};
    };

    /// keys.number(@p key, @p fallback), which must be finite and > 0 (else Keys::fail).
    inline double positiveNumber(const Keys &keys, const std::string &key, double fallback)
    {
        const double v = keys.number(key, fallback);
        if (!(v > 0.0) || !std::isfinite(v))
            keys.fail(key, "must be a finite number > 0, got " + std::to_string(v));
        return v;
    }

    /// @p v for a message, locale-free: the shortest text that reads back as @p v, or with
    /// @p digits significant digits when @p digits > 0.
    inline std::string formatKeyNumber(double v, int digits = 0)
    {
        char buf[64];
        const auto r = digits > 0 ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits)
                                  : std::to_chars(buf, buf + sizeof buf, v);
        return std::string(buf, r.ptr);
    }

    /// The ends of the usable range of a parameter, relative to its natural unit: 1e-6 to
    /// 1e6 times it. Outside it a system degenerates at the workspace's scale (a turning
    /// radius of 1e-200 m makes one propagation step's continuous collision check endless).
    inline constexpr double kUsableScaleLow = 1e-6;
    /// See kUsableScaleLow.
    inline constexpr double kUsableScaleHigh = 1e6;

    /// The length scale systems measure their parameters against: the diagonal of the first
    /// two dimensions of @p bounds (the workspace's x and y), in metres.
    /// @throws std::runtime_error (Keys::fail on volume.max.x) unless it is finite and > 0.
    inline double workspaceDiagonal(const Keys &keys, const ompl::base::RealVectorBounds &bounds)
    {
        double d = 0.0;
        if (bounds.low.size() >= 2 && bounds.high.size() >= 2)
            d = std::hypot(bounds.high[0] - bounds.low[0], bounds.high[1] - bounds.low[1]);
        if (!(d > 0.0) || !std::isfinite(d))
            keys.fail("volume.max.x", "gives a workspace diagonal of " + formatKeyNumber(d) +
                                          " m: systems need a finite diagonal > 0 (volume.min.x/y < volume.max.x/y)");
        return d;
    }

    /// keys.number(@p key, @p fallback), which must be finite and in [@p low, @p high]; else
    /// Keys::fail with "= V is outside the usable range [LOW, HIGH] UNITS (WHY)" (a value
    /// ≤ 0 when @p low > 0: "must be a finite number > 0, got V (the usable range …)").
    /// @p units are the units of the value and the range, e.g. "m/s" (empty: none); @p why
    /// says where the range comes from, e.g. "1e-6 to 1e6 times the workspace's diagonal, 28.3 m".
    inline double rangedNumber(const Keys &keys, const std::string &key, double fallback, double low, double high,
                               const std::string &units, const std::string &why)
    {
        const double v = keys.number(key, fallback);
        if (!(v >= low && v <= high) || !std::isfinite(v))
        {
            const std::string range = "usable range [" + formatKeyNumber(low, 3) + ", " + formatKeyNumber(high, 3) +
                                      "]" + (units.empty() ? "" : " " + units) + " (" + why + ")";
            if (low > 0.0 && v <= 0.0)
                keys.fail(key, "must be a finite number > 0, got " + formatKeyNumber(v) + " (the " + range + ")");
            keys.fail(key, "= " + formatKeyNumber(v) + " is outside the " + range);
        }
        return v;
    }

    /// keys.number(@p key, @p fallback) for a parameter whose natural scale is @p unit (the
    /// workspace's diagonal for a length, the diagonal per second for a speed, …): it must be
    /// finite and in [1e-6·unit, 1e6·unit] (kUsableScaleLow, kUsableScaleHigh), else
    /// Keys::fail naming the range, e.g. "= 1e-200 is outside the usable range [2.83e-05,
    /// 2.83e+07] m (1e-6 to 1e6 times the workspace's diagonal, 28.3 m)". @p units are the
    /// units of the value, e.g. "m"; @p unitText says what @p unit is, e.g. "the workspace's
    /// diagonal" (its value and @p units are appended).
    inline double scaledNumber(const Keys &keys, const std::string &key, double fallback, double unit,
                               const std::string &units, const std::string &unitText)
    {
        return rangedNumber(keys, key, fallback, kUsableScaleLow * unit, kUsableScaleHigh * unit, units,
                            "1e-6 to 1e6 times " + unitText + ", " + formatKeyNumber(unit, 3) + " " + units);
    }

    /// keys.number(@p key, @p fallback), which must be a whole number in [@p low, @p high].
    inline unsigned int wholeNumber(const Keys &keys, const std::string &key, double fallback, unsigned int low,
                                    unsigned int high)
    {
        const double v = keys.number(key, fallback);
        if (!(v >= low && v <= high) || v != std::floor(v))
            keys.fail(key, "must be a whole number in [" + std::to_string(low) + ", " + std::to_string(high) +
                               "], got " + std::to_string(v));
        return static_cast<unsigned int>(v);
    }

    /// The keys of every system with controls: propagation_step, min_control_steps,
    /// max_control_steps.
    inline std::vector<std::string> propagationKeyNames()
    {
        return {"propagation_step", "min_control_steps", "max_control_steps"};
    }

    /// Reads propagation_step (s, default 0.1) and min/max_control_steps (whole steps,
    /// defaults 1 and 50, min ≤ max) from @p keys into @p setup. @p timeScale is the system's
    /// time scale in seconds (the time to cross the workspace's diagonal at its speed):
    /// propagation_step must be 1e-6 to 1e6 times it (scaledNumber()); 0: any finite step > 0.
    inline void readPropagationKeys(const Keys &keys, SystemSetup &setup, double timeScale = 0.0)
    {
        setup.propagationStep =
            timeScale > 0.0
                ? scaledNumber(keys, "propagation_step", 0.1, timeScale, "s",
                               "the time to cross the workspace's diagonal at the system's speed")
                : positiveNumber(keys, "propagation_step", 0.1);
        setup.minControlSteps = wholeNumber(keys, "min_control_steps", 1, 1, 1000000);
        setup.maxControlSteps = wholeNumber(keys, "max_control_steps", 50, 1, 1000000);
        if (setup.maxControlSteps < setup.minControlSteps)
            keys.fail("max_control_steps", "must be >= min_control_steps (" + std::to_string(setup.minControlSteps) +
                                               "), got " + std::to_string(setup.maxControlSteps));
    }

    /// The same propagation without steering: what the sampled connection mode plans with.
    inline ompl::control::StatePropagatorPtr withoutSteering(ompl::control::SpaceInformation *si,
                                                            ompl::control::StatePropagatorPtr inner)
    {
        struct NoSteer : ompl::control::StatePropagator
        {
            NoSteer(ompl::control::SpaceInformation *si, ompl::control::StatePropagatorPtr p)
              : StatePropagator(si), inner(std::move(p))
            {
            }
            void propagate(const ompl::base::State *s, const ompl::control::Control *c, double d,
                           ompl::base::State *r) const override
            {
                inner->propagate(s, c, d, r);
            }
            bool canPropagateBackward() const override { return inner->canPropagateBackward(); }
            ompl::control::StatePropagatorPtr inner;
        };
        return std::make_shared<NoSteer>(si, std::move(inner));
    }

    /// A non-owning SpaceInformationPtr for propagators built inside SystemSetup::propagator
    /// (the harness owns the space information and outlives them).
    inline ompl::control::SpaceInformationPtr borrow(ompl::control::SpaceInformation *si)
    {
        return ompl::control::SpaceInformationPtr(si, [](ompl::control::SpaceInformation *) {});
    }

    /// One system.
    class System
    {
    public:
        virtual ~System() = default;
        /// The name configs use: `system = NAME`.
        virtual std::string name() const = 0;
        virtual std::string description() const = 0;
        /// The [problem] keys this system reads.
        virtual std::vector<KeyDoc> keys() const = 0;
        /// Builds the system for a problem inside @p bounds (x, y of the workspace).
        /// @throws std::runtime_error (through Keys::fail) on a bad key value.
        virtual SystemSetup create(const Keys &keys, const ompl::base::RealVectorBounds &bounds) const = 0;
    };
}  // namespace kinosteer::plugin

/// Exports @p SystemClass from a plugin module, with the descriptor of the build (see
/// PluginDescriptor.h) that the loader checks before it calls the factory.
#define KINOSTEER_SYSTEM_PLUGIN(SystemClass)                                                                   \
    extern "C" BOOST_SYMBOL_EXPORT const ::kinosteer::plugin::PluginDescriptor *kinosteer_plugin_descriptor()   \
    {                                                                                                          \
        static constexpr ::kinosteer::plugin::PluginDescriptor d =                                             \
            ::kinosteer::plugin::makeDescriptor<::kinosteer::plugin::SystemSetup, ::kinosteer::plugin::KeyDoc>(); \
        return &d;                                                                                             \
    }                                                                                                          \
    extern "C" BOOST_SYMBOL_EXPORT int kinosteer_plugin_abi() { return ::kinosteer::plugin::kPluginAbi; }    \
    extern "C" BOOST_SYMBOL_EXPORT ::kinosteer::plugin::System *kinosteer_plugin_create() { return new SystemClass(); }

// SPDX-License-Identifier: BSD-3-Clause
// The `lqr_double_integrator` system: the planar (d = 2) double integrator p̈ = a,
// |aᵢ| ≤ a_max, |vᵢ| ≤ v_max, positions inside the workspace volume.
//
// Connections
// - Analytical (geometric planners): DoubleIntegratorStateSpace<2>, whose distance() is the
//   optimal fixed-final-state cost τ* + r∫‖a‖² (Webb & van den Berg 2013) and whose
//   interpolate() follows that exact trajectory. Its continuous collision check follows the
//   same cubic (`traversal`, parameter = time t ∈ [0, τ*] = fraction·τ*).
// - Sampled / steered (control planners): the closed-form DoubleIntegratorPropagator (its
//   steer() is one piece of the saturated LQR loop, Perez et al. 2012) on the state space
//   chosen by `control_distance`: the LQR cost-to-go (x − y)ᵀP(x − y) (default) or the
//   fixed-final-state cost.
//
// The workspace pose of a state (p, v) is (p_x, p_y, 0): the body of a double integrator
// translates and never turns, so the footprint keeps the fixed heading 0 (a box footprint
// stays axis-aligned; start.theta / goal.theta play no role — start and goal are at rest).
// Its angular speed is then exactly 0 and a traversal's speed bound is sup ‖ṗ‖ alone,
// which makes the conservative-advancement check exact in its assumptions. (Taking the
// velocity direction as heading would turn the footprint with an unbounded rate near v = 0.)
//
// The dynamic bounds in the collision check. The harness checks states and motions with
// the collision checker only, which rejects every non-finite pose by definition
// (CollisionChecker::isValid / clearance). This plugin uses that to enforce the bounds:
// - pose() of a state whose velocity leaves |vᵢ| ≤ v_max is (NaN, NaN, NaN): such a state
//   lies outside the state space, so propagated states that break the speed bound are
//   invalid in every mode (between two propagated states vᵢ is linear in t, so the bound
//   holds on the whole step when it holds at its ends);
// - the traversal of an analytical connection that breaks a bound
//   (FixedFinalStatePath::withinLimits, exact: acceleration, velocity and position) has a
//   non-finite pose and is rejected at its first query — the connection is rejected, not
//   retimed, exactly as DoubleIntegratorMotionValidator does.

#include <ompl/control/SpaceInformation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "kinosteer/collision/PathTraversal.h"
#include "kinosteer/ompl/DoubleIntegratorPropagator.h"
#include "kinosteer/ompl/DoubleIntegratorStateSpace.h"
#include "kinosteer/ompl/LqrDoubleIntegratorStateSpace.h"
#include "kinosteer/plugin/SystemPlugin.h"
#include "detail/SystemDefaults.h"

namespace kinosteer::plugins
{
    namespace
    {
        constexpr int kAxes = 2;
        using Space = DoubleIntegratorStateSpace<kAxes>;
        using Vector = DoubleIntegratorVector<kAxes>;
        using Accel = AxisVector<kAxes>;

        /// Relative slack of the speed bound in pose(): the same as the exact limit check of
        /// the fixed-final-state connections, so that a state on an accepted connection that
        /// touches |vᵢ| = v_max is never rejected for rounding.
        constexpr double kSpeedSlack = FixedFinalStateSteering<kAxes>::kLimitSlack;

        /// The usable range of each LQR weight (lqr.q_position, lqr.q_velocity, lqr.r).
        constexpr double kWeightLow = 1e-5, kWeightHigh = 1e5;

        Vector vectorOf(const ompl::base::State *s)
        {
            return Eigen::Map<const Vector>(s->as<ompl::base::RealVectorStateSpace::StateType>()->values);
        }

        Pose2 notAPose()
        {
            const double nan = std::numeric_limits<double>::quiet_NaN();
            return Pose2{nan, nan, nan};
        }

        /// sup over t ∈ [0, τ] of |v₀ + 2c₂t + 3c₃t²| on one axis: the ends and the vertex.
        double axisSpeedBound(double v0, double c2, double c3, double tau)
        {
            auto vel = [&](double t) { return v0 + t * (2.0 * c2 + 3.0 * c3 * t); };
            double m = std::max(std::fabs(vel(0.0)), std::fabs(vel(tau)));
            if (c3 != 0.0)
            {
                const double tv = -c2 / (3.0 * c3);
                if (tv > 0.0 && tv < tau)
                    m = std::max(m, std::fabs(vel(tv)));
            }
            return m;
        }

        /// The continuous-check traversal of an optimal fixed-final-state connection:
        /// q(t) = (p(t), 0), t ∈ [0, τ*], with the bound ‖ṗ(t)‖ ≤ √(Σᵢ sup|vᵢ|²) and θ̇ = 0.
        /// A connection that breaks a bound gets a non-finite pose (see the file comment).
        std::unique_ptr<collision::PathTraversal> connectionTraversal(const FixedFinalStatePath<kAxes> &path)
        {
            if (!path.withinLimits)
                return std::make_unique<collision::FunctionTraversal>(
                    path.duration, [](double) { return notAPose(); }, 0.0, 0.0);
            double sq = 0.0;
            for (int i = 0; i < kAxes; ++i)
            {
                const double m = axisSpeedBound(path.start(kAxes + i), path.c2(i), path.c3(i), path.duration);
                sq += m * m;
            }
            return std::make_unique<collision::FunctionTraversal>(
                path.duration,
                [path](double t) {
                    const Vector x = path.stateAt(t);
                    return Pose2{x(0), x(1), 0.0};
                },
                std::sqrt(sq), 0.0);
        }

        /// The continuous-check traversal of a constant acceleration @p a held for @p T
        /// seconds from (p, v): q(t) = (p + v·t + ½a·t², 0). ‖v + a·t‖ is convex in t, so
        /// its largest value on [0, T] is at an end: ‖ṗ‖ ≤ max(‖v‖, ‖v + a·T‖), θ̇ = 0.
        std::unique_ptr<collision::PathTraversal> stepTraversal(const Vector &x, const Accel &a, double T)
        {
            const Accel p = x.head<kAxes>(), v = x.tail<kAxes>();
            const double bound = std::max(v.norm(), (v + T * a).norm());
            return std::make_unique<collision::FunctionTraversal>(
                T,
                [p, v, a](double t) {
                    const Accel q = p + t * v + (0.5 * t * t) * a;
                    return Pose2{q(0), q(1), 0.0};
                },
                bound, 0.0);
        }
    }  // namespace

    class LqrDoubleIntegratorSystem : public plugin::System
    {
    public:
        std::string name() const override { return "lqr_double_integrator"; }
        std::string description() const override
        {
            return "planar double integrator |a_i| <= a_max, |v_i| <= v_max; fixed-final-state optimal "
                   "connections (geometric planners), LQR steering (control planners); the footprint "
                   "translates at heading 0";
        }
        std::vector<plugin::KeyDoc> keys() const override
        {
            using defaults::withDefault;
            namespace d = defaults::double_integrator;
            return {{"a_max", withDefault("acceleration bound per axis |a_i| <= a_max, m/s^2; usable range 1e-6 to "
                                          "1e6 times the workspace's diagonal L per second squared",
                                          d::kAMax)},
                    {"v_max", withDefault("speed bound per axis |v_i| <= v_max, m/s; usable range 1e-6 to 1e6 times "
                                          "L per second",
                                          d::kVMax)},
                    {"energy_weight",
                     withDefault("r of the fixed-final-state cost tau + r*integral(|a|^2), s^4/m^2", d::kEnergyWeight)},
                    {"lqr.q_position", withDefault("LQR state weight on the positions, Q = diag(q_p I, q_v I); "
                                                   "usable range [1e-5, 1e5] like every LQR weight",
                                                   d::kQPosition)},
                    {"lqr.q_velocity", withDefault("LQR state weight on the velocities, in [1e-5, 1e5]", d::kQVelocity)},
                    {"lqr.r", withDefault("LQR control weight, R = r I, in [1e-5, 1e5]", d::kLqrR)},
                    {"lqr.piece_steps", "longest LQR steering piece of steer(), in propagation steps (default 10)"},
                    {"control_distance",
                     "distance of the control planners: lqr (cost-to-go (x-y)'P(x-y), default) or "
                     "fixed_final_state (the optimal connection cost)"},
                    {"propagation_step", "control propagation step in seconds (default 0.1); usable range 1e-6 to "
                                         "1e6 times L / v_max"},
                    {"min_control_steps", "minimum control duration in steps (default 1)"},
                    {"max_control_steps", "maximum control duration in steps (default 50)"}};
        }

        plugin::SystemSetup create(const plugin::Keys &keys, const ompl::base::RealVectorBounds &bounds) const override
        {
            auto positive = [&](const char *k, double fallback) { return plugin::positiveNumber(keys, k, fallback); };
            auto wholeSteps = [&](const char *k, double fallback) {
                return plugin::wholeNumber(keys, k, fallback, 1, 1000000);
            };

            DoubleIntegratorLimits<kAxes> limits;
            for (int i = 0; i < kAxes; ++i)
            {
                limits.pLow(i) = bounds.low[i];
                limits.pHigh(i) = bounds.high[i];
            }
            namespace d = defaults::double_integrator;
            const double diagonal = plugin::workspaceDiagonal(keys, bounds);
            limits.aMax = plugin::scaledNumber(keys, "a_max", d::kAMax, diagonal, "m/s^2",
                                               "the workspace's diagonal per second squared");
            limits.vMax = plugin::scaledNumber(keys, "v_max", d::kVMax, diagonal, "m/s",
                                               "the workspace's diagonal per second");
            const double energyWeight = positive("energy_weight", d::kEnergyWeight);
            // The LQR weights only matter relative to each other (P scales with them). In
            // [1e-5, 1e5] every ratio of two stays within 1e10, which the Riccati solver
            // solves; from about 1e12 it refuses (Q, A) as undetectable, from about 1e100 its
            // solution is not stabilizing.
            auto weight = [&](const char *k, double fallback) {
                return plugin::rangedNumber(keys, k, fallback, kWeightLow, kWeightHigh, "",
                                            "the LQR weights are relative: in this range every ratio of two of "
                                            "them stays within 1e10, which the Riccati solver handles");
            };
            const double qp = weight("lqr.q_position", d::kQPosition);
            const double qv = weight("lqr.q_velocity", d::kQVelocity);
            const double lqrR = weight("lqr.r", d::kLqrR);
            const int pieceSteps = static_cast<int>(wholeSteps("lqr.piece_steps", 10));
            const std::string controlDistance = keys.string("control_distance", "lqr");
            if (controlDistance != "lqr" && controlDistance != "fixed_final_state")
                keys.fail("control_distance", "must be lqr or fixed_final_state, got '" + controlDistance + "'");

            auto space = std::make_shared<Space>(limits, energyWeight);
            const LqrSteering<kAxes> lqr = [&] {
                try
                {
                    return LqrSteering<kAxes>::withWeights(limits, qp, qv, lqrR);
                }
                catch (const std::invalid_argument &e)
                {
                    keys.fail("lqr.q_position", "(with lqr.q_velocity = " + plugin::formatKeyNumber(qv) +
                                                    ", lqr.r = " + plugin::formatKeyNumber(lqrR) +
                                                    "): the LQR gains cannot be computed: " + e.what());
                    throw;  // not reached: Keys::fail throws
                }
            }();

            plugin::SystemSetup s;
            s.steeringSpace = space;
            s.steeringValidator = [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::MotionValidatorPtr {
                return std::make_shared<DoubleIntegratorMotionValidator<kAxes>>(si.get());
            };
            const Space *raw = space.get();
            s.traversal = [raw](const ompl::base::State *a,
                                const ompl::base::State *b) -> std::unique_ptr<collision::PathTraversal> {
                return connectionTraversal(raw->path(a, b));
            };
            if (controlDistance == "lqr")
                s.controlStateSpace = std::make_shared<LqrDoubleIntegratorStateSpace<kAxes>>(lqr);
            else
                s.controlStateSpace = std::make_shared<Space>(limits, energyWeight);
            s.controlSpace = doubleIntegratorControlSpace<kAxes>(s.controlStateSpace, limits.aMax);
            s.propagator = [lqr, pieceSteps](ompl::control::SpaceInformation *si,
                                             bool steer) -> ompl::control::StatePropagatorPtr {
                ompl::control::StatePropagatorPtr p =
                    std::make_shared<DoubleIntegratorPropagator<kAxes>>(plugin::borrow(si), lqr, pieceSteps);
                return steer ? p : plugin::withoutSteering(si, p);
            };
            s.controlTraversal = [](const ompl::base::State *st, const ompl::control::Control *c,
                                    double duration) -> std::unique_ptr<collision::PathTraversal> {
                const Accel a = Eigen::Map<const Accel>(
                    c->as<ompl::control::RealVectorControlSpace::ControlType>()->values);
                return stepTraversal(vectorOf(st), a, duration);
            };
            plugin::readPropagationKeys(keys, s, diagonal / limits.vMax);
            const double vBound = limits.vMax * (1.0 + kSpeedSlack);
            s.pose = [vBound](const ompl::base::State *st) {
                const Vector x = vectorOf(st);
                if (!(std::fabs(x(2)) <= vBound && std::fabs(x(3)) <= vBound))
                    return notAPose();
                return Pose2{x(0), x(1), 0.0};
            };
            // Start and goal are at rest: position from the pose, zero velocity.
            s.setPose = [](ompl::base::State *st, const Pose2 &p) {
                double *v = st->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                v[0] = p.x;
                v[1] = p.y;
                v[2] = 0.0;
                v[3] = 0.0;
            };
            // The fixed-final-state cost is asymmetric (a moving state must loop back);
            // bidirectional planners are refused.
            s.symmetric = space->hasSymmetricDistance();
            s.drivesAlongHeading = false;  // the footprint translates; no driving direction
            return s;
        }
    };
}  // namespace kinosteer::plugins

KINOSTEER_SYSTEM_PLUGIN(kinosteer::plugins::LqrDoubleIntegratorSystem)

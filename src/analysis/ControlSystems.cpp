// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/analysis/ControlSystems.h"

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

#include "kinosteer/steering/Angle.h"

namespace kinosteer::lie
{
    namespace
    {
        /// Builds a vector of the same scalar type as the state.
        template <class X>
        auto vec(const X &x, int n)
        {
            using S = typename X::Scalar;
            Eigen::Matrix<S, Eigen::Dynamic, 1> r(n);
            (void)x;
            return r;
        }

        Eigen::VectorXd box(std::initializer_list<double> v)
        {
            Eigen::VectorXd b(static_cast<Eigen::Index>(v.size()));
            Eigen::Index i = 0;
            for (double d : v)
                b[i++] = d;
            return b;
        }

        ControlSystem unicycle()
        {
            ControlSystem s{"unicycle", "x' = v cos(theta), y' = v sin(theta), theta' = omega", {"x", "y", "theta"}, {},
                            box({-5, -5, -kPi}), box({5, 5, kPi})};
            s.fields.push_back(makeVectorField("g1", 3, [](const auto &x) {
                using std::cos;
                using std::sin;
                auto r = vec(x, 3);
                r << cos(x[2]), sin(x[2]), 0.0;
                return r;
            }));
            s.fields.push_back(makeVectorField("g2", 3, [](const auto &x) {
                auto r = vec(x, 3);
                r << 0.0, 0.0, 1.0;
                return r;
            }));
            return s;
        }

        ControlSystem chained3()
        {
            ControlSystem s{"chained3", "z1' = u1, z2' = u2, z3' = z2 u1", {"z1", "z2", "z3"}, {},
                            box({-3, -3, -3}), box({3, 3, 3})};
            s.fields.push_back(makeVectorField("g1", 3, [](const auto &x) {
                auto r = vec(x, 3);
                r << 1.0, 0.0, x[1];
                return r;
            }));
            s.fields.push_back(makeVectorField("g2", 3, [](const auto &x) {
                auto r = vec(x, 3);
                r << 0.0, 1.0, 0.0;
                return r;
            }));
            return s;
        }

        ControlSystem chained4()
        {
            ControlSystem s{"chained4", "z1' = u1, z2' = u2, z3' = z2 u1, z4' = z3 u1", {"z1", "z2", "z3", "z4"}, {},
                            box({-3, -3, -3, -3}), box({3, 3, 3, 3})};
            s.fields.push_back(makeVectorField("g1", 4, [](const auto &x) {
                auto r = vec(x, 4);
                r << 1.0, 0.0, x[1], x[2];
                return r;
            }));
            s.fields.push_back(makeVectorField("g2", 4, [](const auto &x) {
                auto r = vec(x, 4);
                r << 0.0, 1.0, 0.0, 0.0;
                return r;
            }));
            return s;
        }

        ControlSystem brockett()
        {
            ControlSystem s{"brockett", "x1' = u1, x2' = u2, x3' = x1 u2 - x2 u1 (nonholonomic integrator)",
                            {"x1", "x2", "x3"}, {}, box({-3, -3, -3}), box({3, 3, 3})};
            s.fields.push_back(makeVectorField("g1", 3, [](const auto &x) {
                auto r = vec(x, 3);
                r << 1.0, 0.0, -x[1];
                return r;
            }));
            s.fields.push_back(makeVectorField("g2", 3, [](const auto &x) {
                auto r = vec(x, 3);
                r << 0.0, 1.0, x[0];
                return r;
            }));
            return s;
        }

        ControlSystem kinematicCar()
        {
            ControlSystem s{"kinematic_car",
                            "x' = v cos(theta), y' = v sin(theta), theta' = v tan(phi)/L, phi' = w (L = 1 m)",
                            {"x", "y", "theta", "phi"}, {}, box({-5, -5, -kPi, -1.2}), box({5, 5, kPi, 1.2})};
            s.fields.push_back(makeVectorField("g1", 4, [](const auto &x) {
                using std::cos;
                using std::sin;
                using std::tan;
                auto r = vec(x, 4);
                r << cos(x[2]), sin(x[2]), tan(x[3]), 0.0;
                return r;
            }));
            s.fields.push_back(makeVectorField("g2", 4, [](const auto &x) {
                auto r = vec(x, 4);
                r << 0.0, 0.0, 0.0, 1.0;
                return r;
            }));
            return s;
        }

        ControlSystem unicycleTrailer()
        {
            ControlSystem s{"unicycle_trailer",
                            "x' = v cos(theta0), y' = v sin(theta0), theta0' = omega, "
                            "theta1' = v sin(theta0 - theta1)/d (d = 1 m)",
                            {"x", "y", "theta0", "theta1"}, {}, box({-5, -5, -kPi, -kPi}), box({5, 5, kPi, kPi})};
            s.fields.push_back(makeVectorField("g1", 4, [](const auto &x) {
                using std::cos;
                using std::sin;
                auto r = vec(x, 4);
                r << cos(x[2]), sin(x[2]), 0.0, sin(x[2] - x[3]);
                return r;
            }));
            s.fields.push_back(makeVectorField("g2", 4, [](const auto &x) {
                auto r = vec(x, 4);
                r << 0.0, 0.0, 1.0, 0.0;
                return r;
            }));
            return s;
        }

        ControlSystem rotationFields()
        {
            ControlSystem s{"rotation_fields",
                            "x' = u1 Lz(x) + u2 Lx(x), Lz = (-x2, x1, 0), Lx = (0, -x3, x2) (rotations: fails)",
                            {"x1", "x2", "x3"}, {}, box({-2, -2, -2}), box({2, 2, 2})};
            s.fields.push_back(makeVectorField("Lz", 3, [](const auto &x) {
                auto r = vec(x, 3);
                r << -x[1], x[0], 0.0;
                return r;
            }));
            s.fields.push_back(makeVectorField("Lx", 3, [](const auto &x) {
                auto r = vec(x, 3);
                r << 0.0, -x[2], x[1];
                return r;
            }));
            return s;
        }

        const std::map<std::string, std::function<ControlSystem()>> &registry()
        {
            static const std::map<std::string, std::function<ControlSystem()>> r = {
                {"brockett", brockett},           {"chained3", chained3},         {"chained4", chained4},
                {"kinematic_car", kinematicCar},  {"rotation_fields", rotationFields}, {"unicycle", unicycle},
                {"unicycle_trailer", unicycleTrailer}};
            return r;
        }
    }  // namespace

    std::vector<std::string> controlSystemNames()
    {
        std::vector<std::string> names;
        for (const auto &kv : registry())
            names.push_back(kv.first);
        return names;
    }

    ControlSystem controlSystem(const std::string &name)
    {
        auto it = registry().find(name);
        if (it == registry().end())
        {
            std::string known;
            for (const auto &n : controlSystemNames())
                known += (known.empty() ? "" : ", ") + n;
            throw std::invalid_argument("unknown system '" + name + "' (known: " + known + ")");
        }
        return it->second();
    }
}  // namespace kinosteer::lie

// SPDX-License-Identifier: BSD-3-Clause
// Uses only the steering component: the pure math, no OMPL. Its link line and its loaded
// libraries (checked by run_consumer.cmake with ldd) must name no OMPL, FCL, assimp or Boost.
#include <cmath>
#include <cstdio>

#include <kinosteer/steering/DubinsSteering.h>
#include <kinosteer/steering/ReedsSheppSteering.h>
#include <kinosteer/steering/UnicycleSinusoidSteering.h>

int main()
{
    const kinosteer::DubinsSteering dubins(1.0);
    const kinosteer::ReedsSheppSteering rs(1.0);
    // A straight 3 m drive: both are exactly 3 m.
    const double d = dubins.distance({0, 0, 0}, {3, 0, 0});
    const double r = rs.distance({0, 0, 0}, {3, 0, 0});
    // A pure 90° left turn of radius 1: a quarter circle.
    const double q = dubins.distance({0, 0, 0}, {1, 1, M_PI / 2});
    std::printf("steering only: %.12f %.12f %.12f\n", d, r, q);
    return std::fabs(d - 3.0) < 1e-12 && std::fabs(r - 3.0) < 1e-12 && std::fabs(q - M_PI / 2) < 1e-9 ? 0 : 1;
}

// SPDX-License-Identifier: BSD-3-Clause
// The RRT* swap (issue 11): an RRT* program with its own StateValidityChecker and OMPL's
// DiscreteMotionValidator, on the parking lot of configs/default.cfg, with OMPL's
// DubinsStateSpace / ReedsSheppStateSpace and then with Kinosteer's in their place — same
// seeds, an iteration budget (deterministic). Every exact solution is re-checked densely
// (0.5 mm of footprint displacement where the clearance is below that). Asserted: Kinosteer's
// spaces collide no more often than OMPL's under OMPL's validator, and never with
// makeSteeringMotionValidator (δ = the checker's margin) or ContinuousMotionValidator.

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "../../benchmarks/DropInRrtStar.h"
#include "TestSeed.h"

using namespace kinosteer;
using namespace kinosteer::dropin;

namespace
{
    /// Seeded runs per variant (the count).
    constexpr int kRuns = 15;
    /// RRT* iterations per run: enough for most runs to reach the bay, and the whole test
    /// within about a minute and a half on 2 cores.
    constexpr unsigned int kIterations = 1500;

    std::string configPath()
    {
        const char *src = std::getenv("KINOSTEER_SOURCE_DIR");
        return std::string(src ? src : ".") + "/configs/default.cfg";
    }

    struct Tally
    {
        int solved{0}, colliding{0};
        double deepest{0.0};
    };

    Tally runAll(const ParkingLot &lot, Car car, Variant v, std::uint32_t seed, double margin = kUserMargin)
    {
        Tally t;
        for (int r = 0; r < kRuns; ++r)
        {
            const Outcome o =
                plan(lot, car, v, seed + static_cast<std::uint32_t>(r), Budget{kIterations, 0.0}, margin);
            t.solved += o.solved;
            if (o.collides())
            {
                ++t.colliding;
                t.deepest = std::max(t.deepest, o.depth());
            }
        }
        std::cout << "[ swap     ] " << name(car) << ", " << name(v) << ", margin " << margin * 100.0
                  << " cm: " << t.colliding << " of " << t.solved
                  << " solutions collide, deepest " << t.deepest * 100.0 << " cm\n";
        return t;
    }

    void swapCar(Car car)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        const auto seed = static_cast<std::uint32_t>(test::seed(7));
        const ParkingLot lot = loadParkingLot(configPath());
        const Tally ompl = runAll(lot, car, Variant::OmplDiscrete, seed);
        const Tally ours = runAll(lot, car, Variant::OursDiscrete, seed);
        const Tally footprint = runAll(lot, car, Variant::OursFootprint, seed);
        const Tally continuous = runAll(lot, car, Variant::OursContinuous, seed);
        // Collision rates over the solved runs: ours ≤ OMPL's (cross-multiplied).
        EXPECT_LE(ours.colliding * std::max(ompl.solved, 1), ompl.colliding * std::max(ours.solved, 1))
            << name(car) << ": the swapped space collides more often than OMPL's";
        EXPECT_EQ(footprint.colliding, 0) << name(car);
        EXPECT_EQ(continuous.colliding, 0) << name(car);
        // The comparison must rest on solutions.
        for (const Tally *t : {&ompl, &ours, &footprint, &continuous})
            EXPECT_GE(t->solved, kRuns / 2) << name(car);
    }

    /// The swap as the issue measured it: a plain overlap checker (no margin) under OMPL's
    /// DiscreteMotionValidator, OMPL's space against Kinosteer's.
    void swapCarPlainChecker(Car car)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        const auto seed = static_cast<std::uint32_t>(test::seed(11));
        const ParkingLot lot = loadParkingLot(configPath());
        const Tally ompl = runAll(lot, car, Variant::OmplDiscrete, seed, 0.0);
        const Tally ours = runAll(lot, car, Variant::OursDiscrete, seed, 0.0);
        EXPECT_LE(ours.colliding * std::max(ompl.solved, 1), ompl.colliding * std::max(ours.solved, 1))
            << name(car) << ": the swapped space collides more often than OMPL's";
        EXPECT_GE(ompl.solved, kRuns / 2) << name(car);
        EXPECT_GE(ours.solved, kRuns / 2) << name(car);
    }
}  // namespace

TEST(DropInRrtStar, DubinsSwapIsNeverLessSafe) { swapCar(Car::Dubins); }
TEST(DropInRrtStar, ReedsSheppSwapIsNeverLessSafe) { swapCar(Car::ReedsShepp); }
TEST(DropInRrtStar, DubinsSwapWithAPlainOverlapChecker) { swapCarPlainChecker(Car::Dubins); }
TEST(DropInRrtStar, ReedsSheppSwapWithAPlainOverlapChecker) { swapCarPlainChecker(Car::ReedsShepp); }

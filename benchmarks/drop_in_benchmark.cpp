// SPDX-License-Identifier: BSD-3-Clause
// The RRT* swap of issue 11, side by side: an RRT* program with its own validity checker on
// the parking lot of configs/default.cfg, with OMPL's Dubins / Reeds–Shepp space and with
// Kinosteer's in its place under three motion validators. Every exact solution is
// re-checked densely (DropInRrtStar.h). Prints one table row per car, validator and time.
//
//   drop_in_benchmark [--config configs/default.cfg] [--runs 15] [--times 1,5] [--seed 7]
//                     [--iterations N]   (an iteration budget instead of the times)
//                     [--cars dubins|reeds_shepp] [--margin 0.1] [--delta <margin>]
// --margin: the clearance the user's checker keeps (0 = a plain overlap test); --delta: the
// footprint validator's largest displacement (default: the margin).

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "DropInRrtStar.h"
#include "detail/Statistics.h"

using namespace kinosteer;
using namespace kinosteer::dropin;

namespace
{
    using kinosteer::detail::median;
}  // namespace

int main(int argc, char **argv)
{
    std::string config = "configs/default.cfg";
    if (const char *src = std::getenv("KINOSTEER_SOURCE_DIR"))
        config = std::string(src) + "/configs/default.cfg";
    int runs = 15;
    unsigned int seed = 7, iterations = 0;
    double margin = kUserMargin, delta = -1.0;
    std::vector<double> times{1.0, 5.0};
    std::vector<Car> cars{Car::Dubins, Car::ReedsShepp};
    for (int i = 1; i + 1 < argc; i += 2)
    {
        const std::string key = argv[i], value = argv[i + 1];
        if (key == "--config")
            config = value;
        else if (key == "--runs")
            runs = std::stoi(value);
        else if (key == "--seed")
            seed = static_cast<unsigned int>(std::stoul(value));
        else if (key == "--margin")
            margin = std::stod(value);
        else if (key == "--delta")
            delta = std::stod(value);
        else if (key == "--cars")
            cars = value == "dubins" ? std::vector<Car>{Car::Dubins}
                                     : value == "reeds_shepp" ? std::vector<Car>{Car::ReedsShepp} : cars;
        else if (key == "--iterations")
            iterations = static_cast<unsigned int>(std::stoul(value));
        else if (key == "--times")
        {
            times.clear();
            std::stringstream ss(value);
            std::string item;
            while (std::getline(ss, item, ','))
                times.push_back(std::stod(item));
        }
        else
        {
            std::cerr << "unknown option " << key << "\n";
            return 2;
        }
    }
    // RRT* warns that Dubins distances are asymmetric on every run (known and intended here).
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const ParkingLot lot = loadParkingLot(config);
    if (delta < 0.0)
        delta = margin;
    std::printf("parking lot of %s: turning radius %.2f m, footprint radius %.3f m, user margin %.2f m, "
                "footprint validator delta %.3f m, re-check step %.1f mm, %d seeded runs (seeds %u..%u)\n\n",
                config.c_str(), lot.turningRadius, lot.footprintRadius, margin, delta, kDenseStep * 1e3, runs, seed,
                seed + runs - 1);
    std::printf("| car | space + motion validator | budget | solved | colliding paths | deepest penetration (cm) | "
                "median iterations | median cost (m) | median motion checks |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    std::vector<Budget> budgets;
    if (iterations > 0)
        budgets.push_back(Budget{iterations, 0.0});
    else
        for (double t : times)
            budgets.push_back(Budget{0, t});
    for (Car car : cars)
        for (const Budget &budget : budgets)
            for (Variant v : {Variant::OmplDiscrete, Variant::OursDiscrete, Variant::OursFootprint,
                              Variant::OursContinuous})
            {
                int solved = 0, colliding = 0;
                double deepest = 0.0;
                std::vector<double> its, costs, checks;
                for (int r = 0; r < runs; ++r)
                {
                    const Outcome o = plan(lot, car, v, seed + static_cast<unsigned int>(r), budget, margin, delta);
                    its.push_back(o.iterations);
                    checks.push_back(static_cast<double>(o.motionChecks));
                    if (!o.solved)
                        continue;
                    ++solved;
                    costs.push_back(o.cost);
                    if (o.collides())
                    {
                        ++colliding;
                        deepest = std::max(deepest, o.depth());
                    }
                }
                char budgetText[32];
                if (budget.iterations > 0)
                    std::snprintf(budgetText, sizeof budgetText, "%u it", budget.iterations);
                else
                    std::snprintf(budgetText, sizeof budgetText, "%g s", budget.seconds);
                std::printf("| %s | %s | %s | %d/%d | %d/%d | %.1f | %.0f | %.2f | %.0f |\n", name(car), name(v),
                            budgetText, solved, runs, colliding, solved, deepest * 100.0, median(its), median(costs),
                            median(checks));
                std::fflush(stdout);
            }
    return 0;
}

// The pruned Reeds–Shepp selection (shared image quantities, sign pre-tests before the
// arctangents, exact-length bounds) against a brute-force evaluation of every formula
// image (candidates(): all 44 evaluations, which cover the 48 words), plain and weighted.

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "CarCases.h"
#include "TestSeed.h"
#include "kinosteer/reeds_shepp/ReedsSheppSteering.h"

using namespace kinosteer;

TEST(ReedsSheppFastSelection, MatchesBruteForceOverAllWords)
{
    std::mt19937_64 rng(test::seed(77002));
    std::array<ReedsSheppPath, kReedsSheppMaxCandidates> all;
    std::size_t cases = 0;
    for (double rho : {1.0, 0.3, 2.5, 40.0})
    {
        const ReedsSheppSteering rs(rho);
        const ReedsSheppSteering weighted(rho, ReedsSheppCost{2.5, 0.7 * rho});
        auto pairs = test::randomPairs(rng, test::scaled(20000), 12.0 * rho);
        const auto structured = test::structuredPairs(rng, test::scaled(800), rho);
        pairs.insert(pairs.end(), structured.begin(), structured.end());
        std::size_t k = 0;
        for (const auto &p : pairs)
        {
            const double tol = 1e-9 * test::scale(p, rho);
            const std::size_t n = rs.candidates(p.from, p.to, all);
            ASSERT_GE(n, 1u);
            const double fast = rs.distance(p.from, p.to);
            ASSERT_TRUE(std::isfinite(fast)) << p.kind << " " << toString(p.from) << " -> " << toString(p.to);
            ASSERT_NEAR(fast, all[0].cost, tol) << p.kind << " " << toString(p.from) << " -> " << toString(p.to);
            if (++k % 8 == 0)  // the weighted cost through the same pruning
            {
                const std::size_t nw = weighted.candidates(p.from, p.to, all);
                ASSERT_GE(nw, 1u);
                ASSERT_NEAR(weighted.distance(p.from, p.to), all[0].cost, tol)
                    << "weighted " << p.kind << " " << toString(p.from) << " -> " << toString(p.to);
            }
            ++cases;
        }
    }
    EXPECT_GE(cases, test::scaled(100000));
}

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file TestSeed.h
/// Seeds for the randomized tests: fixed by default, overridable with KINOSTEER_TEST_SEED,
/// always printed so that a failure can be replayed.

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

namespace kinosteer::test
{
    /// The seed for a randomized test: KINOSTEER_TEST_SEED if set, else @p fallback.
    /// Records it in the test's XML properties and prints it.
    inline std::uint64_t seed(std::uint64_t fallback)
    {
        std::uint64_t s = fallback;
        if (const char *env = std::getenv("KINOSTEER_TEST_SEED"))
            s = std::strtoull(env, nullptr, 10);
        ::testing::Test::RecordProperty("seed", std::to_string(s));
        std::cout << "[ seed     ] " << s << " (replay with KINOSTEER_TEST_SEED=" << s << ")\n";
        return s;
    }

    /// Case count scaled by KINOSTEER_TEST_SCALE (the opt-in long run sets 100).
    inline std::size_t scaled(std::size_t n)
    {
        if (const char *env = std::getenv("KINOSTEER_TEST_SCALE"))
        {
            const double f = std::strtod(env, nullptr);
            if (f > 0.0)
                return static_cast<std::size_t>(static_cast<double>(n) * f);
        }
        return n;
    }
}  // namespace kinosteer::test

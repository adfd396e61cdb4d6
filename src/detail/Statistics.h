// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Statistics.h
/// Medians for reports and benchmark tables (private helper).

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace kinosteer::detail
{
    /// The median of @p v (the mean of the middle two for an even count); NaN when empty.
    inline double median(std::vector<double> v)
    {
        if (v.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    /// The median of the finite values of @p v; NaN when there is none.
    inline double finiteMedian(std::vector<double> v)
    {
        v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
        return median(std::move(v));
    }
}  // namespace kinosteer::detail

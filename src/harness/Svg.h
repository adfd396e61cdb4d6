// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Svg.h
/// The charts of the report as inline SVG, and the statistics they draw: axes with "nice"
/// tick labels (linear, or log10 by decades), lines and steps with interquartile bands, box
/// plots, empirical CDFs. Pure functions of their arguments, deterministic text (numbers in
/// the "C" locale, no ids but the caller's), so a rebuilt report is byte for byte the same.

#include <cstddef>
#include <string>
#include <vector>

namespace kinosteer::harness::svg
{
    /// @p s with `<`, `>`, `&`, `"` and `'` replaced by entities (text and attribute values).
    std::string escape(const std::string &s);

    /// The quantile @p p (0…1) of @p sorted (ascending, finite, not empty) by linear
    /// interpolation between order statistics: position h = (n − 1)·p, the value at
    /// floor(h) plus (h − floor(h)) times the step to the next (Hyndman & Fan type 7, R's and
    /// NumPy's default). NaN for an empty vector.
    double quantile(const std::vector<double> &sorted, double p);

    /// What a box plot draws of a sample.
    struct BoxStats
    {
        std::size_t n{0};                 ///< finite values drawn
        double q1{0}, median{0}, q3{0};   ///< quartiles by quantile()
        double whiskerLow{0}, whiskerHigh{0};  ///< the extreme values within 1.5 IQR of the box (Tukey)
        std::vector<double> outliers;     ///< the values beyond the whiskers, ascending
    };

    /// The box of the finite values of @p values (NaN and ±inf are left out); n = 0 when none.
    BoxStats boxStats(std::vector<double> values);

    /// One step of an empirical CDF: from @p x on, the share is @p share.
    struct Step
    {
        double x{0}, share{0};
    };

    /// The empirical CDF of @p values over @p total cases: at each distinct finite value x
    /// (ascending) the share of the @p total cases whose value is ≤ x. Values that are NaN or
    /// infinite never count (a run that never solved); @p total may exceed values.size().
    std::vector<Step> ecdf(std::vector<double> values, std::size_t total);

    /// Tick values 1, 2 or 5 × 10^k apart covering [@p lo, @p hi] with about @p target
    /// ticks: the first at or below @p lo, the last at or above @p hi. {lo} when lo == hi.
    std::vector<double> linearTicks(double lo, double hi, int target = 5);

    /// The powers of ten from the one at or below @p lo to the one at or above @p hi
    /// (0.013…4.7 → 0.01, 0.1, 1, 10); needs 0 < lo ≤ hi.
    std::vector<double> decadeTicks(double lo, double hi);

    /// A tick's label: up to 4 significant digits, "0" for a value within 1e-12 of the step
    /// of zero, exponent form below 1e-4 or from 1e6 ("1e-05").
    std::string tickLabel(double v);

    /// An axis: its range (the first and last tick) and ticks.
    struct Axis
    {
        double lo{0}, hi{1};
        bool log{false};
        std::vector<double> ticks;
        /// The position of @p v along the axis, 0 at lo and 1 at hi (clamped to 0…1; a value
        /// ≤ 0 on a log axis is at 0).
        double fraction(double v) const;
    };

    /// A linear axis with linearTicks() over [@p lo, @p hi] (a zero-width range is widened).
    Axis linearAxis(double lo, double hi);
    /// A log10 axis over decades covering [@p lo, @p hi] (0 < lo).
    Axis logAxis(double lo, double hi);
    /// The axis of @p values' finite entries: log10 when all are > 0 and they span more than
    /// two decades, linear from 0 otherwise (linear from the minimum when it is negative).
    Axis autoAxis(const std::vector<double> &values);

    /// Size, margins, labels and the element id of a chart.
    struct Frame
    {
        std::string id;      ///< the svg element's id (for tests and links)
        std::string title;   ///< its title element, read by screen readers and shown on hovering
        std::string xLabel, yLabel;
        int width{780}, height{300}, left{64}, right{250}, top{14}, bottom{44};
    };

    /// One line of a line chart: points (x, y), and optionally a band lo…hi at each x.
    struct Series
    {
        std::string name, color;
        std::vector<double> x, y, lo, hi;  ///< lo and hi empty: no band
        bool steps{false};  ///< draw as a step function (the value holds until the next x)
        bool dashed{false};
    };

    /// A vertical reference line (a goal tolerance, a time limit) with a label.
    struct Marker
    {
        double x{0};
        std::string label;
    };

    /// A chart of lines (and bands) with a legend on the right; names in the legend.
    std::string lineChart(const Frame &frame, const Axis &x, const Axis &y, const std::vector<Series> &series,
                          const std::vector<Marker> &markers = {});

    /// One row of a box chart.
    struct BoxRow
    {
        std::string name, color;
        BoxStats stats;
        std::string note;  ///< drawn after the name when the row has no values ("no path")
    };

    /// Horizontal box plots, one row per entry: box q1…q3, median bar, whiskers, outlier
    /// dots; names on the left, the axis below.
    std::string boxChart(const Frame &frame, const Axis &x, const std::vector<BoxRow> &rows);
}  // namespace kinosteer::harness::svg

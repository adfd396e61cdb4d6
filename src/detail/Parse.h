// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Parse.h
/// The one number parser and formatter behind every text input and output (configs, world
/// and footprint descriptions, command-line arguments, benchmark logs, JSON, reports).
///
/// Everything here is independent of the C and C++ locales: numbers are read with
/// std::from_chars and written with std::to_chars, so a host program that calls
/// setlocale(LC_ALL, "de_DE.UTF-8") still reads and writes '.' as the decimal point.
/// (strtod, atof, std::stod, printf's %g and iostreams all follow the global locale.)

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <system_error>
#include <type_traits>

namespace kinosteer
{
    enum class ParsedNumber
    {
        Ok,          ///< the whole text is a finite number
        NotANumber,  ///< empty, trailing characters, or out of double's range
        NotFinite    ///< inf or nan
    };

    namespace detail
    {
        /// Whether an out-of-range decimal or hexadecimal number text (after its sign) is too
        /// small (underflow) rather than too large: its order of magnitude is negative.
        inline bool underflows(const char *first, const char *last, bool hex)
        {
            auto isDigit = [hex](char c) {
                return hex ? std::isxdigit(static_cast<unsigned char>(c)) != 0 : (c >= '0' && c <= '9');
            };
            // Order of magnitude: the integer digits after leading zeros, or minus the zeros
            // after the point before the first significant digit; plus the exponent (base 10,
            // or base 2 at 4 bits per hexadecimal digit).
            const char *p = first;
            while (p != last && *p == '0')
                ++p;
            long magnitude = 0;
            for (; p != last && isDigit(*p); ++p)
                ++magnitude;
            if (magnitude == 0 && p != last && *p == '.')
                for (++p; p != last && *p == '0'; ++p)
                    --magnitude;
            auto isExponent = [hex](char c) { return hex ? (c == 'p' || c == 'P') : (c == 'e' || c == 'E'); };
            while (p != last && !isExponent(*p))
                ++p;
            long exponent = 0;
            if (p != last)
            {
                ++p;
                const bool minus = p != last && *p == '-';
                long e = 0;
                const auto r = std::from_chars(p != last && *p == '+' ? p + 1 : p, last, e);
                // Clamped far beyond any double's range but far from long's, so that adding
                // the magnitude (at most 4 × the text's length) cannot overflow.
                constexpr long kBeyond = 1000000000000000L;
                exponent = r.ec == std::errc() ? (e > kBeyond ? kBeyond : e < -kBeyond ? -kBeyond : e)
                                               : (minus ? -kBeyond : kBeyond);
            }
            return (hex ? 4 * magnitude : magnitude) + exponent < 0;
        }

        /// parseDouble's scanner: sets @p value also for inf and nan (NotFinite).
        inline ParsedNumber parseAnyDouble(const std::string &text, double &value)
        {
            const char *first = text.data();
            const char *const last = text.data() + text.size();
            while (first != last && (*first == ' ' || *first == '\t' || *first == '\n' || *first == '\r' ||
                                     *first == '\f' || *first == '\v'))
                ++first;
            bool negative = false;
            if (first != last && (*first == '+' || *first == '-'))
            {
                negative = *first == '-';
                ++first;
            }
            if (first == last || *first == '+' || *first == '-')
                return ParsedNumber::NotANumber;
            bool hex = false;
            if (last - first > 2 && first[0] == '0' && (first[1] == 'x' || first[1] == 'X'))
            {
                hex = true;
                first += 2;
                if (*first == '+' || *first == '-')
                    return ParsedNumber::NotANumber;
            }
            double v = 0.0;
            const auto r = std::from_chars(first, last, v, hex ? std::chars_format::hex : std::chars_format::general);
            if (r.ptr != last)
                return ParsedNumber::NotANumber;
            if (r.ec == std::errc::result_out_of_range)
            {
                if (!detail::underflows(first, last, hex))
                    return ParsedNumber::NotANumber;
                v = 0.0;
            }
            else if (r.ec != std::errc())
                return ParsedNumber::NotANumber;
            value = negative ? -v : v;
            return std::isfinite(v) ? ParsedNumber::Ok : ParsedNumber::NotFinite;
        }
    }  // namespace detail

    /// Parses all of @p text as a double, in any locale: optional leading blanks, an optional
    /// sign, a decimal or 0x-prefixed hexadecimal number (what strtod accepts in the "C"
    /// locale), nothing after it. A number too small for a double reads as (signed) zero,
    /// one too large is NotANumber. On Ok, @p value holds the number; it is untouched otherwise.
    inline ParsedNumber parseDouble(const std::string &text, double &value)
    {
        double v = 0.0;
        const ParsedNumber parsed = detail::parseAnyDouble(text, v);
        if (parsed == ParsedNumber::Ok)
            value = v;
        return parsed;
    }

    /// Like parseDouble, but also takes inf, -inf, infinity and nan (how OMPL's logs write a
    /// missing value): true with @p value set when all of @p text is one double.
    inline bool parseReal(const std::string &text, double &value)
    {
        return detail::parseAnyDouble(text, value) != ParsedNumber::NotANumber;
    }

    /// @p v as the shortest text that reads back to the same double ("0.1", "1e+21",
    /// "-0"); "inf", "-inf" and "nan" for the non-finite values. Locale-independent.
    inline std::string formatDouble(double v)
    {
        if (std::isnan(v))
            return "nan";
        if (std::isinf(v))
            return v > 0 ? "inf" : "-inf";
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        return std::string(buf, r.ptr);
    }

    /// @p v with exactly @p digits digits after the point ("3.000"), like printf's "%.*f"
    /// in the "C" locale; "inf", "-inf", "nan" for the non-finite values.
    inline std::string formatFixed(double v, int digits)
    {
        if (std::isnan(v))
            return "nan";
        if (std::isinf(v))
            return v > 0 ? "inf" : "-inf";
        char buf[400];  // the largest double has 309 integer digits
        const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, digits);
        if (r.ec != std::errc())
            return formatDouble(v);
        return std::string(buf, r.ptr);
    }

    /// @p v with @p significant significant digits, like printf's "%.*g" / an ostream with
    /// setprecision(@p significant) in the "C" locale ("1.23457", "1e+21"); "inf", "-inf", "nan".
    inline std::string formatPrecision(double v, int significant)
    {
        if (std::isnan(v))
            return "nan";
        if (std::isinf(v))
            return v > 0 ? "inf" : "-inf";
        char buf[400];
        const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, significant);
        if (r.ec != std::errc())
            return formatDouble(v);
        return std::string(buf, r.ptr);
    }

    /// Parses all of @p text as a whole number (optional sign; no blanks, no fraction), in any
    /// locale. Returns false and leaves @p value untouched otherwise.
    template <class Int>
    bool parseInteger(const std::string &text, Int &value)
    {
        const char *first = text.data();
        const char *const last = text.data() + text.size();
        if (first != last && *first == '+')
            ++first;
        if (first == last || *first == '+' || (std::is_unsigned<Int>::value && *first == '-'))
            return false;
        Int v{};
        const auto r = std::from_chars(first, last, v);
        if (r.ec != std::errc() || r.ptr != last)
            return false;
        value = v;
        return true;
    }
}  // namespace kinosteer

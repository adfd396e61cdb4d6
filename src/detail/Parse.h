#pragma once
/// @file Parse.h
/// The one number parser behind every text input (configs, world and footprint
/// descriptions, command-line arguments): the whole text must be a finite double.

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace kinosteer
{
    enum class ParsedNumber
    {
        Ok,          ///< the whole text is a finite number
        NotANumber,  ///< empty, trailing characters, or out of double's range
        NotFinite    ///< inf or nan
    };

    /// Parses all of @p text (strtod: leading blanks allowed, nothing after the number).
    /// On Ok, @p value holds the number.
    inline ParsedNumber parseDouble(const std::string &text, double &value)
    {
        const char *begin = text.c_str();
        char *end = nullptr;
        errno = 0;
        const double v = std::strtod(begin, &end);
        if (text.empty() || end == begin || *end != '\0' || (errno == ERANGE && std::fabs(v) > 1.0))
            return ParsedNumber::NotANumber;
        if (!std::isfinite(v))
            return ParsedNumber::NotFinite;
        value = v;
        return ParsedNumber::Ok;
    }
}  // namespace kinosteer

// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: detail/Parse.h, the one number parser. Checks its contracts: an Ok
// parse is finite; formatDouble reads back to the same double (bit for bit, "-0" too);
// parseReal accepts whatever parseDouble accepts, with the same value; parseInteger
// agrees with itself through std::to_string. A violated contract aborts (a finding).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "FuzzCommon.h"
#include "detail/Parse.h"

namespace
{
    void check(bool ok, const char *what, const std::string &text)
    {
        if (ok)
            return;
        std::fprintf(stderr, "Parse.h contract violated: %s for '%s'\n", what, text.c_str());
        std::abort();
    }

    bool sameBits(double a, double b)
    {
        return std::memcmp(&a, &b, sizeof a) == 0;
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace kinosteer;
    const std::string text = fuzz::bytes(data, size);
    double v = 12345.0;
    const ParsedNumber p = parseDouble(text, v);
    if (p == ParsedNumber::Ok)
    {
        check(std::isfinite(v), "parseDouble Ok but not finite", text);
        double back = 0.0;
        check(parseDouble(formatDouble(v), back) == ParsedNumber::Ok && sameBits(back, v),
              "formatDouble does not read back", text);
        double r = 0.0;
        check(parseReal(text, r) && sameBits(r, v), "parseReal disagrees with parseDouble", text);
        formatFixed(v, 3);
        formatPrecision(v, 6);
    }
    else
        check(v == 12345.0, "parseDouble changed the value on failure", text);
    double r = 0.0;
    if (parseReal(text, r))
    {
        double back = 0.0;
        check(parseReal(formatDouble(r), back) && (sameBits(back, r) || (std::isnan(back) && std::isnan(r))),
              "formatDouble does not read back through parseReal", text);
    }
    long l = 7;
    if (parseInteger(text, l))
    {
        long back = 0;
        check(parseInteger(std::to_string(l), back) && back == l, "parseInteger round trip", text);
    }
    unsigned long u = 7;
    if (parseInteger(text, u))
        check(text.find('-') == std::string::npos, "unsigned parseInteger took a sign", text);
    return 0;
}

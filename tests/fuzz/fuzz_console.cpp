// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: a console sidecar (`STEM.console`) through harness::readConsole. The
// LogFormatError (a std::runtime_error) it throws for bad input is fine; anything else is a
// finding, and so is a text that reads but does not round-trip: consoleText of what was read
// must read back into the same runs, and be the input itself when it has no comment lines.
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "FuzzCommon.h"
#include "harness/ConsoleSidecar.h"

namespace
{
    bool same(const std::vector<kinosteer::harness::RunConsole> &a, const std::vector<kinosteer::harness::RunConsole> &b)
    {
        if (a.size() != b.size())
            return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (a[i].planner != b[i].planner || a[i].run != b[i].run || !(a[i].messages == b[i].messages) ||
                a[i].dropped != b[i].dropped)
                return false;
        return true;
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace kinosteer::harness;
    const std::string text = kinosteer::fuzz::bytes(data, size);
    std::vector<RunConsole> runs;
    std::vector<std::size_t> lines;
    try
    {
        std::istringstream in(text);
        runs = readConsole(in, "fuzz.console", &lines);
    }
    catch (const std::runtime_error &)
    {
        return 0;
    }
    if (lines.size() != runs.size())
        std::abort();
    const std::string written = consoleText(runs);
    std::istringstream again(written);
    if (!same(readConsole(again, "fuzz.console"), runs))
        std::abort();
    // Comment lines (after the header) are the only thing reading drops.
    const std::size_t header = text.find('\n');
    if (text.find("\n#", header) == std::string::npos && written != text)
        std::abort();
    return 0;
}

// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: an OMPL benchmark log through harness::readLog, and what it reads back
// through writeLog and readLog again (the round trip must hold: a log readLog accepted and
// writeLog wrote reads back to the same text). LogFormatError is the documented answer to
// bad input; anything else escaping, or a failed round trip, is a finding.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "FuzzCommon.h"
#include "harness/BenchmarkLog.h"
#include "harness/BenchmarkLogReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace kinosteer::harness;
    std::istringstream in(kinosteer::fuzz::bytes(data, size));
    Experiment e;
    try
    {
        e = readLog(in, "fuzz.log");
    }
    catch (const LogFormatError &)
    {
        return 0;
    }
    std::ostringstream once;
    writeLog(once, e);
    std::istringstream again(once.str());
    Experiment e2;
    try
    {
        e2 = readLog(again, "fuzz.log (rewritten)");
    }
    catch (const LogFormatError &err)
    {
        std::fprintf(stderr, "writeLog wrote a log readLog refuses: %s\n", err.what());
        std::abort();
    }
    std::ostringstream twice;
    writeLog(twice, e2);
    if (once.str() != twice.str())
    {
        std::fprintf(stderr, "readLog/writeLog round trip differs\n");
        std::abort();
    }
    return 0;
}

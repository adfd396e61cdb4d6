// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file BenchmarkLogReader.h
/// Reads the OMPL benchmark log format (OMPL 1.5.2 `Benchmark::saveResultsToStream`, as
/// writeLog() writes it) back into an Experiment: the inverse of BenchmarkLog.cpp, so that
/// reports can be rebuilt from logs and logs of several runs compared.
///
/// Round trip: for every log L that writeLog() wrote, writeLog(readLog(L)) == L byte for
/// byte. To keep that exact, the reader stores what the log holds, not what was written
/// from: the `<<<| … |>>>` blocks keep their final newline, a run value the log leaves
/// empty is stored as the empty string, and the enum section (OMPL's `status` names of the
/// OMPL that wrote the log: 1.5 and 2.0 differ) is kept verbatim.

#include <istream>
#include <stdexcept>
#include <string>

#include "harness/BenchmarkLog.h"

namespace kinosteer::harness
{
    /// A log that does not follow the format; what() reads "FILE:LINE: expected …, got '…'".
    class LogFormatError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /// Parses one experiment from @p in; @p source names it in messages.
    /// @throws LogFormatError naming source:line and what was expected there.
    Experiment readLog(std::istream &in, const std::string &source);

    /// Reads the log file @p path.
    /// @throws LogFormatError "PATH: cannot open benchmark log: REASON" or as readLog().
    Experiment readLogFile(const std::string &path);
}  // namespace kinosteer::harness

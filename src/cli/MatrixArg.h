// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Matrices on the command line: rows separated by ';', entries by spaces or commas,
// e.g. --A '0 1; 0 0'. Errors quote the offending text.

#include <Eigen/Core>

#include <string>

#include "detail/Json.h"

namespace kinosteer::cli
{
    /// Parses @p text into a matrix; throws UsageError naming @p what and quoting the text
    /// when an entry is not a finite number, a row is empty or rows differ in length.
    Eigen::MatrixXd parseMatrix(const std::string &text, const std::string &what);

    /// Writes @p M as a JSON array of row arrays.
    void writeMatrix(kinosteer::detail::JsonWriter &json, const Eigen::MatrixXd &M);

    /// Formats @p M for humans: one "[a, b, …]" line per row, each prefixed by @p indent.
    std::string formatMatrix(const Eigen::MatrixXd &M, const std::string &indent);
}  // namespace kinosteer::cli

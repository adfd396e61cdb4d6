// SPDX-License-Identifier: BSD-3-Clause
#include "MatrixArg.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "Command.h"
#include "detail/Parse.h"

namespace kinosteer::cli
{
    Eigen::MatrixXd parseMatrix(const std::string &text, const std::string &what)
    {
        std::vector<std::vector<double>> rows;
        std::string rowText;
        std::istringstream in(text);
        std::size_t rowIndex = 0;
        while (std::getline(in, rowText, ';'))
        {
            ++rowIndex;
            std::vector<double> row;
            std::string token;
            for (char &c : rowText)
                if (c == ',' || c == '\t')
                    c = ' ';
            std::istringstream tokens(rowText);
            while (tokens >> token)
            {
                double v = 0.0;
                const ParsedNumber parsed = parseDouble(token, v);
                if (parsed == ParsedNumber::NotANumber)
                    throw UsageError(what + ": '" + token + "' in row " + std::to_string(rowIndex) +
                                     " is not a number (matrix '" + text + "')");
                if (parsed == ParsedNumber::NotFinite)
                    throw UsageError(what + ": '" + token + "' in row " + std::to_string(rowIndex) +
                                     " is not finite (matrix '" + text + "')");
                row.push_back(v);
            }
            if (row.empty())
                throw UsageError(what + ": row " + std::to_string(rowIndex) + " is empty (matrix '" + text +
                                 "'; rows are separated by ';')");
            if (!rows.empty() && row.size() != rows.front().size())
                throw UsageError(what + ": row " + std::to_string(rowIndex) + " has " + std::to_string(row.size()) +
                                 " entries but row 1 has " + std::to_string(rows.front().size()) + " (matrix '" +
                                 text + "')");
            rows.push_back(std::move(row));
        }
        if (rows.empty())
            throw UsageError(what + ": empty matrix '" + text + "' (write rows separated by ';', e.g. '0 1; 0 0')");
        if (!text.empty() && text.find_last_not_of(" \t") != std::string::npos &&
            text[text.find_last_not_of(" \t")] == ';')
            throw UsageError(what + ": matrix '" + text + "' ends with ';' (an empty row)");
        Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.front().size()));
        for (std::size_t i = 0; i < rows.size(); ++i)
            for (std::size_t j = 0; j < rows[i].size(); ++j)
                M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
        return M;
    }

    void writeMatrix(kinosteer::detail::JsonWriter &json, const Eigen::MatrixXd &M)
    {
        json.beginArray();
        for (Eigen::Index i = 0; i < M.rows(); ++i)
        {
            json.beginArray();
            for (Eigen::Index j = 0; j < M.cols(); ++j)
                json.value(M(i, j));
            json.endArray();
        }
        json.endArray();
    }

    std::string formatMatrix(const Eigen::MatrixXd &M, const std::string &indent)
    {
        std::string out;
        char buf[40];
        for (Eigen::Index i = 0; i < M.rows(); ++i)
        {
            out += indent + "[";
            for (Eigen::Index j = 0; j < M.cols(); ++j)
            {
                std::snprintf(buf, sizeof buf, "%s%.12g", j > 0 ? ", " : "", M(i, j));
                out += buf;
            }
            out += "]\n";
        }
        return out;
    }
}  // namespace kinosteer::cli

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// System keys for the plugin tests: numbers from a map, every other key its default.

#include <map>
#include <stdexcept>
#include <string>

#include "kinosteer/plugin/SystemPlugin.h"

namespace kinosteer::test
{
    /// Keys from a map of numbers (the rest take their defaults); fail() throws
    /// std::runtime_error("key K: message").
    class NumberKeys : public plugin::Keys
    {
    public:
        explicit NumberKeys(std::map<std::string, double> values = {}) : values_(std::move(values)) {}
        bool has(const std::string &key) const override { return values_.count(key) > 0; }
        double number(const std::string &key, double fallback) const override
        {
            const auto it = values_.find(key);
            return it == values_.end() ? fallback : it->second;
        }
        std::string string(const std::string &, const std::string &fallback) const override { return fallback; }
        [[noreturn]] void fail(const std::string &key, const std::string &message) const override
        {
            throw std::runtime_error("key " + key + ": " + message);
        }

    private:
        std::map<std::string, double> values_;
    };
}  // namespace kinosteer::test

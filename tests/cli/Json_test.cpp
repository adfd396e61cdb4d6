// SPDX-License-Identifier: BSD-3-Clause
// The one JSON writer (detail/Json.h): escaping, UTF-8, numbers, the non-finite policy, misuse;
// its output parsed back by Python's json module (an independent parser), and summary.json of
// experiments and planners whose names hold `\`, a tab, `"`, a newline and non-ASCII text.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "detail/Json.h"
#include "detail/Parse.h"
#include "harness/Report.h"

using kinosteer::detail::JsonWriter;
using kinosteer::detail::jsonString;
using kinosteer::detail::NonFinite;

namespace
{
    /// Names that broke summary.json when it was concatenated through the HTML escaper.
    const std::vector<std::string> kNastyNames = {
        "back\\slash", "tab\there", "quote\"d", "new\nline", "carriage\rreturn", "bell\x07",
        "caf\xc3\xa9 \xe2\x80\x94 \xe6\x97\xa5\xe6\x9c\xac \xf0\x9f\x9a\x97",  // café — 日本 🚗
        "<html>&amp;'", "\x1f\x7f", ""};

    /// Python's json module takes NaN and Infinity unless told not to: JSON has neither.
    const std::string kStrict =
        "def strict(token):\n"
        "    raise ValueError('not JSON: ' + token)\n";

    std::string tempPath(const std::string &name)
    {
        return (std::filesystem::temp_directory_path() / ("kinosteer_json_test_" + name)).string();
    }

    void writeFile(const std::string &path, const std::string &text)
    {
        std::ofstream f(path, std::ios::binary);
        f << text;
    }

    /// Runs Python's json module on @p json with @p script (which reads sys.argv[1] and
    /// prints "OK" or what is wrong); returns its output.
    std::string python(const std::string &json, const std::string &script, const std::string &tag)
    {
        const std::string jsonPath = tempPath(tag + ".json"), scriptPath = tempPath(tag + ".py");
        writeFile(jsonPath, json);
        writeFile(scriptPath, script);
        const std::string cmd = std::string(KINOSTEER_PYTHON) + " " + scriptPath + " " + jsonPath + " 2>&1";
        std::string out;
        FILE *p = popen(cmd.c_str(), "r");
        if (!p)
            return "cannot run " + cmd;
        char buf[4096];
        std::size_t n;
        while ((n = std::fread(buf, 1, sizeof buf, p)) > 0)
            out.append(buf, n);
        const int rc = pclose(p);
        if (rc != 0)
            out += "\n[exit " + std::to_string(rc) + "]";
        return out;
    }
}  // namespace

TEST(Json, EscapesWhatRfc8259Requires)
{
    EXPECT_EQ(jsonString("a\"b"), "\"a\\\"b\"");
    EXPECT_EQ(jsonString("a\\b"), "\"a\\\\b\"");
    EXPECT_EQ(jsonString("\t\n\r\b\f"), "\"\\t\\n\\r\\b\\f\"");
    EXPECT_EQ(jsonString(std::string("\x01\x1f\0", 3)), "\"\\u0001\\u001f\\u0000\"");
    EXPECT_EQ(jsonString("/<>&'\x7f"), "\"/<>&'\x7f\"") << "nothing else is escaped";
    EXPECT_EQ(jsonString("caf\xc3\xa9 \xf0\x9f\x9a\x97"), "\"caf\xc3\xa9 \xf0\x9f\x9a\x97\"") << "UTF-8 passes through";
}

TEST(Json, InvalidUtf8BecomesTheReplacementCharacter)
{
    const std::string r = "\xef\xbf\xbd";
    EXPECT_EQ(jsonString("a\xff" "b"), "\"a" + r + "b\"");
    EXPECT_EQ(jsonString("\xc3"), "\"" + r + "\"") << "a truncated sequence";
    EXPECT_EQ(jsonString("\xc0\xaf"), "\"" + r + r + "\"") << "an overlong '/'";
    EXPECT_EQ(jsonString("\xed\xa0\x80"), "\"" + r + r + r + "\"") << "a UTF-16 surrogate";
    EXPECT_EQ(jsonString("\xf4\x90\x80\x80"), "\"" + r + r + r + r + "\"") << "above U+10FFFF";
}

TEST(Json, NumbersAndTheNonFinitePolicy)
{
    std::ostringstream out;
    JsonWriter j(out, NonFinite::Null);
    j.beginArray().value(0.1).value(2.0).value(-0.0).value(1e300).value(std::nan("")).value(-INFINITY);
    j.value(std::numeric_limits<std::uint64_t>::max()).value(-3).value(true).null().endArray();
    EXPECT_EQ(out.str(), "[0.1,2,-0.0,1e+300,null,null,18446744073709551615,-3,true,null]\n");

    std::ostringstream strict;
    JsonWriter s(strict);
    s.beginObject().key("x");
    EXPECT_THROW(s.value(std::numeric_limits<double>::infinity()), std::domain_error);
}

TEST(Json, MisuseIsALogicError)
{
    std::ostringstream out;
    JsonWriter j(out);
    j.beginObject();
    EXPECT_THROW(j.value(1), std::logic_error) << "a value without a key";
    j.key("a");
    EXPECT_THROW(j.key("b"), std::logic_error) << "two keys in a row";
    j.value(1);
    EXPECT_THROW(j.endArray(), std::logic_error);
    j.endObject();
    EXPECT_TRUE(j.done());
    EXPECT_THROW(j.value(2), std::logic_error) << "a second top-level value";
    EXPECT_EQ(out.str(), "{\"a\":1}\n");
}

TEST(Json, PythonReadsBackNamesAndBitExactDoubles)
{
    // Doubles: extremes, subnormals and seeded random bit patterns, compared bit for bit
    // (Python's float repr and json read the shortest form back exactly).
    std::vector<double> values = {0.1, 1.0 / 3.0, -0.0, 5e-324, 2.2250738585072014e-308,
                                  std::numeric_limits<double>::max(), 9007199254740993.0, 1e21, 123456789.125};
    const std::uint64_t seed = 4242;
    std::mt19937_64 rng(seed);
    while (values.size() < 2000)
    {
        const std::uint64_t bits = rng();
        double v = 0.0;
        std::memcpy(&v, &bits, sizeof v);
        if (std::isfinite(v))
            values.push_back(v);
    }
    std::ostringstream out;
    JsonWriter j(out);
    j.beginObject().key("names").beginArray();
    for (const auto &n : kNastyNames)
        j.value(n);
    j.endArray().key(kNastyNames[0]).value(kNastyNames[1]).key("bits").beginArray();
    for (double v : values)
    {
        std::uint64_t bits;
        std::memcpy(&bits, &v, sizeof v);
        j.value(bits);
    }
    j.endArray().member("values", values).endObject();

    std::string expectedNames = "[";
    for (const auto &n : kNastyNames)
    {
        expectedNames += expectedNames.size() > 1 ? "," : "";
        for (unsigned char c : n)
            expectedNames += std::to_string(c) + " ";
    }
    expectedNames += "]";
    const std::string script =
        "import json, struct, sys\n" + kStrict +
        "d = json.load(open(sys.argv[1], encoding='utf-8'), parse_constant=strict)\n"
        "names = '[' + ','.join(' '.join(str(b) for b in n.encode('utf-8')) + (' ' if n else '') "
        "for n in d['names']) + ']'\n"
        "if names != " + std::string("'") + expectedNames + "':\n"
        "    print('names differ:', names)\n"
        "if d['back\\\\slash'] != 'tab\\there':\n"
        "    print('a key with a backslash lost its value')\n"
        "bad = [(b, v) for b, v in zip(d['bits'], d['values']) if struct.unpack('<Q', struct.pack('<d', v))[0] != b]\n"
        "if bad or len(d['bits']) != len(d['values']):\n"
        "    print('not bit-exact:', bad[:5])\n"
        "print('OK')\n";
    EXPECT_EQ(python(out.str(), script, "roundtrip"), "OK\n") << "seed " << seed;

    // And our own parser reads every value back bit-exactly too.
    for (double v : values)
    {
        double back = 0.0;
        ASSERT_EQ(kinosteer::parseDouble(kinosteer::formatDouble(v), back), kinosteer::ParsedNumber::Ok);
        EXPECT_EQ(std::memcmp(&back, &v, sizeof v), 0) << kinosteer::formatDouble(v) << " seed " << seed;
    }
}

TEST(Json, SummaryJsonOfNastyNamesIsValid)
{
    using namespace kinosteer::harness;
    std::vector<ReportInput> inputs;
    for (int log = 0; log < 2; ++log)
    {
        ReportInput in;
        in.label = kNastyNames[log] + "label";
        in.log = "dir\\" + kNastyNames[2] + ".log";
        in.config = kNastyNames[3] + ".cfg";
        in.experiment.name = kNastyNames[log + 4];
        in.experiment.timeLimit = 0.1;
        in.experiment.runCount = 2;
        in.experiment.properties["harness overhead REAL"] = "0.25";
        for (std::size_t k = 0; k < kNastyNames.size(); ++k)
        {
            PlannerRecord p;
            p.name = kNastyNames[k] + "[" + std::to_string(k) + "]";
            p.common["steer mode"] = kNastyNames[(k + 1) % kNastyNames.size()];
            p.runs.push_back({{"solved BOOLEAN", "1"}, {"time REAL", "0.5"}, {"path length REAL", "3.25"}});
            p.runs.push_back({{"solved BOOLEAN", "0"}, {"time REAL", "0.1"}});
            in.experiment.planners.push_back(p);
        }
        in.sidecar.warnings = {kNastyNames[0], kNastyNames[6]};
        inputs.push_back(in);
    }
    // One experiment's report, then the comparison of both.
    const std::string single = renderReport({inputs[0]}).json;
    const std::string comparison = renderReport(inputs).json;
    std::string names = "[";
    for (const auto &n : kNastyNames)
        names += jsonString(n) + ",";
    names.back() = ']';
    const std::string script =
        "import json, sys\n" + kStrict +
        "names = " + names + "\n"
        "d = json.load(open(sys.argv[1], encoding='utf-8'), parse_constant=strict)\n"
        "logs = d['logs'] if 'logs' in d else [d]\n"
        "for i, log in enumerate(logs):\n"
        "    got = [p['name'] for p in log['planners']]\n"
        "    want = [n + '[%d]' % k for k, n in enumerate(names)]\n"
        "    if got != want: print('planner names differ:', got)\n"
        "    if [p['mode'] for p in log['planners']] != names[1:] + names[:1]: print('modes differ')\n"
        "    if log['experiment'] != names[i + 4]: print('experiment name differs:', log['experiment'])\n"
        "    if log['config'] != names[3] + '.cfg': print('config differs')\n"
        "    if log['warnings'] != [names[0], names[6]]: print('warnings differ')\n"
        "    if log['harness_overhead'] != 0.25 or log['planner_data_time'] is not None: print('properties')\n"
        "    if log['planners'][0]['success_rate'] != 0.5 or log['planners'][0]['median_cusps'] is not None:\n"
        "        print('figures differ:', log['planners'][0])\n"
        "if 'logs' in d:\n"
        "    if [l['label'] for l in d['logs']] != [names[0] + 'label', names[1] + 'label']: print('labels')\n"
        "    if len(d['comparison']) != len(names): print('comparison rows')\n"
        "print('OK')\n";
    // The Python string literal of the names: JSON string syntax is valid Python here.
    EXPECT_EQ(python(single, script, "single"), "OK\n") << single;
    EXPECT_EQ(python(comparison, script, "comparison"), "OK\n") << comparison;
}

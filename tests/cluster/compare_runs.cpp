// SPDX-License-Identifier: BSD-3-Clause
// cluster_compare_runs WHOLE.log MERGED.log: checks that a merged shard log is the unsharded
// run's apart from what timed, seeded planning changes from run to run. Compared exactly:
// the experiment header (name, OMPL version, seed, time and memory limits, run count), every
// experiment property but the timings (harness overhead, planner data time) — so the
// config hash, config, system and shard ("0/1") —, the planners in order with their
// parameters and progress property names, per planner the number of runs, each run's seed
// in run order and the names of its properties, no crashed run, and the drawing sidecars'
// world and warnings (and that each has a best path for the same planners, or says which
// differ). Not compared: times, solved/status, lengths and every other planning outcome.

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "harness/BenchmarkLogReader.h"
#include "harness/Report.h"

using namespace kinosteer::harness;

namespace
{
    int failures = 0;

    void check(bool ok, const std::string &what)
    {
        if (!ok)
        {
            std::cerr << "cluster_compare_runs: differs: " << what << "\n";
            ++failures;
        }
    }

    std::string keys(const std::map<std::string, std::string> &m)
    {
        std::string s;
        for (const auto &[k, v] : m)
            s += k + ";";
        return s;
    }

    /// The sidecar text up to its paths (the world and the warnings).
    std::string world(const DrawingSidecar &s)
    {
        DrawingSidecar w = s;
        w.paths.clear();
        std::ostringstream out;
        writeDrawing(out, w);
        return out.str();
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc != 3)
    {
        std::cerr << "usage: cluster_compare_runs WHOLE.log MERGED.log\n";
        return 2;
    }
    try
    {
        const ReportInput a = readReportInput(argv[1]), b = readReportInput(argv[2]);
        const Experiment &x = a.experiment, &y = b.experiment;
        check(x.name == y.name, "name " + x.name + " vs " + y.name);
        check(x.omplVersion == y.omplVersion, "OMPL version");
        check(x.seed == y.seed, "seed");
        check(x.timeLimit == y.timeLimit, "time limit");
        check(x.memoryLimit == y.memoryLimit, "memory limit");
        check(x.runCount == y.runCount, "run count");
        auto untimed = [](std::map<std::string, std::string> p) {
            p.erase("harness overhead REAL");
            p.erase("planner data time REAL");
            return p;
        };
        for (const auto &[k, v] : untimed(x.properties))
            check(untimed(y.properties).count(k) && untimed(y.properties).at(k) == v, "property " + k + " = " + v);
        check(keys(untimed(x.properties)) == keys(untimed(y.properties)),
              "property names " + keys(x.properties) + " vs " + keys(y.properties));
        check(x.properties.count("config hash STRING") == 1, "no config hash in " + a.log);
        check(x.planners.size() == y.planners.size(), "planner count");
        std::size_t runs = 0;
        for (std::size_t v = 0; v < x.planners.size() && v < y.planners.size(); ++v)
        {
            const PlannerRecord &p = x.planners[v], &q = y.planners[v];
            check(p.name == q.name, "planner " + std::to_string(v) + ": " + p.name + " vs " + q.name);
            check(p.common == q.common, p.name + ": parameters");
            check(p.progressProperties == q.progressProperties, p.name + ": progress properties");
            check(p.runs.size() == x.runCount && q.runs.size() == x.runCount, p.name + ": run count");
            for (std::size_t r = 0; r < p.runs.size() && r < q.runs.size(); ++r, ++runs)
            {
                const std::string run = p.name + " run " + std::to_string(r);
                check(p.runs[r].at("seed INTEGER") == q.runs[r].at("seed INTEGER"),
                      run + ": seed " + p.runs[r].at("seed INTEGER") + " vs " + q.runs[r].at("seed INTEGER"));
                check(keys(p.runs[r]) == keys(q.runs[r]), run + ": property names");
                check(p.runs[r].at("crashed BOOLEAN") == "0" && q.runs[r].at("crashed BOOLEAN") == "0",
                      run + ": crashed");
            }
        }
        check(a.hasDrawing && b.hasDrawing, "a drawing sidecar is missing");
        check(world(a.sidecar) == world(b.sidecar), "the sidecars' world or warnings");
        std::string pa, pb;
        for (const auto &p : a.sidecar.paths)
            pa += p.planner + " ";
        for (const auto &p : b.sidecar.paths)
            pb += p.planner + " ";
        if (pa != pb)  // a planner that solved in one run only: planning outcome, not merging
            std::cerr << "cluster_compare_runs: note: best paths of " << pa << "vs " << pb << "\n";
        if (failures)
            return 1;
        std::cout << "cluster_compare_runs: " << argv[2] << " holds the " << x.planners.size() << " planners and "
                  << runs << " runs (seeds in order) of " << argv[1] << "\n";
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "cluster_compare_runs: " << e.what() << "\n";
        return 1;
    }
}

// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_analyze steer --system NAME --from X,Y,THETA --to X,Y,THETA [options] [--json]
// Dispatches to the systems registered with RegisterSteerSystem.

#include "Command.h"

namespace kinosteer::cli
{
    namespace
    {
        std::string steerUsage()
        {
            std::string u =
                "usage: kinosteer_analyze steer --system NAME --from STATE --to STATE [options] [--json]\n"
                "  STATE is comma-separated numbers (X,Y,THETA for the SE(2) systems).\n"
                "systems and their options:\n";
            for (const auto &[name, sys] : steerSystems())
                u += "  " + name + "  " + sys.options + "\n";
            return u;
        }

        int runSteer(const std::vector<std::string> &argv, std::ostream &out)
        {
            std::string system;
            for (std::size_t i = 0; i + 1 < argv.size(); ++i)
                if (argv[i] == "--system")
                    system = argv[i + 1];
                else if (argv[i].rfind("--system=", 0) == 0)
                    system = argv[i].substr(9);
            if (system.empty())
                throw UsageError("missing required option --system");
            auto it = steerSystems().find(system);
            if (it == steerSystems().end())
            {
                std::string known;
                for (const auto &kv : steerSystems())
                    known += (known.empty() ? "" : ", ") + kv.first;
                throw UsageError("unknown system '" + system + "' (known: " + known + ")");
            }
            std::vector<std::string> valued = {"system", "from", "to"};
            valued.insert(valued.end(), it->second.valued.begin(), it->second.valued.end());
            std::vector<std::string> flags = {"json"};
            flags.insert(flags.end(), it->second.flags.begin(), it->second.flags.end());
            Args args(argv, valued, flags);
            return it->second.run(args, out);
        }

        // The usage text is built lazily because the systems register in any order.
        const RegisterCommand reg("steer", "optimal steering between two states of a system",
                                  "usage: kinosteer_analyze steer --system NAME --from STATE --to STATE "
                                  "[options] [--json]\n  (kinosteer_analyze steer --system x lists the systems)\n",
                                  [](const std::vector<std::string> &a, std::ostream &out) {
                                      try
                                      {
                                          return runSteer(a, out);
                                      }
                                      catch (const UsageError &e)
                                      {
                                          throw UsageError(std::string(e.what()) + "\n\n" + steerUsage());
                                      }
                                  });
    }  // namespace
}  // namespace kinosteer::cli

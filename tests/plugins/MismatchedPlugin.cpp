// SPDX-License-Identifier: BSD-3-Clause
// A deliberately mismatched system plugin, compiled once per KINOSTEER_MISMATCH case:
//   ompl      the descriptor claims other OMPL headers (1.6.0)
//   layout    another compiler and a larger SystemSetup (as from another header version)
//   truncated a descriptor from an older header: it ends before the version strings
//   legacy    no descriptor at all, only the plugin ABI number of an older Kinosteer
// The loader must refuse each before calling kinosteer_plugin_create (which here returns
// nothing usable).
#include <cstddef>

#include "kinosteer/plugin/SystemPlugin.h"

namespace
{
    constexpr kinosteer::plugin::PluginDescriptor makeMismatched()
    {
        auto d = kinosteer::plugin::makeDescriptor<kinosteer::plugin::SystemSetup, kinosteer::plugin::KeyDoc>();
#if KINOSTEER_MISMATCH_OMPL
        kinosteer::plugin::descriptor_detail::copy(d.omplVersion, "1.6.0");
#elif KINOSTEER_MISMATCH_LAYOUT
        kinosteer::plugin::descriptor_detail::copy(d.compiler, "Clang 99.1.0");
        kinosteer::plugin::descriptor_detail::copy(d.compilerFamily, "Clang 99");
        d.sizeofSystemSetup += 8;
#elif KINOSTEER_MISMATCH_TRUNCATED
        d.size = offsetof(kinosteer::plugin::PluginDescriptor, kinosteerVersion);
        d.abi = 3;
#endif
        return d;
    }
}  // namespace

#if !KINOSTEER_MISMATCH_LEGACY
extern "C" BOOST_SYMBOL_EXPORT const kinosteer::plugin::PluginDescriptor *kinosteer_plugin_descriptor()
{
    static constexpr kinosteer::plugin::PluginDescriptor d = makeMismatched();
    return &d;
}
extern "C" BOOST_SYMBOL_EXPORT int kinosteer_plugin_abi() { return kinosteer::plugin::kPluginAbi; }
#else
extern "C" BOOST_SYMBOL_EXPORT int kinosteer_plugin_abi() { return 3; }
#endif
extern "C" BOOST_SYMBOL_EXPORT kinosteer::plugin::System *kinosteer_plugin_create() { return nullptr; }

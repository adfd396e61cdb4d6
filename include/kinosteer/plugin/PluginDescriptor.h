// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file PluginDescriptor.h
/// What a system plugin was built with, exported by every plugin next to its factory and
/// compared by the loader before it creates anything: the plugin ABI number, the Kinosteer
/// and OMPL versions, the compiler, the C++ library's string ABI and the size of every type
/// the plugin and the harness hand each other. A plugin built against another OMPL, another
/// compiler or an older header is refused with a message that names both sides, instead of
/// crashing inside a virtual call.
///
/// The descriptor is plain C data (fixed-size character arrays, 32-bit integers) so that it
/// can be read even from a plugin whose C++ types differ from the loader's.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/config.h>

#include "kinosteer/Version.h"
#include "kinosteer/steering/Pose2.h"

namespace kinosteer::plugin
{
    /// Bumped whenever the plugin interface changes incompatibly.
    inline constexpr int kPluginAbi = 4;

    /// First field of every descriptor: "KSPD".
    inline constexpr std::uint32_t kDescriptorMagic = 0x4450534bu;

    /// The build facts of one side (plugin or loader). Fields are only ever appended; `size`
    /// tells the reader how many of them the writer knew.
    struct PluginDescriptor
    {
        std::uint32_t magic;             ///< kDescriptorMagic
        std::uint32_t size;              ///< sizeof(PluginDescriptor) where it was built
        std::uint32_t abi;               ///< kPluginAbi
        char kinosteerVersion[24];       ///< KINOSTEER_VERSION of the headers it was built with
        char omplVersion[24];            ///< OMPL_MAJOR.MINOR.PATCH of the OMPL headers
        char compiler[64];               ///< e.g. "GCC 12.2.0" (reported)
        char compilerFamily[24];         ///< e.g. "GCC 12" (compared: same family, same major)
        std::uint32_t cxx11StringAbi;    ///< _GLIBCXX_USE_CXX11_ABI (1, 0, or 2 = not libstdc++)
        std::uint32_t sizeofPointer;     ///< sizeof(void *)
        std::uint32_t sizeofString;      ///< sizeof(std::string)
        std::uint32_t sizeofFunction;    ///< sizeof(std::function<void()>)
        std::uint32_t sizeofSharedPtr;   ///< sizeof(std::shared_ptr<int>)
        std::uint32_t sizeofVector;      ///< sizeof(std::vector<int>)
        std::uint32_t sizeofPose2;       ///< sizeof(kinosteer::Pose2)
        std::uint32_t sizeofSystemSetup; ///< sizeof(plugin::SystemSetup)
        std::uint32_t sizeofKeyDoc;      ///< sizeof(plugin::KeyDoc)
    };

    namespace descriptor_detail
    {
        template <std::size_t N>
        constexpr void copy(char (&to)[N], const char *from)
        {
            std::size_t i = 0;
            for (; i + 1 < N && from[i] != '\0'; ++i)
                to[i] = from[i];
            for (; i < N; ++i)
                to[i] = '\0';
        }

#define KINOSTEER_DESCRIPTOR_STR2(x) #x
#define KINOSTEER_DESCRIPTOR_STR(x) KINOSTEER_DESCRIPTOR_STR2(x)
        inline constexpr const char *kOmplVersion = KINOSTEER_DESCRIPTOR_STR(OMPL_MAJOR_VERSION) "." KINOSTEER_DESCRIPTOR_STR(
            OMPL_MINOR_VERSION) "." KINOSTEER_DESCRIPTOR_STR(OMPL_PATCH_VERSION);
#if defined(__clang__)
        inline constexpr const char *kCompiler = "Clang " __clang_version__;
        inline constexpr const char *kCompilerFamily = "Clang " KINOSTEER_DESCRIPTOR_STR(__clang_major__);
#elif defined(__GNUC__)
        inline constexpr const char *kCompiler = "GCC " __VERSION__;
        inline constexpr const char *kCompilerFamily = "GCC " KINOSTEER_DESCRIPTOR_STR(__GNUC__);
#else
        inline constexpr const char *kCompiler = "unknown";
        inline constexpr const char *kCompilerFamily = "unknown";
#endif
#undef KINOSTEER_DESCRIPTOR_STR
#undef KINOSTEER_DESCRIPTOR_STR2
#if defined(_GLIBCXX_USE_CXX11_ABI)
        inline constexpr std::uint32_t kStringAbi = _GLIBCXX_USE_CXX11_ABI;
#else
        inline constexpr std::uint32_t kStringAbi = 2;
#endif
    }  // namespace descriptor_detail

    /// The descriptor of the translation unit that evaluates it: a plugin's (through
    /// KINOSTEER_SYSTEM_PLUGIN) or the loader's. @p SetupT and @p KeyDocT are SystemSetup and
    /// KeyDoc (templates only so that this header needs no definition of them).
    template <class SetupT, class KeyDocT>
    constexpr PluginDescriptor makeDescriptor()
    {
        PluginDescriptor d{};
        d.magic = kDescriptorMagic;
        d.size = sizeof(PluginDescriptor);
        d.abi = static_cast<std::uint32_t>(kPluginAbi);
        descriptor_detail::copy(d.kinosteerVersion, KINOSTEER_VERSION);
        descriptor_detail::copy(d.omplVersion, descriptor_detail::kOmplVersion);
        descriptor_detail::copy(d.compiler, descriptor_detail::kCompiler);
        descriptor_detail::copy(d.compilerFamily, descriptor_detail::kCompilerFamily);
        d.cxx11StringAbi = descriptor_detail::kStringAbi;
        d.sizeofPointer = sizeof(void *);
        d.sizeofString = sizeof(std::string);
        d.sizeofFunction = sizeof(std::function<void()>);
        d.sizeofSharedPtr = sizeof(std::shared_ptr<int>);
        d.sizeofVector = sizeof(std::vector<int>);
        d.sizeofPose2 = sizeof(Pose2);
        d.sizeofSystemSetup = sizeof(SetupT);
        d.sizeofKeyDoc = sizeof(KeyDocT);
        return d;
    }
}  // namespace kinosteer::plugin

// SPDX-License-Identifier: BSD-3-Clause
// The loader refuses plugins built differently from the harness, before it creates anything,
// and names both sides; every plugin the project builds carries a matching descriptor.
#include <gtest/gtest.h>

#include <cstddef>
#include <string>

#include "harness/PluginLoader.h"

using kinosteer::harness::describeMismatch;
using kinosteer::harness::PluginError;
using kinosteer::harness::PluginLoader;
using kinosteer::harness::thisBuildDescriptor;
namespace kp = kinosteer::plugin;

namespace
{
    /// The message PluginLoader::load(@p name) throws from the mismatched-plugin directory.
    std::string refusal(const std::string &name)
    {
        const PluginLoader loader(KINOSTEER_MISMATCHED_PLUGIN_DIR);
        try
        {
            loader.load(name);
        }
        catch (const PluginError &e)
        {
            return e.what();
        }
        ADD_FAILURE() << "plugin " << name << " was loaded";
        return "";
    }

    std::string harnessOmpl() { return std::string(thisBuildDescriptor().omplVersion); }
}  // namespace

TEST(PluginAbi, OwnDescriptorMatchesItself)
{
    const kp::PluginDescriptor d = thisBuildDescriptor();
    EXPECT_EQ(describeMismatch(&d, d), "");
    EXPECT_EQ(d.magic, kp::kDescriptorMagic);
    EXPECT_EQ(d.abi, static_cast<std::uint32_t>(kp::kPluginAbi));
    EXPECT_EQ(std::string(d.kinosteerVersion), KINOSTEER_VERSION);
    EXPECT_EQ(d.sizeofSystemSetup, sizeof(kp::SystemSetup));
    EXPECT_EQ(d.sizeofString, sizeof(std::string));
}

TEST(PluginAbi, OtherOmplIsRefusedNamingBothVersions)
{
    const std::string msg = refusal("mismatch_ompl");
    EXPECT_NE(msg.find("kinosteer_system_mismatch_ompl.so was built differently from this harness"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("OMPL version: plugin 1.6.0, harness " + harnessOmpl()), std::string::npos) << msg;
    EXPECT_EQ(msg.find("sizeof("), std::string::npos) << "only the OMPL version differs: " << msg;
}

TEST(PluginAbi, OtherCompilerAndLayoutAreRefusedFieldByField)
{
    const std::string msg = refusal("mismatch_layout");
    const kp::PluginDescriptor ours = thisBuildDescriptor();
    EXPECT_NE(msg.find("compiler: plugin Clang 99.1.0, harness " + std::string(ours.compiler)), std::string::npos) << msg;
    EXPECT_NE(msg.find("sizeof(SystemSetup): plugin " + std::to_string(ours.sizeofSystemSetup + 8) + ", harness " +
                       std::to_string(ours.sizeofSystemSetup)),
              std::string::npos)
        << msg;
    EXPECT_EQ(msg.find("OMPL version"), std::string::npos) << msg;
}

TEST(PluginAbi, OlderDescriptorIsReadOnlyAsFarAsItGoes)
{
    const std::string msg = refusal("mismatch_truncated");
    EXPECT_NE(msg.find("plugin ABI: plugin 3, harness " + std::to_string(kp::kPluginAbi)), std::string::npos) << msg;
    EXPECT_NE(msg.find("descriptor size: plugin " + std::to_string(offsetof(kp::PluginDescriptor, kinosteerVersion))),
              std::string::npos)
        << msg;
    // Nothing past its end was read, so no version or size line can appear.
    EXPECT_EQ(msg.find("OMPL version"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("sizeof("), std::string::npos) << msg;
}

TEST(PluginAbi, PluginWithoutDescriptorIsRefusedWithItsAbi)
{
    const std::string msg = refusal("mismatch_legacy");
    EXPECT_NE(msg.find("has no build descriptor: it was built for plugin ABI 3, this harness has plugin ABI " +
                       std::to_string(kp::kPluginAbi)),
              std::string::npos)
        << msg;
}

TEST(PluginAbi, BadMagicIsRefused)
{
    kp::PluginDescriptor d = thisBuildDescriptor();
    d.magic = 7;
    EXPECT_NE(describeMismatch(&d, thisBuildDescriptor()).find("not a Kinosteer plugin descriptor"), std::string::npos);
    EXPECT_NE(describeMismatch(nullptr, thisBuildDescriptor()).find("returned none"), std::string::npos);
}

TEST(PluginAbi, EveryBuiltPluginLoads)
{
    const PluginLoader loader;  // KINOSTEER_PLUGIN_PATH: the build's plugin directory
    const auto names = loader.available();
    ASSERT_GE(names.size(), 5u);
    for (const auto &n : names)
    {
        EXPECT_NO_THROW({
            const auto sys = loader.load(n);
            EXPECT_EQ(sys->system().name(), n);
        }) << n;
    }
}

// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <ompl/control/SpaceInformation.h>

#include <cstdlib>

#include "harness/PluginLoader.h"

using namespace kinosteer;
using namespace kinosteer::harness;

namespace
{
    /// Keys from a map, failing like the harness does.
    class MapKeys : public plugin::Keys
    {
    public:
        std::map<std::string, double> values;
        bool has(const std::string &k) const override { return values.count(k) != 0; }
        double number(const std::string &k, double fallback) const override
        {
            auto it = values.find(k);
            return it == values.end() ? fallback : it->second;
        }
        std::string string(const std::string &, const std::string &fallback) const override { return fallback; }
        [[noreturn]] void fail(const std::string &k, const std::string &m) const override
        {
            throw std::runtime_error("key '" + k + "' " + m);
        }
    };

    ompl::base::RealVectorBounds box()
    {
        ompl::base::RealVectorBounds b(2);
        b.setLow(-10);
        b.setHigh(10);
        return b;
    }
}  // namespace

TEST(PluginLoader, LoadsTheCarPluginsFromTheBuildTree)
{
    PluginLoader loader;
    const auto names = loader.available();
    EXPECT_NE(std::find(names.begin(), names.end(), "dubins"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "reeds_shepp"), names.end());
    for (const char *name : {"dubins", "reeds_shepp"})
    {
        const auto sys = loader.load(name);
        EXPECT_EQ(sys->system().name(), name);
        EXPECT_FALSE(sys->system().keys().empty());
        MapKeys keys;
        keys.values["turningradius"] = 2.5;
        const plugin::SystemSetup s = sys->system().create(keys, box());
        ASSERT_TRUE(s.steeringSpace);
        ASSERT_TRUE(s.controlSpace);
        EXPECT_EQ(s.symmetric, std::string(name) == "reeds_shepp");
        // The objects work: a distance, a steered and an unsteered propagator.
        auto a = s.steeringSpace->allocState(), b = s.steeringSpace->allocState();
        s.setPose(a, {0, 0, 0});
        s.setPose(b, {5, 0, 0});
        EXPECT_NEAR(s.steeringSpace->distance(a, b), 5.0, 1e-12);
        auto si = std::make_shared<ompl::control::SpaceInformation>(s.controlStateSpace, s.controlSpace);
        EXPECT_TRUE(s.propagator(si.get(), true)->canSteer());
        EXPECT_FALSE(s.propagator(si.get(), false)->canSteer());
        s.steeringSpace->freeState(a);
        s.steeringSpace->freeState(b);
        keys.values["turningradius"] = -1;
        try
        {
            sys->system().create(keys, box());
            ADD_FAILURE() << "negative radius accepted";
        }
        catch (const std::exception &e)
        {
            EXPECT_NE(std::string(e.what()).find("turningradius"), std::string::npos) << e.what();
        }
    }
}

TEST(PluginLoader, UnknownSystemListsWhatWasTried)
{
    PluginLoader loader("/nonexistent/plugins");
    EXPECT_EQ(loader.searchPath().front(), "/nonexistent/plugins");
    try
    {
        loader.load("hovercraft");
        FAIL();
    }
    catch (const PluginError &e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("no plugin for system 'hovercraft'"), std::string::npos) << m;
        EXPECT_NE(m.find("/nonexistent/plugins/kinosteer_system_hovercraft.so"), std::string::npos) << m;
        EXPECT_NE(m.find("available systems: dubins"), std::string::npos) << m;
    }
    EXPECT_THROW(loader.load("../evil"), PluginError);
    EXPECT_THROW(loader.load(""), PluginError);
}

TEST(PluginLoader, EnvironmentPathComesBeforeTheBuildTree)
{
    setenv("KINOSTEER_PLUGIN_PATH", "/tmp/a:/tmp/b", 1);
    PluginLoader loader("/tmp/x");
    unsetenv("KINOSTEER_PLUGIN_PATH");
    ASSERT_GE(loader.searchPath().size(), 4u);
    EXPECT_EQ(loader.searchPath()[0], "/tmp/x");
    EXPECT_EQ(loader.searchPath()[1], "/tmp/a");
    EXPECT_EQ(loader.searchPath()[2], "/tmp/b");
}

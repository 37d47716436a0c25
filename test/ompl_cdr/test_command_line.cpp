// The executables' option parser and JSON line: bad input is rejected with the option named.

#include <gtest/gtest.h>

#include <cmath>

#include "ompl_cdr/CommandLine.h"
#include "ompl_cdr/JsonObject.h"

using namespace ompl_cdr;

namespace
{
CommandLine makeCli()
{
    CommandLine cli("prog", "summary");
    cli.addOption("scenario", "FILE", "scenario", std::nullopt, true);
    cli.addOption("time", "S", "time", "60");
    cli.addOption("robots", "N", "robots");
    cli.addOption("planners", "A,B", "planners", "RRT,PRM");
    cli.addFlag("json", "json");
    return cli;
}

std::string errorOf(std::vector<const char*> args)
{
    args.insert(args.begin(), "prog");
    CommandLine cli = makeCli();
    try
    {
        cli.parse(static_cast<int>(args.size()), args.data());
        cli.getDouble("time", 0.0, 100.0);
        if (cli.given("robots"))
            cli.getInt("robots", 1, 64);
        cli.getList("planners");
    }
    catch (const UsageError& e)
    {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(FoundationCommandLine, ParsesValuesDefaultsAndFlags)
{
    CommandLine cli = makeCli();
    const char* args[] = {"prog", "--scenario", "a.yaml", "--time=2.5", "--json"};
    cli.parse(5, args);
    EXPECT_EQ(cli.get("scenario"), "a.yaml");
    EXPECT_DOUBLE_EQ(cli.getDouble("time", 0, 10), 2.5);
    EXPECT_TRUE(cli.flag("json"));
    EXPECT_FALSE(cli.has("robots"));
    EXPECT_EQ(cli.getList("planners"), (std::vector<std::string>{"RRT", "PRM"}));
    EXPECT_NE(cli.usage().find("--scenario FILE"), std::string::npos);
    CommandLine help = makeCli();
    const char* helpArgs[] = {"prog", "--help"};
    help.parse(2, helpArgs);  // --help needs no required option
    EXPECT_TRUE(help.helpRequested());
}

TEST(FoundationCommandLine, RejectsBadInput)
{
    EXPECT_EQ(errorOf({"--scenario", "a"}), "");
    EXPECT_NE(errorOf({}).find("--scenario"), std::string::npos);
    EXPECT_NE(errorOf({"--scenario", "a", "--bogus"}).find("--bogus"), std::string::npos);
    EXPECT_NE(errorOf({"--scenario", "a", "--time"}).find("--time"), std::string::npos);
    EXPECT_NE(errorOf({"--scenario", "a", "--time", "fast"}).find("not a number"), std::string::npos);
    EXPECT_NE(errorOf({"--scenario", "a", "--time", "nan"}).find("not a number"), std::string::npos);
    EXPECT_NE(errorOf({"--scenario", "a", "--time", "1e9"}).find("outside"), std::string::npos);
    EXPECT_NE(errorOf({"--scenario", "a", "--robots", "2.5"}).find("integer"), std::string::npos);
    EXPECT_NE(errorOf({"--scenario", "a", "--robots", "0"}).find("outside"), std::string::npos);
    EXPECT_NE(errorOf({"--scenario", "a", "--planners", "RRT,"}).find("empty"), std::string::npos);
    EXPECT_NE(errorOf({"--scenario", "a", "--scenario", "b"}).find("twice"), std::string::npos);
    EXPECT_NE(errorOf({"--scenario", "a", "stray"}).find("stray"), std::string::npos);
    EXPECT_NE(errorOf({"--scenario", "a", "--json=1"}).find("no value"), std::string::npos);
    EXPECT_NE(errorOf({"--scenario", "a", "--sce", "b"}).find("--sce"), std::string::npos);  // no guessing
    EXPECT_NE(errorOf({"--scenario="}).find("--scenario"), std::string::npos);
}

TEST(FoundationCommandLine, NegativeNumbersAreValues)
{
    CommandLine cli = makeCli();
    cli.addOption("range", "R", "range", "4");
    const char* args[] = {"prog", "--scenario", "a", "--range", "-1", "-h"};
    cli.parse(6, args);
    EXPECT_DOUBLE_EQ(cli.getDouble("range", -10, 10), -1.0);
    EXPECT_TRUE(cli.helpRequested());
}

TEST(FoundationCommandLine, RepeatableOptionKeepsEveryValueInOrder)
{
    CommandLine cli("prog", "summary");
    cli.addRepeatable("config", "SPEC", "a configuration", true);
    cli.addOption("seed", "K", "seed", "1");
    const char* args[] = {"prog", "--config", "a:x=1", "--config=b", "--seed", "3"};
    cli.parse(6, args);
    EXPECT_EQ(cli.getAll("config"), (std::vector<std::string>{"a:x=1", "b"}));
    EXPECT_NE(cli.usage().find("--config SPEC..."), std::string::npos);

    CommandLine missing("prog", "summary");
    missing.addRepeatable("config", "SPEC", "a configuration", true);
    const char* none[] = {"prog"};
    EXPECT_THROW(missing.parse(1, none), UsageError);
    // Only options declared repeatable may repeat.
    CommandLine twice("prog", "summary");
    twice.addRepeatable("config", "SPEC", "a configuration");
    twice.addOption("seed", "K", "seed");
    const char* seeds[] = {"prog", "--seed", "1", "--seed", "2"};
    EXPECT_THROW(twice.parse(5, seeds), UsageError);
}

TEST(FoundationJson, OneLineEscapedOrdered)
{
    JsonObject inner;
    inner.add("kind", "robot_contact").add("robots", std::vector<std::string>{"a", "b\"c"});
    JsonObject o;
    o.add("name", "x\ny").add("n", 3).add("ok", true).add("t", 0.1).add("inf", std::nan("")).add("v", inner);
    o.addOptional("none", std::optional<double>{});
    o.add("rows", std::vector<JsonObject>{inner, JsonObject().add("n", 1)});
    EXPECT_EQ(o.str(),
              "{\"name\":\"x\\ny\",\"n\":3,\"ok\":true,\"t\":0.1,\"inf\":null,"
              "\"v\":{\"kind\":\"robot_contact\",\"robots\":[\"a\",\"b\\\"c\"]},\"none\":null,"
              "\"rows\":[{\"kind\":\"robot_contact\",\"robots\":[\"a\",\"b\\\"c\"]},{\"n\":1}]}");
    for (double x : {1.0 / 3.0, 0.1, 1e-300, 123456789.125, -2.5})
        EXPECT_EQ(std::stod(JsonObject::number(x)), x);
    EXPECT_EQ(JsonObject::number(0.5), "0.5");
}

// cdr_retime_bench: cost of retiming one plan (temporal plan graph build + schedule) and of the per-robot
// shortening that follows it, on a fixed input plan (e.g. a lockstep plan written by
// `cdr_plan --param retime=0 --out FILE`), so the retimer can be profiled apart from planning.

#include <ompl/util/Console.h>
#include <algorithm>
#include <chrono>
#include <ctime>
#include <iostream>
#include <limits>

#include "ToolSupport.h"
#include "ompl_cdr/CommandLine.h"
#include "ompl_cdr/JsonObject.h"
#include "ompl_cdr/PlanIO.h"
#include "ompl_cdr/PlanShortener.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/Retimer.h"

using namespace ompl_cdr;

namespace
{
/// CPU seconds of this thread: on a shared, loaded machine steadier than wall time.
double threadSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

int main(int argc, char** argv)
{
    CommandLine cli(
        "cdr_retime_bench",
        "Retimes a plan file along its temporal plan graph and shortens it (as CDRRRT does after "
        "solving), reporting wall time, pair tests (the retimer's work count), precedences, "
        "makespans and the validator's verdict. Exit code: 0 valid result, 1 invalid, 2 bad input.");
    tools::addScenarioOptions(cli);
    tools::addProblemOptions(cli);
    cli.addOption("plan", "FILE", "plan file to retime (YAML, as written by cdr_plan)", std::nullopt, true);
    cli.addOption("seed", "S", "seed of the shortcut draws", "1");
    cli.addFlag("no-shorten", "retime only (no per-robot shortening)");
    cli.addFlag("no-validate", "skip the validator (profiling the retimer alone)");
    cli.addOption("graph-repeats", "K",
                  "also build the temporal plan graph of the input plan and of the result K times each "
                  "and report the median CPU seconds of one build (graph_input_cpu_s, graph_result_cpu_s)",
                  "0");
    cli.addFlag("json", "print one JSON object as the last line of stdout");
    long long seed = 1, repeats = 0;
    ProblemOptions options;
    const auto readOptions = [&]
    {
        tools::checkScenarioOptions(cli);
        seed = cli.getInt("seed", 1, 4294967295LL);
        repeats = cli.getInt("graph-repeats", 0, 1000);
        options = tools::readProblemOptions(cli);
    };
    if (const auto exitCode = cli.parseOrExit(argc, argv, readOptions))
        return *exitCode;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string scenarioFile = tools::scenarioSource(cli);
    Plan plan;
    MultiRobotProblemPtr problem;
    try
    {
        plan = readPlan(cli.get("plan"));
        problem = ProblemFactory::create(tools::loadScenarioForPlan(cli, plan), options);
    }
    catch (const std::exception& e)
    {
        std::cerr << "cdr_retime_bench: " << e.what() << "\n";
        return 2;
    }
    if (plan.robots.size() != problem->robotCount())
    {
        std::cerr << "cdr_retime_bench: " << cli.get("plan") << ": " << plan.robots.size()
                  << " robots, the scenario has " << problem->robotCount() << "\n";
        return 2;
    }

    // An unlimited pair-test count that still counts the work.
    constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max();
    TemporalPlanGraph::Options graphOptions;
    graphOptions.pairTestsLeft = std::make_shared<std::uint64_t>(kUnlimited);
    const Retimer base = Retimer::forProblem(*problem);
    const Retimer retimer(base.space(), base.metric(), base.radii(), graphOptions);

    const auto start = std::chrono::steady_clock::now();
    const double startCpu = threadSeconds();
    const std::optional<Plan> retimed = retimer.retime(plan);
    const double retimeSeconds = tools::secondsSince(start), retimeCpu = threadSeconds() - startCpu;
    const std::uint64_t retimeTests = kUnlimited - *graphOptions.pairTestsLeft;
    Plan result = retimed ? *retimed : plan;
    double shortenSeconds = 0.0, shortenCpu = 0.0;
    if (retimed && !cli.flag("no-shorten"))
    {
        const auto begin = std::chrono::steady_clock::now();
        const double beginCpu = threadSeconds();
        ompl::RNG rng(static_cast<std::uint32_t>(seed));
        PlanShortener::Options options;  // as CDRRRT: the input's graph predicts the first round's
        options.inputGraphPairTests = retimeTests;
        result = PlanShortener(retimer, problem->spaceInformation(), problem->checker(), options)
                     .shorten(result, rng);
        shortenSeconds = tools::secondsSince(begin);
        shortenCpu = threadSeconds() - beginCpu;
    }
    std::size_t precedences = 0;
    for (const RobotPlan& r : result.robots)
        precedences += r.precedences.size();
    const bool validate = !cli.flag("no-validate");
    const auto violation = validate ? problem->validator().firstViolation(result) : std::nullopt;

    // The median CPU time of one graph build of \a p (unlimited pair tests, as above).
    const auto medianBuild = [&](const Plan& p)
    {
        std::vector<double> seconds;
        for (long long k = 0; k < repeats; ++k)
        {
            TemporalPlanGraph::Options once;
            once.pairTestsLeft = std::make_shared<std::uint64_t>(kUnlimited);
            const double begin = threadSeconds();
            const auto graph = TemporalPlanGraph::build(p, retimer.radii(), retimer.metric(), once);
            seconds.push_back(threadSeconds() - begin);
        }
        std::sort(seconds.begin(), seconds.end());
        return seconds[seconds.size() / 2];
    };

    JsonObject out;
    out.add("scenario", problem->scenario().name).add("robots", problem->robotCount());
    out.add("input_makespan_s", plan.makespan).add("retimed", retimed.has_value());
    out.add("retime_s", retimeSeconds).add("retime_cpu_s", retimeCpu).add("retime_pair_tests", retimeTests);
    out.add("shorten_s", shortenSeconds)
        .add("shorten_cpu_s", shortenCpu)
        .add("pair_tests", kUnlimited - *graphOptions.pairTestsLeft);
    out.add("makespan_s", result.makespan).add("soc_s", result.sumOfCosts()).add("precedences", precedences);
    if (repeats > 0)
        out.add("graph_input_cpu_s", medianBuild(plan)).add("graph_result_cpu_s", medianBuild(result));
    if (validate)
        out.add("valid", !violation);
    if (violation)
        out.add("violation", violation->describe());
    if (cli.flag("json"))
        std::cout << out.str() << "\n";
    else
        std::cout << "retime " << retimeSeconds << " s (CPU " << retimeCpu << " s, " << retimeTests
                  << " pair tests), shorten " << shortenSeconds << " s (CPU " << shortenCpu
                  << " s); makespan " << plan.makespan << " -> " << result.makespan << ", " << precedences
                  << " precedences, " << (violation ? "INVALID" : "valid") << "\n";
    return violation ? 1 : 0;
}

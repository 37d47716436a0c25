#include "ompl_cdr/PlanReplay.h"

#include <algorithm>
#include <stdexcept>

namespace ompl_cdr
{
Plan PlanReplay::run(const Plan& plan, std::mt19937& rng) const
{
    const std::size_t n = plan.robots.size();
    // Node (i, k): robot i at its waypoint k. arrive[i][k], depart[i][k].
    std::vector<std::vector<double>> arrive(n), depart(n), delay(n);
    std::vector<std::vector<std::vector<std::pair<std::size_t, std::size_t>>>> waitsFor(n);
    std::vector<std::vector<std::vector<std::pair<std::size_t, std::size_t>>>> released(n);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t m = plan.robots[i].waypoints.size();
        arrive[i].assign(m, 0.0);
        depart[i].assign(m, 0.0);
        waitsFor[i].assign(m, {});
        released[i].assign(m, {});
        delay[i].resize(m);
        for (double& d : delay[i])
        {
            const bool held = uniform(rng) < delayProbability;
            const double amount = maxDelay * uniform(rng);
            d = held ? amount : 0.0;
        }
    }
    std::vector<std::vector<std::size_t>> pending(n);  // unmet precedences per node
    for (std::size_t i = 0; i < n; ++i)
    {
        pending[i].assign(plan.robots[i].waypoints.size(), 0);
        if (!honourPrecedences)
            continue;
        for (const Precedence& p : plan.robots[i].precedences)
        {
            waitsFor[i][p.waypoint].push_back({p.robot, p.reached});
            released[p.robot][p.reached].push_back({i, p.waypoint});
            ++pending[i][p.waypoint];
        }
    }
    // Each robot advances as far as its precedences let it; reaching a waypoint may release others.
    std::vector<std::size_t> at(n, 0);  // waypoint each robot is at (arrived, not yet departed)
    std::vector<std::size_t> ready;
    for (std::size_t i = 0; i < n; ++i)
        if (pending[i][0] == 0)
            ready.push_back(i);
    auto reach = [&](std::size_t i, std::size_t k)
    {
        for (const auto& [j, l] : released[i][k])
            if (--pending[j][l] == 0 && at[j] == l)
                ready.push_back(j);
    };
    for (std::size_t i = 0; i < n; ++i)
        reach(i, 0);
    std::size_t finished = 0;
    std::vector<char> done(n, 0);
    while (!ready.empty())
    {
        const std::size_t i = ready.back();
        ready.pop_back();
        const auto& w = plan.robots[i].waypoints;
        std::size_t k = at[i];
        while (true)
        {
            double leave = arrive[i][k] + delay[i][k];
            for (const auto& [j, l] : waitsFor[i][k])
                leave = std::max(leave, arrive[j][l]);
            depart[i][k] = leave;
            if (k + 1 == w.size())
            {
                done[i] = 1;
                ++finished;
                break;
            }
            arrive[i][k + 1] = leave + (w[k + 1].time - w[k].time);
            at[i] = ++k;
            reach(i, k);
            if (pending[i][k] > 0)
                break;  // released later by reach() of the robot it waits for
        }
    }
    if (finished != n)
        throw std::invalid_argument("PlanReplay: the plan's precedences form a cycle");

    Plan out;
    out.scenario = plan.scenario;
    out.dimension = plan.dimension;
    out.robots.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        RobotPlan& r = out.robots[i];
        r.name = plan.robots[i].name;
        const auto& w = plan.robots[i].waypoints;
        for (std::size_t k = 0; k < w.size(); ++k)
        {
            r.waypoints.push_back({arrive[i][k], w[k].pose});
            if (depart[i][k] > arrive[i][k] && k + 1 < w.size())
                r.waypoints.push_back({depart[i][k], w[k].pose});
        }
        out.makespan = std::max(out.makespan, r.waypoints.back().time);
    }
    return out;
}
}  // namespace ompl_cdr

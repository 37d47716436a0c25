#include "ompl_cdr/PlannerFactory.h"

#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <stdexcept>

#include "ompl_cdr/planners/CBSMP.h"
#include "ompl_cdr/planners/CDRRRT.h"
#include "ompl_cdr/planners/DRRRT.h"
#include "ompl_cdr/planners/DecoupledPRM.h"
#include "ompl_cdr/planners/MAPFC.h"
#include "ompl_cdr/planners/MRdRRT.h"

namespace og = ompl::geometric;

namespace ompl_cdr
{
namespace
{
template <typename RrtLike>
ompl::base::PlannerPtr rrtLike(const MultiRobotProblem& problem)
{
    auto planner = std::make_shared<RrtLike>(problem.spaceInformation());
    if (problem.options().range > 0.0)
        planner->setRange(problem.options().range);
    return planner;
}

/// Every planner the executables know. Add new planners here, one line each.
void registerBuiltinPlanners(PlannerFactory& factory)
{
    factory.add("RRT", "Composite RRT", &rrtLike<og::RRT>);
    factory.add("RRTConnect", "Composite RRTConnect", &rrtLike<og::RRTConnect>);
    factory.add("PRM", "Composite PRM",
                [](const MultiRobotProblem& p) { return std::make_shared<og::PRM>(p.spaceInformation()); });
    factory.add("DRRRT", "DR-RRT", &DRRRT::forProblem);
    factory.add("CDRRRT", "CDR-RRT", [](const MultiRobotProblem& p) { return CDRRRT::forProblem(p); });
    factory.add("DecoupledPRM", "Decoupled PRM", &DecoupledPRM::forProblem);
    factory.add("MRdRRT", "MRdRRT", &MRdRRT::forProblem);
    factory.add("MAPFC", "MAPFC", &MAPFC::forProblem);
    factory.add("CBSMP", "CBS-MP", &CBSMP::forProblem);
}
}  // namespace

PlannerFactory& PlannerFactory::instance()
{
    static PlannerFactory factory = []
    {
        PlannerFactory f;
        registerBuiltinPlanners(f);
        return f;
    }();
    return factory;
}

void PlannerFactory::add(const std::string& name, const std::string& displayName, Allocator allocator)
{
    entries_[name] = Entry{displayName, std::move(allocator)};
}

std::vector<std::string> PlannerFactory::names() const
{
    std::vector<std::string> out;
    for (const auto& [name, entry] : entries_)
        out.push_back(name);
    return out;
}

const std::string& PlannerFactory::displayName(const std::string& name) const
{
    auto it = entries_.find(name);
    if (it == entries_.end())
        throw std::invalid_argument("unknown planner '" + name + "'");
    return it->second.displayName;
}

ompl::base::PlannerPtr PlannerFactory::create(const std::string& name, const MultiRobotProblem& problem) const
{
    auto it = entries_.find(name);
    if (it == entries_.end())
    {
        std::string known;
        for (const auto& n : names())
            known += (known.empty() ? "" : ", ") + n;
        throw std::invalid_argument("unknown planner '" + name + "' (known: " + known + ")");
    }
    ompl::base::PlannerPtr planner = it->second.allocator(problem);
    planner->setName(it->second.displayName);
    return planner;
}
}  // namespace ompl_cdr

// cdr_collision_bench: cost of one composite validity check as the team grows (spatial hash vs all pairs).

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <limits>
#include <random>

#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/CommandLine.h"
#include "ompl_cdr/JsonObject.h"
#include "ompl_cdr/ProblemFactory.h"

using namespace ompl_cdr;

namespace
{
/// A square room whose area grows with N (constant robot density), with a pillar every `pitch` metres.
Scenario crowd(int n, double density, double pitch, double radius)
{
    Scenario s;
    s.name = "crowd_" + std::to_string(n);
    s.dimension = 2;
    s.workspace.dimension = 2;
    const double side = std::sqrt(n / density);
    s.workspace.bounds.min = {0, 0, 0};
    s.workspace.bounds.max = {side, side, 0};
    for (double x = pitch / 2; x < side; x += pitch)
        for (double y = pitch / 2; y < side; y += pitch)
        {
            skeleton::Box b;
            b.min = {x - 0.2, y - 0.2, 0};
            b.max = {x + 0.2, y + 0.2, 0};
            s.workspace.boxes.push_back(b);
        }
    for (int i = 0; i < n; ++i)
    {
        Robot r;
        r.name = "r" + std::to_string(i);
        r.geometry.shape = RobotGeometry::Shape::Disc;
        r.geometry.radius = radius;
        s.robots.push_back(r);
    }
    return s;
}

/// Random collision-free team placements (rejection sampling robot by robot).
std::vector<std::vector<Eigen::Isometry3d>> freePlacements(const Scenario& s, const CollisionChecker& c,
                                                           int count, std::mt19937& rng)
{
    std::uniform_real_distribution<double> ux(s.workspace.bounds.min.x(), s.workspace.bounds.max.x());
    std::uniform_real_distribution<double> uy(s.workspace.bounds.min.y(), s.workspace.bounds.max.y());
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    std::vector<std::vector<Eigen::Isometry3d>> out;
    for (int k = 0; k < count; ++k)
    {
        std::vector<Eigen::Isometry3d> poses;
        for (std::size_t i = 0; i < s.robots.size(); ++i)
        {
            for (int attempt = 0;; ++attempt)
            {
                Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
                p.linear() = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
                p.translation() = Eigen::Vector3d(ux(rng), uy(rng), 0.0);
                bool ok = c.robotValid(i, p);
                for (std::size_t j = 0; ok && j < i; ++j)
                    ok = c.pairFree(i, p, j, poses[j]);
                if (ok)
                {
                    poses.push_back(p);
                    break;
                }
                if (attempt > 100000)
                    throw std::runtime_error("could not place robot " + std::to_string(i));
            }
        }
        out.push_back(std::move(poses));
    }
    return out;
}

/// The same check with every robot pair tested: the baseline the spatial hash replaces.
bool allPairsValid(const CollisionChecker& c, const std::vector<Eigen::Isometry3d>& poses)
{
    for (std::size_t i = 0; i < poses.size(); ++i)
        if (!c.inBounds(i, poses[i]))
            return false;
    for (std::size_t i = 0; i < poses.size(); ++i)
        for (std::size_t j = i + 1; j < poses.size(); ++j)
            if (!c.pairFree(i, poses[i], j, poses[j]))
                return false;
    for (std::size_t i = 0; i < poses.size(); ++i)
        if (!c.obstacleFree(i, poses[i]))
            return false;
    return true;
}

/// Mean time of one call over a pass of \a calls calls, the fastest of \a passes passes: the machine is
/// shared, and the fastest pass is the one least disturbed by other processes.
template <typename F>
double microsecondsPerCall(F&& f, int calls, int passes)
{
    double best = std::numeric_limits<double>::infinity();
    for (int pass = 0; pass < passes; ++pass)
    {
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < calls; ++i)
            f(i);
        const auto t1 = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double, std::micro>(t1 - t0).count() / calls);
    }
    return best;
}
}  // namespace

int main(int argc, char** argv)
{
    CommandLine cli(
        "cdr_collision_bench",
        "Measures one composite validity check (every robot against bounds, obstacles and every other "
        "robot) on collision-free teams of growing size at constant density, through the spatial hash "
        "and through all pairs. Exit code: 0 done, 2 bad input.");
    cli.addOption("robots", "N,N,...", "team sizes", "10,50,100");
    cli.addOption("states", "K", "distinct free team placements per size", "20");
    cli.addOption("repeats", "R", "timed passes over the placements (the fastest pass is reported)", "100");
    cli.addOption("density", "PER_M2", "robots per square metre", "0.25");
    cli.addOption("pitch", "METRES", "spacing of the 0.4 m pillars", "3");
    cli.addOption("radius", "METRES", "robot (disc) radius", "0.15");
    cli.addOption("seed", "K", "random seed", "1");
    cli.addFlag("json", "print one JSON object as the last line of stdout");
    std::vector<int> sizes;
    int states = 0, repeats = 0;
    double density = 0, pitch = 0, radius = 0;
    long long seed = 1;
    const auto readOptions = [&]
    {
        for (long long n : cli.getIntList("robots", 1, 5000))
            sizes.push_back(static_cast<int>(n));
        states = static_cast<int>(cli.getInt("states", 1, 100000));
        repeats = static_cast<int>(cli.getInt("repeats", 1, 100000));
        density = cli.getDouble("density", 1e-3, 2.0);
        pitch = cli.getDouble("pitch", 0.5, 1e3);
        radius = cli.getDouble("radius", 1e-3, 1.0);
        seed = cli.getInt("seed", 0, 4294967295LL);
    };
    if (const auto exitCode = cli.parseOrExit(argc, argv, readOptions))
        return *exitCode;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::mt19937 rng(static_cast<std::uint32_t>(seed));
    std::vector<JsonObject> rows;
    std::cout << std::fixed << std::setprecision(2);
    std::cout << "robots  obstacles  hash_us  per_robot_us  all_pairs_us  si_isValid_us\n";
    for (int n : sizes)
    {
        Scenario s = crowd(n, density, pitch, radius);
        const auto placements =
            freePlacements(s, CollisionChecker(s, ProblemOptions{}.safetyMargin), states, rng);
        for (int i = 0; i < n; ++i)  // the problem needs a valid start and goal: two of the placements
        {
            s.robots[i].start.position = placements[0][i].translation();
            s.robots[i].goal.position = placements[states > 1 ? 1 : 0][i].translation();
        }
        auto problem =
            ProblemFactory::create(s);  // its checker is the planners' one (safety margin included)
        const CollisionChecker& c = *problem->checker();
        const int calls = states * repeats;
        int valid = 0;
        const double hash =
            microsecondsPerCall([&](int i) { valid += c.isValid(placements[i]); }, states, repeats);
        const double pairs =
            microsecondsPerCall([&](int i) { valid += allPairsValid(c, placements[i]); }, states, repeats);
        // Through OMPL (state -> poses -> check), as planners call it.
        std::vector<ompl::base::ScopedState<>> omplStates;
        for (const auto& poses : placements)
        {
            ompl::base::ScopedState<> st(problem->space());
            for (int i = 0; i < n; ++i)
            {
                Pose p;
                p.position = poses[i].translation();
                p.yaw = std::atan2(poses[i].linear()(1, 0), poses[i].linear()(0, 0));
                problem->space()->setPose(st.get(), i, p);
            }
            omplStates.push_back(st);
        }
        const auto& si = problem->spaceInformation();
        const double viaOmpl =
            microsecondsPerCall([&](int i) { valid += si->isValid(omplStates[i].get()); }, states, repeats);
        if (valid != 3 * calls)
        {
            std::cerr << "cdr_collision_bench: a free placement was reported in collision\n";
            return 1;
        }
        std::cout << std::setw(6) << n << std::setw(11) << c.obstacleObjectCount() << std::setw(9) << hash
                  << std::setw(14) << hash / n << std::setw(14) << pairs << std::setw(15) << viaOmpl << "\n";
        JsonObject row;
        row.add("robots", n).add("obstacles", static_cast<unsigned long>(c.obstacleObjectCount()));
        row.add("hash_us", hash).add("all_pairs_us", pairs).add("ompl_is_valid_us", viaOmpl);
        rows.push_back(row);
    }
    if (cli.flag("json"))
    {
        JsonObject out;
        out.add("states", states).add("repeats", repeats).add("density", density).add("results", rows);
        std::cout << out.str() << std::endl;
    }
    return 0;
}

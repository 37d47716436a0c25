#include "CrossingSchedule.h"

#include <algorithm>
#include <limits>

namespace ompl_cdr::detail
{
namespace
{
/// Earliest times of jobs taken in a fixed order of last entry: each as soon as its release, the spacing
/// behind the previous job of its direction and the exit of every earlier job of the other direction allow.
/// Every constraint only grows with earlier times, so this is the best schedule for that order.
class EarliestSchedule
{
public:
    EarliestSchedule(const std::vector<CrossingJob>& jobs, const std::vector<std::vector<double>>& spacing)
        : jobs_(jobs), spacing_(spacing)
    {
    }

    struct State
    {
        int last[2]{-1, -1};  ///< per direction (0: +1, 1: -1) the last job taken
        double lastIn[2]{0.0, 0.0}, lastOut[2]{0.0, 0.0};
        double makespan{0.0};
    };

    State add(const State& s, int j) const
    {
        const CrossingJob& job = jobs_[j];
        const int d = job.direction > 0 ? 0 : 1;
        double in = std::max(job.release, s.lastOut[1 - d]);
        double out = 0.0;
        if (s.last[d] >= 0)
        {
            const double gap = spacing_[s.last[d]][j];
            in = std::max(in, s.lastIn[d] + gap / jobs_[s.last[d]].speed);
            out = s.lastOut[d] + gap / job.speed;
        }
        out = std::max(out, in + job.crossing);
        State n = s;
        n.last[d] = j;
        n.lastIn[d] = in;
        n.lastOut[d] = out;
        n.makespan = std::max(s.makespan, out + job.tail);
        return n;
    }

    /// A lower bound on the makespan of every completion of \a s by the jobs not \a taken.
    double completionBound(const State& s, const std::vector<char>& taken) const
    {
        double bound = s.makespan;
        for (std::size_t j = 0; j < jobs_.size(); ++j)
            if (!taken[j])
            {
                const int d = jobs_[j].direction > 0 ? 0 : 1;
                bound = std::max(
                    bound, std::max(jobs_[j].release, s.lastOut[1 - d]) + jobs_[j].crossing + jobs_[j].tail);
            }
        return bound;
    }

private:
    const std::vector<CrossingJob>& jobs_;
    const std::vector<std::vector<double>>& spacing_;
};

double pairwiseBound(const std::vector<CrossingJob>& jobs)
{
    double bound = 0.0;
    for (const CrossingJob& a : jobs)
    {
        bound = std::max(bound, a.release + a.crossing + a.tail);
        for (const CrossingJob& b : jobs)
            if (a.direction != b.direction)
            {
                const double aFirst = std::max(a.release + a.crossing, b.release) + b.crossing + b.tail;
                const double bFirst = std::max(b.release + b.crossing, a.release) + a.crossing + a.tail;
                bound = std::max(bound, std::min(aFirst, bFirst));
            }
    }
    return bound;
}

bool sameJob(const CrossingJob& a, const CrossingJob& b, const std::vector<double>& sa,
             const std::vector<double>& sb)
{
    return a.direction == b.direction && a.release == b.release && a.crossing == b.crossing &&
           a.tail == b.tail && a.speed == b.speed && sa == sb;
}

class Search
{
public:
    Search(const std::vector<CrossingJob>& jobs, const std::vector<std::vector<double>>& spacing,
           std::size_t budget, std::chrono::steady_clock::time_point deadline)
        : jobs_(jobs), schedule_(jobs, spacing), budget_(budget), deadline_(deadline), taken_(jobs.size(), 0)
    {
        // Jobs that cannot be told apart are taken in index order only.
        twin_.assign(jobs.size(), -1);
        for (std::size_t j = 0; j < jobs.size(); ++j)
            for (std::size_t k = 0; k < j && twin_[j] < 0; ++k)
                if (sameJob(jobs[j], jobs[k], spacing[j], spacing[k]))
                    twin_[j] = static_cast<int>(k);
        order_.resize(jobs.size());
        for (std::size_t j = 0; j < jobs.size(); ++j)
            order_[j] = static_cast<int>(j);
        std::stable_sort(order_.begin(), order_.end(),
                         [&](int a, int b) { return jobs[a].release < jobs[b].release; });
    }

    /// The least makespan over all orders, or nothing if the budget or the deadline ran out.
    bool run(double& best)
    {
        best_ = std::numeric_limits<double>::infinity();
        visit({}, 0);
        best = best_;
        return !aborted_;
    }

private:
    void visit(const EarliestSchedule::State& s, std::size_t depth)
    {
        if (aborted_)
            return;
        if (depth == jobs_.size())
        {
            best_ = std::min(best_, s.makespan);
            return;
        }
        if (++nodes_ > budget_ || ((nodes_ & 1023) == 0 && std::chrono::steady_clock::now() > deadline_))
        {
            aborted_ = true;
            return;
        }
        if (schedule_.completionBound(s, taken_) >= best_)
            return;
        for (int j : order_)
        {
            if (taken_[j] || (twin_[j] >= 0 && !taken_[twin_[j]]))
                continue;
            taken_[j] = 1;
            visit(schedule_.add(s, j), depth + 1);
            taken_[j] = 0;
        }
    }

    const std::vector<CrossingJob>& jobs_;
    EarliestSchedule schedule_;
    std::size_t budget_, nodes_{0};
    std::chrono::steady_clock::time_point deadline_;
    std::vector<char> taken_;
    std::vector<int> twin_, order_;
    double best_{0.0};
    bool aborted_{false};
};
}  // namespace

CrossingBound crossingBound(const std::vector<CrossingJob>& jobs,
                            const std::vector<std::vector<double>>& spacing, std::size_t nodeBudget,
                            std::chrono::steady_clock::time_point deadline)
{
    CrossingBound result;
    result.makespan = pairwiseBound(jobs);
    if (jobs.empty())
    {
        result.exact = true;
        return result;
    }
    double best = 0.0;
    if (Search(jobs, spacing, nodeBudget, deadline).run(best))
    {
        result.makespan = std::max(result.makespan, best);
        result.exact = true;
    }
    return result;
}
}  // namespace ompl_cdr::detail

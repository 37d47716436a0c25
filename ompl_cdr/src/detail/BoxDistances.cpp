#include "BoxDistances.h"

#include <algorithm>
#include <limits>
#include <queue>

namespace ompl_cdr::detail
{
BoxDistances::BoxDistances(const FreeSpaceCells& cells, Clock::time_point deadline) : cells_(cells)
{
    if (!cells.complete())
        return;
    std::optional<FreeSpaceCells::Merged> merged = cells.merge(deadline);
    if (!merged)
        return;
    boxes_ = std::move(merged->boxes);
    boxOf_ = std::move(merged->boxOf);
    std::vector<std::pair<int, int>> pairs;
    const bool done = cells.forNeighbourPairs(
        [&](std::size_t c, std::size_t d)
        {
            const int a = boxOf_[c], b = boxOf_[d];
            // Neighbouring cells mostly repeat the last pair: skip those before sorting.
            if (a >= 0 && b >= 0 && a != b &&
                (pairs.empty() || pairs.back() != std::make_pair(std::min(a, b), std::max(a, b))))
                pairs.emplace_back(std::min(a, b), std::max(a, b));
        },
        deadline);
    if (!done || Clock::now() > deadline)
        return;
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    boxPortals_.assign(boxes_.size(), {});
    for (const auto& [a, b] : pairs)
    {
        const int id = static_cast<int>(portals_.size());
        portals_.push_back({boxes_[a].intersection(boxes_[b]), a, b});
        boxPortals_[a].push_back(id);
        boxPortals_[b].push_back(id);
    }
    complete_ = Clock::now() <= deadline;
}

std::vector<int> BoxDistances::boxesMeeting(const CellBox& region) const
{
    std::vector<int> out;
    for (std::size_t c : cells_.cellsMeeting(region))
        out.push_back(boxOf_[c]);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::optional<BoxDistances::Field> BoxDistances::from(const CellBox& source, Clock::time_point deadline) const
{
    if (!complete_)
        return std::nullopt;
    Field field;
    field.source = source;
    field.sourceBoxes = boxesMeeting(source);
    field.portal.assign(portals_.size(), std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    for (int b : field.sourceBoxes)
    {
        const CellBox start = source.intersection(boxes_[b]);
        for (int p : boxPortals_[b])
        {
            const double d = start.distance(portals_[p].region);
            if (d < field.portal[p])
            {
                field.portal[p] = d;
                open.push({d, p});
            }
        }
    }
    std::size_t pops = 0;
    while (!open.empty())
    {
        const auto [d, p] = open.top();
        open.pop();
        if (d > field.portal[p])
            continue;
        if ((++pops & 255) == 0 && Clock::now() > deadline)
            return std::nullopt;
        for (int b : {portals_[p].a, portals_[p].b})
            for (int q : boxPortals_[b])
            {
                const double e = d + portals_[p].region.distance(portals_[q].region);
                if (e < field.portal[q])
                {
                    field.portal[q] = e;
                    open.push({e, q});
                }
            }
    }
    return field;
}

double BoxDistances::to(const Field& field, const CellBox& target) const
{
    double best = std::numeric_limits<double>::infinity();
    for (int b : boxesMeeting(target))
    {
        const CellBox end = target.intersection(boxes_[b]);
        if (std::binary_search(field.sourceBoxes.begin(), field.sourceBoxes.end(), b))
            best = std::min(best, field.source.intersection(boxes_[b]).distance(end));
        for (int p : boxPortals_[b])
            best = std::min(best, field.portal[p] + portals_[p].region.distance(end));
    }
    return best;
}
}  // namespace ompl_cdr::detail

#include "ompl_cdr/TemporalPlanGraph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>
#include <unordered_map>

namespace ompl_cdr
{
namespace
{
using Vec3 = Eigen::Vector3d;

/// Pieces shorter than this (seconds) are no motion.
constexpr double kMinDuration = 1e-9;
/// Seconds an alignment cut leaves at least on either side.
constexpr double kMinPieceSeconds = 1e-6;
/// Rounds after the refinements that only cut unorderable pairs' moves at each other's piece times.
constexpr int kAlignRounds = 2;
/// Seconds by which a piece may overlap the next in the plan's timing and still count as before it.
constexpr double kTimeSlack = 1e-9;

double pointSegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

/// Distance between segments [p0, p1] and [q0, q1] (closest points of two segments, clamped).
double segmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1)
{
    const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    if (a <= 1e-18 && e <= 1e-18)
        return r.norm();
    if (a <= 1e-18)
        return pointSegmentDistance(p0, q0, q1);
    if (e <= 1e-18)
        return pointSegmentDistance(q0, p0, p1);
    const double c = d1.dot(r), b = d1.dot(d2), denom = a * e - b * b;
    double s = denom > 1e-18 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
    double t = (b * s + f) / e;
    if (t < 0.0)
    {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
    }
    else if (t > 1.0)
    {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
    }
    return (p0 + s * d1 - (q0 + t * d2)).norm();
}

/// Fractions 0 = f0 < f1 < ... = 1 at which a move from time \a t0 to \a t1 is cut: \a parts equal pieces,
/// also cut at the \a times inside it.
std::vector<double> cutFractions(std::size_t parts, const std::vector<double>& times, double t0, double t1)
{
    std::vector<double> at;
    for (std::size_t k = 0; k <= parts; ++k)
        at.push_back(static_cast<double>(k) / static_cast<double>(parts));
    for (double t : times)
        if (t > t0 && t < t1)
            at.push_back((t - t0) / (t1 - t0));
    std::sort(at.begin(), at.end());
    // Cuts closer than kMinPieceSeconds make no piece of their own (speeds of shorter ones drown in
    // round-off).
    const double minFraction = std::max(1e-9, kMinPieceSeconds / (t1 - t0));
    std::vector<double> kept{0.0};
    for (double f : at)
        if (f - kept.back() > minFraction && 1.0 - f > minFraction)
            kept.push_back(f);
    kept.push_back(1.0);
    return kept;
}

struct CellKey
{
    long long x, y, z;
    bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash
{
    std::size_t operator()(const CellKey& k) const
    {
        return static_cast<std::size_t>(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
    }
};

/// A robot's own straight move (waits left out) with the time span it had in the plan.
struct Move
{
    Pose from, to;
    double t0, t1;
};
}  // namespace

/// One graph build. The refinement rounds only need the pairs that moved at the same time in the plan (a
/// time window per grid cell finds them); the precedences between pairs that did not are searched once, on
/// the final pieces, and only those no earlier precedence implies are kept (vector clocks), which is what
/// keeps robots passing the same places many times cheap.
class TemporalPlanGraph::Builder
{
public:
    Builder(const Plan& plan, const std::vector<double>& radii, const MakespanMetric& metric,
            const Options& options);
    std::optional<TemporalPlanGraph> build();

private:
    /// A piece as the cell lists hold it: what the searches compare, next to each other in memory.
    struct Entry
    {
        double t0, t1;
        std::size_t robot, local, piece;
    };
    /// The pieces of one robot in a cell: [begin, end) of Cell::byRobot.
    struct Run
    {
        std::size_t robot, begin, end;
    };
    /// Pieces whose midpoints fall in one cell of the spatial hash, by start time, and by robot and end time.
    struct Cell
    {
        std::vector<Entry> byStart, byRobot;
        std::vector<Run> runs;
        double maxSpan{0.0};                  ///< longest time span of a piece in the cell
        std::vector<std::size_t> neighbours;  ///< the cells around it and itself (indices into cells_)
    };
    enum class Outcome
    {
        Ordered,  ///< every simultaneous pair ordered, no piece to refine
        Refine,   ///< some moves cut finer: another round
        GiveUp    ///< stopped, out of pair tests, or unorderable after the last round
    };

    double travel(std::size_t robot, const Pose& a, const Pose& b) const;
    void collectMoves();
    TemporalPlanGraph cutPieces();
    void buildGrid(const TemporalPlanGraph& g);
    CellKey keyOf(const Piece& p) const;
    bool stopped() const { return options_.stop && options_.stop(); }
    /// Counts one pair test; false once the shared budget is spent. A spent budget stays at 0 (a
    /// post-decrement would wrap it to 2^64 - 1, and the next build sharing it would run unbounded).
    bool spendPairTest() const
    {
        std::uint64_t* left = options_.pairTestsLeft.get();
        if (!left)
            return true;
        if (*left == 0)
            return false;
        --*left;
        return true;
    }
    bool conflict(const Piece& a, const Piece& b) const;
    Outcome orderSimultaneous(TemporalPlanGraph& g, int round);
    /// What one round's simultaneous pairs ask for.
    struct Refinement
    {
        std::vector<char> refine;  ///< per piece: its move is cut finer
        int round{0};
        bool unorderable{false}, refinable{false};
    };
    /// Orders the simultaneous conflicting pairs between the pieces of \a home and \a other; false once
    /// out of pair tests.
    bool orderCellPairs(TemporalPlanGraph& g, const Cell& home, const Cell& other, Refinement& r);
    void orderPair(TemporalPlanGraph& g, std::size_t p, std::size_t q, Refinement& r);
    bool linkSequential(TemporalPlanGraph& g) const;
    /// Of every robot whose pieces near b's ended before b started, the latest one conflicting with b that
    /// \a clock does not cover, in \a found (and the robot in \a latest); false once out of pair tests.
    bool findLatestConflicts(const TemporalPlanGraph& g, std::size_t b, const std::vector<int>& clock,
                             std::vector<int>& found, std::vector<std::size_t>& latest) const;
    static void keepLatestPerRobot(TemporalPlanGraph& g);

    const Plan& plan_;
    const std::vector<double>& radii_;
    const MakespanMetric& metric_;
    const Options& options_;
    const std::size_t n_;
    const int dim_;
    double maxRadius_{0.0}, maxStep_{0.0}, finest_{0.0}, cell_{1.0};
    std::vector<std::vector<Move>> moves_;
    /// Pieces per move; a move's pieces are cut finer where a pair cannot be ordered or one trails another.
    std::vector<std::vector<std::size_t>> cuts_;
    /// Times at which a move is also cut: those of the pieces of other robots it could not be ordered
    /// with, so that the two move piece by piece in step (a robot tailing another closer than a piece
    /// length is orderable only so, however fine both are cut).
    std::vector<std::vector<std::vector<double>>> aligned_;
    std::vector<std::pair<std::size_t, std::size_t>> origin_;  ///< (robot, move) of every piece
    std::vector<std::size_t> local_;                           ///< index of every piece in its robot's chain
    std::vector<Cell> cells_;
    std::vector<std::size_t> cellOf_;  ///< the cell of every piece
};

TemporalPlanGraph::Builder::Builder(const Plan& plan, const std::vector<double>& radii,
                                    const MakespanMetric& metric, const Options& options)
    : plan_(plan),
      radii_(radii),
      metric_(metric),
      options_(options),
      n_(plan.robots.size()),
      dim_(plan.dimension)
{
    if (radii.size() != n_ || metric.robotCount() != n_)
        throw std::invalid_argument("TemporalPlanGraph: one radius and one speed per robot of the plan");
    maxRadius_ = n_ ? *std::max_element(radii.begin(), radii.end()) : 0.0;
    maxStep_ = options.maxStep;
    if (!(maxStep_ > 0.0))
        maxStep_ = n_ ? std::max(1e-3, 2.0 * *std::min_element(radii.begin(), radii.end())) : 1.0;
    finest_ = maxStep_ / 8.0;
}

double TemporalPlanGraph::Builder::travel(std::size_t robot, const Pose& a, const Pose& b) const
{
    double d = (b.position - a.position).norm();
    if (metric_.countsRotation(robot))
        d += rotationAngle(a, b, dim_) * radii_[robot];
    return d;
}

std::optional<TemporalPlanGraph> TemporalPlanGraph::Builder::build()
{
    collectMoves();
    // After the refinements, rounds that only align the moves of unorderable pairs.
    const int lastRound = options_.refinements + kAlignRounds;
    for (int round = 0; round <= lastRound; ++round)
    {
        if (stopped())
            return std::nullopt;
        TemporalPlanGraph g = cutPieces();
        buildGrid(g);
        const Outcome outcome = orderSimultaneous(g, round);
        if (outcome == Outcome::GiveUp)
            return std::nullopt;
        if (outcome == Outcome::Refine)
            continue;
        if (!linkSequential(g))
            return std::nullopt;
        keepLatestPerRobot(g);
        g.source_ = plan_;
        return g;
    }
    return std::nullopt;
}

void TemporalPlanGraph::Builder::collectMoves()
{
    // Each robot's own segments, collinear runs at one velocity merged, waits left out.
    moves_.assign(n_, {});
    for (std::size_t i = 0; i < n_; ++i)
    {
        const auto& w = plan_.robots[i].waypoints;
        auto& list = moves_[i];
        for (std::size_t k = 0; k + 1 < w.size(); ++k)
        {
            if (metric_.robotDuration(i, w[k].pose, w[k + 1].pose) <= kMinDuration)
                continue;
            if (!list.empty() && list.back().t1 == w[k].time && !metric_.countsRotation(i))
            {
                Move& last = list.back();
                const Vec3 v0 = (last.to.position - last.from.position) / (last.t1 - last.t0);
                const Vec3 v1 = (w[k + 1].pose.position - w[k].pose.position) / (w[k + 1].time - w[k].time);
                if ((v1 - v0).norm() <= 1e-9 * std::max(1.0, v0.norm()))
                {
                    last.to = w[k + 1].pose;
                    last.t1 = w[k + 1].time;
                    continue;
                }
            }
            list.push_back({w[k].pose, w[k + 1].pose, w[k].time, w[k + 1].time});
        }
    }
    cuts_.assign(n_, {});
    aligned_.assign(n_, {});
    for (std::size_t i = 0; i < n_; ++i)
    {
        for (const Move& m : moves_[i])
            cuts_[i].push_back(std::max<std::size_t>(
                1, static_cast<std::size_t>(std::ceil(travel(i, m.from, m.to) / maxStep_))));
        aligned_[i].resize(moves_[i].size());
    }
}

TemporalPlanGraph TemporalPlanGraph::Builder::cutPieces()
{
    // Every move cut into its pieces; a piece keeps the time span it had in the plan.
    TemporalPlanGraph g;
    g.byRobot_.assign(n_, {});
    origin_.clear();
    local_.clear();
    double step = 0.0;
    for (std::size_t i = 0; i < n_; ++i)
        for (std::size_t m = 0; m < moves_[i].size(); ++m)
        {
            const Move& mv = moves_[i][m];
            const std::vector<double> at = cutFractions(cuts_[i][m], aligned_[i][m], mv.t0, mv.t1);
            for (std::size_t k = 0; k + 1 < at.size(); ++k)
            {
                const double s0 = at[k], s1 = at[k + 1];
                Piece p;
                p.robot = i;
                p.interval = m;
                p.t0 = mv.t0 + s0 * (mv.t1 - mv.t0);
                p.t1 = k + 2 == at.size() ? mv.t1 : mv.t0 + s1 * (mv.t1 - mv.t0);
                p.from = k == 0 ? mv.from : RobotPlan::interpolate(mv.from, mv.to, s0, dim_);
                p.to = k + 2 == at.size() ? mv.to : RobotPlan::interpolate(mv.from, mv.to, s1, dim_);
                p.duration = metric_.robotDuration(i, p.from, p.to);
                if (p.duration <= kMinDuration)
                    continue;
                step = std::max(step, (p.to.position - p.from.position).norm());
                local_.push_back(g.byRobot_[i].size());
                g.byRobot_[i].push_back(g.pieces_.size());
                g.pieces_.push_back(std::move(p));
                origin_.push_back({i, m});
            }
        }
    // Two sweeps within collision distance have midpoints within one cell of each other.
    cell_ = std::max(1e-6, step + 2.0 * maxRadius_ + options_.clearance);
    return g;
}

CellKey TemporalPlanGraph::Builder::keyOf(const Piece& p) const
{
    const Vec3 c = 0.5 * (p.from.position + p.to.position) / cell_;
    return CellKey{static_cast<long long>(std::floor(c.x())), static_cast<long long>(std::floor(c.y())),
                   dim_ == 3 ? static_cast<long long>(std::floor(c.z())) : 0};
}

void TemporalPlanGraph::Builder::buildGrid(const TemporalPlanGraph& g)
{
    std::unordered_map<CellKey, std::size_t, CellHash> index;
    cells_.clear();
    cellOf_.resize(g.pieces_.size());
    for (std::size_t p = 0; p < g.pieces_.size(); ++p)
    {
        const Piece& piece = g.pieces_[p];
        const auto [it, added] = index.try_emplace(keyOf(piece), cells_.size());
        if (added)
            cells_.emplace_back();
        Cell& c = cells_[it->second];
        c.byStart.push_back({piece.t0, piece.t1, piece.robot, local_[p], p});
        c.maxSpan = std::max(c.maxSpan, piece.t1 - piece.t0);
        cellOf_[p] = it->second;
    }
    const long long zr = dim_ == 3 ? 1 : 0;
    for (const auto& [key, at] : index)
    {
        Cell& c = cells_[at];
        c.byRobot = c.byStart;
        std::sort(c.byStart.begin(), c.byStart.end(),
                  [](const Entry& a, const Entry& b)
                  { return std::tie(a.t0, a.piece) < std::tie(b.t0, b.piece); });
        // A robot's pieces are numbered in its time order.
        std::sort(c.byRobot.begin(), c.byRobot.end(),
                  [](const Entry& a, const Entry& b)
                  { return std::tie(a.robot, a.local) < std::tie(b.robot, b.local); });
        for (std::size_t k = 0; k < c.byRobot.size(); ++k)
            if (k == 0 || c.byRobot[k].robot != c.byRobot[k - 1].robot)
                c.runs.push_back({c.byRobot[k].robot, k, k + 1});
            else
                c.runs.back().end = k + 1;
        for (long long dx = -1; dx <= 1; ++dx)
            for (long long dy = -1; dy <= 1; ++dy)
                for (long long dz = -zr; dz <= zr; ++dz)
                    if (const auto it = index.find({key.x + dx, key.y + dy, key.z + dz}); it != index.end())
                        c.neighbours.push_back(it->second);
    }
}

bool TemporalPlanGraph::Builder::conflict(const Piece& a, const Piece& b) const
{
    const double reach = radii_[a.robot] + radii_[b.robot] + options_.clearance;
    return segmentDistance(a.from.position, a.to.position, b.from.position, b.to.position) < reach;
}

TemporalPlanGraph::Builder::Outcome TemporalPlanGraph::Builder::orderSimultaneous(TemporalPlanGraph& g,
                                                                                  int round)
{
    // Pairs of pieces that moved at the same time in the plan and come within collision distance: ordered
    // so that the one waiting stands clear, or marked for refinement.
    const auto& pieces = g.pieces_;
    Refinement r;
    r.refine.assign(pieces.size(), 0);
    r.round = round;
    bool spent = false;
    for (std::size_t home = 0; home < cells_.size() && !spent; ++home)
    {
        if (stopped())
            return Outcome::GiveUp;
        for (std::size_t at : cells_[home].neighbours)
            if (!spent)
                spent = !orderCellPairs(g, cells_[home], cells_[at], r);
    }
    if (spent)
        return Outcome::GiveUp;
    if (!r.unorderable && !(r.refinable && round < options_.refinements))
        return Outcome::Ordered;
    if (round == options_.refinements + kAlignRounds)
        return Outcome::GiveUp;
    // A move with a piece to refine is cut twice as fine.
    if (round < options_.refinements)
    {
        std::vector<std::vector<char>> finer(n_);
        for (std::size_t i = 0; i < n_; ++i)
            finer[i].assign(moves_[i].size(), 0);
        for (std::size_t p = 0; p < pieces.size(); ++p)
            if (r.refine[p])
                finer[origin_[p].first][origin_[p].second] = 1;
        for (std::size_t i = 0; i < n_; ++i)
            for (std::size_t m = 0; m < moves_[i].size(); ++m)
                if (finer[i][m])
                    cuts_[i][m] *= 2;
    }
    return Outcome::Refine;
}

bool TemporalPlanGraph::Builder::orderCellPairs(TemporalPlanGraph& g, const Cell& home, const Cell& other,
                                                Refinement& r)
{
    // A sweep over both cells in start-time order: the pieces of \a other that started before a home piece
    // ends and ended after it starts. Each pair once (from its lower piece index).
    std::size_t first = 0;
    for (const Entry& a : home.byStart)
    {
        while (first < other.byStart.size() && other.byStart[first].t0 < a.t0 - other.maxSpan - kTimeSlack)
            ++first;
        for (std::size_t k = first; k < other.byStart.size() && other.byStart[k].t0 < a.t1; ++k)
        {
            const Entry& b = other.byStart[k];
            if (!spendPairTest())
                return false;
            if (b.piece <= a.piece || b.robot == a.robot || a.t1 <= b.t0 + kTimeSlack ||
                b.t1 <= a.t0 + kTimeSlack)
                continue;
            if (conflict(g.pieces_[a.piece], g.pieces_[b.piece]))
                orderPair(g, a.piece, b.piece, r);
        }
    }
    return true;
}

void TemporalPlanGraph::Builder::orderPair(TemporalPlanGraph& g, std::size_t p, std::size_t q, Refinement& r)
{
    // They overlapped in time: one waits where it stands while the other moves. (Off the other's bounding
    // disc is enough: the plan itself may pass closer than reach, so requiring reach here would leave such
    // pairs unorderable.)
    Piece& a = g.pieces_[p];
    Piece& b = g.pieces_[q];
    const double contact = radii_[a.robot] + radii_[b.robot];
    auto clear = [&](const Piece& mover, const Pose& stand)
    { return pointSegmentDistance(stand.position, mover.from.position, mover.to.position) >= contact; };
    const bool coarse = std::max(travel(a.robot, a.from, a.to), travel(b.robot, b.from, b.to)) > finest_;
    bool ordered = true;
    if (clear(a, b.from) && clear(b, a.to))
        b.after.push_back(p);
    else if (clear(b, a.from) && clear(a, b.to))
        a.after.push_back(q);
    else
        ordered = false;
    if (!ordered)
    {
        r.unorderable = true;
        auto& atA = aligned_[origin_[p].first][origin_[p].second];
        auto& atB = aligned_[origin_[q].first][origin_[q].second];
        atA.insert(atA.end(), {b.t0, b.t1});
        atB.insert(atB.end(), {a.t0, a.t1});
    }
    // Coarse pieces are cut finer (also ordered ones: a follower may trail by a piece); unorderable ones are
    // also cut at each other's times (aligned).
    if (coarse || (!ordered && r.round < options_.refinements))
    {
        r.refine[p] = r.refine[q] = 1;
        r.refinable = true;
    }
}

bool TemporalPlanGraph::Builder::linkSequential(TemporalPlanGraph& g) const
{
    // Pairs that came within collision distance at different times: the later one waits for the earlier.
    // Pieces are visited in the plan's time order, each with a vector clock: per robot, the last piece of
    // that robot known to end before it starts (through its own chain and the precedences so far). An
    // earlier conflicting piece of a robot the clock already covers needs no precedence and no test; of the
    // others, only the latest per robot, latest first (their clocks cover the rest). The schedule is the
    // same as with every conflicting pair linked, with a small fraction of the precedences.
    auto& pieces = g.pieces_;
    const std::size_t count = pieces.size();
    std::vector<std::size_t> order(count);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&pieces](std::size_t a, std::size_t b)
              { return std::tie(pieces[a].t0, pieces[a].t1, a) < std::tie(pieces[b].t0, pieces[b].t1, b); });
    // Clocks of all pieces are kept while they fit in options_.clockEntries; else each piece only knows the
    // precedences found for it.
    const bool keepClocks = count * n_ <= options_.clockEntries;
    std::vector<int> clocks(keepClocks ? count * n_ : 0);
    std::vector<char> visited(count, 0);
    std::vector<int> clock(n_), found(n_, -1);
    std::vector<std::size_t> latest;  // robots with a conflicting piece not covered by the clock
    auto absorb = [&](std::size_t q)
    {
        if (keepClocks && visited[q])
            for (std::size_t k = 0; k < n_; ++k)
                clock[k] = std::max(clock[k], clocks[q * n_ + k]);
        int& own = clock[pieces[q].robot];
        own = std::max(own, static_cast<int>(local_[q]));
    };
    for (std::size_t step = 0; step < count; ++step)
    {
        if (step % 256 == 0 && stopped())
            return false;
        const std::size_t b = order[step];
        Piece& piece = pieces[b];
        std::fill(clock.begin(), clock.end(), -1);
        if (local_[b] > 0)
            absorb(g.byRobot_[piece.robot][local_[b] - 1]);
        for (std::size_t q : piece.after)  // the simultaneous pairs' precedences
            absorb(q);
        if (!findLatestConflicts(g, b, clock, found, latest))
            return false;
        const auto pieceOf = [&](std::size_t robot) { return g.byRobot_[robot][found[robot]]; };
        std::sort(latest.begin(), latest.end(),
                  [&](std::size_t x, std::size_t y)
                  { return std::tie(pieces[pieceOf(y)].t1, y) < std::tie(pieces[pieceOf(x)].t1, x); });
        for (std::size_t robot : latest)
        {
            if (found[robot] > clock[robot])
            {
                piece.after.push_back(pieceOf(robot));
                absorb(pieceOf(robot));
            }
            found[robot] = -1;
        }
        latest.clear();
        if (keepClocks)
            std::copy(clock.begin(), clock.end(), clocks.begin() + static_cast<std::ptrdiff_t>(b * n_));
        visited[b] = 1;
    }
    return true;
}

bool TemporalPlanGraph::Builder::findLatestConflicts(const TemporalPlanGraph& g, std::size_t b,
                                                     const std::vector<int>& clock, std::vector<int>& found,
                                                     std::vector<std::size_t>& latest) const
{
    // Per other robot, its pieces in the cells around b that ended before b started and that b's clock does
    // not cover, latest first, up to the first that conflicts with b.
    const Piece& piece = g.pieces_[b];
    const double limit = piece.t0 + kTimeSlack;
    for (std::size_t at : cells_[cellOf_[b]].neighbours)
    {
        const Cell& c = cells_[at];
        for (const Run& run : c.runs)
        {
            if (!spendPairTest())
                return false;
            const std::size_t robot = run.robot;
            const int floor = std::max(clock[robot], found[robot]);
            if (robot == piece.robot || static_cast<int>(c.byRobot[run.end - 1].local) <= floor ||
                c.byRobot[run.begin].t1 > limit)
                continue;
            auto k = static_cast<std::size_t>(
                std::upper_bound(c.byRobot.begin() + static_cast<std::ptrdiff_t>(run.begin),
                                 c.byRobot.begin() + static_cast<std::ptrdiff_t>(run.end), limit,
                                 [](double t, const Entry& e) { return t < e.t1; }) -
                c.byRobot.begin());
            for (; k > run.begin && static_cast<int>(c.byRobot[k - 1].local) > floor; --k)
            {
                const Entry& e = c.byRobot[k - 1];
                if (!spendPairTest())
                    return false;
                if (conflict(piece, g.pieces_[e.piece]))
                {
                    if (found[robot] < 0)
                        latest.push_back(robot);
                    found[robot] = static_cast<int>(e.local);
                    break;
                }
            }
        }
    }
    return true;
}

void TemporalPlanGraph::Builder::keepLatestPerRobot(TemporalPlanGraph& g)
{
    // Per piece and other robot, only the latest piece waited for (the robot's own order implies the
    // earlier ones).
    for (Piece& p : g.pieces_)
    {
        std::sort(p.after.begin(), p.after.end(),
                  [&](std::size_t x, std::size_t y) {
                      return g.pieces_[x].robot != g.pieces_[y].robot
                                 ? g.pieces_[x].robot < g.pieces_[y].robot
                                 : x > y;
                  });
        p.after.erase(std::unique(p.after.begin(), p.after.end(),
                                  [&](std::size_t x, std::size_t y)
                                  { return g.pieces_[x].robot == g.pieces_[y].robot; }),
                      p.after.end());
        for (std::size_t q : p.after)
            g.pieces_[q].released = true;
    }
}

std::optional<TemporalPlanGraph> TemporalPlanGraph::build(const Plan& plan, const std::vector<double>& radii,
                                                          const MakespanMetric& metric,
                                                          const Options& options)
{
    return Builder(plan, radii, metric, options).build();
}

std::size_t TemporalPlanGraph::edgeCount() const
{
    std::size_t e = 0;
    for (const Piece& p : pieces_)
        e += p.after.size();
    return e;
}

Plan TemporalPlanGraph::schedule() const
{
    // Earliest start of every piece (Kahn's order over own-robot order and the precedence edges).
    const std::size_t count = pieces_.size();
    std::vector<std::size_t> ownPrev(count, count), indegree(count, 0);
    std::vector<std::vector<std::size_t>> successors(count);
    for (const auto& chain : byRobot_)
        for (std::size_t k = 1; k < chain.size(); ++k)
        {
            ownPrev[chain[k]] = chain[k - 1];
            successors[chain[k - 1]].push_back(chain[k]);
            ++indegree[chain[k]];
        }
    for (std::size_t p = 0; p < count; ++p)
        for (std::size_t q : pieces_[p].after)
        {
            successors[q].push_back(p);
            ++indegree[p];
        }
    std::vector<double> start(count, 0.0), end(count, 0.0);
    std::vector<std::size_t> ready;
    for (std::size_t p = 0; p < count; ++p)
        if (indegree[p] == 0)
            ready.push_back(p);
    std::size_t done = 0;
    while (!ready.empty())
    {
        const std::size_t p = ready.back();
        ready.pop_back();
        ++done;
        double s = ownPrev[p] < count ? end[ownPrev[p]] : 0.0;
        for (std::size_t q : pieces_[p].after)
            s = std::max(s, end[q]);
        start[p] = s;
        end[p] = s + pieces_[p].duration;
        for (std::size_t q : successors[p])
            if (--indegree[q] == 0)
                ready.push_back(q);
    }
    if (done != count)
        throw std::logic_error("TemporalPlanGraph: the precedence edges form a cycle");

    // Waypoints: pieces of one move run back to back merge, unless a precedence starts or ends
    // between them.
    Plan out;
    out.scenario = source_.scenario;
    out.dimension = source_.dimension;
    out.robots.resize(byRobot_.size());
    std::vector<std::size_t> departs(count), arrives(count);
    for (std::size_t i = 0; i < byRobot_.size(); ++i)
    {
        RobotPlan& r = out.robots[i];
        r.name = source_.robots[i].name;
        r.waypoints.push_back({0.0, source_.robots[i].waypoints.front().pose});
        std::size_t last = count;
        for (std::size_t p : byRobot_[i])
        {
            const Piece& piece = pieces_[p];
            const bool merge = last < count && !pieces_[last].released && piece.after.empty() &&
                               pieces_[last].interval == piece.interval && start[p] <= end[last];
            if (merge)
            {
                r.waypoints.back() = {end[p], piece.to};
                departs[p] = departs[last];
            }
            else
            {
                if (start[p] > r.waypoints.back().time)
                    r.waypoints.push_back({start[p], r.waypoints.back().pose});
                departs[p] = r.waypoints.size() - 1;
                r.waypoints.push_back({end[p], piece.to});
            }
            arrives[p] = r.waypoints.size() - 1;
            last = p;
        }
        // A robot whose plan ends at a pose it only turned to (free for round robots) keeps that pose.
        const Pose& final = source_.robots[i].waypoints.back().pose;
        if ((final.position - r.waypoints.back().pose.position).norm() <= 1e-12)
            r.waypoints.back().pose = final;
        out.makespan = std::max(out.makespan, r.waypoints.back().time);
    }
    for (std::size_t p = 0; p < count; ++p)
        for (std::size_t q : pieces_[p].after)
            out.robots[pieces_[p].robot].precedences.push_back({departs[p], pieces_[q].robot, arrives[q]});
    for (RobotPlan& r : out.robots)
        std::sort(
            r.precedences.begin(), r.precedences.end(),
            [](const Precedence& a, const Precedence& b)
            { return std::tie(a.waypoint, a.robot, a.reached) < std::tie(b.waypoint, b.robot, b.reached); });
    return out;
}
}  // namespace ompl_cdr

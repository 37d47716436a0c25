#include "ompl_cdr/TemporalPlanGraph.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>
#include <tuple>
#include <unordered_map>

#include "ompl_cdr/Angles.h"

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
/// No piece.
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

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

/// Fractions 0 = f0 < f1 < ... = 1 at which a move from time \a t0 to \a t1 is cut, in \a kept: \a parts
/// equal pieces, also cut at the \a times inside it (\a at: scratch).
void cutFractions(std::size_t parts, const std::vector<double>& times, double t0, double t1,
                  std::vector<double>& at, std::vector<double>& kept)
{
    at.clear();
    for (std::size_t k = 0; k <= parts; ++k)
        at.push_back(static_cast<double>(k) / static_cast<double>(parts));
    for (double t : times)
        if (t > t0 && t < t1)
            at.push_back((t - t0) / (t1 - t0));
    std::sort(at.begin(), at.end());
    // Cuts closer than kMinPieceSeconds make no piece of their own (speeds of shorter ones drown in
    // round-off).
    const double minFraction = std::max(1e-9, kMinPieceSeconds / (t1 - t0));
    kept.assign(1, 0.0);
    for (double f : at)
        if (f - kept.back() > minFraction && 1.0 - f > minFraction)
            kept.push_back(f);
    kept.push_back(1.0);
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
        Vec3 middle;  ///< of the piece's straight move
        double half;  ///< half its length
        bool fresh;   ///< cut anew this round: its simultaneous pairs are searched
    };
    /// The pieces of one robot in a cell: [begin, end) of Cell::byRobot, with what the sequential search
    /// looks at first.
    struct Run
    {
        std::size_t robot, begin, end;
        int lastLocal;    ///< local index of the run's last piece
        double firstEnd;  ///< end time of its first piece (the earliest)
    };
    /// Pieces whose midpoints fall in one cell of the spatial hash, by start time, and by robot and end time.
    struct Cell
    {
        std::vector<Entry> byStart, byRobot;
        std::vector<double> starts, ends;     ///< start times in byStart's order; end times, sorted
        std::vector<Run> runs;                ///< by firstEnd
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
    /// The pose a fraction \a s along \a move, as RobotPlan::interpolate has it; in 2D without the
    /// orientation (Piece::yawOnly).
    Pose along(const Move& move, double s) const;
    void collectMoves();
    /// The pieces of every move into \a g (which holds the last round's); a move cut as in the last round
    /// keeps its pieces.
    void cutPieces(TemporalPlanGraph& g);
    void buildGrid(const TemporalPlanGraph& g);
    CellKey keyOf(const Piece& p) const;
    bool stopped() const { return options_.stop && options_.stop(); }
    /// Counts \a count pair tests; false once the shared budget is spent. The build gives up iff its tests
    /// in all exceed the budget, so when they are counted makes no difference. A spent budget stays at 0,
    /// so a later build sharing it also gives up.
    bool spendPairTests(std::uint64_t count) const
    {
        std::uint64_t* left = options_.pairTestsLeft.get();
        if (!left)
            return true;
        if (*left < count)
        {
            *left = 0;
            return false;
        }
        *left -= count;
        return true;
    }
    bool conflict(const Piece& a, const Piece& b) const;
    /// False where the sweeps of the pieces of \a a and \a b certainly do not conflict: their middles are
    /// farther apart than the collision distance and both half lengths (which bounds the segments'
    /// distance from below), by a margin far above the round-off of either computation. Where it is true,
    /// conflict() decides, so every pair gets the verdict conflict() gives it.
    bool mayConflict(const Entry& a, const Entry& b) const
    {
        const double bound = radii_[a.robot] + radii_[b.robot] + options_.clearance + a.half + b.half + 1e-6;
        return (a.middle - b.middle).squaredNorm() <= bound * bound;
    }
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
    std::vector<std::size_t> firstMove_;  ///< per robot, the index of its first move among all moves
    /// Per move (all robots' in turn): cut differently than in the last round (its cuts_ or aligned_
    /// changed), and its pieces' range in the last round.
    std::vector<char> recut_;
    std::vector<std::size_t> firstPiece_, endPiece_;
    std::vector<Piece> previous_;  ///< the last round's pieces
    /// Per piece, its index among the last round's pieces (kNone: cut anew); per last round's piece, its
    /// index now (kNone: its move was cut anew).
    std::vector<std::size_t> oldIndex_, newIndex_;
    std::vector<double> fractionsAt_, kept_;                   ///< cutFractions' buffers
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

Pose TemporalPlanGraph::Builder::along(const Move& move, double s) const
{
    if (dim_ != 2)
        return RobotPlan::interpolate(move.from, move.to, s, dim_);
    // RobotPlan::interpolate's arithmetic; the orientation (sin and cos of the yaw) only where schedule()
    // writes the pose.
    Pose p;
    p.position = move.from.position + s * (move.to.position - move.from.position);
    p.yaw = wrapToPi(move.from.yaw + s * wrapToPi(move.to.yaw - move.from.yaw));
    return p;
}

std::optional<TemporalPlanGraph> TemporalPlanGraph::Builder::build()
{
    collectMoves();
    // After the refinements, rounds that only align the moves of unorderable pairs.
    const int lastRound = options_.refinements + kAlignRounds;
    // The rounds' two piece buffers are the thread's from build to build: fresh blocks of tens of
    // thousands of pieces per round cost more in page faults than cutting them. The graph returned gets
    // its own. Buffers of more than kKeptPieces pieces are not kept.
    constexpr std::size_t kKeptPieces = std::size_t{1} << 18;
    thread_local std::vector<Piece> spare[2];
    struct Lend
    {
        std::vector<Piece>& pool;
        std::vector<Piece>& user;
        Lend(std::vector<Piece>& p, std::vector<Piece>& u) : pool(p), user(u) { user.swap(pool); }
        ~Lend()
        {
            user.clear();
            // Beyond this the thread would hold a buffer of the largest plan it ever retimed for good.
            if (user.capacity() > kKeptPieces)
                std::vector<Piece>().swap(user);
            pool.swap(user);
        }
        Lend(const Lend&) = delete;
        Lend& operator=(const Lend&) = delete;
    };
    TemporalPlanGraph g;
    const Lend lendCurrent(spare[0], g.pieces_), lendPrevious(spare[1], previous_);
    for (int round = 0; round <= lastRound; ++round)
    {
        if (stopped())
            return std::nullopt;
        cutPieces(g);
        buildGrid(g);
        const Outcome outcome = orderSimultaneous(g, round);
        if (outcome == Outcome::GiveUp)
            return std::nullopt;
        if (outcome == Outcome::Refine)
            continue;
        if (!linkSequential(g))
            return std::nullopt;
        keepLatestPerRobot(g);
        TemporalPlanGraph out;
        out.pieces_.assign(std::make_move_iterator(g.pieces_.begin()),
                           std::make_move_iterator(g.pieces_.end()));
        out.byRobot_ = std::move(g.byRobot_);
        out.source_ = plan_;
        return out;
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
    firstMove_.assign(n_ + 1, 0);
    for (std::size_t i = 0; i < n_; ++i)
        firstMove_[i + 1] = firstMove_[i] + moves_[i].size();
    recut_.assign(firstMove_[n_], 1);
    firstPiece_.assign(firstMove_[n_], 0);
    endPiece_.assign(firstMove_[n_], 0);
}

void TemporalPlanGraph::Builder::cutPieces(TemporalPlanGraph& g)
{
    // Every move cut into its pieces; a piece keeps the time span it had in the plan. A move cut as in the
    // last round gets the same pieces again, so they are copied (without the last round's precedences).
    std::swap(g.pieces_, previous_);
    std::size_t expected = 0;
    for (std::size_t i = 0; i < n_; ++i)
        for (std::size_t m = 0; m < moves_[i].size(); ++m)
        {
            const std::size_t id = firstMove_[i] + m;
            expected += recut_[id] ? cuts_[i][m] + aligned_[i][m].size() : endPiece_[id] - firstPiece_[id];
        }
    g.pieces_.clear();
    g.pieces_.reserve(expected);
    g.byRobot_.resize(n_);
    origin_.clear();
    origin_.reserve(expected);
    local_.clear();
    local_.reserve(expected);
    oldIndex_.clear();
    oldIndex_.reserve(expected);
    newIndex_.assign(previous_.size(), kNone);
    double step = 0.0;
    auto keep = [&](std::size_t i, std::size_t m, std::size_t old)
    {
        const Piece& p = g.pieces_.back();
        step = std::max(step, (p.to.position - p.from.position).norm());
        local_.push_back(g.byRobot_[i].size());
        g.byRobot_[i].push_back(g.pieces_.size() - 1);
        origin_.push_back({i, m});
        oldIndex_.push_back(old);
        if (old != kNone)
            newIndex_[old] = g.pieces_.size() - 1;
    };
    for (std::size_t i = 0; i < n_; ++i)
    {
        g.byRobot_[i].clear();
        for (std::size_t m = 0; m < moves_[i].size(); ++m)
        {
            const std::size_t id = firstMove_[i] + m;
            const std::size_t first = g.pieces_.size();
            if (options_.reuseRounds && !recut_[id])
                for (std::size_t q = firstPiece_[id]; q < endPiece_[id]; ++q)
                {
                    const Piece& old = previous_[q];
                    Piece& p = g.pieces_.emplace_back();
                    p.robot = old.robot;
                    p.t0 = old.t0;
                    p.t1 = old.t1;
                    p.from = old.from;
                    p.to = old.to;
                    p.duration = old.duration;
                    p.interval = old.interval;
                    p.yawOnly = old.yawOnly;
                    keep(i, m, q);
                }
            else
            {
                const Move& mv = moves_[i][m];
                cutFractions(cuts_[i][m], aligned_[i][m], mv.t0, mv.t1, fractionsAt_, kept_);
                const std::vector<double>& at = kept_;
                for (std::size_t k = 0; k + 1 < at.size(); ++k)
                {
                    const double s0 = at[k], s1 = at[k + 1];
                    const bool last = k + 2 == at.size();
                    Piece& p = g.pieces_.emplace_back();
                    p.robot = i;
                    p.interval = m;
                    p.t0 = mv.t0 + s0 * (mv.t1 - mv.t0);
                    p.t1 = last ? mv.t1 : mv.t0 + s1 * (mv.t1 - mv.t0);
                    p.from = k == 0 ? mv.from : along(mv, s0);
                    p.to = last ? mv.to : along(mv, s1);
                    p.yawOnly = !last && dim_ == 2;
                    p.duration = metric_.robotDuration(i, p.from, p.to);
                    if (p.duration <= kMinDuration)
                    {
                        g.pieces_.pop_back();
                        continue;
                    }
                    keep(i, m, kNone);
                }
                recut_[id] = 0;
            }
            firstPiece_[id] = first;
            endPiece_[id] = g.pieces_.size();
        }
    }
    // A simultaneous pair of pieces both kept was ordered as it is now (same poses and times; pieces are
    // numbered robot by robot, so in the same order), and did not ask for a finer cut (its moves would be
    // cut anew) or only where no round cuts finer any more: its precedence is kept, and the search of
    // orderSimultaneous is left with the pairs of a piece cut anew.
    if (options_.reuseRounds)
        for (std::size_t p = 0; p < g.pieces_.size(); ++p)
            if (oldIndex_[p] != kNone)
                for (std::size_t q : previous_[oldIndex_[p]].after)
                    if (newIndex_[q] != kNone)
                        g.pieces_[p].after.push_back(newIndex_[q]);
    // Two sweeps within collision distance have midpoints within one cell of each other.
    cell_ = std::max(1e-6, step + 2.0 * maxRadius_ + options_.clearance);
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
        c.byStart.push_back({piece.t0, piece.t1, piece.robot, local_[p], p,
                             0.5 * (piece.from.position + piece.to.position),
                             0.5 * (piece.to.position - piece.from.position).norm(),
                             !options_.reuseRounds || oldIndex_[p] == kNone});
        c.maxSpan = std::max(c.maxSpan, piece.t1 - piece.t0);
        cellOf_[p] = it->second;
    }
    const long long zr = dim_ == 3 ? 1 : 0;
    for (const auto& [key, at] : index)
    {
        Cell& c = cells_[at];
        // Pieces are numbered robot by robot, each robot's in its time order: in piece order, the entries
        // are by robot and local index already.
        c.byRobot = c.byStart;
        std::sort(c.byStart.begin(), c.byStart.end(),
                  [](const Entry& a, const Entry& b)
                  { return std::tie(a.t0, a.piece) < std::tie(b.t0, b.piece); });
        c.starts.reserve(c.byStart.size());
        c.ends.reserve(c.byStart.size());
        for (const Entry& e : c.byStart)
        {
            c.starts.push_back(e.t0);
            c.ends.push_back(e.t1);
        }
        std::sort(c.ends.begin(), c.ends.end());
        for (std::size_t k = 0; k < c.byRobot.size(); ++k)
            if (k == 0 || c.byRobot[k].robot != c.byRobot[k - 1].robot)
                c.runs.push_back(
                    {c.byRobot[k].robot, k, k + 1, static_cast<int>(c.byRobot[k].local), c.byRobot[k].t1});
            else
            {
                c.runs.back().end = k + 1;
                c.runs.back().lastLocal = static_cast<int>(c.byRobot[k].local);
            }
        // The sequential search stops at the first run whose pieces all ended too late (one run per robot,
        // so their order changes nothing else).
        std::sort(c.runs.begin(), c.runs.end(),
                  [](const Run& a, const Run& b)
                  { return std::tie(a.firstEnd, a.robot) < std::tie(b.firstEnd, b.robot); });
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
                {
                    cuts_[i][m] *= 2;
                    recut_[firstMove_[i] + m] = 1;
                }
    }
    return Outcome::Refine;
}

bool TemporalPlanGraph::Builder::orderCellPairs(TemporalPlanGraph& g, const Cell& home, const Cell& other,
                                                Refinement& r)
{
    // A sweep over both cells in start-time order: the pieces of \a other that started before a home piece
    // ends and ended after it starts. Each pair once (from its lower piece index).
    // Every candidate counts as a pair test, also those of a kept piece, which are only counted: a pair of
    // kept pieces keeps its precedence (cutPieces), one with a piece cut anew is searched from that piece.
    // They are counted before the sweep (a build out of tests gives up, whatever it would find), so that
    // the budget also bounds the time of one crowded pair of cells.
    // The candidates of a home piece a are the pieces of other that started in [a.t0 - maxSpan - slack,
    // a.t1): those that started before a.t1 less those that started before the window, both summed over
    // the home pieces by a merge (start times and end times in order).
    const std::vector<double>& starts = other.starts;
    const std::size_t m = starts.size();
    std::uint64_t startedBeforeEnd = 0, startedBeforeWindow = 0;
    std::size_t j = 0;
    for (double end : home.ends)
    {
        while (j < m && starts[j] < end)
            ++j;
        startedBeforeEnd += j;
    }
    auto windowStart = [&](std::size_t& first, const Entry& a)
    {
        while (first < m && starts[first] < a.t0 - other.maxSpan - kTimeSlack)
            ++first;
    };
    std::size_t first = 0;
    for (const Entry& a : home.byStart)
    {
        windowStart(first, a);
        startedBeforeWindow += first;
    }
    if (!spendPairTests(startedBeforeEnd - startedBeforeWindow))
        return false;
    first = 0;
    for (const Entry& a : home.byStart)
    {
        windowStart(first, a);
        if (!a.fresh)
            continue;
        for (std::size_t k = first; k < m && starts[k] < a.t1; ++k)
        {
            const Entry& b = other.byStart[k];
            // Each pair once: from its lower piece, or from the one cut anew.
            if ((b.fresh && b.piece <= a.piece) || b.robot == a.robot || a.t1 <= b.t0 + kTimeSlack ||
                b.t1 <= a.t0 + kTimeSlack)
                continue;
            if (mayConflict(a, b) && conflict(g.pieces_[a.piece], g.pieces_[b.piece]))
                orderPair(g, std::min(a.piece, b.piece), std::max(a.piece, b.piece), r);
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
        recut_[firstMove_[origin_[p].first] + origin_[p].second] = 1;
        recut_[firstMove_[origin_[q].first] + origin_[q].second] = 1;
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
    // Kept by the thread from build to build: they are large (pieces x robots), read only where written,
    // and a fresh zeroed block costs more than the search itself.
    thread_local std::vector<int> clocks;
    if (keepClocks && clocks.size() < count * n_)
        clocks.resize(count * n_);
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
    const Entry self{piece.t0,
                     piece.t1,
                     piece.robot,
                     local_[b],
                     b,
                     0.5 * (piece.from.position + piece.to.position),
                     0.5 * (piece.to.position - piece.from.position).norm(),
                     true};
    // One test per run, whether or not it is looked at, and one per piece compared, counted when the
    // search is done.
    std::uint64_t tested = 0;
    for (std::size_t at : cells_[cellOf_[b]].neighbours)
    {
        const Cell& c = cells_[at];
        tested += c.runs.size();
        for (const Run& run : c.runs)
        {
            if (run.firstEnd > limit)
                break;
            const std::size_t robot = run.robot;
            const int floor = std::max(clock[robot], found[robot]);
            if (robot == piece.robot || run.lastLocal <= floor)
                continue;
            auto k = static_cast<std::size_t>(
                std::upper_bound(c.byRobot.begin() + static_cast<std::ptrdiff_t>(run.begin),
                                 c.byRobot.begin() + static_cast<std::ptrdiff_t>(run.end), limit,
                                 [](double t, const Entry& e) { return t < e.t1; }) -
                c.byRobot.begin());
            for (; k > run.begin && static_cast<int>(c.byRobot[k - 1].local) > floor; --k)
            {
                const Entry& e = c.byRobot[k - 1];
                ++tested;
                if (mayConflict(self, e) && conflict(piece, g.pieces_[e.piece]))
                {
                    if (found[robot] < 0)
                        latest.push_back(robot);
                    found[robot] = static_cast<int>(e.local);
                    break;
                }
            }
        }
    }
    return spendPairTests(tested);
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
    auto endPose = [](const Piece& piece)
    {
        Pose pose = piece.to;
        if (piece.yawOnly)  // as RobotPlan::interpolate sets it
            pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()));
        return pose;
    };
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
                r.waypoints.back() = {end[p], endPose(piece)};
                departs[p] = departs[last];
            }
            else
            {
                if (start[p] > r.waypoints.back().time)
                    r.waypoints.push_back({start[p], r.waypoints.back().pose});
                departs[p] = r.waypoints.size() - 1;
                r.waypoints.push_back({end[p], endPose(piece)});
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

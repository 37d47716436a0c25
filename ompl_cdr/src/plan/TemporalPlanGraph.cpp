#include "ompl_cdr/TemporalPlanGraph.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <utility>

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
/// Neighbour offsets of a grid cell (3 x 3 x 3; in 2D the first 9).
constexpr std::size_t kSlots = 27;
/// Beyond this many pieces the thread would hold the arrays of the largest plan it ever retimed for good:
/// they are freed after the call (ThreadKept).
constexpr std::size_t kKeptPieces = std::size_t{1} << 18;

/// The thread's kept \a T for one call (a build's Workspace, schedule()'s scratch), whose arrays stay from
/// call to call: fresh memory costs more in page faults than the work done in it. A call inside a call (from
/// a stop condition) gets a fresh \a T of its own; after the call, a \a T that held more than kKeptPieces
/// pieces (T::pieceCapacity()) is freed. \a T has a member `bool busy`.
template <class T>
class ThreadKept
{
public:
    ThreadKept() : data_(kept().busy ? *(own_ = std::make_unique<T>()) : kept()) { data_.busy = true; }
    ~ThreadKept()
    {
        if (data_.pieceCapacity() > kKeptPieces)
            data_ = T{};
        data_.busy = false;
    }
    ThreadKept(const ThreadKept&) = delete;
    ThreadKept& operator=(const ThreadKept&) = delete;
    T& get() const { return data_; }

private:
    static T& kept()
    {
        thread_local T t;
        return t;
    }
    std::unique_ptr<T> own_;
    T& data_;
};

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

/// Room for \a count elements in \a buffer, twice that when it must grow: a build's rounds cut finer and
/// finer, and each new block is memory touched for the first time, which costs more than the round's work
/// on it.
template <typename Buffer>
void makeRoom(Buffer& buffer, std::size_t count)
{
    if (count > buffer.capacity())
        buffer.reserve(2 * count);
}

/// Moves \a first past the start times before \a from (\a count of them, ascending): the first piece of a
/// sweep window that opens at \a from.
void skipStartsBefore(const double* starts, std::size_t count, double from, std::size_t& first)
{
    while (first < count && starts[first] < from)
        ++first;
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

/// Cell keys to cell numbers, by open addressing (linear probing) in one array kept from round to round:
/// no node per cell, as a std::unordered_map would allocate round after round.
class CellIndex
{
public:
    /// Empty, sized for about as many cells as the last time.
    void clear()
    {
        std::size_t size = 16;
        while (size < 4 * count_)
            size *= 2;
        slots_.assign(size, Slot{CellKey{0, 0, 0}, kNone});
        count_ = 0;
    }
    /// The number of \a key, and whether it was added with number \a next.
    std::pair<std::size_t, bool> insert(const CellKey& key, std::size_t next)
    {
        if (2 * (count_ + 1) > slots_.size())
            grow();
        Slot& slot = slots_[probe(key)];
        if (slot.cell != kNone)
            return {slot.cell, false};
        slot = {key, next};
        ++count_;
        return {next, true};
    }
    /// The number of \a key (kNone: none).
    std::size_t find(const CellKey& key) const { return slots_.empty() ? kNone : slots_[probe(key)].cell; }

private:
    struct Slot
    {
        CellKey key;
        std::size_t cell;  ///< kNone: empty
    };
    /// The slot holding \a key, or the empty one where it would go.
    std::size_t probe(const CellKey& key) const
    {
        const std::size_t mask = slots_.size() - 1;
        std::size_t at = (CellHash{}(key)*0x9E3779B97F4A7C15ull >> 20) & mask;
        while (slots_[at].cell != kNone && !(slots_[at].key == key))
            at = (at + 1) & mask;
        return at;
    }
    void grow()
    {
        std::vector<Slot, HugePageAllocator<Slot>> old(std::max<std::size_t>(16, 2 * slots_.size()),
                                                       Slot{CellKey{0, 0, 0}, kNone});
        old.swap(slots_);
        for (const Slot& slot : old)
            if (slot.cell != kNone)
                slots_[probe(slot.key)] = slot;
    }
    std::vector<Slot, HugePageAllocator<Slot>> slots_;
    std::size_t count_{0};
};

/// A robot's move at one velocity, from one of its plan's waypoints to a later one (collinear runs merged):
/// pointers into the plan, which outlives the build, rather than copies of poses for every move.
struct Move
{
    const Waypoint* departure;
    const Waypoint* arrival;
    const Pose& from() const { return departure->pose; }
    const Pose& to() const { return arrival->pose; }
    double t0() const { return departure->time; }
    double t1() const { return arrival->time; }
};
}  // namespace

/// One graph build. The refinement rounds only need the pairs that moved at the same time in the plan (a
/// time window per grid cell finds them); the precedences between pairs that did not are searched once, on
/// the final pieces, and only those no earlier precedence implies are kept (vector clocks), which is what
/// keeps robots passing the same places many times cheap.
class TemporalPlanGraph::Builder
{
public:
    /// \brief Builds on the thread's kept Workspace (a fresh one if that is in use).
    /// \a cyclic: whether it gave nothing because the precedences closed a cycle.
    static std::optional<TemporalPlanGraph> run(const Plan& plan, const std::vector<double>& radii,
                                                const MakespanMetric& metric, const Options& options,
                                                bool& cyclic);

private:
    /// A piece as the cell lists hold it: what the searches compare, next to each other in memory.
    /// 64 bytes: the sweeps and searches read entries of a cell one after the other.
    struct Entry
    {
        double t0, t1;
        Vec3 middle;  ///< of the piece's straight move
        double half;  ///< half its length
        std::uint32_t robot, local, piece;
        bool fresh;  ///< cut anew this round: its simultaneous pairs are searched
    };
    static_assert(sizeof(Entry) == 64, "an entry per cache line: the sweeps read a cell's entries in turn");
    /// The pieces of one robot in a cell: [begin, end) of Workspace::byRobot, with what the sequential
    /// search looks at first.
    struct Run
    {
        std::size_t robot, begin, end;
        int lastLocal;    ///< local index of the run's last piece
        double firstEnd;  ///< end time of its first piece (the earliest)
    };
    /// Pieces whose midpoints fall in one cell of the spatial hash: [begin, end) of Workspace::byStart (by
    /// start time), ::starts (their start times), ::ends (their end times, sorted) and ::byRobot (by robot
    /// and end time); its runs, by firstEnd, [runBegin, runEnd) of ::runs; the cells around it and itself,
    /// [neighbourBegin, neighbourEnd) of ::neighbours.
    struct Cell
    {
        std::size_t begin, end, runBegin, runEnd, neighbourBegin, neighbourEnd;
        double maxSpan;     ///< longest time span of a piece in the cell
        std::size_t fresh;  ///< pieces cut anew this round
        /// The last round's cell of the same pieces (kNone: none, some piece is new or gone), whose pair
        /// test counts hold for this one.
        std::size_t previous;
    };
    /// Piece \a piece waits for the end of piece \a after.
    struct Edge
    {
        std::size_t piece, after;
    };
    /// Every array of a build, one of each for all pieces (none per piece or per cell), kept by the thread
    /// from round to round and build to build: a build makes tens of thousands of pieces per round and
    /// fresh memory costs more in page faults than what is computed in it (on large blocks, huge pages:
    /// HugePageAllocator).
    struct Workspace
    {
        Buffer<Piece> pieces, previous;  ///< this round's and the last round's pieces
        /// This round's simultaneous precedences as found; per piece (afterStart/after, as
        /// TemporalPlanGraph::afterStart_/after_), once all are found; the last round's.
        Buffer<Edge> edges;
        Buffer<std::size_t> afterStart, after, previousAfterStart, previousAfter;
        Buffer<Edge> sequential;  ///< the precedences linkSequential adds, as found
        /// Per piece, its index among the last round's pieces (kNone: cut anew); per last round's piece, its
        /// index now (kNone: its move was cut anew).
        Buffer<std::size_t> oldIndex, newIndex;
        Buffer<std::pair<std::size_t, std::size_t>> origin;  ///< (robot, move) of every piece
        Buffer<std::size_t> local;                           ///< index of every piece in its robot's chain
        Buffer<std::size_t> cellOf;                          ///< the cell of every piece
        Buffer<char> refine;  ///< per piece: its move is cut finer (orderSimultaneous)
        Buffer<Cell> cells, previousCells;
        Buffer<CellKey> keys;  ///< of every cell
        CellIndex index, previousIndex;
        Buffer<Entry> byStart, byRobot;
        Buffer<double> starts, ends;
        Buffer<Run> runs;
        Buffer<std::size_t> neighbours;
        /// Per cell and neighbour slot (kSlots, by offset), the pair tests orderCellPairs counted; the last
        /// round's.
        Buffer<std::uint64_t> pairTests, previousPairTests;
        Buffer<std::size_t> slots;   ///< the slot of every neighbour
        Buffer<std::size_t> counts;  ///< counting sorts' scratch
        Buffer<std::size_t> order;   ///< linkSequential's visiting order
        Buffer<char> visited;
        /// Per piece and robot, local index plus one (linkSequential); read only where written in the same
        /// build. 16 bits while every chain is shorter than that.
        Buffer<int> clocks;
        Buffer<std::uint16_t> shortClocks;
        bool busy{false};
        std::size_t pieceCapacity() const { return std::max(pieces.capacity(), previous.capacity()); }
    };

    Builder(const Plan& plan, const std::vector<double>& radii, const MakespanMetric& metric,
            const Options& options, Workspace& workspace);
    std::optional<TemporalPlanGraph> build(bool& cyclic);
    double travel(std::size_t robot, const Pose& a, const Pose& b) const;
    /// The pose a fraction \a s along \a move, as RobotPlan::interpolate has it; in 2D without the
    /// orientation (Piece::yawOnly).
    Pose along(const Move& move, double s) const;
    void collectMoves();
    /// The pieces of every move into Workspace::pieces (the last round's go to ::previous); a move cut as in
    /// the last round keeps its pieces, and precedences between two kept pieces stay (Workspace::edges).
    void cutPieces();
    void buildGrid();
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
    /// Piece \a p's grid entry; \a fresh: cut anew this round.
    Entry entryOf(std::size_t p, bool fresh) const
    {
        const Piece& piece = ws_.pieces[p];
        return {piece.t0,
                piece.t1,
                0.5 * (piece.from.position + piece.to.position),
                0.5 * (piece.to.position - piece.from.position).norm(),
                static_cast<std::uint32_t>(piece.robot),
                static_cast<std::uint32_t>(ws_.local[p]),
                static_cast<std::uint32_t>(p),
                fresh};
    }
    /// False where the sweeps of the pieces of \a a and \a b certainly do not conflict: their middles are
    /// farther apart than the collision distance and both half lengths (which bounds the segments'
    /// distance from below), by a margin far above the round-off of either computation. Where it is true,
    /// conflict() decides, so every pair gets the verdict conflict() gives it.
    bool mayConflict(const Entry& a, const Entry& b) const
    {
        const double bound = radii_[a.robot] + radii_[b.robot] + options_.clearance + a.half + b.half + 1e-6;
        return (a.middle - b.middle).squaredNorm() <= bound * bound;
    }
    enum class Outcome
    {
        Ordered,  ///< every simultaneous pair ordered, no piece to refine
        Refine,   ///< some moves cut finer: another round
        GiveUp    ///< stopped, out of pair tests, or unorderable after the last round
    };
    Outcome orderSimultaneous(int round);
    /// What one round's simultaneous pairs ask for (besides Workspace::refine).
    struct Refinement
    {
        int round{0};
        bool unorderable{false}, refinable{false};
    };
    /// Orders the simultaneous conflicting pairs between the pieces of \a home and \a other; false once
    /// out of pair tests.
    /// The pair tests orderCellPairs counts for \a home and \a other (each candidate pair once).
    std::uint64_t candidatePairs(const Cell& home, const Cell& other) const;
    /// Orders the simultaneous conflicting pairs between the pieces of \a home and \a other after spending
    /// their \a tests (candidatePairs); false once out of pair tests.
    bool orderCellPairs(const Cell& home, const Cell& other, std::uint64_t tests, Refinement& r);
    void orderPair(std::size_t p, std::size_t q, Refinement& r);
    /// Workspace::edges per piece, in the order found, into \a start and \a list (as
    /// TemporalPlanGraph::afterStart_ and after_).
    void group(const Buffer<Edge>& edges, Buffer<std::size_t>& start, Buffer<std::size_t>& list);
    bool linkSequential();
    template <typename Stored>
    bool linkSequential(Buffer<Stored>& clocks);
    /// Of every robot whose pieces near b's ended before b started, the latest one conflicting with b that
    /// \a clock does not cover, in \a found (and the robot in \a latest); false once out of pair tests.
    template <typename Stored>
    bool findLatestConflicts(std::size_t b, const Stored* clock, std::vector<int>& found,
                             std::vector<std::size_t>& latest) const;
    /// The graph: the pieces, and per piece and other robot only the latest piece waited for (the robot's
    /// own order implies the earlier ones).
    TemporalPlanGraph finish();

    const Plan& plan_;
    const std::vector<double>& radii_;
    const MakespanMetric& metric_;
    const Options& options_;
    Workspace& ws_;
    const std::size_t n_;
    const int dim_;
    double maxRadius_{0.0}, maxStep_{0.0}, finest_{0.0}, cell_{1.0};
    double gridCell_{-1.0};  ///< cell_ of the last round's grid (none yet: -1)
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
    std::vector<std::size_t> robotPieces_;           ///< cutPieces' bound on each robot's piece count
    std::vector<double> fractionsAt_, kept_;         ///< cutFractions' buffers
    std::vector<std::vector<std::size_t>> byRobot_;  ///< piece indices in order, per robot
};

std::optional<TemporalPlanGraph> TemporalPlanGraph::Builder::run(const Plan& plan,
                                                                 const std::vector<double>& radii,
                                                                 const MakespanMetric& metric,
                                                                 const Options& options, bool& cyclic)
{
    const ThreadKept<Workspace> workspace;
    return Builder(plan, radii, metric, options, workspace.get()).build(cyclic);
}

TemporalPlanGraph::Builder::Builder(const Plan& plan, const std::vector<double>& radii,
                                    const MakespanMetric& metric, const Options& options,
                                    Workspace& workspace)
    : plan_(plan),
      radii_(radii),
      metric_(metric),
      options_(options),
      ws_(workspace),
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
    // The orientation (sin and cos of the yaw) only where schedule() writes the pose.
    return dim_ == 2 ? RobotPlan::interpolatePositionYaw(move.from(), move.to(), s)
                     : RobotPlan::interpolate(move.from(), move.to(), s, dim_);
}

std::optional<TemporalPlanGraph> TemporalPlanGraph::Builder::build(bool& cyclic)
{
    cyclic = false;
    // Pieces are visited in time order, and each robot's in its own order only if its times never go back
    // (the per-robot clock of linkSequential relies on it): a plan whose times do is not a plan to retime.
    for (const RobotPlan& robot : plan_.robots)
        for (std::size_t k = 1; k < robot.waypoints.size(); ++k)
            if (!(robot.waypoints[k].time >= robot.waypoints[k - 1].time))
                return std::nullopt;
    collectMoves();
    // After the refinements, rounds that only align the moves of unorderable pairs.
    const int lastRound = options_.refinements + kAlignRounds;
    ws_.pieces.clear();
    ws_.afterStart.assign(1, 0);
    ws_.after.clear();
    for (int round = 0; round <= lastRound; ++round)
    {
        if (stopped())
            return std::nullopt;
        cutPieces();
        buildGrid();
        const Outcome outcome = orderSimultaneous(round);
        if (outcome == Outcome::GiveUp)
            return std::nullopt;
        group(ws_.edges, ws_.afterStart, ws_.after);
        if (outcome == Outcome::Refine)
            continue;
        if (!linkSequential())
            return std::nullopt;
        TemporalPlanGraph graph = finish();
        // orderPair() orders each simultaneous pair on its own (who stands while the other moves): two such
        // orders with one robot's own order can close a cycle, which no schedule satisfies (a valid
        // 6-robot plan on warehouse_2m, from a CDR-RRT shortcut, made schedule() throw).
        if (!graph.acyclic())
        {
            cyclic = true;
            return std::nullopt;
        }
        return std::optional<TemporalPlanGraph>(std::move(graph));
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
        list.reserve(w.size());
        for (std::size_t k = 0; k + 1 < w.size(); ++k)
        {
            if (metric_.robotDuration(i, w[k].pose, w[k + 1].pose) <= kMinDuration)
                continue;
            if (!list.empty() && list.back().t1() == w[k].time && !metric_.countsRotation(i))
            {
                Move& last = list.back();
                const Vec3 v0 = (last.to().position - last.from().position) / (last.t1() - last.t0());
                const Vec3 v1 = (w[k + 1].pose.position - w[k].pose.position) / (w[k + 1].time - w[k].time);
                if ((v1 - v0).norm() <= 1e-9 * std::max(1.0, v0.norm()))
                {
                    last.arrival = &w[k + 1];
                    continue;
                }
            }
            list.push_back({&w[k], &w[k + 1]});
        }
    }
    cuts_.assign(n_, {});
    aligned_.assign(n_, {});
    for (std::size_t i = 0; i < n_; ++i)
    {
        cuts_[i].reserve(moves_[i].size());
        for (const Move& m : moves_[i])
            cuts_[i].push_back(std::max<std::size_t>(
                1, static_cast<std::size_t>(std::ceil(travel(i, m.from(), m.to()) / maxStep_))));
        aligned_[i].resize(moves_[i].size());
    }
    firstMove_.assign(n_ + 1, 0);
    for (std::size_t i = 0; i < n_; ++i)
        firstMove_[i + 1] = firstMove_[i] + moves_[i].size();
    recut_.assign(firstMove_[n_], 1);
    firstPiece_.assign(firstMove_[n_], 0);
    endPiece_.assign(firstMove_[n_], 0);
}

void TemporalPlanGraph::Builder::cutPieces()
{
    // Every move cut into its pieces; a piece keeps the time span it had in the plan. A move cut as in the
    // last round gets the same pieces again, so they are copied (without the last round's precedences).
    Workspace& w = ws_;
    std::swap(w.pieces, w.previous);
    std::swap(w.afterStart, w.previousAfterStart);
    std::swap(w.after, w.previousAfter);
    // At most this many pieces per robot (cuts closer than kMinPieceSeconds make none).
    robotPieces_.assign(n_, 0);
    for (std::size_t i = 0; i < n_; ++i)
        for (std::size_t m = 0; m < moves_[i].size(); ++m)
        {
            const std::size_t id = firstMove_[i] + m;
            robotPieces_[i] +=
                recut_[id] ? cuts_[i][m] + aligned_[i][m].size() : endPiece_[id] - firstPiece_[id];
        }
    const std::size_t expected = std::accumulate(robotPieces_.begin(), robotPieces_.end(), std::size_t{0});
    w.pieces.clear();
    makeRoom(w.pieces, expected);
    byRobot_.resize(n_);
    w.origin.clear();
    makeRoom(w.origin, expected);
    w.local.clear();
    makeRoom(w.local, expected);
    w.oldIndex.clear();
    makeRoom(w.oldIndex, expected);
    makeRoom(w.newIndex, w.previous.size());
    w.newIndex.assign(w.previous.size(), kNone);
    double step = 0.0;
    auto keep = [&](std::size_t i, std::size_t m, std::size_t old)
    {
        const Piece& p = w.pieces.back();
        step = std::max(step, (p.to.position - p.from.position).norm());
        w.local.push_back(byRobot_[i].size());
        byRobot_[i].push_back(w.pieces.size() - 1);
        w.origin.push_back({i, m});
        w.oldIndex.push_back(old);
        if (old != kNone)
            w.newIndex[old] = w.pieces.size() - 1;
    };
    for (std::size_t i = 0; i < n_; ++i)
    {
        byRobot_[i].clear();
        byRobot_[i].reserve(robotPieces_[i]);
        for (std::size_t m = 0; m < moves_[i].size(); ++m)
        {
            const std::size_t id = firstMove_[i] + m;
            const std::size_t first = w.pieces.size();
            if (options_.reuseRounds && !recut_[id])
                for (std::size_t q = firstPiece_[id]; q < endPiece_[id]; ++q)
                {
                    w.pieces.push_back(w.previous[q]);  // no piece is released before finish()
                    keep(i, m, q);
                }
            else
            {
                const Move& mv = moves_[i][m];
                cutFractions(cuts_[i][m], aligned_[i][m], mv.t0(), mv.t1(), fractionsAt_, kept_);
                const std::vector<double>& at = kept_;
                for (std::size_t k = 0; k + 1 < at.size(); ++k)
                {
                    const double s0 = at[k], s1 = at[k + 1];
                    const bool last = k + 2 == at.size();
                    Piece& p = w.pieces.emplace_back();
                    p.robot = i;
                    p.interval = m;
                    p.t0 = mv.t0() + s0 * (mv.t1() - mv.t0());
                    p.t1 = last ? mv.t1() : mv.t0() + s1 * (mv.t1() - mv.t0());
                    p.from = k == 0 ? mv.from() : along(mv, s0);
                    p.to = last ? mv.to() : along(mv, s1);
                    p.yawOnly = !last && dim_ == 2;
                    p.duration = metric_.robotDuration(i, p.from, p.to);
                    if (p.duration <= kMinDuration)
                    {
                        w.pieces.pop_back();
                        continue;
                    }
                    keep(i, m, kNone);
                }
                recut_[id] = 0;
            }
            firstPiece_[id] = first;
            endPiece_[id] = w.pieces.size();
        }
    }
    // A simultaneous pair of pieces both kept was ordered as it is now (same poses and times; pieces are
    // numbered robot by robot, so in the same order), and did not ask for a finer cut (its moves would be
    // cut anew) or only where no round cuts finer any more: its precedence is kept, and the search of
    // orderSimultaneous is left with the pairs of a piece cut anew.
    w.edges.clear();
    if (options_.reuseRounds)
        for (std::size_t p = 0; p < w.pieces.size(); ++p)
            if (const std::size_t old = w.oldIndex[p]; old != kNone)
                for (std::size_t k = w.previousAfterStart[old]; k < w.previousAfterStart[old + 1]; ++k)
                    if (const std::size_t q = w.newIndex[w.previousAfter[k]]; q != kNone)
                        w.edges.push_back({p, q});
    // Two sweeps within collision distance have midpoints within one cell of each other.
    cell_ = std::max(1e-6, step + 2.0 * maxRadius_ + options_.clearance);
}

CellKey TemporalPlanGraph::Builder::keyOf(const Piece& p) const
{
    const Vec3 c = 0.5 * (p.from.position + p.to.position) / cell_;
    return CellKey{static_cast<long long>(std::floor(c.x())), static_cast<long long>(std::floor(c.y())),
                   dim_ == 3 ? static_cast<long long>(std::floor(c.z())) : 0};
}

void TemporalPlanGraph::Builder::buildGrid()
{
    Workspace& w = ws_;
    const auto& pieces = w.pieces;
    const std::size_t count = pieces.size();
    if (count > std::numeric_limits<std::uint32_t>::max())
        throw std::length_error("TemporalPlanGraph: more than 2^32 pieces");
    // Cells numbered in the order their first piece comes.
    // The last round's cells, for the pair test counts of cells whose pieces stay (same cell size).
    const bool sameGrid = gridCell_ == cell_;
    gridCell_ = cell_;
    std::swap(w.index, w.previousIndex);
    std::swap(w.cells, w.previousCells);
    std::swap(w.pairTests, w.previousPairTests);
    w.index.clear();
    w.keys.clear();
    makeRoom(w.cellOf, count);
    w.cellOf.resize(count);
    for (std::size_t p = 0; p < count; ++p)
    {
        const CellKey key = keyOf(pieces[p]);
        const auto [cell, added] = w.index.insert(key, w.keys.size());
        if (added)
            w.keys.push_back(key);
        w.cellOf[p] = cell;
    }
    const std::size_t cells = w.keys.size();
    w.counts.assign(cells + 1, 0);
    for (std::size_t p = 0; p < count; ++p)
        ++w.counts[w.cellOf[p] + 1];
    std::partial_sum(w.counts.begin(), w.counts.end(), w.counts.begin());
    w.cells.resize(cells);
    for (std::size_t c = 0; c < cells; ++c)
        w.cells[c] = Cell{w.counts[c], w.counts[c + 1], 0, 0, 0, 0, 0.0, 0, kNone};
    // Pieces are numbered robot by robot, each robot's in its time order: in piece order, a cell's entries
    // are by robot and local index.
    makeRoom(w.byRobot, count);
    w.byRobot.resize(count);
    for (std::size_t p = 0; p < count; ++p)
    {
        const Piece& piece = pieces[p];
        const std::size_t c = w.cellOf[p];
        const bool fresh = !options_.reuseRounds || w.oldIndex[p] == kNone;
        w.byRobot[w.counts[c]++] = entryOf(p, fresh);
        w.cells[c].maxSpan = std::max(w.cells[c].maxSpan, piece.t1 - piece.t0);
        w.cells[c].fresh += fresh ? 1 : 0;
    }
    makeRoom(w.byStart, count);
    w.byStart.assign(w.byRobot.begin(), w.byRobot.end());
    makeRoom(w.starts, count);
    w.starts.resize(count);
    makeRoom(w.ends, count);
    w.ends.resize(count);
    w.runs.clear();
    w.neighbours.clear();
    w.slots.clear();
    w.pairTests.resize(cells * kSlots);
    const long long zr = dim_ == 3 ? 1 : 0;
    const auto from = [](auto& buffer, std::size_t k)
    { return buffer.begin() + static_cast<std::ptrdiff_t>(k); };
    for (std::size_t at = 0; at < cells; ++at)
    {
        Cell& c = w.cells[at];
        std::sort(from(w.byStart, c.begin), from(w.byStart, c.end),
                  [](const Entry& a, const Entry& b)
                  { return std::tie(a.t0, a.piece) < std::tie(b.t0, b.piece); });
        for (std::size_t k = c.begin; k < c.end; ++k)
        {
            w.starts[k] = w.byStart[k].t0;
            w.ends[k] = w.byStart[k].t1;
        }
        std::sort(from(w.ends, c.begin), from(w.ends, c.end));
        c.runBegin = w.runs.size();
        for (std::size_t k = c.begin; k < c.end; ++k)
        {
            const Entry& e = w.byRobot[k];
            if (k == c.begin || e.robot != w.byRobot[k - 1].robot)
                w.runs.push_back({e.robot, k, k + 1, static_cast<int>(e.local), e.t1});
            else
            {
                w.runs.back().end = k + 1;
                w.runs.back().lastLocal = static_cast<int>(e.local);
            }
        }
        c.runEnd = w.runs.size();
        // The sequential search stops at the first run whose pieces all ended too late (one run per robot,
        // so their order changes nothing else).
        std::sort(from(w.runs, c.runBegin), from(w.runs, c.runEnd),
                  [](const Run& a, const Run& b)
                  { return std::tie(a.firstEnd, a.robot) < std::tie(b.firstEnd, b.robot); });
        c.neighbourBegin = w.neighbours.size();
        const CellKey key = w.keys[at];
        std::size_t slot = 0;
        for (long long dx = -1; dx <= 1; ++dx)
            for (long long dy = -1; dy <= 1; ++dy)
                for (long long dz = -zr; dz <= zr; ++dz, ++slot)
                    if (const std::size_t cell = w.index.find({key.x + dx, key.y + dy, key.z + dz});
                        cell != kNone)
                    {
                        w.neighbours.push_back(cell);
                        w.slots.push_back(slot);
                    }
        c.neighbourEnd = w.neighbours.size();
        // All its pieces kept and as many as in the last round's cell of its key: the same pieces (a kept
        // piece keeps its midpoint, so its cell).
        if (sameGrid && c.fresh == 0)
            if (const std::size_t last = w.previousIndex.find(key); last != kNone)
            {
                const Cell& old = w.previousCells[last];
                if (old.end - old.begin == c.end - c.begin)
                    c.previous = last;
            }
    }
}

bool TemporalPlanGraph::Builder::conflict(const Piece& a, const Piece& b) const
{
    const double reach = radii_[a.robot] + radii_[b.robot] + options_.clearance;
    return segmentDistance(a.from.position, a.to.position, b.from.position, b.to.position) < reach;
}

TemporalPlanGraph::Builder::Outcome TemporalPlanGraph::Builder::orderSimultaneous(int round)
{
    // Pairs of pieces that moved at the same time in the plan and come within collision distance: ordered
    // so that the one waiting stands clear, or marked for refinement.
    Workspace& w = ws_;
    const std::size_t count = w.pieces.size();
    Refinement r;
    makeRoom(w.refine, count);
    w.refine.assign(count, 0);
    r.round = round;
    bool spent = false;
    for (std::size_t home = 0; home < w.cells.size() && !spent; ++home)
    {
        if (stopped())
            return Outcome::GiveUp;
        const Cell& c = w.cells[home];
        for (std::size_t k = c.neighbourBegin; k < c.neighbourEnd && !spent; ++k)
        {
            const Cell& other = w.cells[w.neighbours[k]];
            // Two cells of the last round's pieces: the last round's count (the merge is most of the work
            // of the rounds after the first, which cut few moves anew).
            std::uint64_t& tests = w.pairTests[home * kSlots + w.slots[k]];
            tests = c.previous != kNone && other.previous != kNone
                        ? w.previousPairTests[c.previous * kSlots + w.slots[k]]
                        : candidatePairs(c, other);
            spent = !orderCellPairs(c, other, tests, r);
        }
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
        for (std::size_t p = 0; p < count; ++p)
            if (w.refine[p])
                finer[w.origin[p].first][w.origin[p].second] = 1;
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

std::uint64_t TemporalPlanGraph::Builder::candidatePairs(const Cell& home, const Cell& other) const
{
    // The candidates of orderCellPairs' sweep: the pieces of \a other that started before a home piece ends
    // and ended after it starts. Every candidate counts as a pair test, also those of a kept piece, which are
    // only counted: a pair of kept pieces keeps its precedence (cutPieces), one with a piece cut anew is
    // searched from that piece. They are counted before the sweep (a build out of tests gives up, whatever it
    // would find), so that the budget also bounds the time of one crowded pair of cells. The candidates of a
    // home piece a are the pieces of other that started in [a.t0 - maxSpan - slack, a.t1): those that started
    // before a.t1 less those that started before the window, both summed over the home pieces by a merge
    // (start times and end times in order).
    const Workspace& w = ws_;
    // Start times (of either cell) from the compact arrays.
    const double* starts = w.starts.data() + other.begin;
    const double* homeStarts = w.starts.data() + home.begin;
    const std::size_t m = other.end - other.begin, h = home.end - home.begin;
    const double span = other.maxSpan;
    std::uint64_t startedBeforeEnd = 0, startedBeforeWindow = 0;
    std::size_t j = 0;
    for (std::size_t k = home.begin; k < home.end; ++k)
    {
        const double end = w.ends[k];
        while (j < m && starts[j] < end)
            ++j;
        startedBeforeEnd += j;
    }
    std::size_t first = 0;
    for (std::size_t k = 0; k < h; ++k)
    {
        skipStartsBefore(starts, m, homeStarts[k] - span - kTimeSlack, first);
        startedBeforeWindow += first;
    }
    return startedBeforeEnd - startedBeforeWindow;
}

bool TemporalPlanGraph::Builder::orderCellPairs(const Cell& home, const Cell& other, std::uint64_t tests,
                                                Refinement& r)
{
    // A sweep over both cells in start-time order (candidatePairs' window) from the home pieces cut anew;
    // each pair once (from its lower piece index, or from the one cut anew).
    if (!spendPairTests(tests))
        return false;
    if (home.fresh == 0)
        return true;
    const Workspace& w = ws_;
    const double* starts = w.starts.data() + other.begin;
    const double* homeStarts = w.starts.data() + home.begin;
    const Entry* others = w.byStart.data() + other.begin;
    const Entry* homes = w.byStart.data() + home.begin;
    const std::size_t m = other.end - other.begin, h = home.end - home.begin;
    const double span = other.maxSpan;
    std::size_t first = 0;
    for (std::size_t i = 0; i < h; ++i)
    {
        skipStartsBefore(starts, m, homeStarts[i] - span - kTimeSlack, first);
        const Entry& a = homes[i];
        if (!a.fresh)
            continue;
        for (std::size_t k = first; k < m && starts[k] < a.t1; ++k)
        {
            const Entry& b = others[k];
            // Each pair once: from its lower piece, or from the one cut anew.
            if ((b.fresh && b.piece <= a.piece) || b.robot == a.robot || a.t1 <= b.t0 + kTimeSlack ||
                b.t1 <= a.t0 + kTimeSlack)
                continue;
            if (mayConflict(a, b) && conflict(w.pieces[a.piece], w.pieces[b.piece]))
                orderPair(std::min(a.piece, b.piece), std::max(a.piece, b.piece), r);
        }
    }
    return true;
}

void TemporalPlanGraph::Builder::orderPair(std::size_t p, std::size_t q, Refinement& r)
{
    // They overlapped in time: one waits where it stands while the other moves. (Off the other's bounding
    // disc is enough: the plan itself may pass closer than reach, so requiring reach here would leave such
    // pairs unorderable.)
    Workspace& w = ws_;
    const Piece& a = w.pieces[p];
    const Piece& b = w.pieces[q];
    const double contact = radii_[a.robot] + radii_[b.robot];
    auto clear = [&](const Piece& mover, const Pose& stand)
    { return pointSegmentDistance(stand.position, mover.from.position, mover.to.position) >= contact; };
    const bool coarse = std::max(travel(a.robot, a.from, a.to), travel(b.robot, b.from, b.to)) > finest_;
    bool ordered = true;
    const auto aFirst = [&] { return clear(a, b.from) && clear(b, a.to); };
    const auto bFirst = [&] { return clear(b, a.from) && clear(a, b.to); };
    // Options::pairsByStart: the one that started first goes first where it can.
    const bool preferB = options_.pairsByStart && b.t0 < a.t0;
    const Edge aThenB{q, p}, bThenA{p, q};
    if (preferB ? bFirst() : aFirst())
        w.edges.push_back(preferB ? bThenA : aThenB);
    else if (preferB ? aFirst() : bFirst())
        w.edges.push_back(preferB ? aThenB : bThenA);
    else
        ordered = false;
    if (!ordered)
    {
        r.unorderable = true;
        const auto [robotP, moveP] = w.origin[p];
        const auto [robotQ, moveQ] = w.origin[q];
        auto& atA = aligned_[robotP][moveP];
        auto& atB = aligned_[robotQ][moveQ];
        atA.insert(atA.end(), {b.t0, b.t1});
        atB.insert(atB.end(), {a.t0, a.t1});
        recut_[firstMove_[robotP] + moveP] = 1;
        recut_[firstMove_[robotQ] + moveQ] = 1;
    }
    // Coarse pieces are cut finer (also ordered ones: a follower may trail by a piece); unorderable ones are
    // also cut at each other's times (aligned).
    if (coarse || (!ordered && r.round < options_.refinements))
    {
        w.refine[p] = w.refine[q] = 1;
        r.refinable = true;
    }
}

void TemporalPlanGraph::Builder::group(const Buffer<Edge>& edges, Buffer<std::size_t>& start,
                                       Buffer<std::size_t>& list)
{
    // A counting sort by piece that keeps the order found within a piece.
    const std::size_t count = ws_.pieces.size();
    makeRoom(start, count + 1);
    start.assign(count + 1, 0);
    for (const Edge& e : edges)
        ++start[e.piece + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    Buffer<std::size_t>& next = ws_.counts;
    makeRoom(next, count);
    next.assign(start.begin(), start.end() - 1);
    makeRoom(list, edges.size());
    list.resize(edges.size());
    for (const Edge& e : edges)
        list[next[e.piece]++] = e.after;
}

bool TemporalPlanGraph::Builder::linkSequential()
{
    // Clock entries are local indices plus one (0: none) in 16 bits while every chain is short enough:
    // the clocks are the build's largest array, and memory a process touches for the first time costs
    // more than the build's reading of it.
    std::size_t longest = 0;
    for (const auto& chain : byRobot_)
        longest = std::max(longest, chain.size());
    if (longest < std::numeric_limits<std::uint16_t>::max())
        return linkSequential(ws_.shortClocks);
    return linkSequential(ws_.clocks);
}

template <typename Stored>
bool TemporalPlanGraph::Builder::linkSequential(Buffer<Stored>& clocks)
{
    // Pairs that came within collision distance at different times: the later one waits for the earlier.
    // Pieces are visited in the plan's time order, each with a vector clock: per robot, the last piece of
    // that robot known to end before it starts (through its own chain and the precedences so far). An
    // earlier conflicting piece of a robot the clock already covers needs no precedence and no test; of the
    // others, only the latest per robot, latest first (their clocks cover the rest). The schedule is the
    // same as with every conflicting pair linked, with a small fraction of the precedences.
    Workspace& w = ws_;
    const auto& pieces = w.pieces;
    const std::size_t count = pieces.size();
    w.order.resize(count);
    std::iota(w.order.begin(), w.order.end(), 0);
    std::sort(w.order.begin(), w.order.end(),
              [&pieces](std::size_t a, std::size_t b)
              { return std::tie(pieces[a].t0, pieces[a].t1, a) < std::tie(pieces[b].t0, pieces[b].t1, b); });
    // Clocks of all pieces are kept while they fit in options_.clockEntries; else each piece only knows the
    // precedences found for it and its own chain's. A robot's pieces are visited in its chain's order, so
    // the clock of a piece's predecessor is its robot's last clock.
    const bool keepClocks = count * n_ <= options_.clockEntries;
    if (keepClocks && clocks.size() < count * n_)
    {
        clocks.clear();  // nothing to keep: a build reads only what it wrote
        clocks.resize(count * n_);
    }
    w.visited.assign(count, 0);
    w.sequential.clear();
    // Clock entries as stored: local index plus one, 0 for none.
    std::vector<Stored> clock(n_);
    std::vector<Stored> last(n_ * n_, 0);  // per robot, the clock of its last piece visited
    std::vector<int> found(n_, -1);
    std::vector<std::size_t> latest;  // robots with a conflicting piece not covered by the clock
    auto absorb = [&](std::size_t q)
    {
        if (keepClocks && w.visited[q])
        {
            const Stored* stored = clocks.data() + q * n_;
            for (std::size_t k = 0; k < n_; ++k)
                clock[k] = std::max(clock[k], stored[k]);
        }
        Stored& own = clock[pieces[q].robot];
        own = std::max(own, static_cast<Stored>(w.local[q] + 1));
    };
    for (std::size_t step = 0; step < count; ++step)
    {
        if (step % 256 == 0 && stopped())
            return false;
        const std::size_t b = w.order[step];
        const Piece& piece = pieces[b];
        Stored* const robotLast = last.data() + piece.robot * n_;
        std::copy(robotLast, robotLast + n_, clock.begin());
        clock[piece.robot] = static_cast<Stored>(w.local[b]);                // its predecessor's
        for (std::size_t k = w.afterStart[b]; k < w.afterStart[b + 1]; ++k)  // the simultaneous pairs'
            absorb(w.after[k]);
        if (!findLatestConflicts(b, clock.data(), found, latest))
            return false;
        const auto pieceOf = [&](std::size_t robot) { return byRobot_[robot][found[robot]]; };
        std::sort(latest.begin(), latest.end(),
                  [&](std::size_t x, std::size_t y)
                  { return std::tie(pieces[pieceOf(y)].t1, y) < std::tie(pieces[pieceOf(x)].t1, x); });
        for (std::size_t robot : latest)
        {
            if (found[robot] >= static_cast<int>(clock[robot]))  // a later piece than the clock's
            {
                w.sequential.push_back({b, pieceOf(robot)});
                absorb(pieceOf(robot));
            }
            found[robot] = -1;
        }
        latest.clear();
        if (keepClocks)
            std::copy(clock.begin(), clock.end(), clocks.begin() + static_cast<std::ptrdiff_t>(b * n_));
        std::copy(clock.begin(), clock.end(), robotLast);
        w.visited[b] = 1;
    }
    return true;
}

template <typename Stored>
bool TemporalPlanGraph::Builder::findLatestConflicts(std::size_t b, const Stored* clock,
                                                     std::vector<int>& found,
                                                     std::vector<std::size_t>& latest) const
{
    // Per other robot, its pieces in the cells around b that ended before b started and that b's clock does
    // not cover, latest first, up to the first that conflicts with b.
    const Workspace& w = ws_;
    const Piece& piece = w.pieces[b];
    const double limit = piece.t0 + kTimeSlack;
    const Entry self = entryOf(b, true);
    // One test per run, whether or not it is looked at, and one per piece compared, counted when the
    // search is done.
    std::uint64_t tested = 0;
    const Cell& home = w.cells[w.cellOf[b]];
    for (std::size_t n = home.neighbourBegin; n < home.neighbourEnd; ++n)
    {
        const Cell& c = w.cells[w.neighbours[n]];
        tested += c.runEnd - c.runBegin;
        for (std::size_t at = c.runBegin; at < c.runEnd; ++at)
        {
            const Run& run = w.runs[at];
            if (run.firstEnd > limit)
                break;
            const std::size_t robot = run.robot;
            const int floor = std::max(static_cast<int>(clock[robot]) - 1, found[robot]);
            if (robot == piece.robot || run.lastLocal <= floor)
                continue;
            const Entry* entries = w.byRobot.data();
            auto k =
                static_cast<std::size_t>(std::upper_bound(entries + run.begin, entries + run.end, limit,
                                                          [](double t, const Entry& e) { return t < e.t1; }) -
                                         entries);
            for (; k > run.begin && static_cast<int>(entries[k - 1].local) > floor; --k)
            {
                const Entry& e = entries[k - 1];
                ++tested;
                if (mayConflict(self, e) && conflict(piece, w.pieces[e.piece]))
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

TemporalPlanGraph TemporalPlanGraph::Builder::finish()
{
    Workspace& w = ws_;
    const std::size_t count = w.pieces.size();
    TemporalPlanGraph out;
    // Per piece: its simultaneous pairs' precedences, then those linkSequential found (the last round's
    // buffers hold the latter grouped by piece).
    group(w.sequential, w.previousAfterStart, w.previousAfter);
    // Handed over, not copied: the pieces are the build's largest array (the allocator keeps a freed block
    // for the thread's next request of its size).
    out.pieces_.swap(w.pieces);
    out.afterStart_.resize(count + 1);
    out.afterStart_[0] = 0;
    out.after_.reserve(w.after.size() + w.previousAfter.size());
    const auto& pieces = out.pieces_;
    for (std::size_t p = 0; p < count; ++p)
    {
        const auto begin = static_cast<std::ptrdiff_t>(out.after_.size());
        out.after_.insert(out.after_.end(), w.after.begin() + static_cast<std::ptrdiff_t>(w.afterStart[p]),
                          w.after.begin() + static_cast<std::ptrdiff_t>(w.afterStart[p + 1]));
        out.after_.insert(out.after_.end(),
                          w.previousAfter.begin() + static_cast<std::ptrdiff_t>(w.previousAfterStart[p]),
                          w.previousAfter.begin() + static_cast<std::ptrdiff_t>(w.previousAfterStart[p + 1]));
        // Per other robot only the latest piece waited for (the robot's own order implies the earlier ones).
        std::sort(out.after_.begin() + begin, out.after_.end(),
                  [&](std::size_t x, std::size_t y)
                  { return pieces[x].robot != pieces[y].robot ? pieces[x].robot < pieces[y].robot : x > y; });
        out.after_.erase(
            std::unique(out.after_.begin() + begin, out.after_.end(),
                        [&](std::size_t x, std::size_t y) { return pieces[x].robot == pieces[y].robot; }),
            out.after_.end());
        out.afterStart_[p + 1] = out.after_.size();
    }
    for (std::size_t q : out.after_)
        out.pieces_[q].released = true;
    out.byRobot_ = std::move(byRobot_);
    // What schedule() reads of the plan: names and each robot's first and last pose.
    out.source_.scenario = plan_.scenario;
    out.source_.dimension = plan_.dimension;
    out.source_.makespan = plan_.makespan;
    out.source_.robots.resize(n_);
    for (std::size_t i = 0; i < n_; ++i)
    {
        const RobotPlan& from = plan_.robots[i];
        RobotPlan& to = out.source_.robots[i];
        to.name = from.name;
        if (!from.waypoints.empty())
            to.waypoints = {from.waypoints.front(), from.waypoints.back()};
    }
    return out;
}

std::optional<TemporalPlanGraph> TemporalPlanGraph::build(const Plan& plan, const std::vector<double>& radii,
                                                          const MakespanMetric& metric,
                                                          const Options& options)
{
    bool cyclic = false;
    auto graph = Builder::run(plan, radii, metric, options, cyclic);
    if (graph || !cyclic || options.pairsByStart)
        return graph;
    // Pairs ordered by robot closed a cycle (a valid 6-robot warehouse_2m plan of CDR-RRT, kept unretimed
    // and without precedences): ordered by start time, a cycle needs pairs that admit one order only.
    Options byStart = options;
    byStart.pairsByStart = true;
    return Builder::run(plan, radii, metric, byStart, cyclic);
}

struct TemporalPlanGraph::OrderScratch
{
    Buffer<std::size_t> indegree, successorStart, successors, ready, departs, arrives;
    Buffer<double> start, end;
    bool busy{false};
    std::size_t pieceCapacity() const { return indegree.capacity(); }
};

template <class Reached, class PassOn>
std::size_t TemporalPlanGraph::topologicalOrder(OrderScratch& s, Reached&& reached, PassOn&& passOn) const
{
    const std::size_t count = pieces_.size();
    auto& indegree = s.indegree;
    indegree.assign(count, 0);
    // Successors per piece, one array: its own next piece first, then the pieces waiting for it.
    auto& successorStart = s.successorStart;
    successorStart.assign(count + 1, 0);
    for (const auto& chain : byRobot_)
        for (std::size_t k = 1; k < chain.size(); ++k)
            ++successorStart[chain[k - 1] + 1];
    for (std::size_t q : after_)
        ++successorStart[q + 1];
    std::partial_sum(successorStart.begin(), successorStart.end(), successorStart.begin());
    auto& next = s.departs;  // each piece's next free successor slot; schedule() writes departs later
    next.assign(successorStart.begin(), successorStart.end() - 1);
    auto& successors = s.successors;
    successors.resize(successorStart[count]);
    for (const auto& chain : byRobot_)
        for (std::size_t k = 1; k < chain.size(); ++k)
        {
            successors[next[chain[k - 1]]++] = chain[k];
            ++indegree[chain[k]];
        }
    for (std::size_t p = 0; p < count; ++p)
        for (std::size_t k = afterStart_[p]; k < afterStart_[p + 1]; ++k)
        {
            successors[next[after_[k]]++] = p;
            ++indegree[p];
        }
    auto& ready = s.ready;
    ready.clear();
    for (std::size_t p = 0; p < count; ++p)
        if (indegree[p] == 0)
            ready.push_back(p);
    std::size_t done = 0;
    while (!ready.empty())
    {
        const std::size_t p = ready.back();
        ready.pop_back();
        ++done;
        reached(p);
        for (std::size_t k = successorStart[p]; k < successorStart[p + 1]; ++k)
        {
            passOn(p, successors[k]);
            if (--indegree[successors[k]] == 0)
                ready.push_back(successors[k]);
        }
    }
    return done;
}

bool TemporalPlanGraph::acyclic() const
{
    // In the thread's kept arrays: a build checks every graph it gives, and schedule() reuses them.
    const ThreadKept<OrderScratch> scratch;
    return topologicalOrder(
               scratch.get(), [](std::size_t) {}, [](std::size_t, std::size_t) {}) == pieces_.size();
}

Plan TemporalPlanGraph::schedule() const
{
    // Earliest start of every piece, in Kahn's order. The per-piece arrays are the thread's from call to
    // call (as a build's Workspace); a thread's first call touches them for the first time, so there are
    // no more of them than the order needs.
    const std::size_t count = pieces_.size();
    const ThreadKept<OrderScratch> scratch;
    OrderScratch* s = &scratch.get();
    auto& start = s->start;
    auto& end = s->end;
    start.assign(count, 0.0);  // until a piece is reached: the latest end among its predecessors reached
    end.resize(count);
    const std::size_t done = topologicalOrder(
        *s, [&](std::size_t p) { end[p] = start[p] + pieces_[p].duration; },
        [&](std::size_t p, std::size_t q) { start[q] = std::max(start[q], end[p]); });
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
    // Whether piece p only moves its robot's last waypoint on: it continues at once the move of the robot's
    // previous piece \a last, and no precedence starts or ends between them.
    auto merges = [&](std::size_t last, std::size_t p)
    {
        return last < count && !pieces_[last].released && afterStart_[p] == afterStart_[p + 1] &&
               pieces_[last].interval == pieces_[p].interval && start[p] <= end[last];
    };
    Plan out;
    out.scenario = source_.scenario;
    out.dimension = source_.dimension;
    out.robots.resize(byRobot_.size());
    auto& departs = s->departs;
    auto& arrives = s->arrives;
    departs.resize(count);
    arrives.resize(count);
    for (std::size_t i = 0; i < byRobot_.size(); ++i)
    {
        RobotPlan& r = out.robots[i];
        r.name = source_.robots[i].name;
        if (source_.robots[i].waypoints.empty())
            continue;  // no pieces either: it keeps no waypoints (the validator calls such a plan malformed)
        // The exact count first: two per piece at most reserves up to ~35 times what merged moves need
        // (warehouse_1m N = 100's shortening rounds), a page touched anew per robot and round.
        std::size_t waypoints = 1;
        double backTime = 0.0;  // the last waypoint's time: every piece ends there
        std::size_t last = count;
        for (std::size_t p : byRobot_[i])
        {
            if (!merges(last, p))
                waypoints += start[p] > backTime ? 2 : 1;
            backTime = end[p];
            last = p;
        }
        r.waypoints.reserve(waypoints);
        r.waypoints.push_back({0.0, source_.robots[i].waypoints.front().pose});
        last = count;
        for (std::size_t p : byRobot_[i])
        {
            const Piece& piece = pieces_[p];
            if (merges(last, p))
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
        if (r.waypoints.size() != waypoints)
            throw std::logic_error("TemporalPlanGraph: the waypoint count differs from the one reserved");
        // A robot whose plan ends at a pose it only turned to (free for round robots) keeps that pose.
        const Pose& final = source_.robots[i].waypoints.back().pose;
        if ((final.position - r.waypoints.back().pose.position).norm() <= 1e-12)
            r.waypoints.back().pose = final;
        out.makespan = std::max(out.makespan, r.waypoints.back().time);
    }
    std::vector<std::size_t> perRobot(byRobot_.size(), 0);  // each robot's precedences in one allocation
    for (std::size_t p = 0; p < count; ++p)
        perRobot[pieces_[p].robot] += afterStart_[p + 1] - afterStart_[p];
    for (std::size_t i = 0; i < byRobot_.size(); ++i)
        out.robots[i].precedences.reserve(perRobot[i]);
    for (std::size_t p = 0; p < count; ++p)
        for (std::size_t k = afterStart_[p]; k < afterStart_[p + 1]; ++k)
            out.robots[pieces_[p].robot].precedences.push_back(
                {departs[p], pieces_[after_[k]].robot, arrives[after_[k]]});
    for (RobotPlan& r : out.robots)
        std::sort(
            r.precedences.begin(), r.precedences.end(),
            [](const Precedence& a, const Precedence& b)
            { return std::tie(a.waypoint, a.robot, a.reached) < std::tie(b.waypoint, b.robot, b.reached); });
    return out;
}
}  // namespace ompl_cdr

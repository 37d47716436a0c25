#include "ompl_cdr/mapf/GraphFile.h"

#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <vector>

#include "ompl_cdr/mapf/ParseError.h"

namespace ompl_cdr::mapf
{
namespace
{
class LineParser
{
public:
    LineParser(const std::string& file, std::size_t line, std::vector<std::string> tokens)
        : file_(file), line_(line), tokens_(std::move(tokens))
    {
    }

    std::size_t size() const { return tokens_.size(); }
    const std::string& token(std::size_t i) const { return tokens_[i]; }
    [[noreturn]] void fail(const std::string& field, const std::string& message) const
    {
        throw ParseError(file_, line_, field, message);
    }
    void expectCount(std::size_t minimum, std::size_t maximum, const std::string& usage) const
    {
        if (tokens_.size() < minimum || tokens_.size() > maximum)
            fail(tokens_.front(), "usage: " + usage);
    }
    double number(std::size_t i, const std::string& field) const { return toNumber(tokens_[i], field); }
    double toNumber(const std::string& text, const std::string& field) const
    {
        std::size_t used = 0;
        double value = 0.0;
        try
        {
            value = std::stod(text, &used);
        }
        catch (const std::exception&)
        {
            used = 0;
        }
        if (used != text.size() || !std::isfinite(value) || value < 0.0)
            fail(field, "expected a finite number >= 0, got '" + text + "'");
        return value;
    }
    std::uint64_t index(const std::string& text, const std::string& field, std::uint64_t bound) const
    {
        std::size_t used = 0;
        unsigned long long value = 0;
        try
        {
            value = text.empty() || text[0] == '-' ? 0 : std::stoull(text, &used);
        }
        catch (const std::exception&)
        {
            used = 0;
        }
        if (used != text.size() || text.empty())
            fail(field, "expected a non-negative integer, got '" + text + "'");
        if (value >= bound)
            fail(field, text + " is out of range (only " + std::to_string(bound) + " defined so far)");
        return value;
    }
    Time time(const std::string& text, const std::string& field) const
    {
        if (text == "*")
            return kAnyTime;
        return static_cast<Time>(index(text, field, static_cast<std::uint64_t>(kForever)));
    }

private:
    const std::string& file_;
    std::size_t line_;
    std::vector<std::string> tokens_;
};

std::string formatNumber(double value)
{
    std::ostringstream s;
    s << std::setprecision(17) << value;
    return s.str();
}

std::string formatTime(Time t)
{
    return t == kAnyTime ? "*" : std::to_string(t);
}
}  // namespace

Problem GraphFile::read(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
        throw ParseError(path, 0, "file", "cannot open graph file");
    return parse(in, path);
}

Problem GraphFile::parse(std::istream& in, const std::string& name)
{
    auto graph = std::make_shared<Graph>();
    Problem problem;
    std::string line;
    std::size_t lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        const auto hash = line.find('#');
        if (hash != std::string::npos)
            line.erase(hash);
        std::istringstream words(line);
        std::vector<std::string> tokens;
        std::string w;
        while (words >> w)
            tokens.push_back(w);
        if (tokens.empty())
            continue;
        const LineParser p(name, lineNo, tokens);
        const std::string& directive = tokens.front();
        const auto agentIndex = [&](const std::string& text)
        { return static_cast<std::size_t>(p.index(text, "agent", problem.agents.size())); };
        const auto vertexIndex = [&](const std::string& text, const std::string& field)
        { return static_cast<VertexId>(p.index(text, field, graph->numVertices())); };
        if (directive == "vertices")
        {
            p.expectCount(2, 3, "vertices <count> [capacity]");
            const auto count = p.index(tokens[1], "count", 100000000);
            const double capacity = tokens.size() > 2 ? p.number(2, "capacity") : 1.0;
            for (std::uint64_t i = 0; i < count; ++i)
                graph->addVertex(capacity);
        }
        else if (directive == "vertex")
        {
            p.expectCount(1, 2, "vertex [capacity]");
            graph->addVertex(tokens.size() > 1 ? p.number(1, "capacity") : 1.0);
        }
        else if (directive == "edge")
        {
            p.expectCount(3, 5, "edge <u> <v> [capacity] [length]");
            const VertexId u = vertexIndex(tokens[1], "u");
            const VertexId v = vertexIndex(tokens[2], "v");
            if (u == v)
                p.fail("v", "self-loops are not allowed (waiting is implicit)");
            graph->addEdge(u, v, tokens.size() > 3 ? p.number(3, "capacity") : 1.0,
                           tokens.size() > 4 ? p.number(4, "length") : 1.0);
        }
        else if (directive == "agent")
        {
            p.expectCount(3, 4, "agent <start> <goal> [size]");
            problem.agents.push_back({vertexIndex(tokens[1], "start"), vertexIndex(tokens[2], "goal"),
                                      tokens.size() > 3 ? p.number(3, "size") : 1.0});
        }
        else if (directive == "objective")
        {
            p.expectCount(2, 2, "objective soc|makespan");
            const auto objective = parseObjective(tokens[1]);
            if (!objective)
                p.fail("objective", "expected soc or makespan, got '" + tokens[1] + "'");
            problem.objective = *objective;
        }
        else if (directive == "exempt_start_goal")
        {
            p.expectCount(2, 2, "exempt_start_goal true|false");
            if (tokens[1] != "true" && tokens[1] != "false")
                p.fail("exempt_start_goal", "expected true or false, got '" + tokens[1] + "'");
            problem.exemptStartAndGoalOccupancy = tokens[1] == "true";
        }
        else if (directive == "forbid_vertex")
        {
            p.expectCount(4, 4, "forbid_vertex <agent> <vertex> <t|*>");
            problem.constraints.vertices.push_back(
                {agentIndex(tokens[1]), vertexIndex(tokens[2], "vertex"), p.time(tokens[3], "time")});
        }
        else if (directive == "forbid_edge")
        {
            p.expectCount(4, 4, "forbid_edge <agent> <edge> <t|*>");
            problem.constraints.edges.push_back(
                {agentIndex(tokens[1]), static_cast<EdgeId>(p.index(tokens[2], "edge", graph->numEdges())),
                 p.time(tokens[3], "time")});
        }
        else if (directive == "forbid_joint_move")
        {
            p.expectCount(3, std::numeric_limits<std::size_t>::max(),
                          "forbid_joint_move <t|*> <agent>:<from>><to>[@edge] ...");
            ForbiddenJointMove move;
            move.time = p.time(tokens[1], "time");
            for (std::size_t i = 2; i < tokens.size(); ++i)
            {
                const std::string& t = tokens[i];
                const auto colon = t.find(':');
                const auto arrow = t.find('>');
                const auto at = t.find('@');
                if (colon == std::string::npos || arrow == std::string::npos || arrow < colon ||
                    (at != std::string::npos && at < arrow))
                    p.fail("move", "expected <agent>:<from>><to>[@edge], got '" + t + "'");
                AgentMove m;
                m.agent = agentIndex(t.substr(0, colon));
                m.from = vertexIndex(t.substr(colon + 1, arrow - colon - 1), "from");
                m.to = vertexIndex(
                    t.substr(arrow + 1, at == std::string::npos ? std::string::npos : at - arrow - 1), "to");
                if (at != std::string::npos)
                    m.edge = static_cast<EdgeId>(p.index(t.substr(at + 1), "edge", graph->numEdges()));
                move.moves.push_back(m);
            }
            problem.constraints.jointMoves.push_back(std::move(move));
        }
        else if (directive == "forbid_joint_position")
        {
            p.expectCount(3, std::numeric_limits<std::size_t>::max(),
                          "forbid_joint_position <t|*> <agent>:<vertex> ...");
            ForbiddenJointPosition position;
            position.time = p.time(tokens[1], "time");
            for (std::size_t i = 2; i < tokens.size(); ++i)
            {
                const std::string& t = tokens[i];
                const auto colon = t.find(':');
                if (colon == std::string::npos)
                    p.fail("position", "expected <agent>:<vertex>, got '" + t + "'");
                position.positions.push_back(
                    {agentIndex(t.substr(0, colon)), vertexIndex(t.substr(colon + 1), "vertex")});
            }
            problem.constraints.jointPositions.push_back(std::move(position));
        }
        else
            p.fail("directive", "unknown directive '" + directive + "'");
    }
    problem.graph = graph;
    const std::string error = problem.validationError();
    if (!error.empty())
        throw ParseError(name, 0, "problem", error);
    return problem;
}

void GraphFile::write(const Problem& problem, std::ostream& out)
{
    const Graph& g = *problem.graph;
    out << "# mapf graph: " << g.numVertices() << " vertices, " << g.numEdges() << " edges, "
        << problem.agents.size() << " agents\n";
    for (std::size_t v = 0; v < g.numVertices(); ++v)
        out << "vertex " << formatNumber(g.vertexCapacity(static_cast<VertexId>(v))) << "\n";
    for (std::size_t e = 0; e < g.numEdges(); ++e)
    {
        const auto id = static_cast<EdgeId>(e);
        out << "edge " << g.edgeSource(id) << " " << g.edgeTarget(id) << " "
            << formatNumber(g.edgeCapacity(id)) << " " << formatNumber(g.edgeLength(id)) << "\n";
    }
    for (const Agent& a : problem.agents)
        out << "agent " << a.start << " " << a.goal << " " << formatNumber(a.size) << "\n";
    out << "objective " << toString(problem.objective) << "\n";
    out << "exempt_start_goal " << (problem.exemptStartAndGoalOccupancy ? "true" : "false") << "\n";
    const auto& cc = problem.constraints;
    for (const auto& c : cc.vertices)
        out << "forbid_vertex " << c.agent << " " << c.vertex << " " << formatTime(c.time) << "\n";
    for (const auto& c : cc.edges)
        out << "forbid_edge " << c.agent << " " << c.edge << " " << formatTime(c.time) << "\n";
    for (const auto& c : cc.jointMoves)
    {
        out << "forbid_joint_move " << formatTime(c.time);
        for (const AgentMove& m : c.moves)
        {
            out << " " << m.agent << ":" << m.from << ">" << m.to;
            if (m.edge != kAnyEdge && m.edge != kNoEdge)
                out << "@" << m.edge;
        }
        out << "\n";
    }
    for (const auto& c : cc.jointPositions)
    {
        out << "forbid_joint_position " << formatTime(c.time);
        for (const AgentPosition& q : c.positions)
            out << " " << q.agent << ":" << q.vertex;
        out << "\n";
    }
}
}  // namespace ompl_cdr::mapf

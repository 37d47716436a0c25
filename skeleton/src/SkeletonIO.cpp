#include "ompl_cdr/skeleton/SkeletonIO.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <vector>

namespace ompl_cdr::skeleton
{
namespace
{
constexpr const char* kMagic = "ompl_cdr_skeleton";
constexpr int kVersion = 1;

/// Reads the file line by line, skipping blank lines and # comments, and splits lines into tokens.
class LineReader
{
public:
    LineReader(std::istream& in, const std::string& name) : in_(in), name_(name) {}

    /// The next non-empty line's tokens; false at the end of the input.
    bool next(std::vector<std::string>& tokens)
    {
        std::string line;
        while (std::getline(in_, line))
        {
            ++lineNumber_;
            const std::size_t hash = line.find('#');
            if (hash != std::string::npos)
                line.erase(hash);
            std::istringstream words(line);
            tokens.clear();
            for (std::string w; words >> w;)
                tokens.push_back(w);
            if (!tokens.empty())
                return true;
        }
        return false;
    }

    /// The next line, which must exist and have exactly \a count tokens.
    std::vector<std::string> expect(std::size_t count, const std::string& what)
    {
        std::vector<std::string> tokens;
        if (!next(tokens))
            fail("unexpected end of file, expected " + what);
        if (tokens.size() != count)
            fail("expected " + what + " (" + std::to_string(count) + " fields), found " +
                 std::to_string(tokens.size()) + " fields");
        return tokens;
    }

    [[noreturn]] void fail(const std::string& message) const
    {
        throw SkeletonIOError(name_ + ":" + std::to_string(lineNumber_) + ": " + message);
    }

    double number(const std::string& token, const std::string& what) const
    {
        errno = 0;
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end == token.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
            fail(what + " is not a finite number: '" + token + "'");
        return v;
    }

    std::size_t count(const std::string& token, const std::string& what) const
    {
        if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos || token.size() > 18)
            fail(what + " is not a non-negative integer: '" + token + "'");
        return static_cast<std::size_t>(std::stoull(token));
    }

    void keyword(const std::string& token, const std::string& expected) const
    {
        if (token != expected)
            fail("expected '" + expected + "', found '" + token + "'");
    }

private:
    std::istream& in_;
    std::string name_;
    std::size_t lineNumber_{0};
};
}  // namespace

void saveSkeleton(const Skeleton& skeleton, std::ostream& out)
{
    std::ostringstream s;
    s.precision(std::numeric_limits<double>::max_digits10);  // round-trips every double exactly
    s << "# ompl_cdr workspace skeleton; format: docs/skeleton.md\n";
    s << kMagic << ' ' << kVersion << '\n';
    s << "dimension " << skeleton.dimension() << '\n';
    s << "vertices " << skeleton.numVertices() << '\n';
    for (const SkeletonVertex& v : skeleton.vertices())
        s << v.position.x() << ' ' << v.position.y() << ' ' << v.position.z() << ' ' << v.clearance << '\n';
    s << "edges " << skeleton.numEdges() << '\n';
    for (const SkeletonEdge& e : skeleton.edges())
    {
        s << e.source << ' ' << e.target << ' ' << e.points.size() << '\n';
        for (std::size_t i = 0; i < e.points.size(); ++i)
            s << e.points[i].x() << ' ' << e.points[i].y() << ' ' << e.points[i].z() << ' ' << e.clearances[i]
              << '\n';
    }
    out << s.str();
}

void saveSkeleton(const Skeleton& skeleton, const std::string& path)
{
    std::ofstream out(path);
    if (!out)
        throw SkeletonIOError(path + ": cannot open for writing");
    saveSkeleton(skeleton, out);
    out.close();
    if (!out)
        throw SkeletonIOError(path + ": write failed");
}

Skeleton loadSkeleton(std::istream& in, const std::string& name)
{
    LineReader reader(in, name);
    std::vector<std::string> t = reader.expect(2, std::string("'") + kMagic + " <version>'");
    reader.keyword(t[0], kMagic);
    if (reader.count(t[1], "version") != static_cast<std::size_t>(kVersion))
        reader.fail("unsupported version " + t[1] + " (this build reads version " + std::to_string(kVersion) +
                    ")");

    t = reader.expect(2, "'dimension <2|3>'");
    reader.keyword(t[0], "dimension");
    const std::size_t dimension = reader.count(t[1], "dimension");
    if (dimension != 2 && dimension != 3)
        reader.fail("dimension must be 2 or 3, found " + t[1]);
    Skeleton skeleton(static_cast<int>(dimension));

    auto readPoint = [&](const std::string& what, Eigen::Vector3d& p, double& clearance)
    {
        const auto f = reader.expect(4, what + " '<x> <y> <z> <clearance>'");
        p = {reader.number(f[0], "x"), reader.number(f[1], "y"), reader.number(f[2], "z")};
        clearance = reader.number(f[3], "clearance");
        if (clearance < 0.0)
            reader.fail("clearance must not be negative");
    };

    t = reader.expect(2, "'vertices <count>'");
    reader.keyword(t[0], "vertices");
    const std::size_t numVertices = reader.count(t[1], "vertex count");
    for (std::size_t v = 0; v < numVertices; ++v)
    {
        Eigen::Vector3d p;
        double c = 0.0;
        readPoint("vertex " + std::to_string(v), p, c);
        skeleton.addVertex(p, c);
    }

    t = reader.expect(2, "'edges <count>'");
    reader.keyword(t[0], "edges");
    const std::size_t numEdges = reader.count(t[1], "edge count");
    for (std::size_t e = 0; e < numEdges; ++e)
    {
        const auto h = reader.expect(3, "edge " + std::to_string(e) + " header '<source> <target> <points>'");
        const std::size_t source = reader.count(h[0], "source"), target = reader.count(h[1], "target");
        const std::size_t n = reader.count(h[2], "point count");
        if (source >= numVertices || target >= numVertices)
            reader.fail("edge " + std::to_string(e) + " refers to a vertex beyond the " +
                        std::to_string(numVertices) + " vertices");
        if (n < 2)
            reader.fail("edge " + std::to_string(e) + " needs at least 2 points");
        std::vector<Eigen::Vector3d> points(n);
        std::vector<double> clearances(n);
        for (std::size_t i = 0; i < n; ++i)
            readPoint("edge " + std::to_string(e) + " point " + std::to_string(i), points[i], clearances[i]);
        skeleton.addEdge(source, target, std::move(points), std::move(clearances));
    }
    std::vector<std::string> extra;
    if (reader.next(extra))
        reader.fail("unexpected content after the last edge: '" + extra.front() + "'");
    return skeleton;
}

Skeleton loadSkeleton(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
        throw SkeletonIOError(path + ": cannot open for reading");
    return loadSkeleton(in, path);
}
}  // namespace ompl_cdr::skeleton

#include "YamlLimits.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace ompl_cdr::detail
{
namespace
{
constexpr std::size_t kEventsPerByte = 4;

/// Tracks the open collections, their keys and their node counts while yaml-cpp streams events.
class LimitChecker : public YAML::EventHandler
{
public:
    LimitChecker(int maxDepth, std::size_t maxNodes, std::size_t maxEvents)
        : maxDepth_(maxDepth), maxNodes_(maxNodes), maxEvents_(maxEvents)
    {
    }

    void OnDocumentStart(const YAML::Mark&) override {}
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, nullptr, 1); }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override
    {
        const auto it = anchorSizes_.find(anchor);
        leaf(mark, 0, nullptr, it == anchorSizes_.end() ? 1 : it->second);
    }
    void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  const std::string& value) override
    {
        leaf(mark, anchor, &value, 1);
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override
    {
        open(mark, anchor, false);
    }
    void OnSequenceEnd() override { close(); }
    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value) override
    {
        open(mark, anchor, true);
    }
    void OnMapEnd() override { close(); }

private:
    struct Frame
    {
        bool map{false};
        bool expectKey{true};  // maps: the next node is a key
        std::size_t index{0};  // sequences: the next element's index
        std::string key;       // maps: the current key
        std::map<std::string, int> keyLines;
        std::size_t nodes{1};  // nodes of this collection's subtree so far
        YAML::anchor_t anchor{0};
    };

    /// The YAML path of the current node; deep paths end in "..." after kPathParts parts.
    std::string path() const
    {
        constexpr std::size_t kPathParts = 6;
        std::string p;
        std::size_t parts = 0;
        for (const Frame& f : frames_)
        {
            if (++parts > kPathParts)
                return p + "...";
            if (f.map && !f.expectKey)
                p += (p.empty() ? "" : ".") + f.key;
            else if (!f.map)
                p += "[" + std::to_string(f.index) + "]";
        }
        return p;
    }

    /// One more event from the parser. Real YAML has at most kEventsPerByte events per byte (a ':' alone
    /// opens a map with a null key and a null value); yaml-cpp 0.7 emits endless null nodes on some
    /// malformed input (found by fuzzing: 74 bytes gave a million nodes in 1 s).
    void event(const YAML::Mark& mark)
    {
        if (++events_ > maxEvents_)
            throw YamlLimitError("malformed YAML: the parser reports more than " +
                                     std::to_string(maxEvents_) +
                                     " nodes, which a file this size cannot hold",
                                 mark.line, mark.column, path());
    }

    void checkTotal(const YAML::Mark& mark) const
    {
        if (total_ > maxNodes_)
            throw YamlLimitError("more than " + std::to_string(maxNodes_) +
                                     " YAML nodes (a limit that bounds memory; see docs/scenarios.md)",
                                 mark.line, mark.column, path());
    }

    void count(const YAML::Mark& mark, std::size_t n)
    {
        event(mark);
        total_ += n;
        checkTotal(mark);
        if (!frames_.empty())
            frames_.back().nodes += n;
    }

    /// A key or value is complete: the enclosing collection moves on.
    void advance()
    {
        if (frames_.empty())
            return;
        Frame& f = frames_.back();
        if (f.map)
            f.expectKey = !f.expectKey;
        else
            ++f.index;
    }

    void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string* scalar, std::size_t nodes)
    {
        count(mark, nodes);
        if (anchor != 0)
            anchorSizes_[anchor] = nodes;
        if (!frames_.empty() && frames_.back().map && frames_.back().expectKey && scalar)
        {
            Frame& f = frames_.back();
            const auto [it, inserted] = f.keyLines.emplace(*scalar, mark.line);
            if (!inserted)
            {
                f.expectKey = false;
                f.key = *scalar;
                throw YamlLimitError(
                    "duplicate key '" + *scalar + "' (first at line " + std::to_string(it->second + 1) + ")",
                    mark.line, mark.column, path());
            }
            f.key = *scalar;
        }
        advance();
    }

    void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map)
    {
        if (static_cast<int>(frames_.size()) >= maxDepth_)
            throw YamlLimitError("nested more than " + std::to_string(maxDepth_) +
                                     " levels deep (the limit for YAML collections)",
                                 mark.line, mark.column, path());
        event(mark);
        ++total_;
        checkTotal(mark);
        Frame f;
        f.map = map;
        f.anchor = anchor;
        frames_.push_back(std::move(f));
    }

    void close()
    {
        const Frame done = std::move(frames_.back());
        frames_.pop_back();
        if (done.anchor != 0)
            anchorSizes_[done.anchor] = done.nodes;
        if (!frames_.empty())
            frames_.back().nodes += done.nodes;
        advance();
    }

    int maxDepth_;
    std::size_t maxNodes_;
    std::size_t maxEvents_;
    std::size_t total_{0};
    std::size_t events_{0};
    std::vector<Frame> frames_;
    std::map<YAML::anchor_t, std::size_t> anchorSizes_;
};
}  // namespace

std::string readLimitedFile(const std::string& path, std::uintmax_t maxBytes)
{
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error)
        throw std::runtime_error("cannot read the file: " + error.message());
    if (size > maxBytes)
        throw YamlLimitError("the file has " + std::to_string(size) + " bytes; the limit is " +
                                 std::to_string(maxBytes) + " (" + std::to_string(maxBytes >> 20) + " MiB)",
                             -1, -1);
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw std::runtime_error("cannot open the file");
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    text.resize(static_cast<std::size_t>(in.gcount()));
    return text;
}

void checkYamlLimits(const std::string& text, int maxDepth, std::size_t maxNodes)
{
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    LimitChecker checker(maxDepth, maxNodes, kEventsPerByte * text.size() + 16);
    while (parser.HandleNextDocument(checker))
    {
    }
}
}  // namespace ompl_cdr::detail

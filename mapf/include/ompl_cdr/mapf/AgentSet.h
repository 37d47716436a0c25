#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ompl_cdr::mapf
{
/// \brief A set of agent indices as a bitset (used for PBS priority relations).
class AgentSet
{
public:
    explicit AgentSet(std::size_t numAgents = 0) : words_((numAgents + 63) / 64, 0) {}

    bool contains(std::size_t agent) const { return (words_[agent >> 6] >> (agent & 63)) & 1U; }
    void insert(std::size_t agent) { words_[agent >> 6] |= std::uint64_t{1} << (agent & 63); }
    void erase(std::size_t agent) { words_[agent >> 6] &= ~(std::uint64_t{1} << (agent & 63)); }
    void unite(const AgentSet& other)
    {
        for (std::size_t i = 0; i < words_.size(); ++i)
            words_[i] |= other.words_[i];
    }
    std::size_t count() const
    {
        std::size_t n = 0;
        for (std::uint64_t w : words_)
            n += static_cast<std::size_t>(__builtin_popcountll(w));
        return n;
    }
    bool operator==(const AgentSet& other) const { return words_ == other.words_; }

private:
    std::vector<std::uint64_t> words_;
};
}  // namespace ompl_cdr::mapf

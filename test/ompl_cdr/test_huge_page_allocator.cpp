// HugePageAllocator: blocks of every size are aligned, writable and apart (large ones on 2 MB boundaries
// where they are mapped); containers of it grow, copy and are refilled in place; threads allocate and free
// on their own; a request that cannot be met throws and leaves the allocator working.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <new>
#include <stdexcept>
#include <thread>
#include <vector>

#include "ompl_cdr/HugePageAllocator.h"

using namespace ompl_cdr;

namespace
{
constexpr std::size_t kHuge = std::size_t{2} << 20;

std::uintptr_t address(const void* p)
{
    return reinterpret_cast<std::uintptr_t>(p);
}

/// Writes byte \a tag at every position of \a block of \a bytes; true iff it reads back (nothing else
/// wrote into it).
void stamp(void* block, std::size_t bytes, unsigned char tag)
{
    std::memset(block, tag, bytes);
}
bool stamped(const void* block, std::size_t bytes, unsigned char tag)
{
    const auto* b = static_cast<const unsigned char*>(block);
    for (std::size_t k = 0; k < bytes; ++k)
        if (b[k] != tag)
            return false;
    return true;
}

/// An element whose copy throws once a shared countdown reaches zero.
struct Fragile
{
    static int copiesLeft;
    std::uint64_t value{0};
    explicit Fragile(std::uint64_t v) : value(v) {}
    Fragile(const Fragile& o) : value(o.value)
    {
        if (copiesLeft-- == 0)
            throw std::runtime_error("copy");
    }
    Fragile& operator=(const Fragile&) = default;
};
int Fragile::copiesLeft = -1;
}  // namespace

TEST(HugePageAllocator, BlocksOfEverySizeAreAlignedWritableAndApart)
{
    const std::size_t min = hugepages::kHugePageMinBytes;
    const std::vector<std::size_t> sizes{1,       7,   100,     4096,      65536 + 3,
                                         min - 1, min, min + 1, 3 * kHuge, 5 * kHuge + 7};
    std::vector<void*> blocks;
    for (std::size_t k = 0; k < sizes.size(); ++k)
    {
        void* b = hugepages::allocate(sizes[k]);
        ASSERT_NE(b, nullptr);
        EXPECT_EQ(address(b) % alignof(std::max_align_t), 0u) << sizes[k];
        if (hugepages::mapsLargeBlocks() && sizes[k] >= min)
        {
            EXPECT_EQ(address(b) % kHuge, 0u) << sizes[k];
        }
        stamp(b, sizes[k], static_cast<unsigned char>(k + 1));
        blocks.push_back(b);
    }
    // Every block still holds its own bytes after all were written: no two overlap.
    for (std::size_t k = 0; k < sizes.size(); ++k)
        EXPECT_TRUE(stamped(blocks[k], sizes[k], static_cast<unsigned char>(k + 1))) << sizes[k];
    for (std::size_t k = 0; k < sizes.size(); ++k)
        hugepages::deallocate(blocks[k], sizes[k]);
    hugepages::deallocate(nullptr, min);  // ignored
    // Freed mappings can be had again.
    void* again = hugepages::allocate(3 * kHuge);
    stamp(again, 3 * kHuge, 0xab);
    EXPECT_TRUE(stamped(again, 3 * kHuge, 0xab));
    hugepages::deallocate(again, 3 * kHuge);
}

TEST(HugePageAllocator, AThreadsFreedMappingsServeItsNextRequestsOfTheirSize)
{
    if (!hugepages::mapsLargeBlocks())
        GTEST_SKIP() << "blocks come from operator new here";
    // A freed block comes back for a request of its size class (3 MB and 3.5 MB: both 4 MB mappings).
    void* a = hugepages::allocate(3 * kHuge / 2);
    stamp(a, 3 * kHuge / 2, 0x31);
    hugepages::deallocate(a, 3 * kHuge / 2);
    void* b = hugepages::allocate(7 * kHuge / 4);
    EXPECT_EQ(b, a);
    void* c = hugepages::allocate(7 * kHuge / 4);  // a second one while the first is live: a new mapping
    EXPECT_NE(c, b);
    stamp(b, 7 * kHuge / 4, 0x32);
    stamp(c, 7 * kHuge / 4, 0x33);
    EXPECT_TRUE(stamped(b, 7 * kHuge / 4, 0x32));
    hugepages::deallocate(b, 7 * kHuge / 4);
    hugepages::deallocate(c, 7 * kHuge / 4);
    // More freed than the thread keeps (8 blocks, 64 MB): the rest is unmapped, and what is handed out
    // again is whole and apart.
    std::vector<void*> blocks;
    for (int k = 0; k < 24; ++k)
        blocks.push_back(hugepages::allocate(static_cast<std::size_t>(1 + k % 3) * 5 * kHuge));
    for (void*& block : blocks)
    {
        hugepages::deallocate(block, static_cast<std::size_t>(1 + (&block - blocks.data()) % 3) * 5 * kHuge);
        block = nullptr;
    }
    for (int k = 0; k < 24; ++k)
    {
        const std::size_t bytes = static_cast<std::size_t>(1 + k % 3) * 5 * kHuge;
        blocks[static_cast<std::size_t>(k)] = hugepages::allocate(bytes);
        stamp(blocks[static_cast<std::size_t>(k)], bytes, static_cast<unsigned char>(k + 1));
    }
    for (int k = 0; k < 24; ++k)
    {
        const std::size_t bytes = static_cast<std::size_t>(1 + k % 3) * 5 * kHuge;
        EXPECT_TRUE(stamped(blocks[static_cast<std::size_t>(k)], bytes, static_cast<unsigned char>(k + 1)))
            << k;
        hugepages::deallocate(blocks[static_cast<std::size_t>(k)], bytes);
    }
    // A block freed by another thread (kept by that one until it ends, then unmapped).
    void* moved = hugepages::allocate(3 * kHuge);
    stamp(moved, 3 * kHuge, 0x44);
    bool intact = false;
    std::thread(
        [&]
        {
            intact = stamped(moved, 3 * kHuge, 0x44);
            hugepages::deallocate(moved, 3 * kHuge);
        })
        .join();
    EXPECT_TRUE(intact);
}

TEST(HugePageAllocator, VectorsGrowCopyAndAreRefilledInPlace)
{
    // 2^20 elements of 8 bytes: the vector passes from operator new blocks to mapped ones as it grows.
    std::vector<std::uint64_t, HugePageAllocator<std::uint64_t>> v;
    const std::size_t n = std::size_t{1} << 20;
    for (std::size_t k = 0; k < n; ++k)
        v.push_back(k * 2654435761u);
    for (std::size_t k = 0; k < n; ++k)
        ASSERT_EQ(v[k], k * 2654435761u) << k;
    const auto copy = v;
    EXPECT_EQ(copy, v);
    EXPECT_NE(copy.data(), v.data());
    // Cleared and refilled (what the graph builds do from round to round): the same block, no new one.
    const std::uint64_t* block = v.data();
    v.clear();
    v.resize(n / 2, 7);
    v.resize(n, 9);
    EXPECT_EQ(v.data(), block);
    EXPECT_EQ(v[n / 2 - 1], 7u);
    EXPECT_EQ(v[n - 1], 9u);
    EXPECT_EQ(copy[n - 1], (n - 1) * 2654435761u);
    // Rebinding (what node containers and std::vector<bool>-like uses do) gives an equal allocator.
    EXPECT_TRUE(HugePageAllocator<char>(HugePageAllocator<double>()) == HugePageAllocator<char>());
}

TEST(HugePageAllocator, ThreadsAllocateAndFreeOnTheirOwn)
{
    auto work = [](unsigned char tag, bool& ok)
    {
        std::vector<std::vector<unsigned char, HugePageAllocator<unsigned char>>> live(8);
        for (int round = 0; round < 200; ++round)
        {
            auto& v = live[static_cast<std::size_t>(round) % live.size()];
            ok = ok && stamped(v.data(), v.size(), tag);
            // Sizes on both sides of the mapping threshold.
            const std::size_t bytes =
                (round % 3 == 0 ? 3 * kHuge : 4096) + static_cast<std::size_t>(round) * 977;
            v.assign(bytes, tag);
            if (round % 5 == 0)
                std::vector<unsigned char, HugePageAllocator<unsigned char>>().swap(v);  // freed
        }
        for (const auto& v : live)
            ok = ok && stamped(v.data(), v.size(), tag);
    };
    bool ok0 = true, ok1 = true;
    std::thread t0(work, static_cast<unsigned char>(0x11), std::ref(ok0));
    std::thread t1(work, static_cast<unsigned char>(0x22), std::ref(ok1));
    t0.join();
    t1.join();
    EXPECT_TRUE(ok0);
    EXPECT_TRUE(ok1);
}

TEST(HugePageAllocator, ARequestThatCannotBeMetThrowsAndTheAllocatorGoesOn)
{
    HugePageAllocator<double> a;
    EXPECT_THROW(a.allocate(static_cast<std::size_t>(-1) / 4), std::bad_array_new_length);
    // More than any address space: mmap fails (under AddressSanitizer operator new would report it
    // instead of throwing, so only the mapped path is asked).
    if (hugepages::mapsLargeBlocks())
    {
        EXPECT_THROW(hugepages::allocate(std::size_t{1} << 62), std::bad_alloc);
    }
    // A vector whose growth throws in an element's copy keeps what it had (its new block is freed).
    std::vector<Fragile, HugePageAllocator<Fragile>> v;
    for (std::uint64_t k = 0; k < 200000; ++k)
        v.emplace_back(k);
    const std::size_t capacity = v.capacity();
    while (v.size() < capacity)
        v.emplace_back(v.size());
    Fragile::copiesLeft = 1000;  // the reallocation below copies (Fragile's copy may throw, no move)
    EXPECT_THROW(v.emplace_back(std::uint64_t{0}), std::runtime_error);
    Fragile::copiesLeft = -1;
    ASSERT_EQ(v.size(), capacity);
    for (std::size_t k = 0; k < v.size(); ++k)
        ASSERT_EQ(v[k].value, k) << k;
    void* b = a.allocate(std::size_t{1} << 18);  // 2 MB of doubles: mapped
    stamp(b, std::size_t{1} << 21, 0x5a);
    EXPECT_TRUE(stamped(b, std::size_t{1} << 21, 0x5a));
    a.deallocate(static_cast<double*>(b), std::size_t{1} << 18);
}

#include "ompl_cdr/HugePageAllocator.h"

#include <cstdint>
#ifdef __linux__
#include <sys/mman.h>
#endif

#include "detail/AddressSanitizer.h"

namespace ompl_cdr::hugepages
{
namespace
{
constexpr bool kMapped = !OMPL_CDR_ADDRESS_SANITIZER;

#ifdef __linux__
constexpr std::size_t kHugePage = std::size_t{2} << 20;

bool mapped(std::size_t bytes)
{
    return kMapped && bytes >= kHugePageMinBytes;
}

/// The mapping of a block of \a bytes: 2 MB times a power of two (0 if there is none that large). Only
/// the huge pages touched take memory, and blocks of one class are interchangeable, so a freed one can be
/// handed out again for the next request of about its size.
std::size_t mappingSize(std::size_t bytes)
{
    std::size_t size = kHugePage;
    while (size < bytes)
    {
        if (size > (static_cast<std::size_t>(-1) >> 2))
            return 0;
        size *= 2;
    }
    return size;
}

/// Freed mappings kept by the thread for its next requests: a graph build's result and the scratch of
/// schedule() are blocks of the same few sizes build after build, and memory touched before does not
/// fault again. Plain data (no destructor), so that it can be used while other thread-locals are being
/// destroyed; Reaper unmaps what it holds at the thread's end.
struct Cache
{
    static constexpr int kBlocks = 8;
    static constexpr std::size_t kMaxBytes = std::size_t{64} << 20;
    void* block[kBlocks];
    std::size_t size[kBlocks];
    int count;
    std::size_t bytes;
    bool closed;  ///< the thread is ending: nothing is kept any more
};
thread_local Cache cache{};

struct Reaper
{
    Reaper() = default;
    Reaper(const Reaper&) = delete;
    Reaper& operator=(const Reaper&) = delete;
    ~Reaper()
    {
        for (int k = 0; k < cache.count; ++k)
            munmap(cache.block[k], cache.size[k]);
        cache.count = 0;
        cache.bytes = 0;
        cache.closed = true;
    }
};

void* take(std::size_t size)
{
    for (int k = cache.count; k-- > 0;)  // the most recently freed first: its pages are the warmest
        if (cache.size[k] == size)
        {
            void* block = cache.block[k];
            for (int j = k + 1; j < cache.count; ++j)
            {
                cache.block[j - 1] = cache.block[j];
                cache.size[j - 1] = cache.size[j];
            }
            --cache.count;
            cache.bytes -= size;
            return block;
        }
    return nullptr;
}

bool keep(void* block, std::size_t size)
{
    if (cache.closed || size > Cache::kMaxBytes)
        return false;
    // Room is made by unmapping the oldest.
    while (cache.count > 0 && (cache.count == Cache::kBlocks || cache.bytes + size > Cache::kMaxBytes))
    {
        munmap(cache.block[0], cache.size[0]);
        cache.bytes -= cache.size[0];
        for (int j = 1; j < cache.count; ++j)
        {
            cache.block[j - 1] = cache.block[j];
            cache.size[j - 1] = cache.size[j];
        }
        --cache.count;
    }
    thread_local Reaper reaper;  // constructed with the first block kept: destroyed before older locals
    if (cache.closed)
        return false;
    cache.block[cache.count] = block;
    cache.size[cache.count] = size;
    ++cache.count;
    cache.bytes += size;
    return true;
}
#endif
}  // namespace

void* allocate(std::size_t bytes)
{
#ifdef __linux__
    if (mapped(bytes))
    {
        const std::size_t size = mappingSize(bytes);
        if (size == 0)
            throw std::bad_alloc();
        if (void* block = take(size))
            return block;
        // A 2 MB aligned range: map one huge page more than needed and unmap the unaligned ends.
        void* raw =
            mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (raw == MAP_FAILED)
            throw std::bad_alloc();
        const auto at = reinterpret_cast<std::uintptr_t>(raw);
        const std::uintptr_t aligned = (at + kHugePage - 1) / kHugePage * kHugePage;
        if (aligned > at)
            munmap(raw, aligned - at);
        if (const std::size_t tail = at + size + kHugePage - (aligned + size); tail > 0)
            munmap(reinterpret_cast<void*>(aligned + size), tail);
        madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);  // a hint: works without as well
        return reinterpret_cast<void*>(aligned);
    }
#endif
    return ::operator new(bytes);
}

void deallocate(void* block, std::size_t bytes) noexcept
{
    if (!block)
        return;
#ifdef __linux__
    if (mapped(bytes))
    {
        const std::size_t size = mappingSize(bytes);
        if (!keep(block, size))
            munmap(block, size);
        return;
    }
#endif
    ::operator delete(block);
}

bool mapsLargeBlocks()
{
#ifdef __linux__
    return kMapped;
#else
    return false;
#endif
}
}  // namespace ompl_cdr::hugepages

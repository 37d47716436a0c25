#include "ompl_cdr/HugePageAllocator.h"

#include <cstdint>
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace ompl_cdr::hugepages
{
namespace
{
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kMapped = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kMapped = false;
#else
constexpr bool kMapped = true;
#endif
#else
constexpr bool kMapped = true;
#endif

constexpr std::size_t kHugePage = std::size_t{2} << 20;

#ifdef __linux__
bool mapped(std::size_t bytes)
{
    return kMapped && bytes >= kHugePageMinBytes;
}

std::size_t roundUp(std::size_t bytes)
{
    return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}
#else
bool mapped(std::size_t)
{
    return false;
}
#endif
}  // namespace

void* allocate(std::size_t bytes)
{
#ifdef __linux__
    if (mapped(bytes))
    {
        // A 2 MB aligned range: map one huge page more than needed and unmap the unaligned ends.
        const std::size_t size = roundUp(bytes);
        if (size < bytes || size + kHugePage < size)
            throw std::bad_alloc();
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
        munmap(block, roundUp(bytes));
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

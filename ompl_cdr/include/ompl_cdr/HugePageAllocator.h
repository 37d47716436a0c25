#pragma once

#include <cstddef>
#include <new>

namespace ompl_cdr
{
/// \brief Memory for large buffers that are filled soon after they are allocated (the temporal plan graph
/// builds' per-piece arrays): blocks of at least kHugePageMinBytes are mapped on their own (2 MB times a
/// power of two), aligned to 2 MB and asked to be transparent huge pages (madvise(MADV_HUGEPAGE)), so that
/// first touching them faults once per 2 MB instead of once per 4 kB page; a thread keeps up to 8 of its
/// freed mappings (64 MB) and hands them out again for requests of their size class, which then do not
/// fault at all; smaller blocks come from operator new. Nothing process-wide is changed (no malloc
/// tunables). Under AddressSanitizer every block comes from operator new, which the sanitizer checks.
namespace hugepages
{
/// Blocks from this size on are mapped on their own.
constexpr std::size_t kHugePageMinBytes = std::size_t{1} << 20;
/// \brief \a bytes of memory aligned to alignof(std::max_align_t) at least; throws std::bad_alloc.
void* allocate(std::size_t bytes);
/// \brief Frees a block of allocate(\a bytes) (the same \a bytes). Null is ignored.
void deallocate(void* block, std::size_t bytes) noexcept;
/// \brief True where allocate() maps large blocks itself (false under AddressSanitizer).
bool mapsLargeBlocks();
}  // namespace hugepages

/// \brief A stateless std::allocator replacement for std::vector and the like over hugepages::allocate:
/// containers of it that are kept and refilled (cleared, not freed) fault on their pages once.
template <class T>
class HugePageAllocator
{
public:
    using value_type = T;
    HugePageAllocator() noexcept = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept
    {
    }
    T* allocate(std::size_t n)
    {
        static_assert(alignof(T) <= alignof(std::max_align_t), "over-aligned types are not supported");
        if (n > static_cast<std::size_t>(-1) / sizeof(T))
            throw std::bad_array_new_length();
        return static_cast<T*>(hugepages::allocate(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t n) noexcept { hugepages::deallocate(p, n * sizeof(T)); }
    template <class U>
    bool operator==(const HugePageAllocator<U>&) const noexcept
    {
        return true;
    }
    template <class U>
    bool operator!=(const HugePageAllocator<U>&) const noexcept
    {
        return false;
    }
};
}  // namespace ompl_cdr

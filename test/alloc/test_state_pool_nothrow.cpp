// MultiRobotSpace::freeState allocates nothing, so it cannot throw std::bad_alloc: OMPL frees states in
// destructors (a throw there terminates). This executable replaces the global operator new to make every
// allocation of the test's thread fail on demand; it is its own executable so no other test sees that.

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <vector>

#include "../../ompl_cdr/src/detail/AddressSanitizer.h"
#include "../ompl_cdr/FoundationTestUtil.h"
#include "ompl_cdr/MultiRobotSpace.h"

namespace
{
thread_local bool failAllocations = false;
}  // namespace

#if !OMPL_CDR_ADDRESS_SANITIZER
// The sanitizers bring their own operator new; there the pool is off and freeState is operator delete.
void* operator new(std::size_t bytes)
{
    if (failAllocations)
        throw std::bad_alloc();
    if (void* p = std::malloc(bytes ? bytes : 1))
        return p;
    throw std::bad_alloc();
}

// Not inlined: GCC 12 at -O1 would see std::free of a block from operator new (in gtest's code) and warn
// (-Wmismatched-new-delete), not knowing that this operator new is malloc.
[[gnu::noinline]] void operator delete(void* p) noexcept
{
    std::free(p);
}

[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept
{
    std::free(p);
}
#endif

using namespace ompl_cdr;
using namespace ompl_cdr::test;

TEST(StatePool, FreeingStatesAllocatesNothing)
{
#if OMPL_CDR_ADDRESS_SANITIZER
    GTEST_SKIP() << "operator new is the sanitizer's";
#endif
    Scenario s = room2(10, 10);
    for (int i = 0; i < 3; ++i)
        s.robots.push_back(
            robot("r" + std::to_string(i), disc(0.2), pose2(1, 1 + 2 * i), pose2(9, 1 + 2 * i)));
    MultiRobotSpace space(s);
    // More states than one chunk holds, freed in an order unlike their allocation.
    std::vector<ompl::base::State*> states;
    for (int k = 0; k < 20000; ++k)
        states.push_back(space.allocState());
    failAllocations = true;
    bool threw = false;
    try
    {
        for (std::size_t k = 0; k < states.size(); k += 2)
            space.freeState(states[k]);
        for (std::size_t k = 1; k < states.size(); k += 2)
            space.freeState(states[k]);
    }
    catch (const std::bad_alloc&)
    {
        threw = true;
    }
    failAllocations = false;
    EXPECT_FALSE(threw);
    // The freed blocks come back (no new chunk needed: allocation may not fail even when it is refused).
    std::vector<ompl::base::State*> again(states.size(), nullptr);
    failAllocations = true;
    try
    {
        for (auto& st : again)
            st = space.allocState();
    }
    catch (const std::bad_alloc&)
    {
        threw = true;
    }
    failAllocations = false;
    EXPECT_FALSE(threw);
    for (auto* st : again)
        if (st)
            space.freeState(st);
}

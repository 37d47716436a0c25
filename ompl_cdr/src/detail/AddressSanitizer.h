#pragma once

// OMPL_CDR_ADDRESS_SANITIZER: 1 where the translation unit is compiled with AddressSanitizer (GCC defines
// __SANITIZE_ADDRESS__, Clang answers __has_feature), else 0. The memory pools hand out plain operator new
// blocks there, so that the sanitizer sees every block; a test that replaces operator new leaves the
// sanitizer's in place.
#if defined(__SANITIZE_ADDRESS__)
#define OMPL_CDR_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define OMPL_CDR_ADDRESS_SANITIZER 1
#endif
#endif
#ifndef OMPL_CDR_ADDRESS_SANITIZER
#define OMPL_CDR_ADDRESS_SANITIZER 0
#endif

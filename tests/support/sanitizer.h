#pragma once
// SMC_ASAN is 1 in a build with AddressSanitizer (GCC's __SANITIZE_ADDRESS__ or Clang's
// __has_feature): the tests that set an address-space limit skip there, since the
// sanitizer's shadow memory needs terabytes of address space.
#ifndef SMC_ASAN
#if defined(__SANITIZE_ADDRESS__)
#define SMC_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SMC_ASAN 1
#endif
#endif
#endif

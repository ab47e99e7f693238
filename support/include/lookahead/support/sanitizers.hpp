// LOOKAHEAD_ADDRESS_SANITIZER is defined in builds under AddressSanitizer, by gcc's macro or by
// clang's feature test (clang does not define __SANITIZE_ADDRESS__). Such builds reserve
// terabytes of address space, so code that would limit it (RLIMIT_AS) must not.
//
// Exceptions: none (a macro only).
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define LOOKAHEAD_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LOOKAHEAD_ADDRESS_SANITIZER 1
#endif
#endif

#pragma once

// Whether this test binary was built with AddressSanitizer. Under ASan a process's
// RSS says nothing about the program: freed blocks wait in a quarantine (256 MiB
// by default) before reuse, and the shadow memory grows with every page touched.
// Tests that bound RSS check it in the plain build only and say so under ASan;
// everything else they check still runs.

namespace psoloc::testing {

#if defined(__SANITIZE_ADDRESS__)  // GCC
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)  // Clang
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

inline constexpr const char* kRssUnderAsanMessage =
    "RSS bound not checked under AddressSanitizer (quarantine and shadow memory); the "
    "Release suite checks it";

}  // namespace psoloc::testing

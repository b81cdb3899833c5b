// GCC 12 reports -Wmaybe-uninitialized inside libstdc++'s std::function where Catch2's main
// instantiates it, in the sanitizer builds only: a false positive in code we do not own.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

// GCC 12 reports -Wmaybe-uninitialized inside libstdc++'s std::function where Catch2's main
// instantiates it, in the sanitizer builds only: a false positive in code we do not own.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <filesystem>

#include "tests/scratch_dir.h"

// The cases run inside this process's scratch folder, so that what they write under a relative
// name is theirs alone, and the folder goes when they end: the tree and /tmp stay clean.
int main(int argc, char* argv[]) {
  namespace fs = std::filesystem;
  const fs::path home = fs::current_path();
  fs::current_path(dockring::test::scratchDir());
  const int failed = Catch::Session().run(argc, argv);
  fs::current_path(home);
  std::error_code ignored;
  fs::remove_all(dockring::test::scratchDir(), ignored);
  return failed;
}

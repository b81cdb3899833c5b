// GCC 12 reports -Wmaybe-uninitialized inside libstdc++'s std::function where Catch2's main
// instantiates it, in the sanitizer builds only: a false positive in code we do not own.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include <opencv2/core/utility.hpp>

#include "tests/scratch_dir.h"

// The cases run inside this process's scratch folder, so that what they write under a relative
// name is theirs alone, and the folder goes when they end: the tree and /tmp stay clean.
// DOCKRING_TEST_OPENCV_THREADS=0 runs OpenCV's own loops on the calling thread: ThreadSanitizer
// cannot see the joins of OpenCV's TBB pool, and reports races in what a loop leaves behind.
// The arm64 run under qemu-user needs it too: there the pool never returns from its first loop.
int main(int argc, char* argv[]) {
  namespace fs = std::filesystem;
  if (const char* threads = std::getenv("DOCKRING_TEST_OPENCV_THREADS")) {
    cv::setNumThreads(std::atoi(threads));
  }
  const fs::path home = fs::current_path();
  fs::current_path(dockring::test::scratchDir());
  const int failed = Catch::Session().run(argc, argv);
  fs::current_path(home);
  std::error_code ignored;
  fs::remove_all(dockring::test::scratchDir(), ignored);
  return failed;
}

// One scratch folder per test process. ctest runs the cases of one binary as separate processes
// side by side, so a fixed name under /tmp lets one case overwrite another's files mid-read.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace dockring::test {

// This process's own folder under the system temp folder, made on first use; catch_main.cpp
// runs the cases inside it and removes it when they end.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    const auto d =
        std::filesystem::temp_directory_path() / ("dockring_tests_" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace dockring::test

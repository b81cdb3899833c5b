// Where the shared public data sets lie: $DOCKRING_DATASETS, else ../shared/datasets beside the
// checkout (as CI lays it out).
#pragma once

#include <cstdlib>
#include <string>

namespace dockring::test {

inline std::string datasetsDir() {
  if (const char* env = std::getenv("DOCKRING_DATASETS")) return env;
  return DOCKRING_DEFAULT_DATASETS;
}

}  // namespace dockring::test

// Frames lost between two frame numbers, for counters that wrap.
#pragma once

#include <cstdint>

namespace dockring {

// Frames missing between consecutive ids `last` and `next`. GigE Vision block ids are 16 bits
// and skip 0, so 65535 -> 1 is the next frame; V4L2 sequences and USB3 Vision ids count up
// without wrapping in practice. A step backwards (a restarted stream) counts as no loss.
inline int64_t frameIdGap(uint64_t last, uint64_t next, bool sixteenBitNoZero) {
  if (sixteenBitNoZero) {
    const int64_t step = (static_cast<int64_t>(next) - static_cast<int64_t>(last) + 65535) % 65535;
    return step == 0 ? 0 : step - 1;
  }
  return next > last ? static_cast<int64_t>(next - last - 1) : 0;
}

}  // namespace dockring

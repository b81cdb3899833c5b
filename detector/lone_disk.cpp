#include "detector/lone_disk.h"

#include "detector/grey_samples.h"

namespace dockring {

std::string LoneDiskOptions::Check() const {
  if (!(scale > 1 && scale <= 2)) return "lone_disk.scale must be in (1, 2]";
  if (!(maxGreyRange >= 0)) return "lone_disk.max_grey_range must be >= 0";
  if (!(minVisibleShare >= 0 && minVisibleShare <= 1)) {
    return "lone_disk.min_visible_share must be in [0, 1]";
  }
  return "";
}

bool isLoneDisk(const cv::Mat& gray, const DetectedEllipse& c, const LoneDiskOptions& options) {
  if (!options.enabled || c.partnerScale > 0 || c.visibleShare < options.minVisibleShare) {
    return false;
  }
  return sectorGreyRange(gray, c.ellipse, options.scale) > options.maxGreyRange;
}

}  // namespace dockring

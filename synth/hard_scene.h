// The hard yardstick: still frames that show each way the paper's method fails (a ring partly
// hidden by an arm, a blob, the frame edge, a glint or a label; low contrast; blur; rings a few
// pixels across; the band look and a saturated face), and ring-free frames with hard negatives
// (crescents, partial circles whose gap nothing hides, bolt circles, bright-inside disks, the
// Earth's limb). Drawn in image space, so every boundary is an exact ellipse and the share of it
// left visible is computed exactly from the occluders' geometry.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "detector/ellipse_geometry.h"
#include "synth/degradation.h"

namespace dockring {

// What makes a ring still hard; each still has one.
enum class HardCondition {
  Clean,        // none of the below (noise and JPEG only)
  Bar,          // an arm or tool across the ring
  Blob,         // a round part (a second module, the end effector) over the edge
  FrameEdge,    // the ring partly outside the frame
  Glint,        // a saturating sun glint over part of the boundary
  Labels,       // drawn labels or boxes over the ring
  LowContrast,  // face and hatch 10-30 grey levels apart
  Blur,         // defocus sigma 1.5-3.5 px or motion blur 5-15 px
  Small,        // inner semi-major axis 6-12 px
  Band,         // the mock-up look: bright disk, dark band, bright rim
  Saturated,    // an overexposed ring face
};
constexpr int kHardConditions = 11;

// A ring-free frame's distractor.
enum class HardNegative {
  None,           // a ring frame
  Crescent,       // a dark disk partly covered by a bright one
  PartialCircle,  // a dark disk with a wedge cut out, or a C-shaped dark stroke
  BoltCircle,     // small dark disks on a circle
  BrightDisk,     // a bright-inside disk or nozzle lip on a darker body
  EarthLimb,      // the bright Earth cut by the frame
};
constexpr int kHardNegatives = 5;

const char* conditionName(HardCondition c);
const char* negativeName(HardNegative n);

// Something drawn over the ring: a bar with a round end, a disk, or a box.
struct HardOccluder {
  enum class Shape { Bar, Disk, Box } shape = Shape::Disk;
  cv::Point2d from, to;   // Bar: axis from the frame edge to the tip; Box: centre in `from`
  cv::Point2d centre;     // Disk: centre
  double radius = 0;      // Bar: half width (the tip disk 1.4x); Disk: radius; Box: half height
  double halfLength = 0;  // Box: half width
  double angle = 0;       // Box: rotation, radians
  double grey = 100;      // fill, grey levels (255 for a glint)
  bool text = false;      // Box: dark text lines drawn inside

  // True when image point (x, y) is covered.
  bool covers(double x, double y) const;
};

// Everything random about one still, drawn from the yardstick's seed and the still's index.
struct HardSceneSpec {
  cv::Size size;
  HardCondition condition = HardCondition::Clean;
  HardNegative negative = HardNegative::None;
  Ellipse ring;        // ring frames: the boundary the truth names (hatch edge or band outer)
  double face = 180;   // ring face (hatch look) or rim and disk (band look), grey levels
  double hatch = 40;   // hatch (hatch look) or band (band look), grey levels
  double body = 90;    // the spacecraft body around the ring, grey levels
  Ellipse distractor;  // negative frames: the distractor's main circle or ellipse
  double distractorParam = 0;  // its shape parameter (offset, wedge, stroke, bolt count)
  std::vector<HardOccluder> occluders;
  Degradation degradation;  // occluder off: occluders are drawn above
  uint32_t seed = 0;
};

// A rendered still and its truth.
struct HardScene {
  cv::Mat image;                   // 8-bit BGR
  std::optional<Ellipse> truth;    // none on a ring-free frame
  std::string boundary;            // "hatch_edge" or "band_outer"
  std::optional<Ellipse> partner;  // the concentric boundary of opposite polarity
  double visibleShare = 0;         // share of the truth's perimeter in the frame and uncovered
  double contrast = 0;             // grey levels across the truth boundary
  HardSceneSpec spec;
};

// The spec of still `index` of the yardstick of `seed`: the first `rings` indices are ring
// frames (conditions in turn), the rest ring-free (distractors in turn).
HardSceneSpec hardSceneSpec(uint32_t seed, int index, int rings);

// Share of `e`'s perimeter (by arc length) inside a frame of `size` and under no occluder.
double visibleShare(const Ellipse& e, const std::vector<HardOccluder>& occluders, cv::Size size);

// Renders the spec (3x3 supersampled, then the degradations) with its truth.
HardScene renderHardScene(const HardSceneSpec& spec);

}  // namespace dockring

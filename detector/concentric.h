// The docking ring's own signature: its boundary has a concentric partner of the opposite
// polarity (the hatch edge the ring face's outer edge around it, 1.3x out; the band's outer edge
// the bright disk's edge inside it, 0.8x in). A lone dark disk, a crescent or a blob has none.
#pragma once

#include <string>
#include <vector>

#include "detector/arcs.h"
#include "detector/edges.h"
#include "detector/ellipse_geometry.h"
#include "detector/validation.h"

namespace dockring {

struct ConcentricOptions {
  // Turns the partner search (and the ranking by it) off.
  bool enabled = true;
  // Partners are looked for at scales of the candidate in [outerMin, outerMax] (the face's
  // outer edge) and [innerMin, innerMax] (the band look's disk), along rays from its centre.
  double outerMin = 1.12;
  double outerMax = 1.6;
  double innerMin = 0.6;
  double innerMax = 0.9;
  // A partner needs this share of its perimeter backed (it is hidden where the ring is).
  double minSupport = 0.3;

  std::string Check() const;
};

// The scale of `e`'s strongest concentric partner of the polarity opposite `polarity`, or 0
// when none has options.minSupport: the scale where most edge pixels of that polarity lie along
// 64 rays from the centre, then checked by its perimeter support. `scratch` is reused.
double concentricPartner(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                         const ValidationOptions& validation, const ConcentricOptions& options,
                         std::vector<double>* scratch);

}  // namespace dockring

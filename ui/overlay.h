// Draws what the detector saw onto a frame: the fitted ellipse, its arcs coloured by quarter,
// and a text HUD. Shared by every sink.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "detector/detector.h"

namespace dockring {

struct OverlayLayers {
  bool ellipse = true;     // fitted ellipse (green) with centre and axes
  bool chosenArcs = true;  // the arcs the ellipse was grouped from, drawn just outside it
  bool allArcs = false;    // every arc of the frame
  bool hud = true;         // the text lines
};

// Colours of quarters I..IV as in the paper's fig. 9: white, yellow, red, green (BGR).
cv::Scalar quadrantColour(ArcQuadrant q);

// The ring's pose as drawn: the image of its centre (not the ellipse's) and of the tip of its
// normal, in frame pixels.
struct OverlayPose {
  cv::Point2d centre;
  cv::Point2d normalTip;
};

// Marks the ring's centre with a cross and draws its normal as an arrow onto `frame`.
void drawPoseMarks(const OverlayPose& pose, cv::Mat* frame);

// Draws onto `frame` (8-bit BGR) in place. `hudLines` are printed top-left.
void drawOverlay(const Detection& detection, const ArcSet& arcs, const OverlayLayers& layers,
                 const std::vector<std::string>& hudLines, cv::Mat* frame);

}  // namespace dockring

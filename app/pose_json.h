// The "pose" object of a reported ellipse in detect lines and detections files.
#pragma once

#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "pose/ring_pose.h"

namespace dockring {

// {"position":[x,y,z],"range","normal":[nx,ny,nz],"tilt_deg","ambiguous","alternative":{...},
//  "sigma":{"range","position","normal_deg"},"centre_px":[u,v],"ellipse_undistorted":{...}}
// and "closing_speed" when given; metres, camera frame x right, y down, z forward.
nlohmann::ordered_json poseToJson(const RingPose& pose, std::optional<double> closingSpeed);

// Puts each pose into its ellipse of a detections `line` ("pose": null where there is none);
// the closing speed goes to the first, the tracked ring.
void addPosesToJson(const std::vector<std::optional<RingPose>>& poses,
                    std::optional<double> closingSpeed, nlohmann::ordered_json* line);

}  // namespace dockring

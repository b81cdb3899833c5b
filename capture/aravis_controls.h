// The settings of a GenICam camera (through Aravis) a bench user turns while it runs:
// ExposureTime (us), Gain, ExposureAuto (off or continuous) and AcquisitionFrameRate (Hz).
#pragma once

#include <string>
#include <vector>

#include "capture/camera_controls.h"

typedef struct _ArvCamera ArvCamera;

namespace dockring {

// The ones the camera has, with their bounds and current values.
std::vector<CameraControl> readAravisControls(ArvCamera* camera);

// Sets one of `controls` (as readAravisControls gave them); "" or the reason (unknown name,
// out of bounds, refused by the camera).
std::string setAravisControl(ArvCamera* camera, const std::vector<CameraControl>& controls,
                             const std::string& name, double value);

}  // namespace dockring

// `dockring devices`: the cameras this machine offers, V4L2 and Aravis.
#pragma once

#include <iosfwd>

#include <nlohmann/json.hpp>

namespace dockring {

// {"v4l2": [{"path","card","driver","bus","capture","modes":[{"format","width","height","fps"}]}],
//  "aravis": [{"id","vendor","model","serial","protocol","address"}]}; a backend this build
// lacks is null.
nlohmann::ordered_json listDevices(bool includeFakeAravis);

// Prints the list as text or JSON. Returns 0.
int runDevices(bool json, bool includeFakeAravis, std::ostream& out);

}  // namespace dockring

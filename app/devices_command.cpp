#include "app/devices_command.h"

#include <ostream>

#ifdef DOCKRING_HAVE_V4L2
#include "capture/v4l2_source.h"
#endif
#ifdef DOCKRING_HAVE_ARAVIS
#include "capture/aravis_source.h"
#endif

namespace dockring {

nlohmann::ordered_json listDevices(bool includeFakeAravis) {
  nlohmann::ordered_json j;
#ifdef DOCKRING_HAVE_V4L2
  j["v4l2"] = nlohmann::ordered_json::array();
  const auto device = makeLibV4l2Device();
  for (const V4l2DeviceInfo& d : listV4l2Devices(*device)) {
    nlohmann::ordered_json modes = nlohmann::ordered_json::array();
    for (const V4l2Mode& m : d.modes) {
      modes.push_back({{"format", fourccText(m.fourcc)},
                       {"width", m.width},
                       {"height", m.height},
                       {"fps", m.fps}});
    }
    j["v4l2"].push_back({{"path", d.path},
                         {"card", d.card},
                         {"driver", d.driver},
                         {"bus", d.bus},
                         {"capture", d.capture},
                         {"modes", modes}});
  }
#else
  j["v4l2"] = nullptr;
#endif
#ifdef DOCKRING_HAVE_ARAVIS
  j["aravis"] = nlohmann::ordered_json::array();
  for (const AravisDeviceInfo& d : listAravisDevices(includeFakeAravis)) {
    j["aravis"].push_back({{"id", d.id},
                           {"vendor", d.vendor},
                           {"model", d.model},
                           {"serial", d.serial},
                           {"protocol", d.protocol},
                           {"address", d.address}});
  }
#else
  (void)includeFakeAravis;
  j["aravis"] = nullptr;
#endif
  return j;
}

int runDevices(bool json, bool includeFakeAravis, std::ostream& out) {
  const nlohmann::ordered_json j = listDevices(includeFakeAravis);
  if (json) {
    out << j.dump(2) << "\n";
    return 0;
  }
  if (j["v4l2"].is_null()) {
    out << "V4L2: not in this build\n";
  } else if (j["v4l2"].empty()) {
    out << "V4L2: no /dev/video* devices\n";
  } else {
    for (const auto& d : j["v4l2"]) {
      out << "v4l2:" << d["path"].get<std::string>() << "  " << d["card"].get<std::string>()
          << (d["capture"].get<bool>() ? "" : "  (not a capture device)") << "\n";
      // One line per format and size, rates together.
      for (const auto& m : d["modes"]) {
        out << "    " << m["format"].get<std::string>() << " " << m["width"] << "x" << m["height"];
        for (const auto& f : m["fps"]) out << " " << f.get<double>();
        out << (m["fps"].empty() ? "\n" : " fps\n");
      }
    }
  }
  if (j["aravis"].is_null()) {
    out << "Aravis: not in this build\n";
  } else if (j["aravis"].empty()) {
    out << "Aravis: no GigE Vision or USB3 Vision cameras\n";
  } else {
    for (const auto& d : j["aravis"]) {
      out << "aravis:" << d["id"].get<std::string>() << "  " << d["vendor"].get<std::string>()
          << " " << d["model"].get<std::string>() << " (" << d["protocol"].get<std::string>() << " "
          << d["address"].get<std::string>() << ")\n";
    }
  }
  return 0;
}

}  // namespace dockring

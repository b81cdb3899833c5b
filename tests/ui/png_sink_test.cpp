#include "ui/png_sink.h"
#include "tests/scratch_dir.h"

#include <filesystem>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

namespace dockring {

namespace fs = std::filesystem;

TEST_CASE("numbered PNGs, one per frame, as written", "[png]") {
  const fs::path dir = dockring::test::scratchDir() / "dockring_png_sink" / "nested";
  fs::remove_all(dir.parent_path());
  std::string error;
  auto sink = PngSink::open(dir.string(), &error);
  REQUIRE(sink);
  for (int i = 0; i < 3; ++i)
    REQUIRE(sink->write(cv::Mat(10, 12, CV_8UC3, cv::Scalar(i, 2 * i, 3 * i))));
  REQUIRE(fs::exists(dir / "000002.png"));
  CHECK_FALSE(fs::exists(dir / "000003.png"));
  const cv::Mat back = cv::imread((dir / "000002.png").string());
  CHECK(back.at<cv::Vec3b>(5, 5) == cv::Vec3b(2, 4, 6));
}

TEST_CASE("a PNG folder that cannot be made is refused", "[png]") {
  std::string error;
  CHECK_FALSE(PngSink::open("/proc/dockring_cannot", &error));
  CHECK(error.find("cannot create the folder /proc/dockring_cannot") == 0);
}

TEST_CASE("sinks by spec", "[png]") {
  std::string error;
  CHECK(makeFileSink("none", 30, &error));
  CHECK_FALSE(makeFileSink("gif:x", 30, &error));
  CHECK(error == "unknown sink 'gif:x' (window, mp4:PATH, mkv:PATH, png:DIR, rtsp://..., none)");
}

}  // namespace dockring

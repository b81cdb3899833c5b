#include "ui/video_file_sink.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include <catch2/catch.hpp>

#include "tests/ffprobe.h"
#include "tests/scratch_dir.h"

namespace dockring {

namespace fs = std::filesystem;

TEST_CASE("every frame written is in the H.264 MP4, odd sizes padded and said", "[mp4]") {
  const fs::path dir = dockring::test::scratchDir() / "dockring_mp4_sink";
  fs::create_directories(dir);
  const std::string path = (dir / "odd.mp4").string();
  std::string error;
  auto sink = VideoFileSink::open(path, 25, &error);
  REQUIRE(sink);
  for (int i = 0; i < 25; ++i) {
    REQUIRE(sink->write(cv::Mat(121, 161, CV_8UC3, cv::Scalar(i * 10, 100, 50))));
  }
  REQUIRE(sink->close());
  CHECK(sink->framesWritten() == 25);
  CHECK(sink->note() == "161x121 padded to 162x122 for H.264");
  CHECK(test::probeStream(path, "codec_name,width,height,nb_read_frames") == "h264,162,122,25");
}

TEST_CASE("an MP4 path that cannot be written is refused before any frame", "[mp4]") {
  std::string error;
  CHECK_FALSE(VideoFileSink::open("/no/such/folder/out.mp4", 30, &error));
  CHECK(error == "cannot write /no/such/folder/out.mp4 (no folder /no/such/folder)");
  CHECK_FALSE(VideoFileSink::open(dockring::test::scratchDir().string(), 30, &error));
  CHECK(error.find("is a folder") != std::string::npos);
}

}  // namespace dockring

#include "ui/video_file_sink.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include <opencv2/videoio.hpp>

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

TEST_CASE("the H.264 MP4 plays back the colours written, each in its place", "[mp4]") {
  const fs::path dir = dockring::test::scratchDir() / "dockring_mp4_colours";
  fs::create_directories(dir);
  const std::string path = (dir / "colours.mp4").string();
  // Four flat quadrants: blue, green, red, grey (BGR), so a swapped channel or plane shows.
  cv::Mat image(128, 192, CV_8UC3);
  const std::vector<cv::Scalar> colours = {
      {200, 40, 40}, {40, 200, 40}, {40, 40, 200}, {128, 128, 128}};
  for (int q = 0; q < 4; ++q) {
    image(cv::Rect((q % 2) * 96, (q / 2) * 64, 96, 64)).setTo(colours[q]);
  }
  std::string error;
  auto sink = VideoFileSink::open(path, 25, &error);
  REQUIRE(sink);
  for (int i = 0; i < 5; ++i) REQUIRE(sink->write(image));
  REQUIRE(sink->close());
  cv::VideoCapture video(path, cv::CAP_FFMPEG);
  cv::Mat decoded;
  REQUIRE(video.read(decoded));
  REQUIRE(decoded.size() == image.size());
  for (int q = 0; q < 4; ++q) {
    // The quadrant's inside, clear of the chroma blur at its edges.
    const cv::Rect inside((q % 2) * 96 + 8, (q / 2) * 64 + 8, 80, 48);
    const cv::Scalar got = cv::mean(decoded(inside));
    INFO("quadrant " << q << ": " << got);
    for (int c = 0; c < 3; ++c) CHECK(std::abs(got[c] - colours[q][c]) < 8);
  }
}

TEST_CASE("an MP4 path that cannot be written is refused before any frame", "[mp4]") {
  std::string error;
  CHECK_FALSE(VideoFileSink::open("/no/such/folder/out.mp4", 30, &error));
  CHECK(error == "cannot write /no/such/folder/out.mp4 (no folder /no/such/folder)");
  CHECK_FALSE(VideoFileSink::open(dockring::test::scratchDir().string(), 30, &error));
  CHECK(error.find("is a folder") != std::string::npos);
}

}  // namespace dockring

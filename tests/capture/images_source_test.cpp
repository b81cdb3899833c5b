#include "capture/images_source.h"
#include "tests/scratch_dir.h"

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

namespace dockring {

namespace fs = std::filesystem;

namespace {
fs::path freshDir(const std::string& name) {
  const fs::path dir = dockring::test::scratchDir() / ("dockring_images_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
}  // namespace

TEST_CASE("a folder's images come in name order, other files skipped", "[images]") {
  const fs::path dir = freshDir("order");
  for (int i : {3, 1, 2}) {
    cv::imwrite((dir / ("shot" + std::to_string(i) + ".png")).string(),
                cv::Mat(20, 30, CV_8UC3, cv::Scalar(i * 10, 0, 0)));
  }
  std::ofstream(dir / "notes.txt") << "not an image";
  std::string error;
  auto source = ImagesSource::open(dir.string(), {}, &error);
  REQUIRE(source);
  CHECK(source->frameCount() == 3);
  CHECK_FALSE(source->live());
  Frame f;
  for (int i = 1; i <= 3; ++i) {
    REQUIRE(source->read(&f) == ReadStatus::Frame);
    CHECK(f.sequence == i - 1);
    CHECK(f.image.at<cv::Vec3b>(0, 0)[0] == i * 10);
    CHECK(fs::path(f.name).filename() == "shot" + std::to_string(i) + ".png");
  }
  CHECK(source->read(&f) == ReadStatus::End);
}

TEST_CASE("a glob selects its matches", "[images]") {
  const fs::path dir = freshDir("glob");
  cv::imwrite((dir / "a.png").string(), cv::Mat(8, 8, CV_8UC1, cv::Scalar(1)));
  cv::imwrite((dir / "b.jpg").string(), cv::Mat(8, 8, CV_8UC1, cv::Scalar(1)));
  CHECK(listImages((dir / "*.png").string()).size() == 1);
  CHECK(listImages((dir / "*").string()).size() == 2);
}

TEST_CASE("an empty or missing folder, and an undecodable image, are clear errors", "[images]") {
  const fs::path dir = freshDir("empty");
  std::string error;
  CHECK_FALSE(ImagesSource::open(dir.string(), {}, &error));
  CHECK(error.find("no images there") == 0);
  CHECK_FALSE(ImagesSource::open((dir / "nope").string(), {}, &error));
  CHECK(error == "no such folder");

  std::ofstream(dir / "broken.png") << "not a png";
  auto source = ImagesSource::open(dir.string(), {}, &error);
  REQUIRE(source);
  Frame f;
  CHECK(source->read(&f) == ReadStatus::Error);
  CHECK(source->error().find("broken.png: cannot decode") != std::string::npos);
}

}  // namespace dockring

#include <algorithm>
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "detector/edges.h"
#include "tests/test_scenes.h"

TEST_CASE("edges of a drawn disk lie on its boundary, with outward gradients") {
  const dockring::Ellipse e{160, 120, 60, 60, 0};
  const cv::Mat img = dockring::test::ellipseImage({320, 240}, e, 40, 200);
  dockring::EdgeMap map;
  dockring::detectEdges(img, {}, &map);
  int count = 0;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      if (!map.edges.at<uchar>(y, x)) continue;
      ++count;
      const double r = std::hypot(x - e.x, y - e.y);
      CHECK(std::abs(r - 60) < 1.5);
      // Dark inside: the gradient points away from the centre.
      CHECK(map.dx.at<short>(y, x) * (x - e.x) + map.dy.at<short>(y, x) * (y - e.y) > 0);
    }
  }
  CHECK(count > 300);  // about the perimeter, 377 px
}

TEST_CASE("colour and BGRA input give the same edges as gray") {
  const cv::Mat gray = dockring::test::ellipseImage({200, 150}, {100, 75, 40, 25, 0.5}, 30, 210);
  cv::Mat bgr, bgra;
  cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
  cv::cvtColor(gray, bgra, cv::COLOR_GRAY2BGRA);
  dockring::EdgeMap a, b, c;
  dockring::detectEdges(gray, {}, &a);
  dockring::detectEdges(bgr, {}, &b);
  dockring::detectEdges(bgra, {}, &c);
  CHECK(cv::countNonZero(a.edges != b.edges) == 0);
  CHECK(cv::countNonZero(a.edges != c.edges) == 0);
}

TEST_CASE("a flat image has no edges") {
  dockring::EdgeMap map;
  dockring::detectEdges(cv::Mat(100, 100, CV_8UC1, cv::Scalar(128)), {}, &map);
  CHECK(cv::countNonZero(map.edges) == 0);
}

TEST_CASE("EdgeOptions::Check rejects bad values by name") {
  dockring::EdgeOptions o;
  CHECK(o.Check().empty());
  o.blurKernel = 4;
  CHECK(o.Check().find("blur_kernel") != std::string::npos);
  o = {};
  o.cannyHigh = o.cannyLow - 1;
  CHECK(o.Check().find("canny_high") != std::string::npos);
}

TEST_CASE("the edges agree with OpenCV's Canny on the same derivatives") {
  // A ring scene with noise: our suppression and hysteresis against cv::Canny's.
  cv::Mat img = dockring::test::ellipseImage({320, 240}, {150, 110, 70, 45, 0.4}, 50, 190);
  cv::Mat noise(img.size(), CV_8SC1);
  cv::randn(noise, 0, 6);
  cv::add(img, noise, img, cv::noArray(), CV_8U);
  dockring::EdgeMap map;
  dockring::detectEdges(img, {}, &map);
  cv::Mat reference;
  cv::Canny(map.dx, map.dy, reference, 60, 150, true);
  const int ours = cv::countNonZero(map.edges), theirs = cv::countNonZero(reference);
  const int both = cv::countNonZero(map.edges & reference);
  CHECK(theirs > 300);
  CHECK(both >= 0.97 * theirs);
  CHECK(both >= 0.97 * ours);
}

TEST_CASE("the blur is OpenCV's Gaussian within one grey level") {
  cv::Mat img(120, 160, CV_8UC1);
  cv::randu(img, 0, 256);
  for (const int k : {3, 5, 7}) {
    dockring::EdgeOptions o;
    o.blurKernel = k;
    o.blurSigma = 0.8 * k / 3;
    dockring::EdgeMap map;
    dockring::detectEdges(img, o, &map);
    cv::Mat reference;
    cv::GaussianBlur(img, reference, {k, k}, o.blurSigma, o.blurSigma, cv::BORDER_REPLICATE);
    cv::Mat diff;
    cv::absdiff(map.gray, reference, diff);
    double worst = 0;
    cv::minMaxLoc(diff, nullptr, &worst);
    INFO("kernel " << k);
    CHECK(worst <= 1);
  }
}

TEST_CASE("a frame of a size seen before reuses every edge buffer") {
  const cv::Mat img = dockring::test::ellipseImage({320, 240}, {160, 120, 60, 40, 0.3}, 40, 200);
  dockring::EdgeMap map;
  dockring::detectEdges(img, {}, &map);
  const void* buffers[] = {map.gray.data,  map.dx.data,      map.dy.data,
                           map.edges.data, map.rowBlur.data, map.magnitude.data};
  REQUIRE(!map.stripeSeeds.empty());
  const size_t stackCapacity = map.stripeSeeds[0].capacity();
  dockring::detectEdges(img, {}, &map);
  const void* again[] = {map.gray.data,  map.dx.data,      map.dy.data,
                         map.edges.data, map.rowBlur.data, map.magnitude.data};
  for (int i = 0; i < 6; ++i) CHECK(buffers[i] == again[i]);
  CHECK(map.stripeSeeds[0].capacity() == stackCapacity);
}

namespace {

// A noisy ring scene, `size` large, for the comparisons below.
cv::Mat noisyRing(cv::Size size, int seed) {
  cv::Mat img = dockring::test::ellipseImage(
      size, {size.width * 0.45, size.height * 0.5, size.width * 0.3, size.height * 0.2, 0.4}, 50,
      190);
  cv::Mat noise(img.size(), CV_8SC1);
  cv::RNG(seed).fill(noise, cv::RNG::NORMAL, 0, 8);
  cv::add(img, noise, img, cv::noArray(), CV_8U);
  return img;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

}  // namespace

TEST_CASE("the derivatives are cv::Sobel's of the blurred frame") {
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(2, 5), cv::Size(333, 201)}) {
    cv::Mat img(size, CV_8UC1);
    cv::RNG(3).fill(img, cv::RNG::UNIFORM, 0, 256);
    dockring::EdgeMap map;
    dockring::detectEdges(img, {}, &map);
    cv::Mat dx, dy;
    cv::Sobel(map.gray, dx, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
    cv::Sobel(map.gray, dy, CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
    INFO(size.width << "x" << size.height);
    CHECK(same(map.dx, dx));
    CHECK(same(map.dy, dy));
  }
}

namespace {

// Canny's suppression and hysteresis on `map`'s derivatives written plainly, pixel by pixel,
// as the reference for the edge pass's two suppressions (dense rows and sparse rows).
cv::Mat referenceCanny(const dockring::EdgeMap& map, double low, double high) {
  const int w = map.dx.cols, h = map.dx.rows;
  const auto magnitude = [&](int x, int y) -> long {
    if (x < 0 || y < 0 || x >= w || y >= h) return 0;
    const long gx = map.dx.at<short>(y, x), gy = map.dy.at<short>(y, x);
    return gx * gx + gy * gy;
  };
  cv::Mat marks(h, w, CV_8UC1, cv::Scalar(0));
  std::vector<cv::Point> stack;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const long v = magnitude(x, y);
      if (v <= std::floor(low * low)) continue;
      const double gx = map.dx.at<short>(y, x), gy = map.dy.at<short>(y, x);
      const double angle = std::abs(std::atan2(gy, gx)) * 180 / M_PI;  // 0..180
      int ox = 1, oy = 1;                                              // the step across the edge
      const double t = std::atan(13573.0 / 32768) * 180 / M_PI;        // the pass's tan(22.5 deg)
      if (angle < t || angle > 180 - t) {
        oy = 0;
      } else if (std::abs(angle - 90) < t) {
        ox = 0;
      } else if ((gx > 0) != (gy > 0)) {
        ox = -1;
      }
      if (!(v > magnitude(x - ox, y - oy) && v >= magnitude(x + ox, y + oy))) continue;
      marks.at<uchar>(y, x) = v > std::floor(high * high) ? 2 : 1;
      if (marks.at<uchar>(y, x) == 2) stack.emplace_back(x, y);
    }
  }
  while (!stack.empty()) {
    const cv::Point p = stack.back();
    stack.pop_back();
    for (int ny = std::max(0, p.y - 1); ny <= std::min(h - 1, p.y + 1); ++ny) {
      for (int nx = std::max(0, p.x - 1); nx <= std::min(w - 1, p.x + 1); ++nx) {
        if (marks.at<uchar>(ny, nx) != 1) continue;
        marks.at<uchar>(ny, nx) = 2;
        stack.emplace_back(nx, ny);
      }
    }
  }
  return (marks == 2);
}

// How many rows of `map` have more candidates (magnitude above `low`) than one in `share`.
int denseRows(const dockring::EdgeMap& map, double low, int share) {
  int rows = 0;
  for (int y = 0; y < map.dx.rows; ++y) {
    int candidates = 0;
    for (int x = 0; x < map.dx.cols; ++x) {
      const double gx = map.dx.at<short>(y, x), gy = map.dy.at<short>(y, x);
      candidates += gx * gx + gy * gy > std::floor(low * low);
    }
    rows += candidates * share > map.dx.cols;
  }
  return rows;
}

}  // namespace

TEST_CASE("the suppression gives the plain per-pixel result on sparse and dense rows") {
  const cv::Mat img = noisyRing({400, 300}, 4);
  dockring::EdgeMap map;
  dockring::detectEdges(img, {}, &map);
  // The default thresholds leave nearly every row sparse; the second look's make most dense.
  CHECK(denseRows(map, 60, 16) < 30);
  CHECK(same(map.edges, referenceCanny(map, 60, 150)));
  dockring::rethresholdEdges(14, 32, &map);
  CHECK(denseRows(map, 14, 16) > 250);
  CHECK(same(map.edges, referenceCanny(map, 14, 32)));
}

TEST_CASE("the hysteresis follows a faint outline through blocks without a seed") {
  // A faint step (20 grey levels: above the low threshold, under the high one) along a long
  // diagonal, strong at one end: only the first rows hold seeds, so every other block the
  // outline crosses is suppressed when the hysteresis reaches it.
  cv::Mat img(300, 420, CV_8UC1, cv::Scalar(60));
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      if (x + y < 400) continue;
      // Strong at the top right, fading to the faint step by row 40 (a junction would break
      // the outline: its strong neighbour suppresses the faint part beside it).
      img.at<uchar>(y, x) = static_cast<uchar>(y < 40 ? 200 - 3 * y : 80);
    }
  }
  dockring::EdgeOptions options;
  options.cannyLow = 40;
  options.cannyHigh = 150;
  for (const int stripes : {1, 3}) {
    options.stripes = stripes;
    dockring::EdgeMap map;
    dockring::detectEdges(img, options, &map);
    INFO(stripes << " stripes");
    CHECK(same(map.edges, referenceCanny(map, 40, 150)));
    // The faint diagonal is an edge all along, down to x = 110 (y = 290) from the strong part.
    int rowsWithEdge = 0;
    for (int y = 40; y < 290; ++y) rowsWithEdge += cv::countNonZero(map.edges.row(y)) > 0;
    CHECK(rowsWithEdge == 250);
    // Without the strong part the faint step has no seed, and no edge.
    cv::Mat faint = img.clone();
    faint.setTo(80, faint > 100);
    dockring::detectEdges(faint, options, &map);
    CHECK(cv::countNonZero(map.edges) == 0);
    CHECK(same(map.edges, referenceCanny(map, 40, 150)));
  }
}

TEST_CASE("a rethreshold gives the edges of a fresh pass at its thresholds") {
  // The second look keeps the first pass's magnitudes: they must be the frame's, border
  // included, and the first pass's marks must leave nothing behind.
  const cv::Mat img = noisyRing({500, 380}, 3);
  dockring::EdgeOptions faint;
  faint.cannyLow = 14;
  faint.cannyHigh = 32;
  dockring::EdgeMap fresh, again;
  dockring::detectEdges(img, faint, &fresh);
  dockring::detectEdges(img, {}, &again);
  CHECK(cv::countNonZero(fresh.edges) > cv::countNonZero(again.edges) + 200);
  dockring::rethresholdEdges(faint.cannyLow, faint.cannyHigh, &again);
  CHECK(same(again.edges, fresh.edges));
  // And back up: edges found at the low thresholds are cleared again.
  dockring::rethresholdEdges(60, 150, &again);
  dockring::detectEdges(img, {}, &fresh);
  CHECK(same(again.edges, fresh.edges));
}

TEST_CASE("the edge pass in stripes gives the serial result exactly") {
  dockring::EdgeOptions serial, striped;
  serial.stripes = 1;
  striped.stripes = 5;
  // The second frame is smaller than the first, so its buffers are views into larger storage:
  // a stripe must not read the rows and columns beyond the frame.
  for (const cv::Size size : {cv::Size(700, 520), cv::Size(640, 331)}) {
    dockring::EdgeMap reference, map;
    if (size.width < 700) dockring::detectEdges(noisyRing({700, 520}, 1), striped, &map);
    const cv::Mat img = noisyRing(size, 2);
    dockring::detectEdges(img, serial, &reference);
    dockring::detectEdges(img, striped, &map);
    INFO(size.width << "x" << size.height);
    CHECK(map.stripes == 5);
    CHECK(same(map.gray, reference.gray));
    CHECK(same(map.dx, reference.dx));
    CHECK(same(map.dy, reference.dy));
    CHECK(cv::countNonZero(reference.edges) > 500);
    CHECK(same(map.edges, reference.edges));
    // The second look's thresholds, on the derivatives already there.
    dockring::rethresholdEdges(20, 50, &reference);
    dockring::rethresholdEdges(20, 50, &map);
    CHECK(same(map.edges, reference.edges));
  }
  // Stripes have 64 rows at least.
  CHECK(dockring::edgeStripes(striped, 200) == 3);
  CHECK(dockring::edgeStripes(striped, 63) == 1);
}

TEST_CASE("the median gradient magnitude is that of every 4th pixel of every 4th row, truncated") {
  // Noise over a ramp and a disk: magnitudes from a few grey levels to a strong edge's.
  cv::Mat img = dockring::test::ellipseImage({203, 151}, {100, 75, 40, 25, 0.5}, 30, 210);
  cv::Mat noise(img.size(), CV_8UC1);
  cv::randu(noise, 0, 40);
  img += noise;
  dockring::EdgeMap map;
  dockring::detectEdges(img, {}, &map);
  std::vector<double> magnitudes;
  for (int y = 0; y < img.rows; y += 4) {
    for (int x = 0; x < img.cols; x += 4) {
      magnitudes.push_back(std::hypot(map.dx.at<short>(y, x), map.dy.at<short>(y, x)));
    }
  }
  std::sort(magnitudes.begin(), magnitudes.end());
  const double median = std::floor(magnitudes[magnitudes.size() / 2]);
  CHECK(median > 5);
  CHECK(dockring::medianGradientMagnitude(map) == median);
}

TEST_CASE("dense blocks of edges are cleared, a small ring's outline and slivers kept",
          "[texture]") {
  // 100 x 70 in blocks of 32: columns [0, 32), [32, 64), [64, 100); rows [0, 32), [32, 70).
  cv::Mat edges(70, 100, CV_8UC1, cv::Scalar(0));
  // Two concentric circles of radius 12 and 8 (a small ring's two edges) in the first block.
  cv::circle(edges, {16, 16}, 12, cv::Scalar(255), 1);
  cv::circle(edges, {16, 16}, 8, cv::Scalar(255), 1);
  // Every second pixel of the next block an edge: half its area.
  for (int y = 0; y < 32; ++y) {
    for (int x = 32 + (y % 2); x < 64; x += 2) edges.at<uchar>(y, x) = 255;
  }
  // A full 4 x 6 patch in the bottom right corner: a sliver, part of the last block (36 x 38).
  edges(cv::Rect(96, 64, 4, 6)).setTo(255);
  const int ringPixels = cv::countNonZero(edges(cv::Rect(0, 0, 32, 32)));
  REQUIRE(ringPixels > 0.1 * 32 * 32);  // the outline is not sparse, yet below the bar

  cv::Mat cleared = edges.clone();
  CHECK(dockring::clearDenseBlocks(32, 0.25, &cleared) == 1);
  CHECK(cv::countNonZero(cleared(cv::Rect(0, 0, 32, 32))) == ringPixels);
  CHECK(cv::countNonZero(cleared(cv::Rect(32, 0, 32, 32))) == 0);
  CHECK(cv::countNonZero(cleared(cv::Rect(96, 64, 4, 6))) == 24);
  // At a bar above half, nothing goes.
  cleared = edges.clone();
  CHECK(dockring::clearDenseBlocks(32, 0.6, &cleared) == 0);
  CHECK(cv::countNonZero(cleared) == cv::countNonZero(edges));

  // 80 x 40: a remainder of half a block (columns [64, 80)) is a block of its own, one row.
  cv::Mat narrow(40, 80, CV_8UC1, cv::Scalar(0));
  narrow(cv::Rect(64, 0, 16, 32)).setTo(255);  // 512 of the block's 640 pixels
  narrow(cv::Rect(0, 0, 32, 32)).row(5).setTo(255);
  CHECK(dockring::clearDenseBlocks(32, 0.25, &narrow) == 1);
  CHECK(cv::countNonZero(narrow) == 32);
  cv::Mat none;
  CHECK(dockring::clearDenseBlocks(32, 0.25, &none) == 0);
}

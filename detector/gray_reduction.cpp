#include "detector/gray_reduction.h"

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

namespace dockring {

namespace {

// cv::cvtColor's BGR weights in units of 1/1024 (0.114, 0.587, 0.299).
constexpr int kWeightB = 117, kWeightG = 601, kWeightR = 306;

// Gray of the 2 x 2 block of BGR pixels starting at r0 and r1 (two rows).
uchar blockGray(const uchar* r0, const uchar* r1) {
  const int b = r0[0] + r0[3] + r1[0] + r1[3];
  const int g = r0[1] + r0[4] + r1[1] + r1[4];
  const int r = r0[2] + r0[5] + r1[2] + r1[5];
  // Sums of four pixels: a quarter of the weights' total more, rounded.
  return static_cast<uchar>((b * kWeightB + g * kWeightG + r * kWeightR + 2048) >> 12);
}

#if CV_SIMD128
// Sums of horizontally adjacent pairs of 16 bytes, as 8 16-bit lanes.
inline cv::v_uint16x8 pairSums(const cv::v_uint8x16& v) {
  const cv::v_uint16x8 w = cv::v_reinterpret_as_u16(v);
  return (w & cv::v_setall_u16(0xFF)) + (w >> 8);
}

// Gray of 8 blocks from their channel sums (each at most 1020): each weighted term in quarter
// grey levels, their sum rounded to grey levels.
inline cv::v_uint16x8 weighted(const cv::v_uint16x8& b, const cv::v_uint16x8& g,
                               const cv::v_uint16x8& r) {
  const cv::v_uint16x8 sum = cv::v_mul_hi(b << 6, cv::v_setall_u16(kWeightB)) +
                             cv::v_mul_hi(g << 6, cv::v_setall_u16(kWeightG)) +
                             cv::v_mul_hi(r << 6, cv::v_setall_u16(kWeightR));
  return (sum + cv::v_setall_u16(2)) >> 2;
}

// 16 output pixels from 32 BGR pixels of each of rows r0 and r1.
inline void sixteenBlocks(const uchar* r0, const uchar* r1, uchar* out) {
  cv::v_uint8x16 b[4], g[4], r[4];
  cv::v_load_deinterleave(r0, b[0], g[0], r[0]);
  cv::v_load_deinterleave(r0 + 48, b[1], g[1], r[1]);
  cv::v_load_deinterleave(r1, b[2], g[2], r[2]);
  cv::v_load_deinterleave(r1 + 48, b[3], g[3], r[3]);
  const cv::v_uint16x8 low =
      weighted(pairSums(b[0]) + pairSums(b[2]), pairSums(g[0]) + pairSums(g[2]),
               pairSums(r[0]) + pairSums(r[2]));
  const cv::v_uint16x8 high =
      weighted(pairSums(b[1]) + pairSums(b[3]), pairSums(g[1]) + pairSums(g[3]),
               pairSums(r[1]) + pairSums(r[3]));
  cv::v_store(out, cv::v_pack(low, high));
}
#endif

// BGR 8-bit image halved into gray `out` (already sized).
void halveBgrToGray(const cv::Mat& image, cv::Mat* out) {
  for (int y = 0; y < out->rows; ++y) {
    const uchar* r0 = image.ptr<uchar>(2 * y);
    const uchar* r1 = image.ptr<uchar>(2 * y + 1);
    uchar* o = out->ptr<uchar>(y);
    int x = 0;
#if CV_SIMD128
    for (; x + 16 <= out->cols; x += 16) sixteenBlocks(r0 + 6 * x, r1 + 6 * x, o + x);
#endif
    for (; x < out->cols; ++x) o[x] = blockGray(r0 + 6 * x, r1 + 6 * x);
  }
}

// `image` averaged over f x f blocks by cv::resize, the rows and columns past the last whole
// block left out: the scale stays exactly f (which the coarse path maps back by) and cv::resize
// takes its integer-factor path.
void averageBlocks(const cv::Mat& image, int f, cv::Mat* out) {
  const cv::Size size(image.cols / f, image.rows / f);
  cv::resize(image(cv::Rect(0, 0, size.width * f, size.height * f)), *out, size, 0, 0,
             cv::INTER_AREA);
}

}  // namespace

void reduceToGray(const cv::Mat& image, int f, cv::Mat* out, cv::Mat* scratch) {
  const cv::Size size(image.cols / f, image.rows / f);
  if (image.type() == CV_8UC3 && f == 2) {
    out->create(size, CV_8UC1);
    halveBgrToGray(image, out);
    return;
  }
  cv::Mat ownScratch, deeper;
  cv::Mat* halves[2] = {scratch ? scratch : &ownScratch, &deeper};
  int next = 0;
  const cv::Mat* current = &image;
  if (image.type() == CV_8UC3 && f > 2) {
    halves[0]->create(image.rows / 2, image.cols / 2, CV_8UC1);
    halveBgrToGray(image, halves[0]);
    current = halves[0];
    next = 1;
    f /= 2;
  }
  // cv::resize averages 2 x 2 blocks with vector code but larger ones a pixel at a time: at 12 MP
  // a 4 x 4 average took 3.6 ms, two halvings 0.6 ms (medians of 15, one thread).
  while (f > 2 && f % 2 == 0) {
    averageBlocks(*current, 2, halves[next]);
    current = halves[next];
    next ^= 1;
    f /= 2;
  }
  averageBlocks(*current, f, out);
}

void sampleToGray(const cv::Mat& image, int f, cv::Mat* out) {
  const int channels = image.channels();
  if (image.depth() != CV_8U || channels == 2 || channels > 4 || f < 2) {
    reduceToGray(image, f, out);
    return;
  }
  const cv::Size size(image.cols / f, image.rows / f);
  out->create(size, CV_8UC1);
  const int first = f / 2 - 1;  // the central 2 x 2 pixels' first row and column in a block
  for (int y = 0; y < size.height; ++y) {
    const uchar* r0 = image.ptr<uchar>(y * f + first) + first * channels;
    const uchar* r1 = image.ptr<uchar>(y * f + first + 1) + first * channels;
    uchar* o = out->ptr<uchar>(y);
    const int stride = f * channels;
    if (channels == 1) {
      for (int x = 0; x < size.width; ++x) {
        const int i = x * stride;
        o[x] = static_cast<uchar>((r0[i] + r0[i + 1] + r1[i] + r1[i + 1] + 2) >> 2);
      }
      continue;
    }
    for (int x = 0; x < size.width; ++x) {
      const int i = x * stride;
      const int b = r0[i] + r0[i + channels] + r1[i] + r1[i + channels];
      const int g = r0[i + 1] + r0[i + 1 + channels] + r1[i + 1] + r1[i + 1 + channels];
      const int r = r0[i + 2] + r0[i + 2 + channels] + r1[i + 2] + r1[i + 2 + channels];
      o[x] = static_cast<uchar>((b * kWeightB + g * kWeightG + r * kWeightR + 2048) >> 12);
    }
  }
}

}  // namespace dockring

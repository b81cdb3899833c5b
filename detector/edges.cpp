#include "detector/edges.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <opencv2/imgproc.hpp>

namespace dockring {

std::string EdgeOptions::Check() const {
  if (blurKernel != 0 && (blurKernel < 3 || blurKernel % 2 == 0 || blurKernel > 31)) {
    return "edges.blur_kernel must be 0 or an odd number in [3, 31]";
  }
  if (blurSigma < 0) return "edges.blur_sigma must be >= 0";
  if (!(cannyLow > 0)) return "edges.canny_low must be > 0";
  if (!(cannyHigh >= cannyLow)) return "edges.canny_high must be >= edges.canny_low";
  if (stripes < 0 || stripes > 256) return "edges.stripes must be in [0, 256]";
  return "";
}

namespace {

// 8-bit gray of any depth: 16-bit scaled by 1/256 (the high byte), signed and floating-point
// images stretched from their minimum to their maximum (their range is not known). Returns
// `image` itself when it already is 8-bit gray, else the converted copy in `gray`.
const cv::Mat& toGray8(const cv::Mat& image, cv::Mat* gray, cv::Mat* scratch) {
  const int channels = image.channels();
  if (channels != 1 && channels != 3 && channels != 4) {
    CV_Error(cv::Error::BadNumChannels, "detectEdges: 1, 3 or 4 channels expected");
  }
  const cv::Mat* src = &image;
  if (image.depth() != CV_8U) {
    if (image.depth() == CV_16U) {
      image.convertTo(*scratch, CV_8U, 1.0 / 256);
    } else {
      cv::Mat flat = image.reshape(1);
      double lo = 0, hi = 0;
      cv::minMaxLoc(flat, &lo, &hi);  // NaNs are skipped
      const double scale = hi > lo && std::isfinite(hi - lo) ? 255.0 / (hi - lo) : 0.0;
      image.convertTo(*scratch, CV_8U, scale, -lo * scale);
    }
    src = scratch;
  }
  if (channels == 1) return *src;
  cv::cvtColor(*src, *gray, channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  return *gray;
}

// The two per-pixel passes are built for AVX2 as well as the baseline, picked at run time
// (GCC's function multi-versioning), as OpenCV's own kernels are.
// Not under ThreadSanitizer: the clones' resolvers run before its runtime is up and crash.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_THREAD__)
#define DOCKRING_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define DOCKRING_VECTOR_CLONES
#endif

// Frames are split into stripes of at least this many rows, so that a stripe's work outweighs
// handing it to a pool thread.
constexpr int kMinStripeRows = 64;

// A row with more than one candidate in this many pixels takes the branch-free suppression
// (suppressNonMaxima).
constexpr int kDenseShare = 16;

// tan(22.5 deg) in 15-bit fixed point, for both suppressions: |dy| < t|dx| is "horizontal
// gradient", |dx| < t|dy| "vertical", anything else diagonal.
constexpr int kTan22 = 13573;  // round(0.41421356 * 32768)

// Calls body(firstRow, endRow, stripe) for each of `stripes` bands of `rows`, on OpenCV's pool
// when there is more than one (the call returns when all are done).
// Under ThreadSanitizer the stripes run in turn on the calling thread: OpenCV's pool (TBB) is
// not instrumented, so every handover to it would be reported as a race.
template <class Body>
void forStripes(int rows, int stripes, const Body& body) {
  const auto run = [&](const cv::Range& range) {
    for (int s = range.start; s < range.end; ++s) {
      body(rows * s / stripes, rows * (s + 1) / stripes, s);
    }
  };
#if defined(__SANITIZE_THREAD__)
  run(cv::Range(0, stripes));
#else
  if (stripes > 1) {
    cv::parallel_for_(cv::Range(0, stripes), run, stripes);
  } else {
    run(cv::Range(0, 1));
  }
#endif
}

// The separable Gaussian of odd size k <= 31 in 8-bit fixed point (weights sum to 256).
struct BlurKernel {
  int size = 0;
  int weights[32] = {};
};

BlurKernel gaussianKernel(int k, double sigma) {
  if (sigma <= 0) sigma = 0.3 * ((k - 1) * 0.5 - 1) + 0.8;  // OpenCV's default for the size
  const int r = k / 2;
  BlurKernel kernel;
  kernel.size = k;
  double total = 0;
  double raw[32];
  for (int i = 0; i < k; ++i)
    total += raw[i] = std::exp(-0.5 * (i - r) * (i - r) / (sigma * sigma));
  int sum = 0;
  for (int i = 0; i < k; ++i)
    sum += kernel.weights[i] = static_cast<int>(std::lround(256 * raw[i] / total));
  kernel.weights[r] += 256 - sum;  // exact unit gain
  return kernel;
}

// The blur's pass along rows [y0, y1) into 16 bits, the borders replicated.
DOCKRING_VECTOR_CLONES void blurRows(const cv::Mat& src, const BlurKernel& kernel, int y0, int y1,
                                     cv::Mat* rowPass) {
  const int k = kernel.size, r = k / 2, w = src.cols;
  // Tap by tap over whole rows, so each inner loop is a plain vectorisable multiply-add.
  for (int y = y0; y < y1; ++y) {
    const uchar* in = src.ptr<uchar>(y);
    uint16_t* out = rowPass->ptr<uint16_t>(y);
    for (int x = 0; x < w; ++x) out[x] = 0;
    for (int i = 0; i < k; ++i) {
      const uint16_t wi = static_cast<uint16_t>(kernel.weights[i]);
      const uchar* tap = in + i - r;
      for (int x = r; x < w - r; ++x) out[x] = static_cast<uint16_t>(out[x] + wi * tap[x]);
    }
    for (int x = 0; x < w; x = (x == r - 1 && w - r > r) ? w - r : x + 1) {
      if (x >= r && x < w - r) continue;  // the border columns only, replicated
      int acc = 0;
      for (int i = 0; i < k; ++i) acc += kernel.weights[i] * in[std::clamp(x - r + i, 0, w - 1)];
      out[x] = static_cast<uint16_t>(acc);
    }
  }
}

// The blur's pass along columns for rows [y0, y1) (reading the row pass r rows beyond them),
// rounded to 8 bits; `acc` is one row of scratch.
DOCKRING_VECTOR_CLONES void blurColumns(const cv::Mat& rowPass, const BlurKernel& kernel, int y0,
                                        int y1, uint32_t* acc, cv::Mat* dst) {
  const int k = kernel.size, r = k / 2, w = rowPass.cols, h = rowPass.rows;
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < w; ++x) acc[x] = 1u << 15;
    for (int i = 0; i < k; ++i) {
      const uint32_t wi = static_cast<uint32_t>(kernel.weights[i]);
      const uint16_t* tap = rowPass.ptr<uint16_t>(std::clamp(y - r + i, 0, h - 1));
      for (int x = 0; x < w; ++x) acc[x] += wi * tap[x];
    }
    uchar* out = dst->ptr<uchar>(y);
    for (int x = 0; x < w; ++x) out[x] = static_cast<uchar>(acc[x] >> 16);
  }
}

// blurRows and blurColumns for the usual 3-tap kernel: each row read and written once, in place
// of once per tap; the same values.
DOCKRING_VECTOR_CLONES void blurRows3(const cv::Mat& src, const BlurKernel& kernel, int y0, int y1,
                                      cv::Mat* rowPass) {
  const int w = src.cols;
  const uint16_t w0 = static_cast<uint16_t>(kernel.weights[0]);
  const uint16_t w1 = static_cast<uint16_t>(kernel.weights[1]);
  const uint16_t w2 = static_cast<uint16_t>(kernel.weights[2]);
  for (int y = y0; y < y1; ++y) {
    const uchar* in = src.ptr<uchar>(y);
    uint16_t* out = rowPass->ptr<uint16_t>(y);
    for (int x = 1; x < w - 1; ++x) {
      out[x] = static_cast<uint16_t>(w0 * in[x - 1] + w1 * in[x] + w2 * in[x + 1]);
    }
    out[0] = static_cast<uint16_t>((w0 + w1) * in[0] + w2 * in[1]);
    out[w - 1] = static_cast<uint16_t>(w0 * in[w - 2] + (w1 + w2) * in[w - 1]);
  }
}

DOCKRING_VECTOR_CLONES void blurColumns3(const cv::Mat& rowPass, const BlurKernel& kernel, int y0,
                                         int y1, cv::Mat* dst) {
  const int w = rowPass.cols, h = rowPass.rows;
  const uint32_t w0 = static_cast<uint32_t>(kernel.weights[0]);
  const uint32_t w1 = static_cast<uint32_t>(kernel.weights[1]);
  const uint32_t w2 = static_cast<uint32_t>(kernel.weights[2]);
  for (int y = y0; y < y1; ++y) {
    const uint16_t* up = rowPass.ptr<uint16_t>(std::max(y - 1, 0));
    const uint16_t* mid = rowPass.ptr<uint16_t>(y);
    const uint16_t* down = rowPass.ptr<uint16_t>(std::min(y + 1, h - 1));
    uchar* out = dst->ptr<uchar>(y);
    for (int x = 0; x < w; ++x) {
      out[x] = static_cast<uchar>(((1u << 15) + w0 * up[x] + w1 * mid[x] + w2 * down[x]) >> 16);
    }
  }
}

// Both 3x3 Sobel derivatives for rows [y0, y1), the borders replicated: the values of
// cv::Sobel (and cv::spatialGradient), from rows of the frame alone, so a stripe of a view
// into larger storage reads no pixel beyond the frame.
DOCKRING_VECTOR_CLONES void sobelRows(const cv::Mat& gray, int y0, int y1, cv::Mat* dx,
                                      cv::Mat* dy) {
  const int w = gray.cols, h = gray.rows;
  for (int y = y0; y < y1; ++y) {
    const uchar* up = gray.ptr<uchar>(std::max(y - 1, 0));
    const uchar* mid = gray.ptr<uchar>(y);
    const uchar* down = gray.ptr<uchar>(std::min(y + 1, h - 1));
    short* gx = dx->ptr<short>(y);
    short* gy = dy->ptr<short>(y);
    for (int x = 1; x < w - 1; ++x) {
      gx[x] = static_cast<short>((up[x + 1] - up[x - 1]) + 2 * (mid[x + 1] - mid[x - 1]) +
                                 (down[x + 1] - down[x - 1]));
      gy[x] = static_cast<short>((down[x - 1] + 2 * down[x] + down[x + 1]) -
                                 (up[x - 1] + 2 * up[x] + up[x + 1]));
    }
    for (const int x : {0, w - 1}) {  // replicated columns (one and the same when w is 1)
      const int l = std::max(x - 1, 0), r = std::min(x + 1, w - 1);
      gx[x] = static_cast<short>((up[r] - up[l]) + 2 * (mid[r] - mid[l]) + (down[r] - down[l]));
      gy[x] = static_cast<short>((down[l] + 2 * down[x] + down[r]) - (up[l] + 2 * up[x] + up[r]));
    }
  }
}

// The squared L2 magnitude of rows [y0, y1) into the zero-bordered `magnitude`.
DOCKRING_VECTOR_CLONES void squaredMagnitude(const cv::Mat& dx, const cv::Mat& dy, int y0, int y1,
                                             EdgeMap* out) {
  const int w = dx.cols;
  for (int y = y0; y < y1; ++y) {
    const short* gx = dx.ptr<short>(y);
    const short* gy = dy.ptr<short>(y);
    int* m = out->magnitude.ptr<int>(y + 1);
    m[0] = m[w + 1] = 0;
    for (int x = 0; x < w; ++x) m[x + 1] = gx[x] * gx[x] + gy[x] * gy[x];
  }
}

// Canny's candidates and non-maximum suppression of one row, every pixel at once (no branch,
// so the loop vectorises): 0 where the magnitude is at most lowSq or not a maximum across the
// edge (one of four directions), 2 where a maximum above highSq (an edge), else 1. `m` is the
// row's magnitude with one element of border before it, `stride` elements from one row to the
// next.
DOCKRING_VECTOR_CLONES void suppressRow(const short* __restrict gx, const short* __restrict gy,
                                        const int* __restrict m, int stride, int w, int lowSq,
                                        int highSq, uchar* __restrict mark) {
  const int* up = m - stride;
  const int* down = m + stride;
  for (int x = 0; x < w; ++x) {
    // Every neighbour is loaded and the right pair picked by value: selects, not branches.
    const int v = m[x], left = m[x - 1], right = m[x + 1];
    const int upLeft = up[x - 1], upMid = up[x], upRight = up[x + 1];
    const int downLeft = down[x - 1], downMid = down[x], downRight = down[x + 1];
    const int dx = gx[x], dy = gy[x];
    const int ax = dx < 0 ? -dx : dx, ay = dy < 0 ? -dy : dy;
    const bool horizontal = (ay << 15) < kTan22 * ax;
    const bool vertical = (ax << 15) < kTan22 * ay;
    const bool rising = (dx > 0) == (dy > 0);
    const int before = horizontal ? left : vertical ? upMid : rising ? upLeft : upRight;
    const int after = horizontal ? right : vertical ? downMid : rising ? downRight : downLeft;
    // Strict on one side only: a plateau two pixels wide keeps one of them.
    const int kept = (v > lowSq) & (v > before) & (v >= after);
    mark[x] = static_cast<uchar>(kept + (kept & (v > highSq)));
  }
}

// Marks 1 where the row's magnitude `m` exceeds lowSq, 0 elsewhere; returns how many.
DOCKRING_VECTOR_CLONES int markCandidateRow(const int* __restrict m, int w, int lowSq,
                                            uchar* __restrict mark) {
  int count = 0;
  for (int x = 0; x < w; ++x) count += mark[x] = m[x] > lowSq;
  return count;
}

// suppressRow's marks for a row whose candidates (marked 1) are few: only they are visited,
// eight marks read at a time.
void suppressSparseRow(const short* gx, const short* gy, const int* m, int stride, int w,
                       int highSq, uchar* mark) {
  const auto suppress = [&](int x) {
    const int v = m[x];
    const int ax = std::abs(gx[x]), ay = std::abs(gy[x]);
    int before, after;  // the two neighbours across the edge
    if ((ay << 15) < kTan22 * ax) {
      before = m[x - 1], after = m[x + 1];
    } else if ((ax << 15) < kTan22 * ay) {
      before = m[x - stride], after = m[x + stride];
    } else if ((gx[x] > 0) == (gy[x] > 0)) {
      before = m[x - stride - 1], after = m[x + stride + 1];
    } else {
      before = m[x - stride + 1], after = m[x + stride - 1];
    }
    if (!(v > before && v >= after)) {
      mark[x] = 0;
    } else if (v > highSq) {
      mark[x] = 2;
    }
  };
  int x = 0;
  for (; x + 8 <= w; x += 8) {
    uint64_t word;
    std::memcpy(&word, mark + x, sizeof word);
    for (; word != 0; word &= word - 1) suppress(x + (__builtin_ctzll(word) >> 3));
  }
  for (; x < w; ++x) {
    if (mark[x]) suppress(x);
  }
}

// Pushes the edges (2) among the marks [x0, x1) of row y on `seeds`.
void gatherSeeds(const uchar* mark, int x0, int x1, int y, std::vector<cv::Point>* seeds) {
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "mark k of a word is its byte k");
  constexpr uint64_t kEdgeBits = 0x0202020202020202;  // marks are 0, 1, 2: bit 1 is an edge
  int x = x0;
  for (; x + 8 <= x1; x += 8) {  // edges are sparse: eight marks read at a time
    uint64_t word;
    std::memcpy(&word, mark + x, sizeof word);
    for (word &= kEdgeBits; word != 0; word &= word - 1) {
      seeds->emplace_back(x + (__builtin_ctzll(word) >> 3), y);
    }
  }
  for (; x < x1; ++x) {
    if (mark[x] == 2) seeds->emplace_back(x, y);
  }
}

// Canny's marks, as suppressRow makes them, for the pixels [x0, x1) of rows [y0, y1) (reading
// the magnitude a pixel beyond them); its edges (2) pushed on `seeds`.
void suppressSpan(int lowSq, int highSq, int x0, int x1, int y0, int y1, EdgeMap* out,
                  std::vector<cv::Point>* seeds) {
  const int w = x1 - x0;
  // Elements from one magnitude row to the next: the view's storage may be wider than w + 2.
  const int stride = static_cast<int>(out->magnitude.step1());
  for (int y = y0; y < y1; ++y) {
    uchar* mark = out->edges.ptr<uchar>(y);
    const short* gx = out->dx.ptr<short>(y) + x0;
    const short* gy = out->dy.ptr<short>(y) + x0;
    const int* m = out->magnitude.ptr<int>(y + 1) + 1 + x0;
    // Visiting a candidate costs about what kDenseShare pixels of the branch-free pass do
    // (measured at 1280x720): a span with more candidates than that share takes the latter.
    const int candidates = markCandidateRow(m, w, lowSq, mark + x0);
    if (candidates * kDenseShare > w) {
      suppressRow(gx, gy, m, stride, w, lowSq, highSq, mark + x0);
    } else if (candidates > 0) {
      suppressSparseRow(gx, gy, m, stride, w, highSq, mark + x0);
    }
    if (seeds) gatherSeeds(mark, x0, x1, y, seeds);
  }
}

// True when a magnitude of [m, m + w) exceeds t.
DOCKRING_VECTOR_CLONES bool anyAbove(const int* __restrict m, int w, int t) {
  int any = 0;
  for (int x = 0; x < w; ++x) any |= m[x] > t;
  return any != 0;
}

// The suppression is made block by block, and only where it can matter: in the blocks holding a
// pixel above the high threshold (the hysteresis' seeds), and in those the hysteresis reaches
// from them. Elsewhere (most of a frame at a second look's low thresholds, where noise makes
// candidates of a tenth of the pixels) the marks stay kUnsuppressed. The edges are the same.
constexpr int kBlockCols = 64, kBlockRows = 32;
constexpr uchar kUnsuppressed = 3;

// Marks for the block rows [b0, b1): each block with a seed suppressed, the others left
// kUnsuppressed (out->seededBlocks their flags); the seeds pushed on `seeds`.
void suppressSeededBlocks(int lowSq, int highSq, int b0, int b1, EdgeMap* out,
                          std::vector<cv::Point>* seeds) {
  const int w = out->dx.cols, h = out->dx.rows;
  const int across = (w + kBlockCols - 1) / kBlockCols;
  for (int by = b0; by < b1; ++by) {
    const int y0 = by * kBlockRows, y1 = std::min(h, y0 + kBlockRows);
    uchar* seeded = &out->seededBlocks[static_cast<size_t>(by) * across];
    std::fill(seeded, seeded + across, 0);
    for (int y = y0; y < y1; ++y) {
      const int* m = out->magnitude.ptr<int>(y + 1) + 1;
      for (int bx = 0; bx < across; ++bx) {
        if (seeded[bx]) continue;
        const int x0 = bx * kBlockCols;
        seeded[bx] = anyAbove(m + x0, std::min(w, x0 + kBlockCols) - x0, highSq);
      }
    }
    // Runs of blocks alike, one call a row each.
    for (int bx = 0; bx < across;) {
      int end = bx + 1;
      while (end < across && seeded[end] == seeded[bx]) ++end;
      const int x0 = bx * kBlockCols, x1 = std::min(w, end * kBlockCols);
      if (seeded[bx]) {
        suppressSpan(lowSq, highSq, x0, x1, y0, y1, out, seeds);
      } else {
        for (int y = y0; y < y1; ++y)
          std::memset(out->edges.ptr<uchar>(y) + x0, kUnsuppressed, x1 - x0);
      }
      bx = end;
    }
  }
}

// Canny's hysteresis: every candidate (1) 8-connected to an edge (2) becomes one, from the
// seeds on `stack` (emptied), suppressing each block it reaches that is not yet. Which
// candidates end up edges does not depend on the seeds' order.
void followEdges(int lowSq, int highSq, std::vector<cv::Point>* stack, EdgeMap* out) {
  cv::Mat* marks = &out->edges;
  const int w = marks->cols, h = marks->rows;
  const auto visit = [&](uchar* row, int nx, int ny) {
    if (row[nx] == kUnsuppressed) {
      // A block without a seed of its own: none of its marks is an edge yet.
      const int bx = nx / kBlockCols, by = ny / kBlockRows;
      suppressSpan(lowSq, highSq, bx * kBlockCols, std::min(w, (bx + 1) * kBlockCols),
                   by * kBlockRows, std::min(h, (by + 1) * kBlockRows), out, nullptr);
    }
    if (row[nx] != 1) return;
    row[nx] = 2;
    stack->emplace_back(nx, ny);
  };
  while (!stack->empty()) {
    const cv::Point p = stack->back();
    stack->pop_back();
    if (p.x > 0 && p.y > 0 && p.x < w - 1 && p.y < h - 1) {  // all eight neighbours exist
      for (int ny = p.y - 1; ny <= p.y + 1; ++ny) {
        uchar* row = marks->ptr<uchar>(ny);
        visit(row, p.x - 1, ny);
        visit(row, p.x, ny);
        visit(row, p.x + 1, ny);
      }
      continue;
    }
    for (int ny = std::max(0, p.y - 1); ny <= std::min(h - 1, p.y + 1); ++ny) {
      uchar* row = marks->ptr<uchar>(ny);
      for (int nx = std::max(0, p.x - 1); nx <= std::min(w - 1, p.x + 1); ++nx) visit(row, nx, ny);
    }
  }
}

// Marks of rows [y0, y1) made 255 for an edge (2), 0 for the rest.
DOCKRING_VECTOR_CLONES void finishMarks(int y0, int y1, cv::Mat* marks) {
  // The width read once: a store through uchar* may alias marks->cols, which would otherwise be
  // reloaded on every pixel and keep the loop from vectorising.
  const int w = marks->cols;
  for (int y = y0; y < y1; ++y) {
    uchar* row = marks->ptr<uchar>(y);
    for (int x = 0; x < w; ++x) row[x] = static_cast<uchar>(-(row[x] == 2));
  }
}

// Canny's last two steps on the derivatives in `out` (dx, dy): a pixel whose squared L2
// magnitude exceeds low^2 and is a maximum across the edge is a candidate; candidates
// 8-connected to one above high^2 become edges (255). The seeded blocks are suppressed in
// out->stripes bands of block rows; the hysteresis, which crosses them, runs on the calling
// thread. out->magnitude holds their squared magnitude, as detectEdges leaves it.
void cannyFromDerivatives(double low, double high, EdgeMap* out) {
  const int h = out->dx.rows, w = out->dx.cols;
  // Squared magnitudes are integers: v > t^2 exactly when v > floor(t^2).
  const int lowSq = static_cast<int>(std::min(std::floor(low * low), 2147483647.0));
  const int highSq = static_cast<int>(std::min(std::floor(high * high), 2147483647.0));
  // Marks: 0 no edge, 1 candidate, 2 edge, kUnsuppressed. Written into out->edges, made 0/255
  // at the end.
  const int stripes = out->stripes;
  if (static_cast<int>(out->stripeSeeds.size()) < stripes) out->stripeSeeds.resize(stripes);
  const int down = (h + kBlockRows - 1) / kBlockRows;
  out->seededBlocks.resize(static_cast<size_t>(down) * ((w + kBlockCols - 1) / kBlockCols));
  forStripes(down, stripes, [&](int b0, int b1, int s) {
    out->stripeSeeds[s].clear();
    suppressSeededBlocks(lowSq, highSq, b0, b1, out, &out->stripeSeeds[s]);
  });
  // Each stripe's seeds are grown in place: the edges do not depend on the seeds' order, and
  // at a second look's low thresholds there are too many to copy into one stack.
  for (int s = 0; s < stripes; ++s) followEdges(lowSq, highSq, &out->stripeSeeds[s], out);
  forStripes(h, stripes, [&](int y0, int y1, int) { finishMarks(y0, y1, &out->edges); });
}

}  // namespace

void viewInto(cv::Mat* storage, cv::Size size, int type, cv::Mat* view) {
  if (storage->type() != type || storage->rows < size.height || storage->cols < size.width) {
    storage->create(std::max(storage->rows, size.height), std::max(storage->cols, size.width),
                    type);
  }
  *view = (*storage)(cv::Rect(0, 0, size.width, size.height));
}

int edgeStripes(const EdgeOptions& options, int rows) {
  const int wanted = options.stripes == 0 ? cv::getNumThreads() : options.stripes;
  return std::max(1, std::min(wanted, rows / kMinStripeRows));
}

void detectEdges(const cv::Mat& image, const EdgeOptions& options, EdgeMap* out) {
  const cv::Size size = image.size();
  const int stripes = edgeStripes(options, size.height);
  out->stripes = stripes;
  viewInto(&out->storage[0], size, CV_8UC1, &out->gray);
  viewInto(&out->storage[1], size, CV_16SC1, &out->dx);
  viewInto(&out->storage[2], size, CV_16SC1, &out->dy);
  viewInto(&out->storage[3], size, CV_8UC1, &out->edges);
  viewInto(&out->storage[4], size, CV_16UC1, &out->rowBlur);
  viewInto(&out->storage[5], {size.width + 2, size.height + 2}, CV_32SC1, &out->magnitude);
  viewInto(&out->storage[6], {size.width, stripes}, CV_32SC1, &out->columnSum);
  const cv::Mat& gray = toGray8(image, &out->gray, &out->converted);
  if (options.blurKernel > 0) {
    // Blurred straight into out->gray: an 8-bit gray input is read in place, not copied.
    // Each pass reads rows beyond its stripe, so all stripes finish one before the next.
    const BlurKernel kernel = gaussianKernel(options.blurKernel, options.blurSigma);
    const bool threeTaps = kernel.size == 3 && size.width >= 2;
    forStripes(size.height, stripes, [&](int y0, int y1, int) {
      if (threeTaps) {
        blurRows3(gray, kernel, y0, y1, &out->rowBlur);
      } else {
        blurRows(gray, kernel, y0, y1, &out->rowBlur);
      }
    });
    forStripes(size.height, stripes, [&](int y0, int y1, int s) {
      if (threeTaps) {
        blurColumns3(out->rowBlur, kernel, y0, y1, &out->gray);
      } else {
        blurColumns(out->rowBlur, kernel, y0, y1, out->columnSum.ptr<uint32_t>(s), &out->gray);
      }
    });
  } else if (&gray != &out->gray) {
    gray.copyTo(out->gray);
  }
  // The magnitude of each stripe while its derivatives are still in the cache; its border of
  // zeros, so the suppression needs no bounds checks, by memset (setTo would allocate).
  std::memset(out->magnitude.ptr<int>(0), 0, sizeof(int) * (size.width + 2));
  std::memset(out->magnitude.ptr<int>(size.height + 1), 0, sizeof(int) * (size.width + 2));
  forStripes(size.height, stripes, [&](int y0, int y1, int) {
    sobelRows(out->gray, y0, y1, &out->dx, &out->dy);
    squaredMagnitude(out->dx, out->dy, y0, y1, out);
  });
  cannyFromDerivatives(options.cannyLow, options.cannyHigh, out);
}

void rethresholdEdges(double cannyLow, double cannyHigh, EdgeMap* edges) {
  cannyFromDerivatives(cannyLow, cannyHigh, edges);
}

double medianGradientMagnitude(const EdgeMap& edges) {
  // A histogram of the truncated magnitudes: the truncated root is monotonic, so the bin where
  // the count passes half is the truncated root of the median squared magnitude.
  constexpr int kBins = 2048;  // magnitudes are below sqrt(2) * 4 * 255 < 1443
  std::array<int, kBins> count{};
  int samples = 0;
  for (int y = 0; y < edges.dx.rows; y += 4) {
    const int* m = edges.magnitude.ptr<int>(y + 1) + 1;
    for (int x = 0; x < edges.dx.cols; x += 4, ++samples) {
      ++count[std::min(static_cast<int>(std::sqrt(static_cast<double>(m[x]))), kBins - 1)];
    }
  }
  if (samples == 0) return 0.0;
  int rank = samples / 2, bin = 0;
  while (rank >= count[bin]) rank -= count[bin++];
  return bin;
}

namespace {
// The start of block i of n over `length` pixels: the last block takes the remainder, so it is
// from half a block to one and a half blocks long.
int blockStart(int i, int n, int block, int length) {
  return i == n ? length : i * block;
}
}  // namespace

int clearDenseBlocks(int block, double maxDensity, cv::Mat* edges) {
  if (edges->empty()) return 0;
  // A sliver of a block at the map's end would be "dense" with any edge crossing it.
  const int across = std::max(1, (edges->cols + block / 2) / block);
  const int down = std::max(1, (edges->rows + block / 2) / block);
  int cleared = 0;
  for (int j = 0; j < down; ++j) {
    const int y0 = blockStart(j, down, block, edges->rows);
    const int y1 = blockStart(j + 1, down, block, edges->rows);
    for (int i = 0; i < across; ++i) {
      const int x0 = blockStart(i, across, block, edges->cols);
      const cv::Rect square(x0, y0, blockStart(i + 1, across, block, edges->cols) - x0, y1 - y0);
      cv::Mat view = (*edges)(square);
      if (cv::countNonZero(view) > maxDensity * square.area()) {
        view.setTo(0);
        ++cleared;
      }
    }
  }
  return cleared;
}

}  // namespace dockring

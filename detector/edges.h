// Stage 1: Canny edges with the Sobel derivatives kept for every pixel.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace dockring {

struct EdgeOptions {
  // Gaussian pre-smoothing kernel size (odd, >= 3), or 0 for none. Suppresses sensor noise and
  // JPEG blocking that would otherwise break arcs into short pieces.
  int blurKernel = 3;
  // Gaussian sigma of the pre-smoothing; 0 derives it from the kernel size as OpenCV does,
  // 0.3 * ((k - 1) / 2 - 1) + 0.8.
  double blurSigma = 0.8;
  // Canny hysteresis thresholds on the L2 magnitude of the 3x3 Sobel derivatives
  // (a step of 1 grey level gives magnitude 4).
  double cannyLow = 60.0;
  double cannyHigh = 150.0;
  // The per-row passes (blur, Sobel, suppression) split into this many stripes of rows run on
  // OpenCV's thread pool (cv::parallel_for_); 0: one per cv::getNumThreads(), so a caller that
  // sets OpenCV to one thread (`dockring bench`) runs them on its own thread. Stripes have at
  // least 64 rows; the result is the same for any count.
  int stripes = 0;

  // Returns an empty string when the options are valid, else what is wrong.
  std::string Check() const;
};

// The edge map and the derivatives it was made from; buffers are reused between frames.
struct EdgeMap {
  cv::Mat gray;       // CV_8UC1 smoothed input
  cv::Mat dx;         // CV_16SC1 Sobel d/dx
  cv::Mat dy;         // CV_16SC1 Sobel d/dy
  cv::Mat edges;      // CV_8UC1, 255 on edge pixels
  cv::Mat converted;  // scratch: the input at 8 bits when it came deeper
  cv::Mat rowBlur;    // scratch: CV_16UC1 horizontal pass of the blur
  // CV_32SC1 squared gradient magnitude, one pixel of zeros around; kept from detectEdges for
  // rethresholdEdges, which reads it instead of computing it again.
  cv::Mat magnitude;
  cv::Mat columnSum;  // scratch: CV_32SC1, a row per stripe for the blur's vertical pass
  // scratch: each stripe's hysteresis seeds, the stack its edges grow from
  std::vector<std::vector<cv::Point>> stripeSeeds;
  int stripes = 1;  // the stripes the last detectEdges split the frame into, reused by rethreshold
  // scratch: which blocks of the frame hold a pixel above the high threshold, block rows first
  std::vector<unsigned char> seededBlocks;
  // The allocations behind gray, dx, dy, edges, rowBlur, magnitude and columnSum, which are
  // views into them: they only grow, so search windows of varying size reuse them.
  cv::Mat storage[7];
};

// Makes `*view` a `size` x `type` view into `*storage`, growing the storage only when it is
// too small or of another type.
void viewInto(cv::Mat* storage, cv::Size size, int type, cv::Mat* view);

// The stripes detectEdges splits a frame of `rows` rows into under `options`.
int edgeStripes(const EdgeOptions& options, int rows);

// Converts `image` (gray, BGR or BGRA of any depth: 16-bit by its high byte, signed and float
// stretched from their minimum to maximum) to 8-bit gray, smooths it, computes Sobel derivatives
// and Canny edges (non-maximum suppression and hysteresis on the L2 magnitude) from exactly
// those derivatives, all into `out`. The blur and Canny are our own, so that a frame of a size
// seen before allocates nothing.
void detectEdges(const cv::Mat& image, const EdgeOptions& options, EdgeMap* out);

// Canny's suppression and hysteresis again on the derivatives detectEdges left in `edges`, at
// other thresholds: a second look at the same frame without its blur and Sobel passes.
void rethresholdEdges(double cannyLow, double cannyHigh, EdgeMap* edges);

// Clears the edges (255) of `edges` in each `block` x `block` square, from the top left, where
// more than `maxDensity` of its pixels are edges: texture, which no outline fills so densely.
// The last block of each row and column takes the map's remainder: from half a block to one and
// a half blocks. Returns how many blocks were cleared.
int clearDenseBlocks(int block, double maxDensity, cv::Mat* edges);

// The median L2 gradient magnitude (truncated to an integer) of `edges`' derivatives over every
// 4th pixel of every 4th row, from the squared magnitude detectEdges left: on most frames flat
// surfaces dominate, so it measures noise and fine texture.
double medianGradientMagnitude(const EdgeMap& edges);

}  // namespace dockring

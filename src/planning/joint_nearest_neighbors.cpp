// The scan behind JointNearestNeighbors::nearest: plain code, and the same arithmetic on AVX2 (four lanes of
// doubles, two vectors a block) chosen at run time. Products and sums are separate instructions in both (no
// fused multiply-add: neither compilation enables FMA), so every lane's squared distance is the same to the bit.

#include "puma_blocks/planning/joint_nearest_neighbors.h"

#include <immintrin.h>

namespace puma_blocks::nearest_detail {

namespace {

constexpr std::size_t kStride = kDof * kBlock;  // doubles a block

#pragma GCC push_options
#pragma GCC target("avx2")
std::size_t nearestInBlocksAvx2(const double* coordinates, std::size_t blocks, const double* q) {
  // Per lane: the least squared distance so far and the block it is in (a block number is exact in a double).
  __m256d best[2] = {_mm256_set1_pd(std::numeric_limits<double>::infinity()),
                     _mm256_set1_pd(std::numeric_limits<double>::infinity())};
  __m256d from[2] = {_mm256_setzero_pd(), _mm256_setzero_pd()};
  for (std::size_t b = 0; b < blocks; ++b) {
    const double* block = coordinates + b * kStride;
    __m256d d2[2] = {_mm256_setzero_pd(), _mm256_setzero_pd()};
    for (std::size_t j = 0; j < kDof; ++j) {
      const __m256d qj = _mm256_set1_pd(q[j]);
      for (int h = 0; h < 2; ++h) {
        const __m256d diff = _mm256_sub_pd(_mm256_loadu_pd(block + j * kBlock + 4 * h), qj);
        d2[h] = _mm256_add_pd(d2[h], _mm256_mul_pd(diff, diff));
      }
    }
    const __m256d at = _mm256_set1_pd(static_cast<double>(b));
    for (int h = 0; h < 2; ++h) {
      // Strictly less: a lane keeps the earliest block of its least distance, as the plain scan does.
      const __m256d nearer = _mm256_cmp_pd(d2[h], best[h], _CMP_LT_OQ);
      best[h] = _mm256_blendv_pd(best[h], d2[h], nearer);
      from[h] = _mm256_blendv_pd(from[h], at, nearer);
    }
  }
  alignas(32) double lane_best[kBlock], lane_from[kBlock];
  _mm256_store_pd(lane_best, best[0]);
  _mm256_store_pd(lane_best + 4, best[1]);
  _mm256_store_pd(lane_from, from[0]);
  _mm256_store_pd(lane_from + 4, from[1]);
  // The least of the lanes' bests, and of the lanes holding it, the smallest element index.
  std::size_t index = 0;
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < kBlock; ++l) {
    const std::size_t i = static_cast<std::size_t>(lane_from[l]) * kBlock + l;
    if (lane_best[l] < least || (lane_best[l] == least && i < index)) {
      least = lane_best[l];
      index = i;
    }
  }
  return index;
}
#pragma GCC pop_options

}  // namespace

std::size_t nearestInBlocksPlain(const double* coordinates, std::size_t blocks, const double* q) {
  double best = std::numeric_limits<double>::infinity();
  std::size_t index = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    const double* block = coordinates + b * kStride;
    double d2[kBlock] = {};
    for (std::size_t j = 0; j < kDof; ++j)
      for (std::size_t l = 0; l < kBlock; ++l) {
        const double diff = block[j * kBlock + l] - q[j];
        d2[l] += diff * diff;
      }
    for (std::size_t l = 0; l < kBlock; ++l)
      if (d2[l] < best) {
        best = d2[l];
        index = b * kBlock + l;
      }
  }
  return index;
}

std::size_t nearestInBlocks(const double* coordinates, std::size_t blocks, const double* q) {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2 ? nearestInBlocksAvx2(coordinates, blocks, q) : nearestInBlocksPlain(coordinates, blocks, q);
}

}  // namespace puma_blocks::nearest_detail

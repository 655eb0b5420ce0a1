// The parallel LSD radix sort: per chunk digit counts, offsets summed digit-major, chunk-minor
// (which keeps the sort stable), a scatter per chunk.
#include "radix_sort.hpp"

#include "fw/base/tasks.hpp"

#include <algorithm>
#include <cstddef>

namespace fw::collision::detail {

void radixSort(std::vector<std::uint64_t>& keys, std::vector<std::uint64_t>& spare, int low, int bits, int threads) {
  constexpr std::size_t kChunk = 1 << 16;
  constexpr int kMaxDigit = 11;
  const std::size_t n = keys.size();
  if (n < 2 || bits <= 0) return;
  spare.resize(n);
  const int passes = (bits + kMaxDigit - 1) / kMaxDigit;
  const int digit = (bits + passes - 1) / passes;
  const std::size_t buckets = std::size_t{1} << digit;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  const int workers = chunks > 1 ? threads : 1;
  // counts[c * buckets + d]: keys of chunk c with digit d, then (after the sum) where they go.
  std::vector<std::size_t> counts(chunks * buckets);
  for (int pass = 0; pass < passes; ++pass) {
    const int shift = low + digit * pass;
    const std::uint64_t mask = buckets - 1;
    std::fill(counts.begin(), counts.end(), 0);
    forEachTask(chunks, workers, [&](std::size_t c) {
      std::size_t* count = &counts[c * buckets];
      for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) ++count[(keys[i] >> shift) & mask];
    });
    std::size_t sum = 0;
    for (std::size_t d = 0; d < buckets; ++d) {
      for (std::size_t c = 0; c < chunks; ++c) {
        const std::size_t here = counts[c * buckets + d];
        counts[c * buckets + d] = sum;
        sum += here;
      }
    }
    forEachTask(chunks, workers, [&](std::size_t c) {
      std::size_t* next = &counts[c * buckets];
      for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i)
        spare[next[(keys[i] >> shift) & mask]++] = keys[i];
    });
    keys.swap(spare);
  }
}

}  // namespace fw::collision::detail

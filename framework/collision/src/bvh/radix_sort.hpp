// Internal: the parallel radix sort of 64-bit keys (the Morton build's codes, the sorted pair
// lists), the same order on any thread count.
#pragma once

#include <cstdint>
#include <vector>

namespace fw::collision::detail {

/// Sorts `keys` stably by their bits [low, low + bits) (least significant digit first, digits of at
/// most 11 bits), on up to `threads` threads (fw::forEachTask; 1: the caller). Every chunk of the
/// input counts its digits, the counts are summed digit by digit in chunk order, and every chunk
/// scatters its keys, so the result is the stable order whatever the thread count. `spare` is
/// scratch (kept between calls).
void radixSort(std::vector<std::uint64_t>& keys, std::vector<std::uint64_t>& spare, int low, int bits, int threads);

}  // namespace fw::collision::detail

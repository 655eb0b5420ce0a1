// The project's one seeded random source (see fw/cases/cases.hpp, RandomSource).
#include "fw/cases/cases.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fw::cases {

std::uint64_t RandomSource::engineBits() {
  if (fromBytes_ && pos_ != SIZE_MAX) {
    // Bytes used up: continue with an engine seeded by them (rejection loops must terminate).
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint8_t b : bytes_) h = (h ^ b) * 1099511628211ull;
    engine_.seed(h);
    pos_ = SIZE_MAX;
  }
  return engine_();
}

std::uint32_t RandomSource::bits() {
  if (!fromBytes_ || pos_ == SIZE_MAX || pos_ + 4 > bytes_.size())
    return static_cast<std::uint32_t>(engineBits() >> 32);
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | bytes_[pos_++];
  return v;
}

std::uint8_t RandomSource::byte() {
  if (!fromBytes_ || pos_ == SIZE_MAX || pos_ >= bytes_.size()) return static_cast<std::uint8_t>(engineBits() >> 56);
  return bytes_[pos_++];
}

double RandomSource::unit() {
  if (resolution_ == Resolution::Bits32) return bits() / 4294967296.0;
  if (!fromBytes_ || pos_ == SIZE_MAX) return static_cast<double>(engineBits() >> 11) * 0x1.0p-53;
  const std::uint64_t hi = bits(), lo = bits();
  return static_cast<double>(((hi << 32) | lo) >> 11) * 0x1.0p-53;
}
double RandomSource::uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
int RandomSource::index(int n) { return static_cast<int>(bits() % static_cast<std::uint32_t>(n)); }
bool RandomSource::chance(double p) { return unit() < p; }
double RandomSource::normal() {
  const double u1 = std::max(unit(), 1e-300), u2 = unit();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace fw::cases

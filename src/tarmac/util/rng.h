// Small, fast, portable random number generator with a serializable state.
// Every random draw in tarmac (environments, action sampling) goes through it,
// so results depend only on seeds, never on the standard library's
// implementation or on thread scheduling.
#ifndef TARMAC_UTIL_RNG_H_
#define TARMAC_UTIL_RNG_H_

#include <array>
#include <cstdint>

namespace tarmac {

// Mixes a 64-bit value (SplitMix64 finalizer); used to derive independent
// seeds.
inline uint64_t mix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Derives a seed for stream `index` of `seed` (e.g. environment e of a batch).
inline uint64_t derive_seed(uint64_t seed, uint64_t index) {
  return mix64(mix64(seed) ^ mix64(index + 0x632BE59BD9B4E019ULL));
}

// xoshiro256** generator.
class Rng {
 public:
  explicit Rng(uint64_t seed = 0) { this->seed(seed); }

  // Re-seeds the generator; the same seed always yields the same sequence.
  void seed(uint64_t seed) {
    uint64_t x = seed;
    for (auto& s : s_) {
      x += 0x9E3779B97F4A7C15ULL;
      s = mix64(x);
    }
  }

  // Next raw 64-bit value.
  uint64_t next() {
    const uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform double in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // Uniform integer in [0, n) for n >= 1 (Lemire's multiply-shift, negligible
  // bias for small n).
  uint32_t below(uint32_t n) {
    return static_cast<uint32_t>(((next() >> 32) * static_cast<uint64_t>(n)) >>
                                 32);
  }

  // The full state, for checkpoints.
  const std::array<uint64_t, 4>& state() const { return s_; }
  void set_state(const std::array<uint64_t, 4>& s) { s_ = s; }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::array<uint64_t, 4> s_{};
};

}  // namespace tarmac

#endif  // TARMAC_UTIL_RNG_H_

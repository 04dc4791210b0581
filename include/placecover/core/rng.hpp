#pragma once
/// @file
/// Seeded random streams. There is no global RNG: each randomized step derives its own stream from
/// (seed, stream ids...), so results do not depend on thread count or scheduling.

#include <cstdint>
#include <initializer_list>

namespace placecover {

/// SplitMix64 finaliser: a bijective 64-bit mixer.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27U)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31U);
}

/// Derives a stream seed from a base seed and a list of stream ids (placement index, guard, ...).
constexpr std::uint64_t deriveSeed(std::uint64_t seed, std::initializer_list<std::uint64_t> ids) {
  std::uint64_t h = mix64(seed);
  for (std::uint64_t id : ids) {
    h = mix64(h ^ mix64(id + 0x632be59bd9b4e019ULL));
  }
  return h;
}

/// Small, fast, portable generator (xoshiro256**). Same seed gives the same sequence on every
/// platform and standard library, unlike std distributions.
class Rng {
 public:
  /// Seeds the four state words from @p seed via SplitMix64.
  explicit Rng(std::uint64_t seed = 0);

  /// Next 64 random bits.
  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n); n must be > 0.
  std::uint64_t below(std::uint64_t n);
  /// Standard normal (Box-Muller, no cached second value: stateless apart from the stream).
  double normal();

 private:
  std::uint64_t s_[4];
};

}  // namespace placecover

#pragma once
// Random numbers of one ensemble member, keyed on (seed, member, stream) only: member i
// draws the same numbers whether it runs alone, on any thread, rank or shard.
//
//   key    = SplitMix64(SplitMix64(SplitMix64(seed) ^ member) ^ stream)
//   engine = std::mt19937_64 seeded with key (its output sequence is fixed by the standard)
//   U(0,1) = (engine() >> 11) * 2^-53 + 2^-54     (53 bits, never 0 or 1)
//   N(0,1) = Box-Muller on two such uniforms (written out here: std::normal_distribution's
//            algorithm is not fixed by the standard, so libraries differ)
// Streams separate the plant draws from the sea realisation of the same member (and from its
// bootstrap weights, bootstrap.h).
#include <cstdint>
#include <random>

namespace smc::ensemble {

enum class Stream : std::uint64_t { kPlant = 1, kSea = 2, kCommand = 3, kBootstrap = 4 };

// Steele, Lea, Flood (2014) SplitMix64 finaliser: a bijection with full avalanche.
constexpr std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

constexpr std::uint64_t MemberKey(std::uint64_t seed, std::uint64_t member, Stream stream) {
  return SplitMix64(SplitMix64(SplitMix64(seed) ^ member) ^ static_cast<std::uint64_t>(stream));
}

class MemberStream {
 public:
  MemberStream(std::uint64_t seed, std::uint64_t member, Stream stream)
      : engine_(MemberKey(seed, member, stream)) {}
  double Uniform01();   // open interval (0, 1)
  double Normal();      // standard normal
  std::uint64_t Bits() { return engine_(); }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace smc::ensemble

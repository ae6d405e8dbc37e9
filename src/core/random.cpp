#include "core/random.hpp"

namespace tfsph {

namespace {
constexpr std::uint32_t kMul0 = 0xD2511F53u, kMul1 = 0xCD9E8D57u;
constexpr std::uint32_t kWeyl0 = 0x9E3779B9u, kWeyl1 = 0xBB67AE85u;

inline void mulhilo(std::uint32_t a, std::uint32_t b, std::uint32_t& hi, std::uint32_t& lo) {
  std::uint64_t p = static_cast<std::uint64_t>(a) * b;
  hi = static_cast<std::uint32_t>(p >> 32);
  lo = static_cast<std::uint32_t>(p);
}
}  // namespace

std::array<std::uint32_t, 4> philox4x32_10(std::array<std::uint32_t, 4> c, std::array<std::uint32_t, 2> k) {
  for (int round = 0; round < 10; ++round) {
    std::uint32_t hi0, lo0, hi1, lo1;
    mulhilo(kMul0, c[0], hi0, lo0);
    mulhilo(kMul1, c[2], hi1, lo1);
    c = {hi1 ^ c[1] ^ k[0], lo1, hi0 ^ c[3] ^ k[1], lo0};
    k[0] += kWeyl0;
    k[1] += kWeyl1;
  }
  return c;
}

std::array<std::uint32_t, 4> CounterRandom::bits(std::uint64_t id, std::uint64_t step, RandomStream stream,
                                                 std::uint32_t draw) const {
  // Counter: 32 bits of id low, id high, step low, and (step high ^ stream<<24 ^ draw) would
  // collide; instead fold the stream and draw into the key, which Philox mixes fully.
  std::array<std::uint32_t, 4> counter = {static_cast<std::uint32_t>(id), static_cast<std::uint32_t>(id >> 32),
                                          static_cast<std::uint32_t>(step), static_cast<std::uint32_t>(step >> 32)};
  std::array<std::uint32_t, 2> key = {static_cast<std::uint32_t>(seed_) ^ (static_cast<std::uint32_t>(stream) * 0x85EBCA6Bu),
                                      static_cast<std::uint32_t>(seed_ >> 32) ^ (draw * 0xC2B2AE35u + 0x27D4EB2Fu)};
  return philox4x32_10(counter, key);
}

double CounterRandom::uniform(std::uint64_t id, std::uint64_t step, RandomStream stream, std::uint32_t draw) const {
  auto w = bits(id, step, stream, draw);
  std::uint64_t r = (static_cast<std::uint64_t>(w[0]) << 21) ^ (w[1] >> 11);  // 53 bits
  return static_cast<double>(r & ((1ull << 53) - 1)) * (1.0 / 9007199254740992.0);
}

}  // namespace tfsph

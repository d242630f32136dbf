#include "og/core/rand_num.h"

#include <atomic>

#include "og/core/error.h"

namespace og {
namespace {
std::atomic<std::uint64_t> g_seed{20260101};
std::atomic<std::uint64_t> g_counter{0};
// Generators made after ResetRandomStreams count from here: far from the program's global ones
// (counted from 0 at start-up), so the two never share a stream.
constexpr std::uint64_t kAfterReset = std::uint64_t(1) << 40;
std::atomic<std::uint64_t> g_generation{1};
}  // namespace

void SetRandomSeed(std::uint64_t seed) {
  g_seed = seed;
  ++g_generation;
}

void ResetRandomStreams() { g_counter = kAfterReset; }
std::uint64_t RandomSeed() { return g_seed; }

// Each generator gets its own stream, derived from the global seed and its creation order,
// so a run is repeatable and two generators do not repeat each other.
RandNum::RandNum() : index_(++g_counter) { Restart(); }

void RandNum::Restart() {
  engine_.seed(g_seed.load() * 6364136223846793005ULL + index_ * 1442695040888963407ULL);
  generation_ = g_generation;
}

void RandNum::Seed(std::uint64_t seed) {
  engine_.seed(seed);
  own_seed_ = true;
}

RandNum::RandNum(Real min, Real max) : RandNum() { Def(min, max); }

void RandNum::Def(Real min, Real max) {
  if (!std::isfinite(min) || !std::isfinite(max)) throw Error("RandNum::Def: the bounds must be finite");
  min_ = min;
  max_ = max;
}

Real RandNum::operator()() {
  if (!own_seed_ && generation_ != g_generation) Restart();
  const Real unit = static_cast<Real>(engine_() >> 11) * 0x1.0p-53;  // [0, 1)
  return min_ + (max_ - min_) * unit;
}

}  // namespace og

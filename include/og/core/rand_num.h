/// RandNum: uniformly distributed random numbers in [min, max), reproducible from a seed.
#pragma once
#include <cstdint>
#include <random>

#include "og/core/real.h"

namespace og {

// The seed of all random numbers (og render --seed N sets it). Every RandNum starts its sequence
// anew after this call — also the global ones of a scene, made before the seed was known — so a
// run, or a restarted scene, is repeatable.
void SetRandomSeed(std::uint64_t seed);
std::uint64_t RandomSeed();
// Generators made after this call get the streams that generators made after the previous call
// got, in the same order: the scene runner calls it before Init, so that the generators a scene
// makes in Init repeat themselves when the scene runs again in the same program. Generators
// still alive from before may then share a stream with new ones; global ones never do.
void ResetRandomStreams();

class RandNum {
 public:
  RandNum();  // [-1, 1), as the handbook's rnd( )
  RandNum(Real min, Real max);
  void Def(Real min, Real max);
  void Seed(std::uint64_t seed);
  Real operator()();
  Real Min() const { return min_; }
  Real Max() const { return max_; }

 private:
  void Restart();
  std::mt19937_64 engine_;
  std::uint64_t index_ = 0;       // creation order: its own stream
  std::uint64_t generation_ = 0;  // the SetRandomSeed call its stream belongs to
  bool own_seed_ = false;
  Real min_ = -1, max_ = 1;
};

}  // namespace og

// ResetRandomStreams: generators made after it repeat the ones made after the previous call.
#include <gtest/gtest.h>

#include "og/core/rand_num.h"

namespace og {
namespace {

TEST(RandNum, GeneratorsMadeAfterAResetRepeatTheirStreams) {
  auto run = [] {
    ResetRandomStreams();
    RandNum a(0, 1), b(0, 1);
    return std::vector<Real>{a(), a(), b(), b()};
  };
  SetRandomSeed(5);
  const std::vector<Real> first = run();
  EXPECT_EQ(run(), first) << "the same seed and order: the same numbers";
  EXPECT_NE(first[0], first[2]) << "two generators of one run differ";
  SetRandomSeed(6);
  EXPECT_NE(run(), first);
  SetRandomSeed(20260101);
}

}  // namespace
}  // namespace og

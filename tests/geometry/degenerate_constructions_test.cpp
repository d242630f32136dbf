// Near-degenerate constructions never draw NaN or infinity: every construction class of the
// geometry layer, fed points that coincide, lie on a line or a circle or nearly so, vectors of
// zero length or parallel ones, and scalars that are zero, tiny or negative, either refuses them
// with og::Error or draws finite numbers only. Fixed seeds; a failure prints the numbers.
#include <gtest/gtest.h>

#include <cstdlib>

#include "constructions.h"
#include "finite_frame.h"
#include "og/core/error.h"
#include "og/draw/frame.h"

namespace og {
namespace {

// Seeds a construction; OG_PROPERTY_SEEDS asks for more in a long run.
int SeedCount() {
  const char* n = std::getenv("OG_PROPERTY_SEEDS");
  return n && std::atoi(n) > 0 ? std::atoi(n) : 200;
}

// A frame with the view a scene's Projection::Def would give it.
Frame ViewFrame(bool is3d) {
  Frame frame;
  frame.view.kind = is3d ? View::ThreeD : View::TwoD;
  frame.view.window = {-12, 12, -10, 10};
  return frame;
}

class DegenerateConstructions : public ::testing::TestWithParam<int> {};

TEST_P(DegenerateConstructions, DrawOnlyFiniteNumbersOrRefuse) {
  const test::Construction construction = test::AllConstructions()[static_cast<std::size_t>(GetParam())];
  int drawn = 0, refused = 0;
  for (int seed = 1; seed <= SeedCount(); ++seed) {
    test::SeededNumbers numbers(static_cast<std::uint64_t>(seed) * 1000003u + static_cast<std::uint64_t>(GetParam()));
    Frame frame = ViewFrame(construction.is3d);
    {
      ScopedFrame scope(frame);
      try {
        construction.build(numbers);
      } catch (const Error&) {
        ++refused;
      } catch (const std::exception& e) {
        ADD_FAILURE() << construction.name << ", seed " << seed << ": threw " << e.what() << " (not og::Error) for "
                      << numbers.Log();
      }
    }
    drawn += !frame.items.empty();
    const std::string where = test::FirstNonFinite(frame);
    ASSERT_EQ(where, "") << construction.name << ", seed " << seed << ": a non-finite number in " << where
                         << " for the numbers " << numbers.Log();
  }
  // The degenerate numbers must not make every attempt fail: the constructions draw too.
  EXPECT_GT(drawn, SeedCount() / 20) << construction.name << ": drawn " << drawn << ", refused " << refused;
}

INSTANTIATE_TEST_SUITE_P(EveryClass, DegenerateConstructions,
                         ::testing::Range(0, static_cast<int>(test::AllConstructions().size())),
                         [](const ::testing::TestParamInfo<int>& info) {
                           std::string name = test::AllConstructions()[static_cast<std::size_t>(info.param)].name;
                           std::string id;
                           for (char c : name) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return std::to_string(info.param) + "_" + id.substr(0, 40);
                         });

}  // namespace
}  // namespace og

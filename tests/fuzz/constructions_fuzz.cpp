// The geometric constructions fed any numbers — NaN, infinities, the ends of the doubles as well
// as coincident, collinear and concyclic points (tests/geometry/constructions.h: circles through
// three points, conics through five, spline knots and weights, solids, kinematics, …). A
// construction refuses its numbers with og::Error or draws finite numbers only.
#include <fuzzer/FuzzedDataProvider.h>

#include "constructions.h"
#include "fuzz_tools.h"
#include "og/core/error.h"

namespace {

// The fuzzer's bytes as the choices of og::test::Numbers.
class FuzzNumbers : public og::test::Numbers {
 public:
  explicit FuzzNumbers(FuzzedDataProvider& in) : Numbers(true), in_(in) {}

 protected:
  std::uint32_t Pick(std::uint32_t n) override { return in_.ConsumeIntegralInRange<std::uint32_t>(0, n - 1); }
  og::Real Uniform() override { return in_.ConsumeProbability<og::Real>(); }
  og::Real Raw() override {
    std::uint64_t bits = in_.ConsumeIntegral<std::uint64_t>();
    og::Real r;
    std::memcpy(&r, &bits, sizeof r);
    return r;
  }

 private:
  FuzzedDataProvider& in_;
};

const std::vector<og::test::Construction>& All() {
  static const std::vector<og::test::Construction> all = og::test::AllConstructions();
  return all;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const og::test::Construction& construction = All()[data[0] % All().size()];
  FuzzedDataProvider in(data + 1, size - 1);
  FuzzNumbers numbers(in);
  og::Frame frame;
  frame.view.kind = construction.is3d ? og::View::ThreeD : og::View::TwoD;
  {
    og::ScopedFrame scope(frame);
    try {
      construction.build(numbers);
    } catch (const og::Error&) {
    }
  }
  // A finding names the numbers the construction was given.
  if (const std::string where = og::test::FirstNonFinite(frame); !where.empty()) {
    std::fprintf(stderr, "%s: a non-finite number in the frame: %s; the numbers: %s\n", construction.name,
                 where.c_str(), numbers.Log().c_str());
    std::abort();
  }
  return 0;
}

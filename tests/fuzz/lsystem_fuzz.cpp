// L-system grammars: an atom, a turn angle and rules, produced and drawn by the canvas's turtle.
#include <fuzzer/FuzzedDataProvider.h>

#include <array>

#include "fuzz_tools.h"
#include "og/canvas/canvas.h"
#include "og/canvas/l_system.h"
#include "og/core/error.h"

namespace {

// The length of the produced string, without producing it: symbol counts generation by generation.
double ProducedLength(const std::string& atom, const std::array<std::string, 256>& rules, const std::array<bool, 256>& has,
                      int generations) {
  std::array<double, 256> count{};
  for (unsigned char c : atom) ++count[c];
  for (int g = 0; g < generations; ++g) {
    std::array<double, 256> next{};
    for (int c = 0; c < 256; ++c) {
      if (count[c] == 0) continue;
      if (!has[c]) {
        next[c] += count[c];
        continue;
      }
      for (unsigned char r : rules[c]) next[r] += count[c];
    }
    count = next;
  }
  double n = 0;
  for (double c : count) n += c;
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const std::string atom = in.ConsumeRandomLengthString(32);
  const double angle = in.ConsumeFloatingPoint<double>();
  const int generations = in.ConsumeIntegralInRange(0, 8);
  std::array<std::string, 256> rules;
  std::array<bool, 256> has{};
  try {
    og::LSystem system(atom, angle);
    for (int r = in.ConsumeIntegralInRange(0, 4); r > 0; --r) {
      const char symbol = in.ConsumeIntegral<char>();
      const std::string replacement = in.ConsumeRandomLengthString(24);
      system.AddRule(symbol, replacement);
      rules[static_cast<unsigned char>(symbol)] = replacement;
      has[static_cast<unsigned char>(symbol)] = true;
    }
    // Millions of segments are the grammar's right, but they take the fuzzer's time.
    if (ProducedLength(atom, rules, has, generations) > 200000) return 0;
    system.Produce(generations);
    og::Frame frame;
    og::ScopedFrame scope(frame);
    og::Canvas canvas(640, 480);
    canvas.setWindow(-10, 10, -10, 10);
    canvas.setViewport(0, 640, 0, 480);
    og::TurtleOptions options;
    options.step = in.ConsumeFloatingPointInRange<double>(-100, 100);
    options.angle_jitter = in.ConsumeFloatingPointInRange<double>(0, 30);
    options.length_jitter = in.ConsumeFloatingPointInRange<double>(0, 1);
    options.taper = in.ConsumeFloatingPointInRange<double>(0, 1);
    og::RandNum random;
    system.Draw(canvas, generations, options, &random);
    og::fuzz::RequireFinite(frame, "an L-system");
  } catch (const og::Error&) {
  }
  return 0;
}

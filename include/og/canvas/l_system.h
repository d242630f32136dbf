/// LSystem: an atom, production rules and a turn angle; the produced string drives a turtle on a
/// Canvas: F forward drawing, f forward moving, + turn right, - turn left, [ push, ] pop.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "og/canvas/canvas.h"
#include "og/core/rand_num.h"

namespace og {
/// How the turtle draws an L-system: step, jitter of turns and lengths.
struct TurtleOptions {
  Real step = 1;            // length of F
  Real angle_jitter = 0;    // each turn varies by up to ± this many degrees (random trees)
  Real length_jitter = 0;   // each F varies by up to ± this fraction of its length
  Real width = 2;           // line weight at the root (reference pixels)
  Real taper = 1;           // the weight is multiplied by this at each '[' (tapering trees)
  Real min_width = 0.5;
};

class LSystem {
 public:
  LSystem(std::string atom, Real angle);
  // Replaces every `symbol` by `replacement` in each generation (one rule a symbol).
  LSystem& AddRule(char symbol, std::string replacement);
  // The string after `generations` productions. Throws og::Error for unbalanced brackets,
  // symbols that are neither turtle commands nor have a rule, or a string beyond 50 million symbols.
  std::string Produce(int generations) const;
  // Draws the produced string with the canvas's turtle from its CP and CD.
  void Draw(Canvas& canvas, int generations, const TurtleOptions& options = {}, RandNum* random = nullptr) const;
  // The end points of the lines Draw would draw from `start` in the direction `angle` (degrees),
  // in world coordinates and unclipped: with Extent( ) the window that holds the whole plant (the
  // lecture's automatic window). A random plant gives the same points as its Draw when `random`
  // restarts from the same seed.
  std::vector<P2d> Points(const P2d& start, Real angle, int generations, const TurtleOptions& options = {},
                          RandNum* random = nullptr) const;
  Real Angle() const { return angle_; }

 private:
  void Check(const std::string& text, const char* what) const;
  // Walks the turtle over the produced string: step(from, to, visible, width) for every F and f,
  // and once more where it stops; returns its direction there.
  template <class Step>
  Real Walk(P2d cp, Real cd, int generations, const TurtleOptions& o, RandNum* random, Step&& step) const;
  std::string atom_;
  Real angle_;
  std::map<char, std::string> rules_;
};

}  // namespace og

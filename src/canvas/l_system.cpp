#include "og/canvas/l_system.h"

#include <cmath>
#include <cstring>
#include <stack>

#include "og/core/error.h"

namespace og {

namespace {
constexpr std::size_t kMaxLength = 50'000'000;
bool IsCommand(char c) { return std::strchr("Ff+-[]", c) != nullptr; }
}  // namespace

LSystem::LSystem(std::string atom, Real angle) : atom_(std::move(atom)), angle_(angle) {
  if (atom_.empty()) throw Error("LSystem: the atom is empty");
}

LSystem& LSystem::AddRule(char symbol, std::string replacement) {
  if (symbol == '[' || symbol == ']' || symbol == '+' || symbol == '-')
    throw Error(std::string("LSystem::AddRule: '") + symbol + "' is a turtle command and cannot be replaced");
  rules_[symbol] = std::move(replacement);
  return *this;
}

void LSystem::Check(const std::string& text, const char* what) const {
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (!IsCommand(c) && !rules_.count(c))
      throw Error(std::string("LSystem: unknown symbol '") + c + "' in the " + what + " (at " + std::to_string(i) +
                  "; use F f + - [ ] or give it a rule)");
    depth += c == '[' ? 1 : c == ']' ? -1 : 0;
    if (depth < 0) throw Error(std::string("LSystem: ']' without '[' in the ") + what);
  }
  if (depth != 0) throw Error(std::string("LSystem: unbalanced brackets in the ") + what + " (" + std::to_string(depth) + " '[' not closed)");
}

std::string LSystem::Produce(int generations) const {
  if (generations < 0) throw Error("LSystem::Produce: the number of generations must not be negative");
  Check(atom_, "atom");
  for (const auto& [symbol, replacement] : rules_) Check(replacement, (std::string("rule for '") + symbol + "'").c_str());
  // Count the symbols generation by generation first, so that an explosive system is refused
  // before any memory is spent on it.
  std::map<char, long double> count;
  for (char c : atom_) count[c] += 1;
  for (int g = 0; g < generations; ++g) {
    std::map<char, long double> next;
    long double length = 0;
    for (const auto& [c, n] : count) {
      const auto rule = rules_.find(c);
      for (char d : rule == rules_.end() ? std::string(1, c) : rule->second) next[d] += n;
    }
    for (const auto& [c, n] : next) length += n;
    if (length > kMaxLength)
      throw Error("LSystem::Produce: generation " + std::to_string(g + 1) + " would have more than 50 million symbols");
    count = std::move(next);
  }
  std::string current = atom_;
  for (int g = 0; g < generations; ++g) {
    std::string next;
    next.reserve(current.size() * 4);
    for (char c : current) {
      const auto rule = rules_.find(c);
      if (rule == rules_.end()) {
        next += c;
      } else {
        next += rule->second;
      }
    }
    current = std::move(next);
  }
  return current;
}

template <class Step>
Real LSystem::Walk(P2d cp, Real cd, int generations, const TurtleOptions& o, RandNum* random, Step&& step) const {
  const std::string text = Produce(generations);
  struct State {
    P2d cp;
    Real cd, width;
  };
  std::stack<State> saved;
  Real width = o.width;
  auto jitter = [&](Real amount) { return random && amount != 0 ? amount * (*random)() : 0.0; };
  for (char c : text) {
    switch (c) {
      case 'F':
      case 'f': {
        const Real dist = o.step * (1 + jitter(o.length_jitter));
        const P2d next(cp.x + dist * std::cos(Arc(cd)), cp.y + dist * std::sin(Arc(cd)));
        step(cp, next, c == 'F', width);
        cp = next;
        break;
      }
      case '+': cd -= angle_ + jitter(o.angle_jitter); break;  // right
      case '-': cd += angle_ + jitter(o.angle_jitter); break;  // left
      case '[':
        saved.push({cp, cd, width});
        width = std::max(o.min_width, width * o.taper);
        break;
      case ']':
        cp = saved.top().cp;
        cd = saved.top().cd;
        width = saved.top().width;
        saved.pop();
        break;
      default: break;  // variables only steer the production
    }
  }
  step(cp, cp, false, width);  // where the turtle stops
  return cd;
}

void LSystem::Draw(Canvas& canvas, int generations, const TurtleOptions& o, RandNum* random) const {
  auto step = [&](const P2d& from, const P2d& to, bool visible, Real width) {
    if (!(canvas.getCP() == from)) canvas.moveTo(from);
    canvas.setLineWidth(width);
    if (visible) {
      canvas.lineTo(to);
    } else {
      canvas.moveTo(to);
    }
  };
  const Real cd_end = Walk(canvas.getCP(), canvas.getCD(), generations, o, random, step);
  canvas.turnTo(cd_end);
}

std::vector<P2d> LSystem::Points(const P2d& start, Real angle, int generations, const TurtleOptions& o,
                                 RandNum* random) const {
  std::vector<P2d> points;
  Walk(start, angle, generations, o, random, [&](const P2d& from, const P2d& to, bool visible, Real) {
    if (visible) {
      points.push_back(from);
      points.push_back(to);
    }
  });
  return points;
}

}  // namespace og

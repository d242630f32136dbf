// Numbers for constructions that test their own limits: points that coincide, lie on one line,
// on one circle or nearly so, vectors of zero or tiny length, parallel to earlier ones, scalars
// that are zero, tiny, negative or far out. Two sources: a seeded generator (the property test)
// and the bytes of a fuzzer; both keep a log of what they gave, for the failure message.
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "og/core/p2d.h"
#include "og/core/p3d.h"

namespace og::test {

class Numbers {
 public:
  virtual ~Numbers() = default;

  // A length, coefficient or angle: ordinary, zero, tiny, negative, or far out.
  Real Scalar() {
    Real r = 0;
    switch (Pick(8)) {
      case 0: r = 0; break;
      case 1: r = Sign(), r *= std::pow(10.0, -300 + 291 * Uniform()); break;  // 1e-300 … 1e-9
      case 2: r = Sign(), r *= std::pow(10.0, 3 + (far_ ? 300 : 5) * Uniform()); break;
      case 3: r = std::round(20 * Uniform() - 10); break;  // whole numbers: equal values are likely
      case 4: r = far_ ? Raw() : 20 * Uniform() - 10; break;
      default: r = 20 * Uniform() - 10; break;
    }
    Log(r);
    return r;
  }
  // A length, radius or size: mostly positive, sometimes zero, tiny, huge or negative.
  Real Length() {
    Real r = 0;
    switch (Pick(10)) {
      case 0: r = 0; break;
      case 1: r = std::pow(10.0, -300 + 291 * Uniform()); break;
      case 2: r = std::pow(10.0, 3 + (far_ ? 300 : 5) * Uniform()); break;
      case 3: r = -10 * Uniform(); break;
      case 4: r = far_ ? Raw() : 10 * Uniform(); break;
      default: r = 0.1 + 10 * Uniform(); break;
    }
    Log(r);
    return r;
  }
  // A parameter near [a, b]: inside mostly, at its ends, or just outside.
  Real Parameter(Real a, Real b) {
    Real r = a;
    switch (Pick(6)) {
      case 0: r = a; break;
      case 1: r = b; break;
      case 2: r = a - (b - a) * Uniform(); break;
      default: r = a + (b - a) * Uniform(); break;
    }
    Log(r);
    return r;
  }
  // A positive count in [lo, hi].
  int Count(int lo, int hi) {
    const int n = lo + static_cast<int>(Pick(static_cast<std::uint32_t>(hi - lo + 1)));
    log_ << n << ' ';
    return n;
  }

  P2d Point2() {
    P2d p = Fresh2();
    const auto k = static_cast<std::uint32_t>(points2_.size());
    switch (k ? Pick(9) : 8) {
      case 0: p = points2_[Pick(k)]; break;                                    // coincident
      case 1: {  // nearly coincident
        p = points2_[Pick(k)];
        const Real tiny = Tiny();
        p += tiny * Direction2();
        break;
      }
      case 2: p = Collinear2(k); break;
      case 3: {
        p = Collinear2(k);
        const Real tiny = Tiny();
        p += tiny * Direction2();
        break;
      }
      case 4: {  // on the circle about one earlier point through another: tangencies, concyclic points
        const P2d c = points2_[Pick(k)], q = points2_[Pick(k)];
        const Real angle = 2 * PI * Uniform(), r = c.Distance(q) * (1 + (Pick(2) ? 0 : Tiny()));
        p = P2d(c.x + r * std::cos(angle), c.y + r * std::sin(angle));
        break;
      }
      case 5: {  // parallelogram: parallels
        const P2d a = points2_[Pick(k)], b = points2_[Pick(k)], c = points2_[Pick(k)];
        p = a + (b - c);
        break;
      }
      default: break;
    }
    points2_.push_back(p);
    log_ << "(" << p.x << ", " << p.y << ") ";
    return p;
  }
  V2d Vector2() {
    const Real length = Scalar();
    V2d v = length * Direction2();
    if (!vectors2_.empty() && Pick(3) == 0) {  // parallel
      const Real scale = Scalar();
      v = scale * vectors2_[Pick(static_cast<std::uint32_t>(vectors2_.size()))];
    }
    vectors2_.push_back(v);
    return v;
  }

  P3d Point3() {
    P3d p = Fresh3();
    const auto k = static_cast<std::uint32_t>(points3_.size());
    switch (k ? Pick(8) : 7) {
      case 0: p = points3_[Pick(k)]; break;
      case 1: {
        p = points3_[Pick(k)];
        const Real tiny = Tiny();
        p += tiny * Direction3();
        break;
      }
      case 2: p = Collinear3(k); break;
      case 3: {
        p = Collinear3(k);
        const Real tiny = Tiny();
        p += tiny * Direction3();
        break;
      }
      case 4: {  // in the plane of three earlier points: coplanar
        const P3d a = points3_[Pick(k)], b = points3_[Pick(k)], c = points3_[Pick(k)];
        const Real s = 2 * Uniform() - 1, t = 2 * Uniform() - 1;
        p = a + s * (b - a) + t * (c - a);
        break;
      }
      default: break;
    }
    points3_.push_back(p);
    log_ << "(" << p.x << ", " << p.y << ", " << p.z << ") ";
    return p;
  }
  V3d Vector3() {
    const Real length = Scalar();
    V3d v = length * Direction3();
    if (!vectors3_.empty() && Pick(3) == 0) {  // parallel
      const Real scale = Scalar();
      v = scale * vectors3_[Pick(static_cast<std::uint32_t>(vectors3_.size()))];
    }
    vectors3_.push_back(v);
    return v;
  }

  std::string Log() const { return log_.str(); }

 protected:
  // Far out: also numbers near the ends of the doubles, infinities and NaN (the fuzzer's).
  explicit Numbers(bool far) : far_(far) { log_.precision(17); }
  virtual std::uint32_t Pick(std::uint32_t n) = 0;  // 0 … n − 1
  virtual Real Uniform() = 0;                       // in [0, 1)
  virtual Real Raw() { return 20 * Uniform() - 10; }  // any double

 private:
  Real Sign() { return Pick(2) ? 1 : -1; }
  Real Tiny() { return std::pow(10.0, -16 + 10 * Uniform()); }  // 1e-16 … 1e-6
  Real Coordinate() {
    if (far_ && Pick(6) == 0) return Raw();
    return Pick(3) == 0 ? std::round(20 * Uniform() - 10) : 20 * Uniform() - 10;
  }
  // Braces: the coordinates are drawn in order (function arguments are not), so that every compiler
  // turns the same fuzzer bytes into the same numbers and a finding replays in the main build.
  P2d Fresh2() { return P2d{Coordinate(), Coordinate()}; }
  P3d Fresh3() { return P3d{Coordinate(), Coordinate(), Coordinate()}; }
  // On the line of two earlier points, between them or beyond.
  P2d Collinear2(std::uint32_t k) {
    const P2d a = points2_[Pick(k)], b = points2_[Pick(k)];
    return Between(a, b, 4 * Uniform() - 1.5);
  }
  P3d Collinear3(std::uint32_t k) {
    const P3d a = points3_[Pick(k)], b = points3_[Pick(k)];
    return Between(a, b, 4 * Uniform() - 1.5);
  }
  V2d Direction2() {
    const Real a = 2 * PI * Uniform();
    return V2d(std::cos(a), std::sin(a));
  }
  V3d Direction3() {
    const Real z = 2 * Uniform() - 1, a = 2 * PI * Uniform(), r = std::sqrt(std::max(0.0, 1 - z * z));
    return V3d(r * std::cos(a), r * std::sin(a), z);
  }
  template <class P>
  static P Between(const P& a, const P& b, Real t) {
    return a + t * (b - a);
  }
  void Log(Real r) { log_ << r << ' '; }

  bool far_;
  std::vector<P2d> points2_;
  std::vector<P3d> points3_;
  std::vector<V2d> vectors2_;
  std::vector<V3d> vectors3_;
  std::ostringstream log_;
};

// The property test's numbers: near-degenerate, from a seed.
class SeededNumbers : public Numbers {
 public:
  explicit SeededNumbers(std::uint64_t seed) : Numbers(false), random_(seed) {}

 protected:
  std::uint32_t Pick(std::uint32_t n) override { return std::uniform_int_distribution<std::uint32_t>(0, n - 1)(random_); }
  Real Uniform() override { return std::uniform_real_distribution<Real>(0, 1)(random_); }

 private:
  std::mt19937_64 random_;
};

}  // namespace og::test

#include "homogeneous.h"

#include <algorithm>

namespace og::projective {

M3 Multiply(const M3& a, const M3& b) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

H3 Apply(const M3& m, const H3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

M3 Transposed(const M3& m) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = m[j][i];
  return r;
}

M3 Adjugate(const M3& m) {
  // Row i of the adjugate is the cross product of columns i+1 and i+2, so A·adj(A) = det · I.
  const H3 c0{m[0][0], m[1][0], m[2][0]}, c1{m[0][1], m[1][1], m[2][1]}, c2{m[0][2], m[1][2], m[2][2]};
  const H3 r0 = Cross(c1, c2), r1 = Cross(c2, c0), r2 = Cross(c0, c1);
  return {{{r0[0], r0[1], r0[2]}, {r1[0], r1[1], r1[2]}, {r2[0], r2[1], r2[2]}}};
}

Real Determinant(const M3& m) {
  return Det(H3{m[0][0], m[1][0], m[2][0]}, H3{m[0][1], m[1][1], m[2][1]}, H3{m[0][2], m[1][2], m[2][2]});
}

M3 Normalized(const M3& m) {
  Real largest = 0;
  for (const auto& row : m)
    for (Real x : row) largest = std::max(largest, std::fabs(x));
  if (!(largest > 0)) return m;
  M3 r = m;
  for (auto& row : r)
    for (Real& x : row) x /= largest;
  return r;
}

M3 FromColumns(const H3& a, const H3& b, const H3& c) {
  return {{{a[0], b[0], c[0]}, {a[1], b[1], c[1]}, {a[2], b[2], c[2]}}};
}

M2 Multiply(const M2& a, const M2& b) {
  return {{{a[0][0] * b[0][0] + a[0][1] * b[1][0], a[0][0] * b[0][1] + a[0][1] * b[1][1]},
           {a[1][0] * b[0][0] + a[1][1] * b[1][0], a[1][0] * b[0][1] + a[1][1] * b[1][1]}}};
}

H2 Apply(const M2& m, const H2& v) { return {m[0][0] * v[0] + m[0][1] * v[1], m[1][0] * v[0] + m[1][1] * v[1]}; }

M2 Adjugate(const M2& m) { return {{{m[1][1], -m[0][1]}, {-m[1][0], m[0][0]}}}; }

M2 FrameMap(const H2& a, const H2& b, const H2& c) {
  // Columns λa and μb with λa + μb = c (Cramer's rule).
  const Real d = Det(a, b);
  const Real lambda = Det(c, b) / d, mu = Det(a, c) / d;
  return {{{lambda * a[0], mu * b[0]}, {lambda * a[1], mu * b[1]}}};
}

}  // namespace og::projective

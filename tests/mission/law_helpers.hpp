// Laws, paths and independent reference solutions for the mission tests: the
// Lambert W closed form of the round law's thresholds and a high-order quadrature.
#pragma once

#include <cmath>
#include <functional>

#include "calibrate/laws/laws.hpp"
#include "mission/body.hpp"

namespace regoseis::test {

/// Principal branch W0(x) for x > 0 from its logarithm L = ln x, solving
/// w + ln w = L by Newton's method in long double (robust for huge x).
inline long double lambert_w0_from_log(long double L) {
  long double w = L > 1 ? L - std::log(L) : std::exp(L);
  for (int k = 0; k < 200; ++k) {
    const long double f = w + std::log(w) - L;
    const long double step = f / (1 + 1 / w);
    w -= step;
    if (w <= 0) w = 1e-30L;
    if (std::abs(step) < 1e-19L * std::abs(w)) break;
  }
  return w;
}

/// Round-law threshold distance in closed form: ln(v/v0) = (R ln a)/2 - ln R
/// with k = -ln(a)/2, c = ln(v0/v): k R + ln R = c, so R = W0(k e^c) / k.
inline long double round_law_threshold(long double v0, long double v, long double a) {
  const long double k = -std::log(a) / 2;
  const long double c = std::log(v0 / v);
  return lambert_w0_from_log(std::log(k) + c) / k;
}

/// Composite 5-point Gauss-Legendre quadrature of f on [a, b] in n panels.
inline long double gauss_legendre(const std::function<long double(long double)>& f, long double a,
                                  long double b, int n = 2000) {
  static const long double x[5] = {0.0L, 0.5384693101056830910363144L, -0.5384693101056830910363144L,
                                   0.9061798459386639927976269L, -0.9061798459386639927976269L};
  static const long double w[5] = {0.5688888888888888888888889L, 0.4786286704993664680412915L,
                                   0.4786286704993664680412915L, 0.2369268850561890875142640L,
                                   0.2369268850561890875142640L};
  const long double h = (b - a) / n;
  long double s = 0;
  for (int i = 0; i < n; ++i) {
    const long double m = a + (i + 0.5L) * h;
    for (int k = 0; k < 5; ++k) s += w[k] * f(m + 0.5L * h * x[k]);
  }
  return s * 0.5L * h;
}

/// The same pressure P [Pa] along the whole path.
inline mission::PathPressure constant_pressure(double p) {
  mission::PathPressure pp;
  pp.kind = mission::PathPressure::Kind::Constant;
  pp.constant_pa = p;
  return pp;
}

/// A packing law with ln a = c0 + c_v ln v + c_p ln P and an optional covariance.
inline laws::PackingLaws law_with(double c0, double c_v, double c_p) {
  laws::PackingLaws p;
  p.packing = "rcp";
  p.attenuation.coefficients = {c0, c_v, c_p};
  p.attenuation.kick_speed_m_s = {0.01, 5.0};
  p.attenuation.pressure_pa = {0.1, 5e4};
  return p;
}

}  // namespace regoseis::test

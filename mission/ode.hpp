// Adaptive Runge-Kutta integration of small ODE systems (Dormand-Prince 5(4),
// Hairer, Norsett & Wanner, "Solving ODEs I", sect. II.5) and Brent's root
// finder: the numerical tools of the mission propagation and thresholds.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

#include "common/errors.hpp"

namespace regoseis::mission {

/// Local error tolerance of the adaptive integrator: each step keeps the
/// estimated error of every component below atol + rtol |y| (the Hairer norm).
/// With the defaults, ln E along a mission path is accurate to about 1e-9
/// absolute (checked in tests against closed forms).
struct OdeTolerance {
  double rtol = 1e-11;
  double atol = 1e-11;
  int max_steps = 200000;
};

template <std::size_t N>
struct OdePoint {
  double x;
  std::array<double, N> y;
};

/// Integrates y' = f(x, y) from (x0, y0) to x1 > x0 with Dormand-Prince 5(4)
/// and step-size control. When `accepted` is given, every accepted step end
/// (x0 first, x1 last) is appended: event location brackets roots with these.
template <std::size_t N, class F>
std::array<double, N> integrate_dopri5(const F& f, double x0, std::array<double, N> y, double x1,
                                       const OdeTolerance& tol,
                                       std::vector<OdePoint<N>>* accepted = nullptr) {
  using A = std::array<double, N>;
  if (accepted) accepted->push_back({x0, y});
  if (!(x1 > x0)) return y;
  // Butcher tableau of DOPRI5 (FSAL; the 7th stage is the 5th-order solution).
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                   a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                   b6 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;

  double x = x0;
  double h = std::min((x1 - x0) / 16.0, 0.05 * std::max(std::abs(x0), 1e-3));
  A k1 = f(x, y), k2, k3, k4, k5, k6, k7, yt, yn;
  for (int step = 0; step < tol.max_steps; ++step) {
    bool last = false;
    if (x + h >= x1 || (x1 - (x + h)) < 1e-12 * std::abs(x1)) {
      h = x1 - x;
      last = true;
    }
    for (std::size_t i = 0; i < N; ++i) yt[i] = y[i] + h * a21 * k1[i];
    k2 = f(x + c2 * h, yt);
    for (std::size_t i = 0; i < N; ++i) yt[i] = y[i] + h * (a31 * k1[i] + a32 * k2[i]);
    k3 = f(x + c3 * h, yt);
    for (std::size_t i = 0; i < N; ++i) yt[i] = y[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
    k4 = f(x + c4 * h, yt);
    for (std::size_t i = 0; i < N; ++i)
      yt[i] = y[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
    k5 = f(x + c5 * h, yt);
    for (std::size_t i = 0; i < N; ++i)
      yt[i] = y[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
    k6 = f(x + h, yt);
    for (std::size_t i = 0; i < N; ++i)
      yn[i] = y[i] + h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
    k7 = f(x + h, yn);
    double err2 = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      const double e = h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
      const double sc = tol.atol + tol.rtol * std::max(std::abs(y[i]), std::abs(yn[i]));
      err2 += (e / sc) * (e / sc);
    }
    const double err = std::sqrt(err2 / static_cast<double>(N));
    if (!std::isfinite(err))
      throw SimulationError("the propagation integral produced a non-finite value at R = " +
                                format_value(x) + " m",
                            step, {}, "Check the calibration's coefficients");
    if (err <= 1.0) {
      x = last ? x1 : x + h;
      y = yn;
      k1 = k7;  // first same as last
      if (accepted) accepted->push_back({x, y});
      if (last) return y;
      h *= std::clamp(0.9 * std::pow(std::max(err, 1e-10), -0.2), 0.2, 5.0);
    } else {
      h *= std::clamp(0.9 * std::pow(err, -0.2), 0.1, 1.0);
    }
  }
  throw SimulationError("the propagation integral needed more than " + std::to_string(tol.max_steps) +
                            " steps before R = " + format_value(x1) + " m",
                        tol.max_steps, {}, "Loosen the tolerance or check the calibration");
}

/// Brent's method (Brent 1973, ch. 4; the zeroin algorithm): a root of g in
/// [a, b], where g(a) and g(b) differ in sign, to |x - root| <= 2 eps |x| + xtol.
/// Converges superlinearly on smooth g and never leaves the bracket.
double brent_root(const std::function<double(double)>& g, double a, double b, double ga, double gb,
                  double xtol = 0.0, int max_iter = 200);

}  // namespace regoseis::mission

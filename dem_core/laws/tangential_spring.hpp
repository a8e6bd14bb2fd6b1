// Tangential contact force: a spring attached where the contact starts, stretched
// by the tangential relative motion (rotation included), kept in the tangent
// plane as the contact turns, and truncated at the Coulomb limit mu |f_n|.
#pragma once

#include <cmath>

#include "dem_core/vec3.hpp"

namespace regoseis::dem {

/// Frictionless contacts: no tangential force; compiles the spring code away.
struct NoFriction {
  static constexpr bool enabled = false;
};

/// The study's linear spring: k_t constant [N/m].
struct LinearTangentialSpring {
  static constexpr bool enabled = true;
  double k_t = 0;            // [N/m], > 0
  double mu = 0;             // Coulomb coefficient [-]
  double damping_ratio = 0;  // gamma_t / gamma_n [-]
  double stiffness(double /*k_n*/, double /*sqrt_xi*/) const { return k_t; }
};

/// Mindlin's no-slip stiffness k_t = 8 G* sqrt(R* xi) (Mindlin 1949; the
/// LAMMPS/LIGGGHTS choice). Since k_n = (4/3) E* sqrt(R*), k_t = c k_n sqrt(xi)
/// with c = 6 G*/E*, one constant per material.
struct MindlinTangentialSpring {
  static constexpr bool enabled = true;
  double ratio = 0;          // c = 6 G* / E* [-]
  double mu = 0;             // Coulomb coefficient [-]
  double damping_ratio = 0;  // gamma_t / gamma_n [-]
  double stiffness(double k_n, double sqrt_xi) const { return ratio * k_n * sqrt_xi; }
};

/// Advances the spring `s` (tangential displacement of i relative to j since the
/// contact began [m]) by this step's relative tangential motion and returns the
/// tangential force on i [N].
///  - s is first rotated into the current tangent plane with its length kept
///    (the contact frame turns with the grains; LAMMPS granular does the same);
///  - s += v_t dt, f_t = -k_t s - gamma_t v_t;
///  - |f_t| > mu f_n: slip. f_t is scaled to mu f_n and s reset to the stretch
///    that gives that force, so the spring never stores more than the limit.
/// n: unit normal from j to i; v_t: tangential relative velocity of i's contact
/// point w.r.t. j's [m/s]; f_n: the normal force magnitude the limit uses (the
/// clamped elastic + damping force; cohesion adds no friction capacity).
template <class Spring>
inline Vec3 advance_tangential_spring(const Spring& law, Vec3& s, Vec3 n, Vec3 v_t, double k_t,
                                      double gamma_t, double f_n, double dt) {
  const double sn = dot(s, n);
  if (sn != 0.0) {
    // Project and restore the length: |s - (s.n) n|^2 = |s|^2 - (s.n)^2, so the
    // factor is (1 - c)^(-1/2) with c = (s.n)^2/|s|^2, the squared sine of the
    // frame's turn this step (~1e-10); 1 + c/2 is exact to O(c^2).
    const double c = sn * sn / norm2(s);
    s = (1.0 + 0.5 * c) * (s - sn * n);
  }
  s += dt * v_t;
  Vec3 f = -(k_t * s) - gamma_t * v_t;
  const double limit = law.mu * f_n;
  const double f2 = norm2(f);
  if (f2 > limit * limit) {
    f = (limit / std::sqrt(f2)) * f;
    if (k_t > 0.0) s = (-1.0 / k_t) * (f + gamma_t * v_t);
  }
  return f;
}

}  // namespace regoseis::dem

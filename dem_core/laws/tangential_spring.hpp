// Tangential contact force: a spring attached where the contact starts, stretched
// by the tangential relative motion (rotation included), kept in the tangent
// plane as the contact turns, and truncated at the Coulomb limit mu |f_n|
// (Cundall & Strack 1979). The laws differ in their stiffness k_t only.
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>

#include "dem_core/contact_model.hpp"
#include "dem_core/laws/hertz_normal.hpp"
#include "dem_core/vec3.hpp"

namespace regoseis::dem {

/// What a tangential law's evaluate() gives for one contact, by value.
struct TangentialContact {
  Vec3 force;        // f_t on i [N], in the tangent plane; 0 once apart
  Vec3 spring;       // s after this step [m]; 0 once apart (a new contact starts a new spring)
  double power = 0;  // f_t . v_t [W], on the pair (springs, slip and the tangential dashpot)
};

/// The spring's step, shared by the laws, written without branches (sliding,
/// apart and a zero stiffness are selections) so that the pair loop runs it in
/// vector lanes. s: tangential displacement of i relative to j since the
/// contact began [m]; n: unit normal from j to i; v_t: tangential velocity of
/// i's contact point relative to j's [m/s]; k_t [N/m]; gamma_t [kg/s]; limit =
/// mu f_n [N], f_n the clamped normal force (cohesion adds no friction capacity).
///  - s is first rotated into the current tangent plane with its length kept
///    (the contact frame turns with the grains; LAMMPS granular does the same):
///    |s - (s.n) n|^2 = |s|^2 - (s.n)^2, so the factor is (1 - c)^(-1/2) with
///    c = (s.n)^2/|s|^2, the squared sine of the frame's turn this step
///    (~1e-10); 1 + c/2 is exact to O(c^2). s = 0 has nothing to turn (c = 0).
///  - s += v_t dt, f_t = -k_t s - gamma_t v_t;
///  - |f_t| > mu f_n: slip. f_t is scaled to mu f_n and s reset to the stretch
///    that gives that force, so the spring never stores more than the limit
///    (none with k_t = 0, which has no such stretch).
/// Always inlined, as every law's evaluate(): a call left in the pair loop
/// runs it one pair at a time instead of in vector lanes, with the same
/// numbers (docs/performance.md; tests/dem_core/pair_loop_inlined_test.sh).
[[gnu::always_inline]] inline TangentialContact coulomb_spring_step(Vec3 s, Vec3 n, Vec3 v_t, double k_t, double gamma_t, double limit,
                                             double dt, bool touching) {
  const double sn = dot(s, n), s2 = norm2(s);
  const double turn = 1.0 + 0.5 * sn * sn / std::max(s2, 1e-300);
  s = turn * (s - sn * n) + dt * v_t;
  Vec3 f = -(k_t * s) - gamma_t * v_t;
  const double f2 = norm2(f);
  const bool slide = f2 > limit * limit;
  const double scale = slide ? limit / std::sqrt(std::max(f2, 1e-300)) : 1.0;
  f = Vec3{f.x * scale, f.y * scale, f.z * scale};
  const double inv_kt = k_t > 0.0 ? 1.0 / k_t : 0.0;
  s.x = slide ? -(f.x + gamma_t * v_t.x) * inv_kt : s.x;
  s.y = slide ? -(f.y + gamma_t * v_t.y) * inv_kt : s.y;
  s.z = slide ? -(f.z + gamma_t * v_t.z) * inv_kt : s.z;
  f = Vec3{touching ? f.x : 0.0, touching ? f.y : 0.0, touching ? f.z : 0.0};
  s = Vec3{touching ? s.x : 0.0, touching ? s.y : 0.0, touching ? s.z : 0.0};
  return TangentialContact{f, s, dot(f, v_t)};
}

// A tangential law provides: kName (for kernel_name), kModel (its
// ContactModel::tangential), chosen_by and from_model (the ContactModel that
// selects it and its constants), stiffness(k_n, sqrt(xi)) at an overlap,
// evaluate() of one contact and energy() of its spring. It reads the normal
// law's constant k_n and evaluation (f_n, gamma_n, sqrt(xi)).

/// Frictionless contacts: no tangential force; compiles the spring code away.
struct NoFriction {
  static constexpr bool enabled = false;
  static constexpr std::string_view kName = "frictionless";
  static constexpr TangentialModel kModel = TangentialModel::none;
  static bool chosen_by(const ContactModel& m) { return !m.frictional(); }
  static NoFriction from_model(const ContactModel& /*m*/) { return {}; }
};

/// The study's linear spring: k_t constant [N/m].
struct LinearTangentialSpring {
  static constexpr bool enabled = true;
  static constexpr std::string_view kName = "linear-spring";
  static constexpr TangentialModel kModel = TangentialModel::linear;
  double k_t = 0;            // [N/m], > 0
  double mu = 0;             // Coulomb coefficient [-]
  double damping_ratio = 0;  // gamma_t / gamma_n [-]

  static bool chosen_by(const ContactModel& m) { return m.frictional() && m.tangential == kModel; }
  static LinearTangentialSpring from_model(const ContactModel& m) {
    return {m.tangential_stiffness_n_m, m.material.friction_coefficient, m.tangential_damping_ratio};
  }
  /// k_t [N/m] at any overlap.
  double stiffness(double /*k_n*/, double /*sqrt_xi*/) const { return k_t; }
  [[gnu::always_inline]] TangentialContact evaluate(Vec3 s, Vec3 n, Vec3 v_t, double k_n, NormalContact c, double dt,
                                                    bool touching) const {
    return coulomb_spring_step(s, n, v_t, stiffness(k_n, c.sqrt_overlap), damping_ratio * c.damping, mu * c.force,
                               dt, touching);
  }
  /// Energy stored in the spring, (1/2) k_t |s|^2 [J].
  double energy(double k_n, double sqrt_xi, Vec3 s) const { return 0.5 * stiffness(k_n, sqrt_xi) * norm2(s); }
};

/// Mindlin's no-slip stiffness k_t = 8 G* sqrt(R* xi) (Mindlin 1949; the
/// LAMMPS/LIGGGHTS choice). Since k_n = (4/3) E* sqrt(R*), k_t = c k_n sqrt(xi)
/// with c = 6 G*/E*, one constant per material.
struct MindlinTangentialSpring {
  static constexpr bool enabled = true;
  static constexpr std::string_view kName = "mindlin";
  static constexpr TangentialModel kModel = TangentialModel::mindlin;
  double ratio = 0;          // c = 6 G* / E* [-]
  double mu = 0;             // Coulomb coefficient [-]
  double damping_ratio = 0;  // gamma_t / gamma_n [-]

  static bool chosen_by(const ContactModel& m) { return m.frictional() && m.tangential == kModel; }
  static MindlinTangentialSpring from_model(const ContactModel& m) {
    const Material& mat = m.material;
    return {6.0 * mat.effective_shear_modulus_pa() / mat.effective_modulus_pa(), mat.friction_coefficient,
            m.tangential_damping_ratio};
  }
  /// k_t = c k_n sqrt(xi) [N/m]; k_n the Hertz constant [N m^-3/2], sqrt_xi [m^1/2].
  double stiffness(double k_n, double sqrt_xi) const { return ratio * k_n * sqrt_xi; }
  [[gnu::always_inline]] TangentialContact evaluate(Vec3 s, Vec3 n, Vec3 v_t, double k_n, NormalContact c, double dt,
                                                    bool touching) const {
    return coulomb_spring_step(s, n, v_t, stiffness(k_n, c.sqrt_overlap), damping_ratio * c.damping, mu * c.force,
                               dt, touching);
  }
  /// Energy stored in the spring at this overlap's stiffness, (1/2) k_t |s|^2
  /// [J] (the potential of -k_t s at fixed overlap).
  double energy(double k_n, double sqrt_xi, Vec3 s) const { return 0.5 * stiffness(k_n, sqrt_xi) * norm2(s); }
};

}  // namespace regoseis::dem

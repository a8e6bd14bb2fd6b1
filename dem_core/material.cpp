#include "dem_core/material.hpp"

#include <cmath>
#include <numbers>

#include "common/errors.hpp"

namespace regoseis::dem {

void Material::validate() const {
  auto require = [](bool ok, const char* key, const char* expected, double v) {
    if (!ok) throw ConfigError(key, expected, format_value(v));
  };
  require(std::isfinite(density_kg_m3) && density_kg_m3 > 0, "material.density_kg_m3",
          "a density > 0 [kg/m^3]", density_kg_m3);
  require(std::isfinite(youngs_modulus_pa) && youngs_modulus_pa > 0, "material.youngs_modulus_pa",
          "a Young's modulus > 0 [Pa]", youngs_modulus_pa);
  require(std::isfinite(poisson_ratio) && poisson_ratio > -1.0 && poisson_ratio < 0.5,
          "material.poisson_ratio", "a Poisson ratio in (-1, 0.5) [-]", poisson_ratio);
  require(std::isfinite(friction_coefficient) && friction_coefficient >= 0,
          "material.friction_coefficient", "a friction coefficient >= 0 [-]", friction_coefficient);
}

double Material::effective_modulus_pa() const {
  return youngs_modulus_pa / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
}

double Material::effective_shear_modulus_pa() const {
  return youngs_modulus_pa / (4.0 * (2.0 - poisson_ratio) * (1.0 + poisson_ratio));
}

double Material::shear_modulus_pa() const { return youngs_modulus_pa / (2.0 * (1.0 + poisson_ratio)); }

Material basalt() { return Material{3200.0, 7.8e10, 0.25, 0.5}; }

double sphere_mass(double radius_m, double density_kg_m3) {
  return 4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m * density_kg_m3;
}

}  // namespace regoseis::dem

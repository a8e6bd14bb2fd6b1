// LAMMPS data files (atom_style sphere: id type diameter density x y z, plus
// Velocities), so a packing settled here can run in LAMMPS and one made
// elsewhere can start a scene here. Written atomically; read with line-numbered errors.
#pragma once

#include <string>

#include "dem_core/particles.hpp"

namespace regoseis::column {

struct LammpsBox {
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0, zlo = 0, zhi = 0;  // [m]
};

/// Writes grains (SI units, LAMMPS `units si`) with their velocities and
/// angular velocities. `density_kg_m3` per grain is derived from mass and radius.
void write_lammps_data(const std::string& path, const dem::ParticleStore& grains, const LammpsBox& box,
                       const std::string& title, bool overwrite);

struct LammpsData {
  dem::ParticleStore grains;  // ids renumbered 0..N-1 in file order
  LammpsBox box;
};

/// Reads an atom_style sphere data file. Throws ConfigError (file:line) on a
/// malformed line and IoError when the file cannot be read.
LammpsData read_lammps_data(const std::string& path);

}  // namespace regoseis::column

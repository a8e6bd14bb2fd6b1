#include "column/checkpoint_file.hpp"

#include "column/packing_cache.hpp"
#include "column/state_group.hpp"
#include "common/errors.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::column {

namespace {

constexpr int kPhaseColumns = 8;  // phase, simulated_s, steps, wall_s, kinetic, coordination, top, bottom

void write_cursor(io::H5Group g, const ProtocolCursor& c) {
  g.attribute("phase", static_cast<std::int64_t>(c.phase));
  g.attribute("phase_name", phase_name(c.phase));
  g.attribute("entered", static_cast<std::int64_t>(c.entered));
  g.attribute("loop_active", static_cast<std::int64_t>(c.loop_active));
  g.attribute("loop_start_s", c.loop_start_s);
  g.attribute("loop_dt_s", c.loop_dt_s);
  g.attribute("loop_count", c.loop_count);
  g.attribute("settle_stage", static_cast<std::int64_t>(c.settle_stage));
  g.attribute("gravity_now_m_s2", c.gravity_now_m_s2);
  g.attribute("pressure_now_pa", c.pressure_now_pa);
  g.attribute("last_update_s", c.last_update_s);
  g.attribute("start_pressure_pa", c.start_pressure_pa);
  g.attribute("steady_checks", static_cast<std::int64_t>(c.steady_checks));
  g.attribute("rest_attempts", static_cast<std::int64_t>(c.rest_attempts));
  g.attribute("next_check_s", c.next_check_s);
  g.attribute("check_interval_s", c.check_interval_s);
  g.attribute("modes_valid", static_cast<std::int64_t>(c.modes_valid));
  g.attribute("modes_lowest_rad_s", c.modes.lowest_rad_s);
  g.attribute("modes_piston_critical_n_s_m", c.modes.piston_critical_n_s_m);
  g.attribute("modes_transit_s", c.modes.transit_s);
  g.attribute("modes_step", c.modes_step);
  g.attribute("column_mass_kg", c.column_mass_kg);
  g.attribute("piston_mass_kg", c.piston_mass_kg);
  g.attribute("initial_top_m", c.initial_top_m);
  g.attribute("log_time_s", c.log_time_s);
  g.attribute("log_step", c.log_step);
  g.attribute("wall_before_s", c.wall_before_s);
  std::vector<double> rows;
  for (const PhaseStats& p : c.phases)
    rows.insert(rows.end(), {static_cast<double>(p.phase), p.simulated_s, static_cast<double>(p.steps), p.wall_s,
                             p.kinetic_energy_j, p.coordination, p.top_pressure_pa, p.bottom_pressure_pa});
  g.write_matrix("phases", c.phases.size(), kPhaseColumns, rows);
}

ProtocolCursor read_cursor(const io::H5InGroup& g) {
  ProtocolCursor c;
  const std::int64_t phase = g.attribute_int("phase");
  if (phase < 0 || phase > static_cast<std::int64_t>(Phase::done))
    throw IoError(g.file(), "the checkpoint names an unknown protocol phase (" + std::to_string(phase) + ")",
                  "delete it and start the run afresh");
  c.phase = static_cast<Phase>(phase);
  c.entered = g.attribute_int("entered") != 0;
  c.loop_active = g.attribute_int("loop_active") != 0;
  c.loop_start_s = g.attribute_double("loop_start_s");
  c.loop_dt_s = g.attribute_double("loop_dt_s");
  c.loop_count = g.attribute_int("loop_count");
  c.settle_stage = static_cast<int>(g.attribute_int("settle_stage"));
  c.gravity_now_m_s2 = g.attribute_double("gravity_now_m_s2");
  c.pressure_now_pa = g.attribute_double("pressure_now_pa");
  c.last_update_s = g.attribute_double("last_update_s");
  c.start_pressure_pa = g.attribute_double("start_pressure_pa");
  c.steady_checks = static_cast<int>(g.attribute_int("steady_checks"));
  c.rest_attempts = static_cast<int>(g.attribute_int("rest_attempts"));
  c.next_check_s = g.attribute_double("next_check_s");
  c.check_interval_s = g.attribute_double("check_interval_s");
  c.modes_valid = g.attribute_int("modes_valid") != 0;
  c.modes.lowest_rad_s = g.attribute_double("modes_lowest_rad_s");
  c.modes.piston_critical_n_s_m = g.attribute_double("modes_piston_critical_n_s_m");
  c.modes.transit_s = g.attribute_double("modes_transit_s");
  c.modes_step = g.attribute_int("modes_step");
  c.column_mass_kg = g.attribute_double("column_mass_kg");
  c.piston_mass_kg = g.attribute_double("piston_mass_kg");
  c.initial_top_m = g.attribute_double("initial_top_m");
  c.log_time_s = g.attribute_double("log_time_s");
  c.log_step = g.attribute_int("log_step");
  c.wall_before_s = g.attribute_double("wall_before_s");
  std::size_t rows = 0, cols = 0;
  const std::vector<double> m = g.matrix("phases", rows, cols);
  if (rows > 0 && cols != kPhaseColumns)
    throw IoError(g.file(), "the checkpoint's phase log has " + std::to_string(cols) + " columns, not 8",
                  "delete it and start the run afresh");
  for (std::size_t r = 0; r < rows; ++r) {
    const double* v = &m[r * cols];
    c.phases.push_back(PhaseStats{static_cast<Phase>(static_cast<int>(v[0])), v[1], static_cast<std::int64_t>(v[2]),
                                  v[3], v[4], v[5], v[6], v[7]});
  }
  return c;
}

}  // namespace

void write_checkpoint(const std::string& path, const ColumnScene& scene, const Checkpoint& ck) {
  io::H5Output out(path, io::Layout{kCheckpointLayout, kCheckpointLayoutVersion}, /*overwrite=*/true);
  io::H5Group root = out.root();
  // The scene and the build, as the packing cache keys them: a checkpoint is
  // only resumed by the code and the inputs that wrote it.
  root.write_text("key_text", packing_key_text(scene) + "kick " + format_value(scene.protocol.kick_speed_m_s));
  write_cursor(root.group("cursor"), ck.cursor);
  io::H5Group settings = root.group("settings");
  write_settings(settings, ck.settings);
  io::H5Group state = root.group("state");
  write_state(state, ck.state);
  out.commit();
}

Checkpoint read_checkpoint(const std::string& path, const ColumnScene& scene) {
  io::H5Input in(path, io::Layout{kCheckpointLayout, kCheckpointLayoutVersion});
  const io::H5InGroup root = in.root();
  if (root.text("key_text") != packing_key_text(scene) + "kick " + format_value(scene.protocol.kick_speed_m_s))
    throw IoError(path,
                  "this checkpoint was written for another scene, other command-line values or another build of "
                  "regoseis, so resuming from it would not reproduce the run",
                  "resume with the same scene, options and executable, or delete the checkpoint and start afresh");
  Checkpoint ck;
  ck.cursor = read_cursor(root.group("cursor"));
  ck.settings = read_settings(root.group("settings"));
  ck.state = read_state(root.group("state"));
  return ck;
}

}  // namespace regoseis::column

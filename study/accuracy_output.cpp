#include "study/accuracy_output.hpp"

#include <cmath>
#include <sstream>

#include "common/csv.hpp"
#include "common/format.hpp"
#include "common/json.hpp"
#include "common/printable.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::study {

namespace {

// Numbers for the table, "-" where there is none (no arrival).
std::string num_g(double v, int significant = 4) { return std::isfinite(v) ? text::general(v, significant) : "-"; }
std::string num_f(double v, int decimals) { return std::isfinite(v) ? text::fixed(v, decimals) : "-"; }
std::string num_e(double v, int decimals) { return std::isfinite(v) ? text::scientific(v, decimals) : "-"; }

std::string pad(const std::string& s, std::size_t w) { return s.size() >= w ? s + " " : s + std::string(w - s.size(), ' '); }

std::string case_label(const AccuracyRow& r) {
  return text::printable(r.scene) + " (" + r.packing + ", " + std::to_string(r.grains) + " grains) at " + num_g(r.overburden_pa, 6) +
         " Pa, kick " + num_g(r.kick_m_s, 6) + " m/s";
}

bool same_case(const AccuracyRow& a, const AccuracyRow& b) {
  return a.scene == b.scene && a.overburden_pa == b.overburden_pa && a.kick_m_s == b.kick_m_s;
}

std::string percent(double dev) { return std::isfinite(dev) ? text::signed_fixed(100 * dev, 3) + " %" : "no arrival"; }

}  // namespace

std::string StudyProvenance::line() const {
  std::ostringstream s;
  s << "regoseis " << version << " (commit " << git_commit << "), " << date << ", " << threads << " thread(s)";
  if (wall_time_s > 0) s << ", study " << static_cast<long>(wall_time_s + 0.5) << " s";
  return s.str();
}

std::string accuracy_table_text(const AccuracyStudy& s, const std::vector<AccuracyRow>& rows,
                                const StudyProvenance& prov) {
  std::ostringstream o;
  o << "Accuracy against cost: " << text::printable(s.name) << " (" << text::printable(s.source_file) << ")\n"
    << prov.line() << "\n";
  o << "deviation: wave speed against the knob's converged setting (marked *); default: the scene's own (marked d);\n"
       "budget: largest energy-budget residual / kick energy; cost: wave wall time, plus settling for packing knobs.\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const AccuracyRow& r = rows[k];
    if (k == 0 || !same_case(r, rows[k - 1])) o << "\n" << case_label(r) << "\n";
    if (k == 0 || !same_case(r, rows[k - 1]) || r.knob != rows[k - 1].knob)
      o << "  " << pad(std::string(knob_name(r.knob)) + " [" + knob_unit(r.knob) + "]", 28) << pad("peak", 8)
        << pad("wave m/s", 11) << pad("deviation", 13) << pad("budget", 10) << pad("dt s", 10) << pad("wave s", 9)
        << pad("settle s", 10) << pad("cost s", 9) << "packing\n";
    std::string mark = r.is_reference ? "*" : "";
    if (r.is_default) mark += "d";
    o << "  " << pad(num_g(r.value, 5) + " " + mark, 28) << pad(r.interpolated ? "interp" : "sample", 8)
      << pad(num_f(r.wave_speed_m_s, 2), 11) << pad(r.is_reference ? "reference" : percent(r.deviation), 13)
      << pad(num_e(r.energy_budget_error, 2), 10) << pad(num_g(r.time_step_s, 3), 10)
      << pad(num_f(r.wave_wall_s, 2), 9) << pad(num_f(r.settle_wall_s, 1), 10) << pad(num_f(r.cost_s, 2), 9)
      << (r.steady ? "steady" : "NOT steady") << (r.jammed ? ", jammed" : ", NOT jammed") << "\n";
  }
  o << "\nWhat the defaults buy (every knob at the scene's setting):\n";
  for (const DefaultsSummary& d : summarize_defaults(rows)) {
    o << "  " << text::printable(d.scene) << " at " << num_g(d.overburden_pa, 6) << " Pa, kick " << num_g(d.kick_m_s, 6) << " m/s: ";
    if (std::isfinite(d.worst_deviation))
      o << "wave speed within " << num_f(100 * d.worst_deviation, 2) << " % of converged (worst knob "
        << knob_name(d.worst_knob) << "; sum over knobs " << num_f(100 * d.total_deviation, 2) << " %)";
    else
      o << "no wave speed: the pulse did not reach the measuring slice, or the converged setting's did not ("
        << knob_name(d.worst_knob) << ")";
    o << " at " << num_f(d.wave_wall_s, 2) << " s per wave run (settling " << num_f(d.settle_wall_s, 1)
      << " s)\n";
  }
  return o.str();
}

std::string accuracy_csv(const AccuracyStudy& s, const std::vector<AccuracyRow>& rows, const StudyProvenance& prov) {
  std::string o = csv::comment("accuracy study " + s.name + " (" + s.source_file + ")") + csv::comment(prov.line());
  o += csv::row({"scene", "packing", "grains", "overburden_pa", "kick_m_s", "knob", "value", "interpolated",
                 "is_reference", "is_default", "arrived", "steady", "jammed", "wave_speed_m_s", "arrival_time_s",
                 "deviation", "energy_budget_error", "time_step_s", "wave_wall_s", "settle_wall_s", "cost_s"});
  auto g = [](double v) { return csv::number(v, 10, "nan"); };
  auto b = [](bool v) { return std::string(v ? "1" : "0"); };
  for (const AccuracyRow& r : rows)
    o += csv::row({r.scene, r.packing, std::to_string(r.grains), g(r.overburden_pa), g(r.kick_m_s), knob_name(r.knob),
                   g(r.value), b(r.interpolated), b(r.is_reference), b(r.is_default), b(r.arrived), b(r.steady),
                   b(r.jammed), g(r.wave_speed_m_s), g(r.arrival_time_s), g(r.deviation), g(r.energy_budget_error),
                   g(r.time_step_s), g(r.wave_wall_s), g(r.settle_wall_s), g(r.cost_s)});
  return o;
}

std::string accuracy_json(const AccuracyStudy& s, const std::vector<AccuracyRow>& rows, const StudyProvenance& prov) {
  json::Value root = json::Value::object();
  root["study"] = s.name;
  root["file"] = s.source_file;
  root["provenance"] = prov.line();
  root["threads"] = prov.threads;
  root["wall_time_s"] = prov.wall_time_s;
  json::Value& out = root["rows"] = json::Value::array();
  for (const AccuracyRow& r : rows) {
    json::Value v = json::Value::object();
    v["scene"] = r.scene;
    v["packing"] = r.packing;
    v["grains"] = r.grains;
    v["overburden_pa"] = r.overburden_pa;
    v["kick_m_s"] = r.kick_m_s;
    v["knob"] = knob_name(r.knob);
    v["value"] = r.value;
    v["interpolated"] = r.interpolated;
    v["is_reference"] = r.is_reference;
    v["is_default"] = r.is_default;
    v["arrived"] = r.arrived;
    v["steady"] = r.steady;
    v["jammed"] = r.jammed;
    v["wave_speed_m_s"] = r.wave_speed_m_s;
    v["arrival_time_s"] = r.arrival_time_s;
    v["deviation"] = r.deviation;
    v["energy_budget_error"] = r.energy_budget_error;
    v["time_step_s"] = r.time_step_s;
    v["wave_wall_s"] = r.wave_wall_s;
    v["settle_wall_s"] = r.settle_wall_s;
    v["cost_s"] = r.cost_s;
    out.push_back(v);
  }
  json::Value& d = root["defaults"] = json::Value::array();
  for (const DefaultsSummary& x : summarize_defaults(rows)) {
    json::Value v = json::Value::object();
    v["scene"] = x.scene;
    v["overburden_pa"] = x.overburden_pa;
    v["kick_m_s"] = x.kick_m_s;
    v["worst_deviation"] = x.worst_deviation;
    v["worst_knob"] = knob_name(x.worst_knob);
    v["total_deviation"] = x.total_deviation;
    v["wave_wall_s"] = x.wave_wall_s;
    v["settle_wall_s"] = x.settle_wall_s;
    d.push_back(v);
  }
  return root.dump(2) + "\n";
}

void write_accuracy_h5(const std::string& path, const AccuracyStudy& s, const std::vector<AccuracyRow>& rows,
                       const StudyProvenance& prov, bool overwrite) {
  io::H5Output out(path, io::Layout{kAccuracyLayout, kAccuracyLayoutVersion}, overwrite);
  io::H5Group root = out.root();
  io::H5Group pv = io::write_provenance(root, prov.version, prov.git_commit, prov.date, prov.threads);
  pv.attribute("study_wall_time_s", prov.wall_time_s);
  pv.attribute("line", prov.line());
  io::H5Group st = root.group("study");
  st.attribute("name", s.name);
  st.attribute("file", s.source_file);
  st.write_text("text", s.source_text);
  for (std::size_t k = 0; k < s.scenes.size(); ++k) st.write_text("scene_" + std::to_string(k), s.scenes[k].source_text);
  // One dataset per column, one entry per run (the CSV's columns).
  io::H5Group rg = root.group("rows");
  rg.attribute("count", static_cast<std::int64_t>(rows.size()));
  std::ostringstream scenes, knobs, packings;
  for (const AccuracyRow& r : rows) {
    scenes << r.scene << '\n';
    packings << r.packing << '\n';
    knobs << knob_name(r.knob) << '\n';
  }
  rg.write_text("scene", scenes.str());       // one name per line
  rg.write_text("packing", packings.str());
  rg.write_text("knob", knobs.str());
  auto column = [&](const char* name, auto get) {
    std::vector<double> v;
    for (const AccuracyRow& r : rows) v.push_back(static_cast<double>(get(r)));
    rg.write(name, v);
  };
  column("grains", [](const AccuracyRow& r) { return r.grains; });
  column("overburden_pa", [](const AccuracyRow& r) { return r.overburden_pa; });
  column("kick_m_s", [](const AccuracyRow& r) { return r.kick_m_s; });
  column("value", [](const AccuracyRow& r) { return r.value; });
  column("interpolated", [](const AccuracyRow& r) { return r.interpolated; });
  column("is_reference", [](const AccuracyRow& r) { return r.is_reference; });
  column("is_default", [](const AccuracyRow& r) { return r.is_default; });
  column("arrived", [](const AccuracyRow& r) { return r.arrived; });
  column("steady", [](const AccuracyRow& r) { return r.steady; });
  column("jammed", [](const AccuracyRow& r) { return r.jammed; });
  column("wave_speed_m_s", [](const AccuracyRow& r) { return r.wave_speed_m_s; });
  column("arrival_time_s", [](const AccuracyRow& r) { return r.arrival_time_s; });
  column("deviation", [](const AccuracyRow& r) { return r.deviation; });
  column("energy_budget_error", [](const AccuracyRow& r) { return r.energy_budget_error; });
  column("time_step_s", [](const AccuracyRow& r) { return r.time_step_s; });
  column("wave_wall_s", [](const AccuracyRow& r) { return r.wave_wall_s; });
  column("settle_wall_s", [](const AccuracyRow& r) { return r.settle_wall_s; });
  column("cost_s", [](const AccuracyRow& r) { return r.cost_s; });
  out.commit();
}

}  // namespace regoseis::study

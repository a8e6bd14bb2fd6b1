#include "calibrate/calibration_file.hpp"

#include <sstream>

#include "calibrate/case_store.hpp"
#include "calibrate/fits_group.hpp"
#include "calibrate/laws/laws_group.hpp"
#include "common/errors.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::calibrate {

std::string CalibrationProvenance::line() const {
  std::ostringstream s;
  s << "regoseis " << version << " (commit " << git_commit << "), " << date << ", " << ranks << " rank(s) x "
    << threads << " thread(s)";
  if (wall_time_s > 0) s << ", sweep " << static_cast<long>(wall_time_s + 0.5) << " s";
  return s.str();
}

void write_calibration_file(const std::string& path, const Sweep& sweep, const std::vector<StoredCase>& cases,
                            const FitReport& fits, const laws::Calibration& laws_, const CalibrationProvenance& prov,
                            bool overwrite) {
  io::H5Output out(path, io::Layout{laws::kCalibrationLayout, laws::kCalibrationLayoutVersion}, overwrite);
  io::H5Group root = out.root();
  io::H5Group pv = io::write_provenance(root, prov.version, prov.git_commit, prov.date, prov.threads);
  pv.attribute("ranks", static_cast<std::int64_t>(prov.ranks));
  pv.attribute("sweep_wall_time_s", prov.wall_time_s);
  pv.attribute("line", prov.line());
  io::H5Group sw = root.group("sweep");
  sw.attribute("name", sweep.name);
  sw.attribute("file", sweep.source_file);
  sw.write_text("text", sweep.source_text);
  sw.write("pressures_pa", sweep.pressures_pa);
  io::H5Group cs = root.group("cases");
  cs.attribute("count", static_cast<std::int64_t>(cases.size()));
  for (std::size_t k = 0; k < cases.size(); ++k) {
    io::H5Group g = cs.group("case_" + std::to_string(k));
    write_stored_case(g, cases[k]);
  }
  write_fits(root, fits);
  laws::write_laws(root, laws_);
  out.commit();
}

CalibrationContents read_calibration_file(const std::string& path) {
  io::H5Input in(path, io::Layout{laws::kCalibrationLayout, laws::kCalibrationLayoutVersion});
  const io::H5InGroup root = in.root();
  CalibrationContents out;
  for (const char* g : {"provenance", "sweep", "cases", "fits", "laws"})
    if (!root.has(g))
      throw IoError(path, std::string("the calibration has no /") + g + " group",
                    "It was not written by `regoseis calibrate`, or is damaged: regenerate it");
  out.provenance = root.group("provenance").attribute_string("line");
  out.git_commit = root.group("provenance").attribute_string("git_commit");
  out.sweep_text = root.group("sweep").text("text");
  out.sweep_name = root.group("sweep").attribute_string("name");
  const io::H5InGroup cs = root.group("cases");
  const auto n = cs.attribute_int("count");
  for (std::int64_t k = 0; k < n; ++k) {
    out.cases.push_back(read_stored_case(cs.group("case_" + std::to_string(k))));
  }
  out.fits = read_fits(root);
  out.laws = laws::read_calibration(path);
  return out;
}

}  // namespace regoseis::calibrate

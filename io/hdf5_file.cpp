#include "io/hdf5_file.hpp"

#include <H5Cpp.h>

#include <filesystem>

#include "common/errors.hpp"

namespace regoseis::io {

namespace {
void quiet_hdf5() {
  // HDF5 prints its own error stack by default; we report errors ourselves.
  static const bool done = [] {
    H5::Exception::dontPrint();
    return true;
  }();
  (void)done;
}

[[noreturn]] void rethrow_write(const std::string& file, const std::string& what) {
  std::error_code ec;
  const auto space = std::filesystem::space(std::filesystem::path(file).parent_path().empty()
                                                ? std::filesystem::path(".")
                                                : std::filesystem::path(file).parent_path(),
                                            ec);
  std::string remedy = "Check the disk and the folder's permissions";
  if (!ec && space.available < (1u << 20)) remedy = "The disk is full: free space or write elsewhere";
  throw IoError(file, "HDF5 could not write " + what, remedy);
}

H5::StrType string_type() {
  H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  t.setCset(H5T_CSET_UTF8);
  return t;
}
}  // namespace

// ---------------------------------------------------------------- writing

H5Group::H5Group(std::shared_ptr<H5::Group> g, std::string file, std::string path)
    : g_(std::move(g)), file_(std::move(file)), path_(std::move(path)) {}

H5Group H5Group::group(const std::string& name) {
  try {
    return H5Group(std::make_shared<H5::Group>(g_->createGroup(name)), file_, path_ + "/" + name);
  } catch (const H5::Exception&) {
    rethrow_write(file_, "group " + path_ + "/" + name);
  }
}

void H5Group::write(const std::string& name, const std::vector<double>& values) {
  try {
    hsize_t dims[1] = {values.size()};
    H5::DataSpace space(1, dims);
    H5::DataSet ds = g_->createDataSet(name, H5::PredType::NATIVE_DOUBLE, space);
    if (!values.empty()) ds.write(values.data(), H5::PredType::NATIVE_DOUBLE);
  } catch (const H5::Exception&) {
    rethrow_write(file_, "dataset " + path_ + "/" + name);
  }
}

void H5Group::write(const std::string& name, const std::vector<std::int64_t>& values) {
  try {
    hsize_t dims[1] = {values.size()};
    H5::DataSpace space(1, dims);
    H5::DataSet ds = g_->createDataSet(name, H5::PredType::NATIVE_INT64, space);
    if (!values.empty()) ds.write(values.data(), H5::PredType::NATIVE_INT64);
  } catch (const H5::Exception&) {
    rethrow_write(file_, "dataset " + path_ + "/" + name);
  }
}

void H5Group::write_matrix(const std::string& name, std::size_t rows, std::size_t cols,
                           const std::vector<double>& values) {
  try {
    hsize_t dims[2] = {rows, cols};
    H5::DataSpace space(2, dims);
    H5::DataSet ds = g_->createDataSet(name, H5::PredType::NATIVE_DOUBLE, space);
    if (!values.empty()) ds.write(values.data(), H5::PredType::NATIVE_DOUBLE);
  } catch (const H5::Exception&) {
    rethrow_write(file_, "dataset " + path_ + "/" + name);
  }
}

void H5Group::write_text(const std::string& name, const std::string& text) {
  try {
    H5::DataSpace scalar(H5S_SCALAR);
    H5::StrType t = string_type();
    H5::DataSet ds = g_->createDataSet(name, t, scalar);
    const char* p = text.c_str();
    ds.write(&p, t);
  } catch (const H5::Exception&) {
    rethrow_write(file_, "text " + path_ + "/" + name);
  }
}

void H5Group::attribute(const std::string& name, double v) {
  try {
    H5::Attribute a = g_->createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR));
    a.write(H5::PredType::NATIVE_DOUBLE, &v);
  } catch (const H5::Exception&) {
    rethrow_write(file_, "attribute " + path_ + "@" + name);
  }
}

void H5Group::attribute(const std::string& name, std::int64_t v) {
  try {
    H5::Attribute a = g_->createAttribute(name, H5::PredType::NATIVE_INT64, H5::DataSpace(H5S_SCALAR));
    a.write(H5::PredType::NATIVE_INT64, &v);
  } catch (const H5::Exception&) {
    rethrow_write(file_, "attribute " + path_ + "@" + name);
  }
}

void H5Group::attribute(const std::string& name, const std::string& v) {
  try {
    H5::StrType t = string_type();
    H5::Attribute a = g_->createAttribute(name, t, H5::DataSpace(H5S_SCALAR));
    const char* p = v.c_str();
    a.write(t, &p);
  } catch (const H5::Exception&) {
    rethrow_write(file_, "attribute " + path_ + "@" + name);
  }
}

H5Output::H5Output(const std::string& path, const Layout& layout, bool overwrite)
    : atomic_(path, overwrite) {
  quiet_hdf5();
  try {
    file_ = std::make_unique<H5::H5File>(atomic_.temp_path(), H5F_ACC_TRUNC);
  } catch (const H5::Exception&) {
    rethrow_write(path, "a new file");
  }
  H5Group r = root();
  r.attribute("layout", layout.name);
  r.attribute("layout_version", static_cast<std::int64_t>(layout.version));
}

H5Output::~H5Output() = default;

H5Group H5Output::root() {
  return H5Group(std::make_shared<H5::Group>(file_->openGroup("/")), atomic_.path(), "");
}

void H5Output::commit() {
  try {
    file_->flush(H5F_SCOPE_GLOBAL);
    file_->close();
  } catch (const H5::Exception&) {
    rethrow_write(atomic_.path(), "the file's last blocks");
  }
  atomic_.commit();
}

// ---------------------------------------------------------------- reading

H5InGroup::H5InGroup(std::shared_ptr<H5::Group> g, std::string file, std::string path)
    : g_(std::move(g)), file_(std::move(file)), path_(std::move(path)) {}

void H5InGroup::fail(const std::string& what) const {
  throw IoError(file_, "cannot read " + what + " (the file is damaged or was not written by this version)",
                "Regenerate the file, or check that it is the one you meant");
}

bool H5InGroup::has(const std::string& name) const {
  try {
    return g_->nameExists(name);
  } catch (const H5::Exception&) {
    return false;
  }
}

std::vector<std::string> H5InGroup::children() const {
  std::vector<std::string> out;
  try {
    const hsize_t n = g_->getNumObjs();
    for (hsize_t i = 0; i < n; ++i) out.push_back(g_->getObjnameByIdx(i));
  } catch (const H5::Exception&) {
    fail("the members of " + (path_.empty() ? std::string("/") : path_));
  }
  return out;
}

H5InGroup H5InGroup::group(const std::string& name) const {
  try {
    return H5InGroup(std::make_shared<H5::Group>(g_->openGroup(name)), file_, path_ + "/" + name);
  } catch (const H5::Exception&) {
    fail("group " + path_ + "/" + name);
  }
}

namespace {
template <class T>
std::vector<T> read_all(H5::Group& g, const std::string& name, const H5::PredType& type,
                        std::size_t* rows = nullptr, std::size_t* cols = nullptr) {
  H5::DataSet ds = g.openDataSet(name);
  H5::DataSpace sp = ds.getSpace();
  const int rank = sp.getSimpleExtentNdims();
  hsize_t dims[2] = {0, 1};
  if (rank < 1 || rank > 2) throw H5::DataSetIException("read", "unexpected rank");
  sp.getSimpleExtentDims(dims);
  if (rows) *rows = dims[0];
  if (cols) *cols = rank == 2 ? dims[1] : 1;
  std::vector<T> out(dims[0] * (rank == 2 ? dims[1] : 1));
  if (!out.empty()) ds.read(out.data(), type);
  return out;
}
}  // namespace

std::vector<double> H5InGroup::doubles(const std::string& name) const {
  try {
    return read_all<double>(*g_, name, H5::PredType::NATIVE_DOUBLE);
  } catch (const H5::Exception&) {
    fail("dataset " + path_ + "/" + name);
  }
}

std::vector<std::int64_t> H5InGroup::integers(const std::string& name) const {
  try {
    return read_all<std::int64_t>(*g_, name, H5::PredType::NATIVE_INT64);
  } catch (const H5::Exception&) {
    fail("dataset " + path_ + "/" + name);
  }
}

std::vector<double> H5InGroup::matrix(const std::string& name, std::size_t& rows,
                                      std::size_t& cols) const {
  try {
    return read_all<double>(*g_, name, H5::PredType::NATIVE_DOUBLE, &rows, &cols);
  } catch (const H5::Exception&) {
    fail("dataset " + path_ + "/" + name);
  }
}

std::string H5InGroup::text(const std::string& name) const {
  try {
    H5::DataSet ds = g_->openDataSet(name);
    std::string s;
    ds.read(s, ds.getStrType());
    return s;
  } catch (const H5::Exception&) {
    fail("text " + path_ + "/" + name);
  }
}

bool H5InGroup::has_attribute(const std::string& name) const {
  try {
    return g_->attrExists(name);
  } catch (const H5::Exception&) {
    return false;
  }
}

double H5InGroup::attribute_double(const std::string& name) const {
  try {
    double v = 0;
    g_->openAttribute(name).read(H5::PredType::NATIVE_DOUBLE, &v);
    return v;
  } catch (const H5::Exception&) {
    fail("attribute " + path_ + "@" + name);
  }
}

std::int64_t H5InGroup::attribute_int(const std::string& name) const {
  try {
    std::int64_t v = 0;
    g_->openAttribute(name).read(H5::PredType::NATIVE_INT64, &v);
    return v;
  } catch (const H5::Exception&) {
    fail("attribute " + path_ + "@" + name);
  }
}

std::string H5InGroup::attribute_string(const std::string& name) const {
  try {
    H5::Attribute a = g_->openAttribute(name);
    std::string s;
    a.read(a.getStrType(), s);
    return s;
  } catch (const H5::Exception&) {
    fail("attribute " + path_ + "@" + name);
  }
}

H5Input::H5Input(const std::string& path, const Layout& expected) : path_(path) {
  quiet_hdf5();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw IoError(path, "no such file", "Check the path");
  try {
    if (!H5::H5File::isHdf5(path))
      throw IoError(path, "not an HDF5 file (or truncated before its header)",
                    "Regenerate it; regoseis writes whole files only, so a partial one came from elsewhere");
    file_ = std::make_unique<H5::H5File>(path, H5F_ACC_RDONLY);
  } catch (const H5::Exception&) {
    throw IoError(path, "HDF5 cannot open the file (damaged or truncated)", "Regenerate it");
  }
  H5InGroup r = root();
  if (!r.has_attribute("layout") || !r.has_attribute("layout_version"))
    throw IoError(path, "not a regoseis file (no layout attribute); expected a " + expected.name + " file",
                  "Pass a file that regoseis wrote");
  const std::string name = r.attribute_string("layout");
  version_ = static_cast<int>(r.attribute_int("layout_version"));
  if (name != expected.name)
    throw IoError(path, "is a " + name + " file, expected a " + expected.name + " file",
                  "Pass the right kind of file");
  if (version_ != expected.version)
    throw IoError(path,
                  "has layout version " + std::to_string(version_) + " of " + name +
                      ", this build reads version " + std::to_string(expected.version),
                  "Regenerate it with this version of regoseis (see docs/file_formats.md)");
}

H5Input::~H5Input() = default;

H5InGroup H5Input::root() const {
  try {
    return H5InGroup(std::make_shared<H5::Group>(file_->openGroup("/")), path_, "");
  } catch (const H5::Exception&) {
    throw IoError(path_, "HDF5 cannot open the root group (damaged file)", "Regenerate it");
  }
}

}  // namespace regoseis::io

#include "io/hdf5_file.hpp"

#include "core/diagnostics.hpp"

namespace dpm {
namespace {

// HDF5 prints its error stack to stderr by default; the output reports errors itself.
void silenceHdf5() {
  static const bool silenced = [] { return H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0; }();
  (void)silenced;
}

// The most specific message on HDF5's error stack (the stack lists every layer; the innermost says what
// actually went wrong: "No such file or directory", "name already exists"), then clears the stack.
std::string hdf5Message() {
  std::string message;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* error, void* out) -> herr_t {
        if (n == 0 && error->desc) *static_cast<std::string*>(out) = error->desc;
        return 0;
      },
      &message);
  H5Eclear2(H5E_DEFAULT);
  return message.empty() ? "no further detail from HDF5" : message;
}

// File access without HDF5's file lock: a user reading the file (h5py holds it open with a shared lock)
// must not make the next snapshot fail and the run stop. The file is complete between snapshots, so a
// reader sees finished snapshots; one that reads during a write may see an error and opens the file again.
H5Handle unlockedAccess() {
  H5Handle properties(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
#if H5_VERSION_GE(1, 10, 7)
  H5Pset_file_locking(properties.get(), false, true);
#endif
  return properties;
}

// Creation properties without modification times in object headers (HDF5 records them by default, in
// seconds): the file's bytes then depend only on what was written, so two runs of a case, or a run
// continued from a checkpoint and one that never stopped, write the same file.
H5Handle untimed(hid_t propertyClass) {
  H5Handle properties(H5Pcreate(propertyClass), H5Pclose);
  H5Pset_obj_track_times(properties.get(), false);
  return properties;
}

H5Handle stringType() {
  H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

}  // namespace

H5Handle& H5Handle::operator=(H5Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = other.id_;
    close_ = other.close_;
    other.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void H5Handle::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = H5I_INVALID_HID;
}

bool H5Handle::close() {
  if (id_ < 0) return true;
  const bool ok = close_(id_) >= 0;
  id_ = H5I_INVALID_HID;
  return ok;
}

Hdf5File Hdf5File::create(const std::filesystem::path& path) {
  silenceHdf5();
  const H5Handle access = unlockedAccess();  // alive until the check: any HDF5 call clears the error stack
  H5Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose);
  Hdf5File f(path, H5Handle());
  if (!file.valid()) f.fail("cannot create");
  f.file_ = std::move(file);
  return f;
}

Hdf5File Hdf5File::open(const std::filesystem::path& path, unsigned flags) {
  silenceHdf5();
  const H5Handle access = unlockedAccess();
  H5Handle file(H5Fopen(path.c_str(), flags, access.get()), H5Fclose);
  Hdf5File f(path, H5Handle());
  if (!file.valid()) f.fail("cannot open");
  f.file_ = std::move(file);
  return f;
}

Hdf5File Hdf5File::openForAppend(const std::filesystem::path& path) { return open(path, H5F_ACC_RDWR); }

Hdf5File Hdf5File::openForReading(const std::filesystem::path& path) { return open(path, H5F_ACC_RDONLY); }

void Hdf5File::flushAndClose() {
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) fail("cannot flush");
  if (!file_.close()) fail("cannot close");
}

void Hdf5File::fail(const std::string& doing) const {
  throw RunError(doing + " HDF5 file '" + path_.string() + "': " + hdf5Message());
}

H5Handle Hdf5File::createGroup(hid_t parent, const std::string& name) const {
  const H5Handle properties = untimed(H5P_GROUP_CREATE);
  H5Handle g(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, properties.get(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) fail("cannot create group '" + name + "' in");
  return g;
}

H5Handle Hdf5File::openGroup(hid_t parent, const std::string& name) const {
  H5Handle g(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) fail("cannot open group '" + name + "' in");
  return g;
}

H5Handle Hdf5File::openDataset(hid_t parent, const std::string& name) const {
  H5Handle d(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail("cannot open dataset '" + name + "' in");
  return d;
}

bool Hdf5File::exists(hid_t parent, const std::string& name) const {
  const htri_t found = H5Lexists(parent, name.c_str(), H5P_DEFAULT);
  if (found < 0) fail("cannot look for '" + name + "' in");
  return found > 0;
}

std::vector<std::string> Hdf5File::children(hid_t group) const {
  // By index and name rather than H5Literate, whose callback type differs between HDF5 1.10 and 1.12.
  H5G_info_t info;
  if (H5Gget_info(group, &info) < 0) fail("cannot list a group of");
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t length = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    if (length < 0) fail("cannot list a group of");
    std::string name(static_cast<std::size_t>(length) + 1, '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(length));
    names.push_back(std::move(name));
  }
  return names;
}

void Hdf5File::remove(hid_t parent, const std::string& name) const {
  if (H5Ldelete(parent, name.c_str(), H5P_DEFAULT) < 0) fail("cannot delete '" + name + "' from");
}

void Hdf5File::setAttribute(hid_t object, const std::string& name, const std::string& value) const {
  const H5Handle type = stringType();
  const H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const H5Handle a(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const char* text = value.c_str();
  if (!a.valid() || H5Awrite(a.get(), type.get(), &text) < 0) fail("cannot write attribute '" + name + "' in");
}

void Hdf5File::setScalarAttribute(hid_t object, const std::string& name, hid_t fileType, hid_t memoryType,
                                  const void* value) const {
  const H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const H5Handle a(H5Acreate2(object, name.c_str(), fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  // fail() before the handles close: closing them is an HDF5 call, which would clear the error stack.
  if (!a.valid() || H5Awrite(a.get(), memoryType, value) < 0) fail("cannot write attribute '" + name + "' in");
}

void Hdf5File::setAttribute(hid_t object, const std::string& name, double value) const {
  setScalarAttribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void Hdf5File::setAttribute(hid_t object, const std::string& name, std::int64_t value) const {
  setScalarAttribute(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void Hdf5File::setAttribute(hid_t object, const std::string& name, std::int32_t value) const {
  setScalarAttribute(object, name, H5T_STD_I32LE, H5T_NATIVE_INT32, &value);
}

bool Hdf5File::hasAttribute(hid_t object, const std::string& name) const {
  const htri_t found = H5Aexists(object, name.c_str());
  if (found < 0) fail("cannot look for attribute '" + name + "' in");
  return found > 0;
}

std::string Hdf5File::stringAttribute(hid_t object, const std::string& name) const {
  const H5Handle a(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!a.valid()) fail("cannot find attribute '" + name + "' in");
  const H5Handle stored(H5Aget_type(a.get()), H5Tclose);
  if (H5Tget_class(stored.get()) != H5T_STRING || H5Tis_variable_str(stored.get()) <= 0)
    throw RunError("attribute '" + name + "' in HDF5 file '" + path_.string() + "' is not a text");
  const H5Handle type = stringType();
  char* text = nullptr;
  if (H5Aread(a.get(), type.get(), &text) < 0) fail("cannot read attribute '" + name + "' in");
  std::string value = text ? text : "";
  H5free_memory(text);
  return value;
}

void Hdf5File::writeArray(hid_t group, const std::string& name, hid_t fileType, hid_t memoryType, const void* data,
                          std::uint64_t rows, std::uint64_t columns, const std::string& unit,
                          const std::string& description) const {
  writeShaped(group, name, fileType, memoryType, data, columns > 1 ? std::vector<std::uint64_t>{rows, columns}
                                                                   : std::vector<std::uint64_t>{rows},
              unit, description);
}

void Hdf5File::writeShaped(hid_t group, const std::string& name, hid_t fileType, hid_t memoryType, const void* data,
                           const std::vector<std::uint64_t>& shape, const std::string& unit,
                           const std::string& description) const {
  const std::vector<hsize_t> dims(shape.begin(), shape.end());
  const H5Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  const H5Handle properties = untimed(H5P_DATASET_CREATE);
  const H5Handle d(H5Dcreate2(group, name.c_str(), fileType, space.get(), H5P_DEFAULT, properties.get(), H5P_DEFAULT),
                   H5Dclose);
  if (!d.valid()) fail("cannot create dataset '" + name + "' in");
  std::uint64_t values = 1;
  for (auto n : shape) values *= n;
  // An empty dataset (no contacts) has its shape, (0,) or (0, 3), and nothing to write.
  if (values > 0 && H5Dwrite(d.get(), memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail("cannot write dataset '" + name + "' in");
  setAttribute(d.get(), "unit", unit);
  setAttribute(d.get(), "description", description);
}

void Hdf5File::writeReals(hid_t group, const std::string& name, const std::vector<double>& values,
                          const std::vector<std::uint64_t>& shape, const std::string& unit,
                          const std::string& description) const {
  writeShaped(group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), shape, unit, description);
}

void Hdf5File::writeColumn(hid_t group, const std::string& name, const std::vector<double>& values,
                           const std::string& unit, const std::string& description) const {
  writeArray(group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), values.size(), 1, unit, description);
}

void Hdf5File::writeColumn(hid_t group, const std::string& name, const std::vector<std::uint64_t>& values,
                           const std::string& unit, const std::string& description) const {
  writeArray(group, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, values.data(), values.size(), 1, unit, description);
}

void Hdf5File::writeColumn(hid_t group, const std::string& name, const std::vector<std::int32_t>& values,
                           const std::string& unit, const std::string& description) const {
  writeArray(group, name, H5T_STD_I32LE, H5T_NATIVE_INT32, values.data(), values.size(), 1, unit, description);
}

void Hdf5File::writeVectors(hid_t group, const std::string& name, const std::vector<Vec3>& values,
                            const std::string& unit, const std::string& description) const {
  std::vector<double> flat;  // row-major n x 3 (a Vec3 is three packed doubles, but say so explicitly)
  flat.reserve(3 * values.size());
  for (const auto& v : values) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
  writeArray(group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, flat.data(), values.size(), 3, unit, description);
}

void Hdf5File::createSeries(hid_t parent, const std::string& name, hid_t fileType, const std::string& unit,
                            const std::string& description) const {
  const hsize_t none[1] = {0}, unlimited[1] = {H5S_UNLIMITED}, chunk[1] = {512};
  const H5Handle space(H5Screate_simple(1, none, unlimited), H5Sclose);
  const H5Handle properties = untimed(H5P_DATASET_CREATE);
  H5Pset_chunk(properties.get(), 1, chunk);  // extendible datasets must be chunked
  const H5Handle d(H5Dcreate2(parent, name.c_str(), fileType, space.get(), H5P_DEFAULT, properties.get(), H5P_DEFAULT),
                   H5Dclose);
  if (!d.valid()) fail("cannot create dataset '" + name + "' in");
  setAttribute(d.get(), "unit", unit);
  setAttribute(d.get(), "description", description);
}

std::uint64_t Hdf5File::seriesLength(hid_t parent, const std::string& name) const {
  const H5Handle d = openDataset(parent, name);
  const H5Handle space(H5Dget_space(d.get()), H5Sclose);
  hsize_t dims[1] = {0};
  if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) != 1 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
    throw RunError("dataset '" + name + "' in HDF5 file '" + path_.string() + "' is not a 1-D series");
  return dims[0];
}

std::uint64_t Hdf5File::rowsOf(hid_t group, const std::string& name, std::uint64_t columns) const {
  const H5Handle d = openDataset(group, name);
  const H5Handle space(H5Dget_space(d.get()), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  hsize_t dims[2] = {0, 0};
  if (rank != (columns > 1 ? 2 : 1) || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0 ||
      (columns > 1 && dims[1] != columns))
    throw RunError("dataset '" + name + "' in HDF5 file '" + path_.string() + "' does not have the shape (n" +
                   (columns > 1 ? ", " + std::to_string(columns) : std::string()) + ")");
  return dims[0];
}

void Hdf5File::readArray(hid_t group, const std::string& name, hid_t memoryType, void* data, std::uint64_t rows) const {
  const H5Handle d = openDataset(group, name);
  // HDF5 converts the stored type to the memory type (values that do not fit fail the read).
  if (rows > 0 && H5Dread(d.get(), memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail("cannot read dataset '" + name + "' in");
}

std::vector<double> Hdf5File::readReals(hid_t group, const std::string& name, std::uint64_t columns) const {
  const std::uint64_t rows = rowsOf(group, name, columns);
  std::vector<double> values(rows * columns);
  readArray(group, name, H5T_NATIVE_DOUBLE, values.data(), rows);
  return values;
}

std::vector<std::int32_t> Hdf5File::readInt32s(hid_t group, const std::string& name) const {
  const std::uint64_t rows = rowsOf(group, name, 1);
  std::vector<std::int32_t> values(rows);
  readArray(group, name, H5T_NATIVE_INT32, values.data(), rows);
  return values;
}

std::vector<std::uint64_t> Hdf5File::readUInt64s(hid_t group, const std::string& name) const {
  const std::uint64_t rows = rowsOf(group, name, 1);
  std::vector<std::uint64_t> values(rows);
  readArray(group, name, H5T_NATIVE_UINT64, values.data(), rows);
  return values;
}

std::vector<Vec3> Hdf5File::readVectors(hid_t group, const std::string& name) const {
  const std::vector<double> flat = readReals(group, name, 3);
  std::vector<Vec3> values(flat.size() / 3);
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = Vec3(flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]);
  return values;
}

void Hdf5File::appendValue(hid_t parent, const std::string& name, hid_t memoryType, const void* value) const {
  const H5Handle d = openDataset(parent, name);
  const H5Handle before(H5Dget_space(d.get()), H5Sclose);
  hsize_t n[1] = {0};
  H5Sget_simple_extent_dims(before.get(), n, nullptr);
  const hsize_t grown[1] = {n[0] + 1}, one[1] = {1};
  if (H5Dset_extent(d.get(), grown) < 0) fail("cannot extend '" + name + "' in");
  const H5Handle space(H5Dget_space(d.get()), H5Sclose);
  const H5Handle memory(H5Screate_simple(1, one, nullptr), H5Sclose);
  if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, n, nullptr, one, nullptr) < 0 ||
      H5Dwrite(d.get(), memoryType, memory.get(), space.get(), H5P_DEFAULT, value) < 0)
    fail("cannot append to '" + name + "' in");
}

void Hdf5File::appendToSeries(hid_t parent, const std::string& name, double value) const {
  appendValue(parent, name, H5T_NATIVE_DOUBLE, &value);
}

void Hdf5File::appendToSeries(hid_t parent, const std::string& name, std::int64_t value) const {
  appendValue(parent, name, H5T_NATIVE_INT64, &value);
}

void Hdf5File::resizeSeries(hid_t parent, const std::string& name, std::uint64_t length) const {
  const H5Handle d = openDataset(parent, name);
  const hsize_t n[1] = {length};
  if (H5Dset_extent(d.get(), n) < 0) fail("cannot shrink '" + name + "' in");
}

}  // namespace dpm

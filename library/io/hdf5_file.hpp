#pragma once
// A thin layer over the HDF5 C API for the 'hdf5' output: handles that close themselves, and every
// failure turned into a RunError naming the file, what was being done and HDF5's own innermost message.
// HDF5's automatic error printing is switched off, so nothing of it reaches stderr.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace dpm {

// One HDF5 identifier (file, group, dataset, dataspace, type, attribute, property list), closed on
// destruction with the function that matches its kind.
class H5Handle {
 public:
  using Close = herr_t (*)(hid_t);
  H5Handle() = default;
  H5Handle(hid_t id, Close close) : id_(id), close_(close) {}
  H5Handle(H5Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = H5I_INVALID_HID; }
  H5Handle& operator=(H5Handle&& other) noexcept;
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  ~H5Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();
  // Closes now and reports whether HDF5 managed (the file's close is where buffered data is written).
  bool close();

 private:
  hid_t id_ = H5I_INVALID_HID;
  Close close_ = nullptr;
};

// An open HDF5 file and the operations the snapshot layout needs; each throws RunError on failure.
class Hdf5File {
 public:
  static Hdf5File create(const std::filesystem::path& path);  // replaces any file of that name
  static Hdf5File openForAppend(const std::filesystem::path& path);
  static Hdf5File openForReading(const std::filesystem::path& path);  // read only (from_file reads a run's output)
  // H5Fflush and H5Fclose: after this the file on disk holds everything written so far.
  void flushAndClose();

  hid_t root() const { return file_.get(); }
  const std::filesystem::path& path() const { return path_; }

  H5Handle createGroup(hid_t parent, const std::string& name) const;
  H5Handle openGroup(hid_t parent, const std::string& name) const;
  H5Handle openDataset(hid_t parent, const std::string& name) const;
  bool exists(hid_t parent, const std::string& name) const;
  std::vector<std::string> children(hid_t group) const;  // link names, in name order
  void remove(hid_t parent, const std::string& name) const;

  void setAttribute(hid_t object, const std::string& name, const std::string& value) const;
  void setAttribute(hid_t object, const std::string& name, double value) const;
  void setAttribute(hid_t object, const std::string& name, std::int64_t value) const;
  void setAttribute(hid_t object, const std::string& name, std::int32_t value) const;
  bool hasAttribute(hid_t object, const std::string& name) const;
  std::string stringAttribute(hid_t object, const std::string& name) const;

  // A dataset of n values (or n x 3 for vectors) with its `unit` and `description` attributes.
  void writeColumn(hid_t group, const std::string& name, const std::vector<double>& values, const std::string& unit,
                   const std::string& description) const;
  void writeColumn(hid_t group, const std::string& name, const std::vector<std::uint64_t>& values,
                   const std::string& unit, const std::string& description) const;
  void writeColumn(hid_t group, const std::string& name, const std::vector<std::int32_t>& values,
                   const std::string& unit, const std::string& description) const;
  void writeVectors(hid_t group, const std::string& name, const std::vector<Vec3>& values, const std::string& unit,
                    const std::string& description) const;

  // A dataset of any shape (row-major, the last index fastest), with its `unit` and `description`.
  void writeReals(hid_t group, const std::string& name, const std::vector<double>& values,
                  const std::vector<std::uint64_t>& shape, const std::string& unit, const std::string& description) const;

  // A dataset read whole, converted to the memory type: n values, or n x 3 flattened row by row for vectors
  // (`columns` 1 or 3: a dataset of another shape is refused).
  std::vector<double> readReals(hid_t group, const std::string& name, std::uint64_t columns = 1) const;
  std::vector<std::int32_t> readInt32s(hid_t group, const std::string& name) const;
  std::vector<std::uint64_t> readUInt64s(hid_t group, const std::string& name) const;
  std::vector<Vec3> readVectors(hid_t group, const std::string& name) const;

  // 1-D datasets that grow by one value per snapshot (/time, /step).
  void createSeries(hid_t parent, const std::string& name, hid_t fileType, const std::string& unit,
                    const std::string& description) const;
  std::uint64_t seriesLength(hid_t parent, const std::string& name) const;
  void appendToSeries(hid_t parent, const std::string& name, double value) const;
  void appendToSeries(hid_t parent, const std::string& name, std::int64_t value) const;
  void resizeSeries(hid_t parent, const std::string& name, std::uint64_t length) const;

  // Throws RunError "<doing> HDF5 file '<path>': <HDF5's message>". Call it right after the failing
  // call: any further HDF5 call (closing a handle too) clears the error stack the message comes from.
  [[noreturn]] void fail(const std::string& doing) const;

 private:
  Hdf5File(std::filesystem::path path, H5Handle file) : path_(std::move(path)), file_(std::move(file)) {}
  void writeShaped(hid_t group, const std::string& name, hid_t fileType, hid_t memoryType, const void* data,
                   const std::vector<std::uint64_t>& shape, const std::string& unit, const std::string& description) const;
  void writeArray(hid_t group, const std::string& name, hid_t fileType, hid_t memoryType, const void* data,
                  std::uint64_t rows, std::uint64_t columns, const std::string& unit, const std::string& description) const;
  void readArray(hid_t group, const std::string& name, hid_t memoryType, void* data, std::uint64_t rows) const;
  std::uint64_t rowsOf(hid_t group, const std::string& name, std::uint64_t columns) const;
  static Hdf5File open(const std::filesystem::path& path, unsigned flags);  // H5F_ACC_RDWR or H5F_ACC_RDONLY
  void appendValue(hid_t parent, const std::string& name, hid_t memoryType, const void* value) const;
  void setScalarAttribute(hid_t object, const std::string& name, hid_t fileType, hid_t memoryType,
                          const void* value) const;

  std::filesystem::path path_;
  H5Handle file_;
};

}  // namespace dpm

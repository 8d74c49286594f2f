#pragma once
// A ParaView time series (.pvd): an index of snapshot files with their times, rewritten atomically
// after every snapshot so that it is valid whenever the run stops. After a restart the index is rewritten
// from the entries saved in the checkpoint, which drops any snapshot a killed run wrote after it.
#include <filesystem>
#include <string>
#include <vector>

namespace dpm {

class BinaryReader;
class BinaryWriter;

class PvdSeries {
 public:
  struct Entry {
    double time;
    std::string dataset;  // relative to the .pvd's folder
    int part;
  };

  explicit PvdSeries(std::filesystem::path file) : file_(std::move(file)) {}
  // `dataset` is relative to the .pvd's folder.
  void add(double time, const std::string& dataset, int part = 0);
  const std::filesystem::path& file() const { return file_; }
  std::size_t size() const { return entries_.size(); }
  const std::vector<Entry>& entries() const { return entries_; }

  // Replaces the entries and rewrites the file (a restart).
  void restore(std::vector<Entry> entries);
  void saveState(BinaryWriter& out) const;
  // Reads what saveState wrote, without touching any file (restore() writes them). FormatError on
  // entries no run writes: more than kMaxSnapshots, times not finite or not increasing, names that are
  // not plain file names.
  static std::vector<Entry> readState(BinaryReader& in);

 private:
  void rewrite() const;
  std::filesystem::path file_;
  std::vector<Entry> entries_;
};

}  // namespace dpm

#pragma once
// A ParaView time series (.pvd): an index of snapshot files with their times, rewritten atomically
// after every snapshot so that it is valid whenever the run stops.
#include <filesystem>
#include <string>
#include <vector>

namespace dpm {

class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path file) : file_(std::move(file)) {}
  // `dataset` is relative to the .pvd's folder.
  void add(double time, const std::string& dataset, int part = 0);
  const std::filesystem::path& file() const { return file_; }
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    double time;
    std::string dataset;
    int part;
  };
  std::filesystem::path file_;
  std::vector<Entry> entries_;
};

}  // namespace dpm

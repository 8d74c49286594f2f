#include "io/pvd_series.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <iomanip>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/binary_stream.hpp"
#include "io/snapshot_schedule.hpp"

namespace dpm {

void PvdSeries::add(double time, const std::string& dataset, int part) {
  entries_.push_back({time, dataset, part});
  rewrite();
}

void PvdSeries::restore(std::vector<Entry> entries) {
  entries_ = std::move(entries);
  rewrite();
}

void PvdSeries::rewrite() const {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& e : entries_)
    xml << "    <DataSet timestep=\"" << std::setprecision(17) << e.time << "\" group=\"\" part=\"" << e.part
        << "\" file=\"" << e.dataset << "\"/>\n";
  xml << "  </Collection>\n</VTKFile>\n";
  writeFileAtomically(file_, xml.str());
}

void PvdSeries::saveState(BinaryWriter& out) const {
  out.put<std::uint64_t>(entries_.size());
  for (const auto& e : entries_) {
    out.put<double>(e.time);
    out.putString(e.dataset);
    out.put<std::int32_t>(e.part);
  }
}

std::vector<PvdSeries::Entry> PvdSeries::readState(BinaryReader& in) {
  const auto n = in.getCount(kMaxSnapshots, "entries in a .pvd series");
  std::vector<Entry> entries;
  for (std::uint64_t k = 0; k < n; ++k) {
    Entry e;
    e.time = in.get<double>();
    e.dataset = in.getString();
    e.part = in.get<std::int32_t>();
    const std::string at = "series entry " + std::to_string(k) + ": ";
    if (!std::isfinite(e.time)) in.fail(at + "the time is not finite");
    if (!entries.empty() && e.time <= entries.back().time) in.fail(at + "the times do not increase");
    // The name goes into XML and names a file next to the series: only plain names a run writes.
    const bool plain = !e.dataset.empty() && e.dataset.size() < 256 && e.dataset.find("..") == std::string::npos &&
                       std::all_of(e.dataset.begin(), e.dataset.end(), [](char c) {
                         return c > ' ' && c < 127 && std::string_view("/\\\"<>&").find(c) == std::string_view::npos;
                       });
    if (!plain) in.fail(at + "the file name is not a plain file name");
    if (e.part < 0) in.fail(at + "the part number is negative");
    entries.push_back(std::move(e));
  }
  return entries;
}

}  // namespace dpm

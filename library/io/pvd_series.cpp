#include "io/pvd_series.hpp"

#include <iomanip>
#include <sstream>

#include "io/atomic_file.hpp"

namespace dpm {

void PvdSeries::add(double time, const std::string& dataset, int part) {
  entries_.push_back({time, dataset, part});
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& e : entries_)
    xml << "    <DataSet timestep=\"" << std::setprecision(17) << e.time << "\" group=\"\" part=\"" << e.part
        << "\" file=\"" << e.dataset << "\"/>\n";
  xml << "  </Collection>\n</VTKFile>\n";
  writeFileAtomically(file_, xml.str());
}

}  // namespace dpm

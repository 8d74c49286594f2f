#pragma once
// Reading back what the VTK output wrote, for the tests of that output: the series index and one PolyData file.
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace dpm::test {

// The (time, file) entries of a ParaView .pvd series, in file order.
inline std::vector<std::pair<double, std::string>> pvdEntries(const std::filesystem::path& pvd) {
  std::ifstream in(pvd);
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  std::vector<std::pair<double, std::string>> entries;
  const std::regex dataset(R"re(<DataSet timestep="([^"]+)"[^>]*file="([^"]+)")re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset); it != std::sregex_iterator(); ++it)
    entries.emplace_back(std::stod((*it)[1]), (*it)[2]);
  return entries;
}

inline vtkSmartPointer<vtkPolyData> readPolyData(const std::filesystem::path& file) {
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
  return data;
}

}  // namespace dpm::test

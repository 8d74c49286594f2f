#pragma once
// Writes a VTK XML data set atomically (a temporary file renamed into place): a kill never leaves half a file.
#include <vtkSmartPointer.h>

#include <filesystem>
#include <system_error>

#include "core/diagnostics.hpp"
#include "io/atomic_file.hpp"

namespace dpm {

template <class Writer, class Data>
void writeVtk(const std::filesystem::path& target, Data data) {
  const auto temporary = temporaryPathFor(target);
  auto writer = vtkSmartPointer<Writer>::New();
  writer->SetFileName(temporary.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  if (writer->Write() != 1) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw RunError("VTK could not write '" + target.string() + "' (disk full or no permission?)");
  }
  commitFile(temporary, target);
}

}  // namespace dpm

#pragma once
// PNG plots of a coarse-graining stage's profiles (format png, one resolved direction): one picture per field
// (FILE_<field>.png, FILE_<field>_<species>.png for a species' own), the field against the resolved
// coordinate in its last frame; a vector's components, a tensor's six independent ones (xx yy zz xy xz yz) or
// the species of a per-species field as separate lines. For a quick look: FILE.csv and FILE.h5 hold every
// frame exactly.
#include <filesystem>
#include <string>
#include <vector>

#include "cg/cg_accumulator.hpp"

namespace dpm {

// Writes the plots of `frame` into `folder`; returns the files written.
std::vector<std::filesystem::path> writeCgProfilePlots(const std::filesystem::path& folder, const CgSettings& settings,
                                                       const CgGrid& grid, const CgFrame& frame);
// The files writeCgProfilePlots writes, as a glob for the stage's file list.
std::string cgProfilePlotPattern(const CgSettings& settings);

}  // namespace dpm

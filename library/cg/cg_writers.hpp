#pragma once
// Where a coarse-graining stage's frames go: one HDF5 file with every frame (FILE.h5), a VTK image-data
// series for ParaView (FILE_NNNNNN.vti, FILE.pvd; cylindrical: a structured grid, FILE_NNNNNN.vts), a CSV table of profiles (FILE.csv) and PNG plots of the
// last frame's profiles (cg_profile_plots.hpp), written when the stage closes. The layouts are in
// docs/coarse-graining.md. A frame is written whole when it is complete; after a restart the files are cut
// back to the frames the checkpoint had written.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cg/cg_accumulator.hpp"
#include "io/pvd_series.hpp"

namespace dpm {

class BinaryReader;
class BinaryWriter;

class CgWriters {
 public:
  CgWriters(const CgSettings& settings, const CgGrid& grid);
  std::vector<std::string> fileNames() const;
  void open(const std::filesystem::path& folder);
  void write(const CgFrame& frame, const CgKernel& kernel);
  // After the last frame: the plots of it (format png), if this process wrote one.
  void close();
  std::vector<std::filesystem::path> files() const;  // the ones a user opens
  void saveState(BinaryWriter& out) const;
  // `frames`: how many the checkpoint had written (the accumulator's count); later ones are removed.
  void resume(const std::filesystem::path& folder, BinaryReader& in, std::uint64_t frames);

 private:
  void writeHdf5(const CgFrame& frame, const CgKernel& kernel) const;
  void writeVti(const CgFrame& frame);
  void writeVts(const CgFrame& frame);
  std::string vtkExtension() const;
  void writeCsv(const CgFrame& frame);
  std::string csvHeader(const CgFrame& frame) const;
  const CgSettings& settings_;
  const CgGrid& grid_;
  std::filesystem::path folder_;
  std::optional<PvdSeries> pvd_;
  std::uint64_t csvBytes_ = 0;
  std::optional<CgFrame> lastFrame_;  // format png
  std::vector<std::filesystem::path> plots_;
};

// The name of a field's values in files: "density", or "density_small" for a species' own.
std::string cgValueName(const CgFieldValues& f);
// The names of a field's components: "" for one, "x" .. "z" for a vector, "xx" .. "zz" for a tensor (cylindrical:
// "r", "theta", "z" and "rr", "rtheta", ...), the species' names for per-species fields.
std::vector<std::string> cgComponentNames(const CgFieldValues& f, const CgSettings& settings);

}  // namespace dpm

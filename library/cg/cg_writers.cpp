#include "cg/cg_writers.hpp"

#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLStructuredGridWriter.h>

#include <fstream>
#include <sstream>

#include "cg/cg_cylinder.hpp"
#include "cg/cg_profile_plots.hpp"
#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "io/binary_stream.hpp"
#include "io/hdf5_file.hpp"
#include "io/hdf5_layout.hpp"
#include "io/snapshot_files.hpp"
#include "io/vtk_write.hpp"

namespace dpm {
namespace {

constexpr const char* kCgFormatName = "dpmapp-cg";

bool cylindrical(const CgSettings& s) { return s.coordinates == CgCoordinates::Cylindrical; }

// The resolved and averaged directions' names: "xz" and "y"; cylindrical, comma-separated: "r,z" and "theta".
std::pair<std::string, std::string> directionNames(const CgSettings& s) {
  std::string resolved, averaged;
  const std::string separator = cylindrical(s) ? "," : "";
  for (int a = 0; a < 3; ++a) {
    std::string& to = std::find(s.resolved.begin(), s.resolved.end(), a) != s.resolved.end() ? resolved : averaged;
    to += (to.empty() ? "" : separator) + cgAxisName(s, a);
  }
  return {resolved, averaged};
}

std::vector<double> asVector(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// A field's values as a VTK point array, named as in the other files.
vtkSmartPointer<vtkDoubleArray> pointArray(const CgFieldValues& v, long points) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(cgValueName(v).c_str());
  array->SetNumberOfComponents(v.components);
  array->SetNumberOfTuples(points);
  for (long k = 0; k < points; ++k) array->SetTypedTuple(k, v.values.data() + k * v.components);
  return array;
}

}  // namespace

std::string cgValueName(const CgFieldValues& f) { return f.group.empty() ? f.info->name : f.info->name + "_" + f.group; }

std::vector<std::string> cgComponentNames(const CgFieldValues& f, const CgSettings& settings) {
  if (f.info->components < 0) return settings.speciesNames;
  if (f.components == 1) return {""};
  if (f.components == 4) return {"1", "2", "3", "4"};
  std::vector<std::string> names;
  for (int a = 0; a < 3; ++a) {
    if (f.components == 3) names.push_back(cgAxisName(settings, a));
    if (f.components == 9)
      for (int b = 0; b < 3; ++b) names.push_back(std::string(cgAxisName(settings, a)) + cgAxisName(settings, b));
  }
  return names;
}

CgWriters::CgWriters(const CgSettings& settings, const CgGrid& grid) : settings_(settings), grid_(grid) {}

std::vector<std::string> CgWriters::fileNames() const {
  std::vector<std::string> names;
  if (settings_.hdf5) names.push_back(settings_.file + ".h5");
  if (settings_.vtk) names.push_back(settings_.file + "_*." + vtkExtension()), names.push_back(settings_.file + ".pvd");
  if (settings_.csv) names.push_back(settings_.file + ".csv");
  if (settings_.png) names.push_back(cgProfilePlotPattern(settings_));
  return names;
}

std::string CgWriters::vtkExtension() const { return cylindrical(settings_) ? "vts" : "vti"; }

std::vector<std::filesystem::path> CgWriters::files() const {
  std::vector<std::filesystem::path> files;
  if (settings_.hdf5) files.push_back(folder_ / (settings_.file + ".h5"));
  if (settings_.vtk) files.push_back(folder_ / (settings_.file + ".pvd"));
  if (settings_.csv) files.push_back(folder_ / (settings_.file + ".csv"));
  files.insert(files.end(), plots_.begin(), plots_.end());
  return files;
}

void CgWriters::open(const std::filesystem::path& folder) {
  folder_ = folder;
  csvBytes_ = 0;
  if (settings_.hdf5) {
    Hdf5File f = Hdf5File::create(folder_ / (settings_.file + ".h5"));
    f.setAttribute(f.root(), "format", std::string(kCgFormatName));
    f.setAttribute(f.root(), "layout_version", std::int32_t{1});
    const char* kernels[] = {"gaussian", "lucy", "heaviside"};
    f.setAttribute(f.root(), "kernel", std::string(kernels[static_cast<int>(settings_.kernel)]));
    const char* modes[] = {"instantaneous", "average", "smoothed"};
    f.setAttribute(f.root(), "mode", std::string(modes[static_cast<int>(settings_.mode)]));
    f.setAttribute(f.root(), "coordinates", std::string(cylindrical(settings_) ? "cylindrical" : "cartesian"));
    const auto [resolved, averaged] = directionNames(settings_);
    f.setAttribute(f.root(), "resolved", resolved);
    f.setAttribute(f.root(), "averaged", averaged);
    const H5Handle grid = f.createGroup(f.root(), "grid");
    for (const CgAxis& a : grid_.axes()) {
      std::vector<double> x(static_cast<std::size_t>(a.points));
      for (long k = 0; k < a.points; ++k) x[static_cast<std::size_t>(k)] = a.coordinate(k);
      f.writeColumn(grid.get(), cgAxisName(settings_, a.axis), x, cgAxisUnit(settings_, a.axis), "grid point coordinates (cell centres)");
    }
    const std::string units = cylindrical(settings_) ? "m, rad, m" : "m";
    const std::string what = cylindrical(settings_) ? " (r, theta, z)" : "";
    f.writeColumn(grid.get(), "min", asVector(settings_.bounds.min), units, "lower corner of the grid and the averaged range" + what);
    f.writeColumn(grid.get(), "max", asVector(settings_.bounds.max), units, "upper corner of the grid and the averaged range" + what);
    if (cylindrical(settings_)) {
      const CgCylinderFrame frame(settings_);
      f.writeColumn(grid.get(), "axis_point", asVector(frame.point), "m", "a point of the axis, where z = 0 (x, y, z)");
      f.writeColumn(grid.get(), "axis_direction", asVector(frame.axis), "1", "the axis' unit direction: z grows along it");
      f.writeColumn(grid.get(), "theta_zero", asVector(frame.e1), "1", "the unit direction of theta = 0");
      f.writeColumn(grid.get(), "theta_quarter", asVector(frame.e2), "1", "the unit direction of theta = 90 degrees: axis x theta_zero");
    }
    f.createGroup(f.root(), "frames");
    f.flushAndClose();
  }
  if (settings_.vtk) pvd_.emplace(folder_ / (settings_.file + ".pvd"));
  if (settings_.csv) {
    const auto path = folder_ / (settings_.file + ".csv");
    if (!std::ofstream(path, std::ios::trunc)) throw RunError("cannot create '" + path.string() + "'");
  }
}

void CgWriters::write(const CgFrame& frame, const CgKernel& kernel) {
  if (settings_.hdf5) writeHdf5(frame, kernel);
  if (settings_.vtk && cylindrical(settings_)) writeVts(frame);
  if (settings_.vtk && !cylindrical(settings_)) writeVti(frame);
  if (settings_.csv) writeCsv(frame);
  if (settings_.png) lastFrame_ = frame;
}

void CgWriters::close() {
  if (lastFrame_) plots_ = writeCgProfilePlots(folder_, settings_, grid_, *lastFrame_);
  lastFrame_.reset();
}

void CgWriters::writeHdf5(const CgFrame& frame, const CgKernel& kernel) const {
  Hdf5File f = Hdf5File::openForAppend(folder_ / (settings_.file + ".h5"));
  const H5Handle frames = f.openGroup(f.root(), "frames");
  const H5Handle g = f.createGroup(frames.get(), snapshotGroupName(frame.number));
  f.setAttribute(g.get(), "time", frame.time);
  f.setAttribute(g.get(), "first_time", frame.firstTime);
  f.setAttribute(g.get(), "last_time", frame.lastTime);
  f.setAttribute(g.get(), "samples", static_cast<std::int64_t>(frame.samples));
  f.setAttribute(g.get(), "width", kernel.width());
  f.setAttribute(g.get(), "cutoff", kernel.cutoff());
  // Shape: the resolved axes with the last one first (z, y, x: C order, x fastest), then the components.
  std::vector<std::uint64_t> shape;
  for (auto a = grid_.axes().rbegin(); a != grid_.axes().rend(); ++a) shape.push_back(static_cast<std::uint64_t>(a->points));
  for (const CgFieldValues& v : frame.fields) {
    auto s = shape;
    if (v.components > 1 || shape.empty()) s.push_back(static_cast<std::uint64_t>(v.components));
    hid_t parent = g.get();
    H5Handle species;
    if (!v.group.empty()) {
      species = f.exists(g.get(), v.group) ? f.openGroup(g.get(), v.group) : f.createGroup(g.get(), v.group);
      parent = species.get();
    }
    f.writeReals(parent, v.info->name, v.values, s, v.info->unit, v.info->description);
  }
  f.flushAndClose();
}

void CgWriters::writeVti(const CgFrame& frame) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  int dims[3] = {1, 1, 1};
  double origin[3], spacing[3];
  for (int a = 0; a < 3; ++a) {  // an averaged direction is one point at the centre of its range
    origin[a] = 0.5 * (settings_.bounds.min[a] + settings_.bounds.max[a]);
    spacing[a] = settings_.bounds.max[a] - settings_.bounds.min[a];
  }
  for (const CgAxis& a : grid_.axes()) {
    dims[a.axis] = static_cast<int>(a.points);
    origin[a.axis] = a.coordinate(0);
    spacing[a.axis] = a.spacing();
  }
  image->SetDimensions(dims);
  image->SetOrigin(origin);
  image->SetSpacing(spacing);
  const long points = grid_.points();
  // VTK's points run x fastest, then y, then z; the grid's run the first resolved axis fastest: the same order.
  for (const CgFieldValues& v : frame.fields) image->GetPointData()->AddArray(pointArray(v, points));
  const std::string name = snapshotFileName(settings_.file, frame.number, "vti");
  writeVtk<vtkXMLImageDataWriter>(folder_ / name, image);
  pvd_->add(frame.time, name);
}

// A structured grid of the points' Cartesian positions (an averaged direction: one point in the middle of its
// range); each field as it is (cylindrical components), and each vector and tensor also in Cartesian components
// (<name>_cartesian), which ParaView's glyphs and filters expect.
void CgWriters::writeVts(const CgFrame& frame) {
  const CgCylinderFrame cylinder(settings_);
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  int dims[3] = {1, 1, 1};
  for (const CgAxis& a : grid_.axes()) dims[a.axis] = static_cast<int>(a.points);
  grid->SetDimensions(dims);
  const long points = grid_.points();
  auto positions = vtkSmartPointer<vtkPoints>::New();
  positions->SetDataTypeToDouble();
  positions->SetNumberOfPoints(points);
  std::vector<Eigen::Matrix3d> bases(static_cast<std::size_t>(points));  // rows e_r, e_theta, e_z
  for (long k = 0; k < points; ++k) {
    const Vec3 q = cgCylindricalPoint(settings_, grid_, k);
    const Vec3 x = cylinder.position(q[0], q[1], q[2]);
    positions->SetPoint(k, x.data());
    Eigen::Matrix3d& b = bases[static_cast<std::size_t>(k)];
    b.row(0) = (std::cos(q[1]) * cylinder.e1 + std::sin(q[1]) * cylinder.e2).transpose();
    b.row(1) = (-std::sin(q[1]) * cylinder.e1 + std::cos(q[1]) * cylinder.e2).transpose();
    b.row(2) = cylinder.axis.transpose();
  }
  grid->SetPoints(positions);
  // VTK's points run i (r) fastest, then j (theta), then k (z): the grid's order.
  for (const CgFieldValues& v : frame.fields) {
    grid->GetPointData()->AddArray(pointArray(v, points));
    if (v.info->components != 3 && v.info->components != 9) continue;
    auto cartesian = vtkSmartPointer<vtkDoubleArray>::New();
    cartesian->SetName((cgValueName(v) + "_cartesian").c_str());
    cartesian->SetNumberOfComponents(v.components);
    cartesian->SetNumberOfTuples(points);
    for (long k = 0; k < points; ++k) {
      const Eigen::Matrix3d& b = bases[static_cast<std::size_t>(k)];
      const double* local = v.values.data() + k * v.components;
      double out[9];
      if (v.components == 3) {
        const Vec3 w = b.transpose() * Vec3(local[0], local[1], local[2]);
        for (int a = 0; a < 3; ++a) out[a] = w[a];
      } else {
        const Eigen::Matrix3d t = b.transpose() * Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(local) * b;
        for (int a = 0; a < 9; ++a) out[a] = t(a / 3, a % 3);
      }
      cartesian->SetTypedTuple(k, out);
    }
    grid->GetPointData()->AddArray(cartesian);
  }
  const std::string name = snapshotFileName(settings_.file, frame.number, "vts");
  writeVtk<vtkXMLStructuredGridWriter>(folder_ / name, grid);
  pvd_->add(frame.time, name);
}

std::string CgWriters::csvHeader(const CgFrame& frame) const {
  std::ostringstream out;
  out << "frame,time";
  if (!grid_.axes().empty()) out << ',' << cgAxisName(settings_, grid_.axes()[0].axis);
  for (const CgFieldValues& v : frame.fields)
    for (const auto& c : cgComponentNames(v, settings_))
      out << ',' << cgValueName(v) << (c.empty() ? "" : "_" + c);
  out << '\n';
  return out.str();
}

void CgWriters::writeCsv(const CgFrame& frame) {
  std::ostringstream out;
  out.precision(17);
  if (csvBytes_ == 0) out << csvHeader(frame);
  for (long k = 0; k < grid_.points(); ++k) {
    out << frame.number << ',' << frame.time;
    if (!grid_.axes().empty()) out << ',' << grid_.axes()[0].coordinate(k);
    for (const CgFieldValues& v : frame.fields)
      for (int c = 0; c < v.components; ++c) out << ',' << v.values[static_cast<std::size_t>(k * v.components + c)];
    out << '\n';
  }
  const auto path = folder_ / (settings_.file + ".csv");
  std::ofstream file(path, std::ios::app | std::ios::binary);
  const std::string text = out.str();
  file << text;
  file.flush();
  if (!file) throw RunError("cannot write '" + path.string() + "' (disk full or no permission?)");
  csvBytes_ += text.size();
}

void CgWriters::saveState(BinaryWriter& out) const {
  out.put<std::uint64_t>(csvBytes_);
  if (pvd_) pvd_->saveState(out);
}

void CgWriters::resume(const std::filesystem::path& folder, BinaryReader& in, std::uint64_t frames) {
  csvBytes_ = in.get<std::uint64_t>();
  const auto entries = settings_.vtk ? PvdSeries::readState(in) : std::vector<PvdSeries::Entry>{};
  // Everything is read and checked; only now touch the folder. What the stopped run wrote after the checkpoint goes.
  folder_ = folder;
  if (settings_.vtk) {
    pvd_.emplace(folder_ / (settings_.file + ".pvd"));
    requireSeriesFiles(pvd_->file(), entries);
    removeSnapshotsFrom(folder_, settings_.file, vtkExtension(), frames);
    pvd_->restore(entries);
  }
  if (settings_.hdf5) {
    const auto path = folder_ / (settings_.file + ".h5");
    if (!std::filesystem::exists(path)) throw RunError("cannot continue '" + path.string() + "': it is missing");
    Hdf5File f = Hdf5File::openForAppend(path);
    if (!f.hasAttribute(f.root(), "format") || f.stringAttribute(f.root(), "format") != kCgFormatName)
      throw RunError("cannot continue '" + path.string() + "': it is not a dpmapp coarse-graining file");
    const H5Handle group = f.openGroup(f.root(), "frames");
    for (const auto& name : f.children(group.get()))
      if (name.find_first_not_of("0123456789") == std::string::npos && std::stoull(name) >= frames)
        f.remove(group.get(), name);
    f.flushAndClose();
  }
  if (settings_.csv) {
    const auto path = folder_ / (settings_.file + ".csv");
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec || size < csvBytes_) throw RunError("cannot continue '" + path.string() + "': it is missing or shorter "
                                               "than at the checkpoint");
    std::filesystem::resize_file(path, csvBytes_);
  }
}

}  // namespace dpm

#pragma once
// Run-time measurements: named quantities of the present state (the kinetic energy, how many particles are in a
// box, a centre of mass, a wall's force, the front of a flow), computed when an event's condition or the
// 'measurement_series' output asks. A case declares them under `measurements`; conditions use them by name.
#include <string>

namespace dpm {

class BinaryReader;
class BinaryWriter;
class Catalog;
class Simulation;

class Measurement {
 public:
  virtual ~Measurement() = default;
  virtual double value(const Simulation& s) const = 0;
  virtual std::string unit() const = 0;  // SI, for the series' header
  // A measurement over an interval (mass_flux) remembers its last evaluation; the checkpoint carries it.
  virtual void saveState(BinaryWriter&) const {}
  virtual void restoreState(BinaryReader&) {}
};

void registerMeasurements(Catalog& catalog);

}  // namespace dpm

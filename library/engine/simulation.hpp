#pragma once
// The engine: the state of a run and the time step, in the order MercuryDPM uses:
// half kick -> drift -> walls move -> boundaries -> ghosts -> neighbour search -> forces -> half kick.
// Written for domain decomposition: only owned particles are integrated, ghosts are rebuilt each step,
// and every interaction with a ghost is resolved by the stable ids, never by storage order.
#include <memory>
#include <string>
#include <vector>

#include <random>

#include "boundaries/boundary.hpp"
#include "expr/parameters.hpp"
#include "insertion/inserter.hpp"
#include "motion/held_motion.hpp"
#include "protocol/protocol.hpp"
#include "contact/contact_energy.hpp"
#include "contact/contact_history.hpp"
#include "contact/contact_table.hpp"
#include "core/box.hpp"
#include "engine/contact_record.hpp"
#include "neighbour/hierarchical_grid.hpp"
#include "neighbour/linked_cells.hpp"
#include "neighbour/pair_list.hpp"
#include "particles/particle_store.hpp"
#include "particles/species.hpp"
#include "walls/wall.hpp"

namespace dpm {

// What happens to a particle whose centre leaves the domain across a face that is not periodic.
enum class OutsideDomain { Delete, Warn, Stop };

struct SimulationSettings {
  double endTime = 0;
  double timeStep = 0;
  Vec3 gravity = Vec3::Zero();
  Box domain;
  Topology topology;
  // An overlap beyond this fraction of the smaller radius stops the run: the contact is far too soft
  // for the impact (particles would pass through each other), and the results would be silently wrong.
  double maxOverlapFraction = 0.5;
  // Initial overlaps accepted up to this fraction of the smaller radius (simulation.initial_overlap; 0: none,
  // beyond the start-up tolerance). With `offsetInitialOverlaps` each contact overlapping at the start keeps that
  // overlap as an offset which its normal force does not count, F = F(overlap - offset), so that a packing made
  // with another contact law starts without a force jump. The offset is kept until the contact opens, and
  // follows it down as it opens (offset = min(offset, overlap)): it never grows, so it never pushes, and a
  // contact that has opened once is an ordinary one. Stored only when asked for. Without it the overlaps act
  // in full (a packing settled by dpmapp under the same law, whose overlaps are the forces that hold it up).
  double initialOverlap = 0;
  bool offsetInitialOverlaps = false;
  // Neighbour search: linked cells, or a hierarchical grid for polydisperse packings.
  bool hierarchicalGrid = false;
  // Verlet skin: pairs closer than contact + skin are listed and the list is kept until a particle has
  // moved half the skin. 0 rebuilds every step.
  double skin = 0;
  // Use the contact kernel that reads every slot at run time even where one compiled for the scene's slot
  // set exists (the results are the same bit for bit; this is there to measure what generality costs).
  bool generalContactKernel = false;
  // Tally what the contacts store and dissipate, by mechanism (contact_energy.hpp); the general kernel then
  // runs with the audit compiled in. Asked for by an energy_balance output.
  bool energyAudit = false;
  // Record the contacts of every force computation, not only those an output writes (a stress measurement).
  bool recordContactsAlways = false;
  // Sort the owned particles by cell every this many list rebuilds (0: never).
  std::uint64_t sortEveryRebuilds = 10;
  // Checked when the neighbour list is rebuilt (a particle is then at most half the skin further out).
  OutsideDomain outsideDomain = OutsideDomain::Stop;
};

class BinaryReader;
class BinaryWriter;

// Where the mechanical energy (kinetic + gravitational potential) of the free owned particles went, J.
// dissipated = start + wallWork + heldWork + inserted - removed + wrapped - now: the energy lost in contacts
// (damping, friction, plastic laws) plus the elastic energy stored in the contacts at this moment.
struct EnergyBalance {
  double start = 0;     // at t = 0
  double now = 0;
  double wallWork = 0;  // done by moving walls on the particles
  double heldWork = 0;  // done by held particles moved by a prescribed motion (belts, rotating rough walls)
  double inserted = 0;  // brought in by particles inserted during the run
  double removed = 0;   // carried out by particles removed during the run
  double wrapped = 0;   // potential energy jumps of particles wrapped across a periodic face along gravity
  double gravitySwitch = 0;  // potential energy changes when an event switched gravity
  double dissipated() const { return start + wallWork + heldWork + inserted - removed + wrapped + gravitySwitch - now; }
};

struct ContactEnergyLedger;
// With the energy audit: (kinetic + potential + stored + dissipated) now minus what the scene started with and
// received (at start + stored at start + wall work + inserted - removed + wrapped). Zero but for the
// integration's error.
double auditedBalanceError(const EnergyBalance& e, const ContactEnergyLedger& c);

class Simulation {
 public:
  Simulation(SimulationSettings settings, SpeciesTable species, ContactTable laws,
             std::vector<std::unique_ptr<Wall>> walls, ParticleStore particles);

  // Inserters and boundaries that act in every step (rate insertion, outflow); `seed` starts the random
  // stream they draw from.
  void addDuringRun(std::unique_ptr<Inserter> inserter);
  void addDuringRun(std::unique_ptr<Boundary> boundary);
  void seedRunRandom(std::uint64_t seed) { rng_.seed(seed); }
  // Holds the particles of the species that have a motion (motionOfSpecies[species], or ParticleStore::kFree),
  // now and whenever a particle of such a species is created. Called once, before the first step.
  void holdParticles(std::vector<std::unique_ptr<HeldMotion>> motions, std::vector<std::int16_t> motionOfSpecies);
  const std::vector<std::unique_ptr<HeldMotion>>& heldMotions() const { return motions_; }
  // The run's measurements and events (protocol/protocol.hpp); nullptr when the case has none.
  void setProtocol(std::unique_ptr<Protocol> protocol) { protocol_ = std::move(protocol); }
  const Protocol* protocol() const { return protocol_.get(); }
  // What events do. A disabled wall does not touch particles (it still moves); a gravity switch books the
  // change of potential energy; removal books the energy carried out. Called where particles may change.
  void setWallEnabled(std::size_t wall, bool on);
  bool wallEnabled(std::size_t wall) const { return wallOn_.empty() || wallOn_[wall]; }
  void setGravity(const Vec3& gravity);
  void setControlledWallVelocity(std::size_t wall, const Vec3& v) { walls_.at(wall)->setControlledVelocity(v, time_); }
  // A wall declared 'motion_starts: by_event' starts its motion now (t_start = time()).
  void startWallMotion(std::size_t wall);
  // Run-time boundaries and inserters (by their index among those that act during the run) and outputs (by their
  // index in 'outputs') that events switch off and on. A disabled boundary removes nothing; a disabled inserter
  // inserts nothing and owes nothing for the time it is off; a disabled output writes nothing (its schedule runs
  // on, so it writes again at its next scheduled time once enabled).
  void setBoundaryEnabled(std::size_t k, bool on);
  void setInserterEnabled(std::size_t k, bool on);
  void setOutputEnabled(std::size_t k, bool on);
  bool boundaryEnabled(std::size_t k) const { return boundaryOn_.empty() || boundaryOn_[k]; }
  bool inserterEnabled(std::size_t k) const { return inserterOn_.empty() || inserterOn_[k]; }
  bool outputEnabled(std::size_t k) const { return outputOn_.empty() || outputOn_[k]; }
  void setOutputCount(std::size_t n) { outputCount_ = n; }
  // The case's named parameters (expr/parameters.hpp): an event sets one; the walls' velocities then follow.
  void setParameters(std::shared_ptr<Parameters> parameters) { parameters_ = std::move(parameters); }
  const Parameters* parameters() const { return parameters_.get(); }
  void setParameter(std::size_t k, double value);
  void setControlledMotionSpeed(std::size_t motion, double speed) { motions_.at(motion)->setControlledSpeed(speed); }
  // Returns how many it removed; like a boundary's, they are counted in removed() by the run-time changes that
  // called it (applyRunTimeChanges), and only there may it be called.
  template <class Inside>
  std::size_t removeFreeParticles(Inside&& inside) {
    std::size_t n = 0;
    for (std::size_t i = particles_.mobile(); i-- > 0;)
      if (inside(particles_.position[i])) {
        energy_.removed += mechanicalEnergy(i);
        particles_.removeOwned(i);
        ++n;
      }
    return n;
  }
  std::size_t inserted() const { return inserted_; }
  std::size_t removed() const { return removed_; }
  std::size_t leftDomain() const { return leftDomain_; }  // deleted for leaving the domain (part of removed())
  std::size_t outsideDomainNow() const;                    // owned particles outside it now (outside_domain: warn)

  void step();  // advances by one time step
  // Computes the forces of the current state if that has not happened yet (before the first step, and
  // before anything reads the forces of the initial state). Separate from the constructor so that a
  // scene can be checked (overlaps) before any force is computed.
  void ensureForces();

  double time() const { return time_; }
  long steps() const { return step_; }
  const SimulationSettings& settings() const { return settings_; }
  const ParticleStore& particles() const { return particles_; }
  const SpeciesTable& species() const { return species_; }
  const std::vector<std::unique_ptr<Wall>>& walls() const { return walls_; }
  std::size_t contactCount() const;  // particle pairs and wall contacts interacting in the last step
  std::uint64_t listRebuilds() const { return rebuilds_; }
  std::size_t listedPairs() const { return pairs_.size(); }
  std::string contactKernelName() const;  // which compiled force kernel the particle pairs use
  // Contacts of the last force computation, if recording was asked for before it (outputs that write
  // contacts ask before the steps they write; recording costs a copy per contact, so it is off otherwise).
  void recordContacts(bool on) { recording_ = on || settings_.recordContactsAlways; }
  const std::vector<ContactRecord>& contactRecords() const { return records_; }
  // Candidate pairs the neighbour search has proposed so far (its work, independent of the machine).
  std::uint64_t candidatePairs() const { return candidatePairs_; }

  double kineticEnergy() const { return translationalEnergy() + rotationalEnergy(); }  // owned particles
  double potentialEnergy() const;  // gravitational, -m g.x summed over the owned particles
  EnergyBalance energyBalance() const;
  // The contacts' stored and dissipated energy by mechanism, when settings().energyAudit (zero otherwise).
  const ContactEnergyLedger& contactEnergy() const { return ledger_; }

  // Checkpoints: everything that evolves during the run, bit for bit (the case provides the rest).
  // restoreState() is called on a simulation built from the same case; it checks what it reads.
  void saveState(BinaryWriter& out) const;
  void restoreState(BinaryReader& in);
  double translationalEnergy() const;
  double rotationalEnergy() const;

  struct Overlap {
    double relative = 0;  // overlap / smaller radius
    double depth = 0;     // m
    std::uint64_t first = 0, second = 0;  // particle ids; `second` is unused for a wall
    int wall = -1;                        // index of the wall, or -1 for two particles
  };
  // The largest overlap between particles, or between a particle and a wall, at this moment.
  Overlap largestOverlap() const;  // translational + rotational, owned particles
  // Throws RunError naming the first particle whose state is not finite.
  void checkFinite() const;

 private:
  void wrapPeriodic();
  double mechanicalEnergy(std::size_t i) const;
  void updateRange(double largestRadius);
  void makeGhosts();
  void sortByCell();  // the owned particles in cell order, every few list rebuilds
  void computeForces();
  // The force loop over the pair list (pair_forces.cpp), with the kernel chosen for the scene, and the
  // same for one slot set (contact_kernel.hpp: AnySlots or FixedSlots).
  void computePairForces();
  // kOffsets: the pairs may carry initial-overlap offsets (settings().offsetInitialOverlaps): only the general
  // kernel is compiled with them, so that the others have none of their code in the pair loop.
  template <class Slots, class Audit = NoAudit, bool kOffsets = false>
  void pairForces(Audit audit = {});
  // Which compiled kernel the particle pairs use: the one for the slot set of every law between the
  // species present, or the general one.
  enum class Kernel { General, LinearCoulomb, LinearFrictionless, HertzMindlin, LinearCoulombRolling };
  Kernel chooseKernel() const;
  // The Verlet list from the current positions (wrapped, with fresh ghosts), keeping the history of the
  // pairs in `kept` (by pair key). `runTimeChanges` lets the run-time boundaries and inserters act first.
  void rebuildPairs(const std::vector<std::uint64_t>& idsOfTheList);
  // Runs the run-time boundaries and inserters; returns whether they changed the particles.
  bool applyRunTimeChanges(double dt, bool checkDomain);
  std::size_t handleParticlesOutsideDomain();  // deletes them, or stops the run
  // The history of the touching pairs by id pair; `ids` are the store's ids when the list was built.
  std::unordered_map<std::uint64_t, ContactState> touchingPairs(const std::vector<std::uint64_t>& ids) const;
  void listPairs(const std::unordered_map<std::uint64_t, ContactState>& kept);
  bool kickAndDrift(double dt);  // returns whether the pair list must be rebuilt
  double moveHeldParticles(double dt);  // their prescribed motion; returns the largest squared move since the list
  void startHeldParticles(std::uint64_t firstId);  // the velocities of the held particles with ids from firstId
  void bookHeldWork();  // the work the moving held particles did in this force computation
  void updateGhosts();
  void buildNeighbourSearch();
  template <class Visit>
  void forEachCandidatePair(Visit&& visit) const {
    if (settings_.hierarchicalGrid)
      hgrid_.forEachPair(visit);
    else
      cells_.forEachPair(visit);
  }
  void record(std::uint64_t first, std::uint64_t second, int wall, const Vec3& point, const ContactGeometry& c,
              const Vec3& force);
  [[noreturn]] void tooDeep(std::uint64_t a, const std::string& other, double overlap, double radius) const;
  void wallForces();

  SimulationSettings settings_;
  SpeciesTable species_;
  ContactTable laws_;
  std::vector<std::unique_ptr<Wall>> walls_;
  ParticleStore particles_;
  ContactHistory history_;  // wall contacts; particle pairs keep theirs in pairs_
  bool seedingOffsets_ = false;  // the first force computation records the initial overlaps as offsets
  ContactEnergyTally tally_;    // this force computation's contact energies (energy audit only)
  ContactEnergyLedger ledger_;  // their running totals
  PairList pairs_;
  std::vector<Vec3> referencePosition_;  // owned positions when the list was built
  std::vector<Vec3> ghostShift_;         // of each ghost from its origin
  std::vector<std::uint32_t> ghostOrigin_;
  std::vector<std::uint64_t> idsBefore_;  // buffer: the store's ids before run-time changes
  bool listValid_ = false;
  Kernel kernel_ = Kernel::General;
  std::uint64_t rebuilds_ = 0;
  LinkedCells cells_;
  HierarchicalGrid hgrid_;
  double range_ = 0;  // largest centre distance at which two particles touch
  double largestRadius_ = 0;  // of any particle the scene can hold
  double reach_ = 0;  // largest surface separation at which two particles interact (adhesion)
  double time_ = 0;
  long step_ = 0;
  bool forcesReady_ = false;
  std::vector<std::unique_ptr<Inserter>> runInserters_;
  std::vector<std::unique_ptr<Boundary>> runBoundaries_;
  std::vector<std::unique_ptr<HeldMotion>> motions_;
  std::vector<std::int16_t> motionOfSpecies_;  // empty when nothing is held
  std::unique_ptr<Protocol> protocol_;
  std::vector<char> wallOn_;  // empty: every wall acts
  std::vector<char> boundaryOn_, inserterOn_, outputOn_;  // empty: every one acts
  std::size_t outputCount_ = 0;
  std::shared_ptr<Parameters> parameters_;
  bool heldMove_ = false;  // some held particles move (not all fixed)
  std::mt19937_64 rng_;
  std::size_t inserted_ = 0, removed_ = 0, leftDomain_ = 0;
  std::uint64_t candidatePairs_ = 0;
  EnergyBalance energy_;  // accumulated terms; `now` is filled in on request
  bool recording_ = settings_.recordContactsAlways;
  std::vector<ContactRecord> records_;
};

}  // namespace dpm

// The DEM system: particles (structure of arrays), walls, neighbour search,
// contact history and velocity-Verlet time integration.
#pragma once

#include "demLib/ContactLaw.hpp"
#include "demLib/Params.hpp"
#include "demLib/ThreadTuner.hpp"

#include <cstdint>
#include <functional>
#include <atomic>
#include <memory>
#include <string>
#include <vector>
#include <utility>

namespace dem
{

class NeighbourList;
class DecomposedSystem;

namespace detail
{
struct DomainHook;
struct DriftFlags;
struct KickDrift;
struct WallWork;
struct Evaluation;
struct EvaluationResult;
struct ThreadShare;
struct StepTeam;
} // namespace detail

/// Particle data, one array per quantity.
struct Particles
{
    std::vector<std::int64_t> id;
    std::vector<int> group;
    std::vector<double> radius;
    std::vector<double> mass;
    std::vector<double> invMass;    ///< 0 for frozen particles
    std::vector<double> invInertia; ///< 0 for frozen particles
    std::vector<Vec3> x;
    std::vector<Vec3> v;
    std::vector<Vec3> omega;
    std::vector<Vec3> force;        ///< total force of the last step, N
    std::vector<Vec3> torque;       ///< total torque of the last step, N m
    std::vector<Vec3> contactForce; ///< sum of contact forces (particles and walls), N
    /// Force set from outside (gas drag in coupled mode), N; held constant
    /// until changed.
    std::vector<Vec3> externalForce;

    std::size_t size() const { return x.size(); }

    /// f(array) for every array above, in this order (the order of the
    /// checkpoint): what adds, removes, reorders or stores particles goes
    /// through it, so that no array can be left out of one of them.
    template<class F>
    void forEachArray(F&& f)
    {
        f(id);
        f(group);
        f(radius);
        f(mass);
        f(invMass);
        f(invInertia);
        f(x);
        f(v);
        f(omega);
        f(force);
        f(torque);
        f(contactForce);
        f(externalForce);
    }
    template<class F>
    void forEachArray(F&& f) const
    {
        f(id);
        f(group);
        f(radius);
        f(mass);
        f(invMass);
        f(invInertia);
        f(x);
        f(v);
        f(omega);
        f(force);
        f(torque);
        f(contactForce);
        f(externalForce);
    }
};

/// A particle that crossed the exit plane and left the simulation.
struct ExitEvent
{
    std::int64_t id;
    int group;
    double time;
    Vec3 position;
    Vec3 velocity;
};

/// Counters for the log and for benchmarks.
struct SystemStats
{
    long neighbourBuilds = 0;
    std::size_t neighbourPairs = 0;
    std::size_t activeContacts = 0; ///< particle-particle contacts of the last step
    std::size_t wallContacts = 0;
};

/// From this many mobile particles a system with SimulationParams::threads
/// 0 on a machine of several cores times its steps on one thread and on the
/// OpenMP maximum (OMP_NUM_THREADS, or every core), alternated, and keeps
/// the faster (ThreadTuner); below it, one thread (a step of a few
/// microseconds, which a second thread cannot shorten). One and several
/// threads give the same result bit for bit, so the choice changes only the
/// speed.
inline constexpr std::size_t measuredThreadsFrom = 256;

class System
{
public:
    /// Validates all parameters; throws ParameterError naming the keyword.
    System(SimulationParams sim, std::vector<MaterialParams> materials, std::vector<GroupParams> groups,
        std::vector<WallParams> walls, ExitParams exit = ExitParams());
    ~System();
    System(const System&) = delete;
    System& operator=(const System&) = delete;

    // ---- particles ----
    /// Add one particle; returns its id. Throws ParameterError for a bad group
    /// or a diameter <= 0.
    std::int64_t addParticle(int group, double diameter, const Vec3& x, const Vec3& v = Vec3::Zero(),
        const Vec3& omega = Vec3::Zero(), std::int64_t id = -1);
    /// Random insertion without overlap (with existing particles and among
    /// the new ones, and inside the region). Deterministic for a seed.
    /// Returns the number inserted; throws SimulationError if the region is
    /// too full to place them.
    long insertRandom(const InsertionParams& p);
    /// A diameter drawn for a group (its size distribution), for a given
    /// uniform random number u in [0, 1).
    double groupDiameter(int group, double u) const;

    /// Freeze a group (held still, velocities zeroed, still collides) or
    /// release it. Used to freeze a settled packing.
    void setGroupFrozen(int group, bool frozen);

    /// Remove every particle for which remove[i] is true (e.g. fines above a
    /// bed height). Contact history of the others is kept.
    void removeParticles(const std::vector<char>& remove);

    /// The index in particles() of the particle with identifier id, or -1
    /// when no particle has it (never added, or removed). The System keeps
    /// this view through additions, removals and its own reordering (the
    /// spatial sort at a neighbour rebuild): remade in O(n) after the order
    /// changed, then O(1) a lookup. (Identifiers changed from outside:
    /// invalidateNeighbours() first.)
    long indexOfId(std::int64_t id) const;

    // ---- time ----
    /// Time step: given, or rayleighFraction * Rayleigh time of the smallest
    /// mobile particle (recomputed when the particle set or a frozen flag
    /// changes).
    double timeStep() const;
    /// Rayleigh time of the smallest mobile particle, s (0 if none).
    double rayleighTimeMin() const;
    void setTimeStep(double dt);
    /// Verlet skin, m (set with the time step when particles change).
    double skin() const { return skin_; }
    double time() const { return time_; }
    /// Reset the DEM clock (not the state nor the contact history), e.g. to
    /// the run's start time once a packing has been prepared.
    void setTime(double t);
    /// Rayleigh time of the smallest particle of the mobile groups (the
    /// smallest diameter of a distribution), s; known before any insertion.
    double rayleighTimeMinOfGroups() const;
    long stepCount() const { return step_; }
    /// Advance n steps. Throws SimulationError (NaN, out of domain, overlap)
    /// with the particle, the time and the likely cause; the state is then
    /// that of the failing step, part-way (positions and clock advanced,
    /// velocities at the half step): write it for inspection, not to restart.
    void step(long n = 1);
    /// Step until the kinetic energy per mobile particle falls below
    /// threshold (J), checked every checkInterval steps, or maxTime elapses.
    /// Returns true if it settled. afterCheck, if given, is called after
    /// each check that does not end it with the kinetic energy per mobile
    /// particle (J), e.g. for a progress line.
    bool settle(double threshold, double maxTime, long checkInterval = 1000,
        const std::function<void(double)>& afterCheck = {});

    // ---- state ----
    const Particles& particles() const { return p_; }
    /// Mutable access for the coupling (externalForce) and for tests; after
    /// changing positions or radii call invalidateNeighbours().
    Particles& particles() { return p_; }
    void invalidateNeighbours();
    /// Frozen particles get no force in the time loop; this sums their
    /// contact forces (particle-particle) from the last step, for output.
    void refreshFrozenContactForces();
    const std::vector<ExitEvent>& exits() const { return exits_; }
    /// Kinetic energy (translation + rotation) of group g, or of all mobile
    /// particles with g < 0, J.
    double kineticEnergy(int g = -1) const;
    /// Particles of group g, or all mobile particles with g < 0.
    std::size_t count(int g) const;

    const SimulationParams& simulation() const { return sim_; }
    const std::vector<MaterialParams>& materials() const { return materials_; }
    const std::vector<GroupParams>& groups() const { return groups_; }
    const std::vector<WallParams>& walls() const { return walls_; }
    const ExitParams& exitParams() const { return exit_; }
    int groupIndex(const std::string& name) const; ///< -1 if unknown
    bool wallActive(std::size_t w) const;
    /// Wall position at the current time (moving walls).
    Vec3 wallPoint(std::size_t w) const;
    const SystemStats& stats() const { return stats_; }
    /// The OpenMP threads of the time step: SimulationParams::threads, or
    /// with 0 those of the last step (1 before the first; see
    /// measuredThreadsFrom).
    int threads() const;
    /// Change SimulationParams::threads between steps (0: measured); the
    /// trajectory does not change.
    void setThreads(int threads);
    /// The measurement behind threads 0, nullptr when there is none (a
    /// given count, one core, fewer than measuredThreadsFrom mobile
    /// particles, a sub-domain).
    const ThreadTuner* threadTuner() const { return tuner_.get(); }
    /// Bytes held by particle data, neighbour list and histories.
    std::size_t memoryBytes() const;

    // ---- checkpoint ----
    /// Full state, contact history included (binary). A run restarted from
    /// it continues exactly as the uninterrupted one. Written crash-safe
    /// (a temporary file renamed over path: a kill leaves the old or the new
    /// file) with the payload's length and FNV-1a checksum in its header.
    void writeCheckpoint(const std::string& path) const;
    /// Throws CheckpointDamaged (truncated, bad length or checksum) or
    /// IoError (not a checkpoint, or not of this case), naming the file.
    /// Reads the current format and the previous one (no checksum).
    void readCheckpoint(const std::string& path);
    /// Whether the file at path is a complete checkpoint (magic, length and
    /// checksum; the content is not checked against a case). Throws
    /// CheckpointDamaged or IoError naming the file and what is wrong.
    static void verifyCheckpoint(const std::string& path);

private:
    /// A sub-domain of a decomposed run reaches into the state (its
    /// particles, the ghosts, the contact histories by id).
    friend class DecomposedSystem;
    /// The Verlet skin for the particles present: skinFraction times the
    /// smallest mobile diameter (of all particles when none is mobile).
    double skinForParticles() const;
    /// The checks of every parameter (Validate.cpp), in sections; each
    /// throws ParameterError naming the keyword.
    void validate();
    void validateSimulation() const;
    void validateMaterials() const;
    void validateGroups();
    void validateWalls();
    void validateExit();
    /// The mask over the groups of a list of names (all when empty).
    std::vector<char> groupMask(const std::vector<std::string>& names, const std::string& keyword) const;
    void setupPairConstants();
    void ensureInitialised();
    using DriftFlags = detail::DriftFlags;
    /// The opening half kick and the drift of one particle with the tests
    /// of the step (the state's arrays at the time of the call).
    detail::KickDrift kickDrift() const;
    /// The exact per-step tests of the domain, the state and the exit for
    /// every particle (after a drift that needs a rebuild).
    void stepTests(DriftFlags& flags) const;
    /// Forces and torques at the current state; kickHalf > 0 also applies
    /// the closing half kick of velocity Verlet (dt/2). Without
    /// advanceHistory the contact springs are not loaded (a refresh).
    /// record: keep the per-entry results (always with two threads).
    /// next (not null): the opening kick and drift of the next step are
    /// done in the pass of the closing kick, with their tests in *next,
    /// unless the evaluation fails (then it throws, nothing moved).
    /// Returns whether the next step's drift was done.
    bool computeForces(double kickHalf, bool advanceHistory, bool record = true, DriftFlags* next = nullptr);
    /// The setup of a force evaluation (one thread, before the team's
    /// region): the scratch arrays sized, the wall state at the time.
    detail::Evaluation prepareEvaluation(double kickHalf, bool advanceHistory, bool record, bool driftNext);
    /// One force evaluation by every thread of a team (inside a parallel
    /// region of nThreads_; one thread alone too): the pair and wall passes,
    /// a barrier, the closing pass, a barrier; r the same in every thread.
    /// parity: the set of thread shares, alternated by each evaluation of
    /// a region (0 at its start).
    void evaluate(const detail::Evaluation& e, detail::EvaluationResult& r, int& parity);
    /// The particle-particle contacts (PairForces.cpp), the calling thread's
    /// share of the rows: keep the per-entry results, refresh (clear the
    /// entries of pairs apart), direct (sum per particle as they are
    /// computed: one thread).
    /// claim: the shared counter of the rows handed out in chunks (more
    /// threads and a long list), nullptr for the thread's own range
    void pairPass(const detail::Evaluation& e, detail::ThreadShare& mine, std::atomic<std::size_t>* claim);
    /// The wall contacts of the calling thread's share of the mobile
    /// particles (WallForces.cpp).
    void wallPass(const detail::Evaluation& e, detail::ThreadShare& mine);
    /// The closing pass over the same share: the sums per particle, the
    /// closing kick and, with drift, the next step's kick and drift.
    void closingPass(const detail::Evaluation& e, bool drift, detail::ThreadShare& mine);
    /// Whether each wall is active, and where, at time t (wallOnScratch_,
    /// wallPointScratch_).
    void prepareWallState(double t);
    /// After an evaluation: the counters and flags of the state; throws
    /// for an overlap beyond the limit.
    void finishEvaluation(const detail::EvaluationResult& r, bool kept, bool direct);
    /// Up to count steps whose opening kick and drift were done without a
    /// test firing, in one parallel region; the run stops after the step
    /// whose drift needs a rebuild, an exit or the check of the state (or
    /// was not done). Returns the steps done; flags and moved as step()'s.
    long teamSteps(long count, DriftFlags& flags, bool& moved);
    /// The error of an overlap beyond maxOverlapFraction (Guards.cpp).
    [[noreturn]] void throwOverlapError(double pairRatio, long pairEntry, double wallRatio, long wallParticle) const;
    void applyExits();
    void checkState() const;
    void rebuildNeighbours();
    /// Sum of the pair forces and torques on particle i from the per-entry
    /// arrays, added to f and t.
    void gatherPairForces(std::size_t i, Vec3& f, Vec3& t) const;
    /// Particle i's results (f, t) of the pairs in the rows after its own
    /// from entry kFrom on, added in their order (to its sum so far).
    void addLaterPairForces(std::size_t i, std::size_t kFrom, Vec3& f, Vec3& t) const;
    /// Largest overlap / smaller radius of the pairs in contact and its entry.
    void worstPairOverlap(double& worstRatio, long& worstEntry) const;
    /// The walls each particle can touch before the next rebuild (from
    /// xAtBuild_); clearFar: clear the wall history of the others.
    void updateWallNear(bool clearFar);
    /// Reorder the particles along a Morton curve (before a rebuild).
    void sortParticles();
    void compactRemoved();
    void refreshMobileIndex();
    /// moving_, made again if the particle set or its order changed.
    const std::vector<std::size_t>& movingIndex();
    /// Thread t of nt: its share [k0, k1) of the mobile particles (mobile_
    /// positions), the same in the wall, pair and closing passes so that a
    /// particle's data stay with one thread through a step.
    void threadShare(int t, int nt, std::size_t& k0, std::size_t& k1) const
    {
        if (shareBounds_.size() == std::size_t(nt) + 1)
        {
            k0 = shareBounds_[std::size_t(t)];
            k1 = shareBounds_[std::size_t(t) + 1];
            return;
        }
        const std::size_t nm = mobile_.size();
        k0 = nm * std::size_t(t) / std::size_t(nt);
        k1 = nm * std::size_t(t + 1) / std::size_t(nt);
    }
    /// The shares of the threads cut at equal work (particles, walls and
    /// list entries) for a short list of rows, made after each rebuild;
    /// none for a longer one (equal counts, and dynamic chunks of
    /// pairChunk rows in the pair pass).
    void makeThreadShares();
    static constexpr std::size_t pairChunk = 256;
    std::vector<std::size_t> shareBounds_;
    std::vector<std::size_t> shareWork_; ///< makeThreadShares' prefix of the work
    /// With the shares of several threads: for each particle, 1 + the
    /// thread that sums its pair forces as they come (the one whose rows
    /// hold it, when no lower thread's row holds it as a partner), else 0
    /// (gathered from the per-entry results after the pair pass; frozen
    /// particles need no sum). The sums keep the order of one thread.
    std::vector<std::uint16_t> splitSum_;
    /// With several threads: the first particle of each thread's rows in
    /// the pair pass, and n; the first entry of those rows, and the end.
    std::vector<std::size_t> pairFirst_;
    std::vector<std::size_t> shareEntries_;
    /// nThreads_ from SimulationParams::threads, or with 0 from tuner_
    /// (made when there is a choice) or one.
    void chooseThreads();
    /// nThreads_ and the shares that depend on it, for the next step.
    void setThreadCount(int threads);
    /// step(n) on nThreads_.
    void advance(long n);
    std::unique_ptr<ThreadTuner> tuner_;

    /// f(array) for every per-particle array of the state: those of
    /// Particles, the positions at the last build and the frozen flags,
    /// then (after betweenArrays(), where the checkpoint stores the
    /// neighbour list) each wall's contact history: the order of the
    /// checkpoint.
    template<class F, class G = void (*)()>
    void forEachStateArray(
        F&& f, G&& betweenArrays = [] {})
    {
        p_.forEachArray(f);
        f(xAtBuild_);
        f(frozen_);
        betweenArrays();
        for (auto& h : wallHistory_)
        {
            f(h);
        }
    }
    template<class F, class G = void (*)()>
    void forEachStateArray(
        F&& f, G&& betweenArrays = [] {}) const
    {
        p_.forEachArray(f);
        f(xAtBuild_);
        f(frozen_);
        betweenArrays();
        for (const auto& h : wallHistory_)
        {
            f(h);
        }
    }
    /// f(array) for the per-particle arrays derived from the state at a
    /// rebuild (updateWallNear): the walls within reach, the guards' mask.
    template<class F>
    void forEachDerivedArray(F&& f)
    {
        f(wallNear_);
        f(guardNear_);
    }
    /// The derived arrays sized to the particles, each as for a particle
    /// just added (every wall evaluated, the guards on) until the next build
    void resetDerivedArrays()
    {
        wallNear_.assign(p_.size(), ~std::uint64_t(0));
        guardNear_.assign(p_.size(), 1);
        nearGeneration_ = ~std::uint64_t(0);
    }

    SimulationParams sim_;
    std::vector<MaterialParams> materials_;
    std::vector<GroupParams> groups_;
    std::vector<WallParams> walls_;
    ExitParams exit_;

    std::vector<int> groupMaterial_;            ///< material index per group
    std::vector<int> wallMaterial_;             ///< material index per wall
    std::vector<std::vector<char>> wallActsOn_; ///< [wall][group]
    std::vector<char> exitGroup_;               ///< [group]
    std::vector<PairConstants> pairConstants_;  ///< [matA * nMat + matB]

    Particles p_;
    std::vector<Vec3> xAtBuild_;
    /// the particle set whose frozen positions xAtBuild_ holds (rebuildNeighbours)
    std::uint64_t xAtBuildGeneration_ = ~std::uint64_t(0);
    std::vector<std::vector<ContactHistory>> wallHistory_; ///< [wall][particle]
    std::vector<std::uint64_t> wallNear_;                  ///< per particle: bit w, wall w is evaluated
    /// per particle: within a skin of the domain's bounds or of the exit
    /// (at the last build), so tested for them every step (KickDrift)
    std::vector<char> guardNear_;
    std::uint64_t nearGeneration_ = ~std::uint64_t(0); ///< the particle set wallNear_, guardNear_ were made for
    double nearSkin_ = 0;                              ///< and the skin
    std::unique_ptr<NeighbourList> list_;
    std::vector<ExitEvent> exits_;
    std::vector<char> removed_;

    /// per particle: 1 frozen, 0 mobile; 2 and 3 a ghost of a decomposed
    /// run (a copy of another sub-domain's particle, mobile or frozen there:
    /// held like a frozen one, its state set by its owner every step, its
    /// mass kept for the contact law)
    std::vector<char> frozen_;
    /// the sub-domain of a decomposed run (null: a serial run); with it
    /// every step takes the path of single steps, with the exchanges
    detail::DomainHook* hook_ = nullptr;
    /// the contact forces of the frozen particles were gathered from the
    /// sub-domains that own them (DecomposedSystem::gatherInto): kept by
    /// refreshFrozenContactForces (this system's list has no forces)
    bool frozenForcesGathered_ = false;
    /// the indices of the mobile particles, ascending: the loops of the step
    /// that skip frozen particles run over these (set at every rebuild and
    /// compaction, the only places the order or the count change between
    /// force evaluations)
    std::vector<std::size_t> mobile_;
    std::size_t mobileOf_ = 0; ///< the particle count mobile_ was made for
    /// the particles whose row of the neighbour list has entries, ascending
    /// (the pair pass runs over these; set with mobile_)
    std::vector<std::size_t> pairRows_;
    std::size_t pairRowsOf_ = 0;
    /// the indices of the particles that move (frozen flag 0, or 2: the
    /// ghost of a mobile particle), ascending, for the particle set and the
    /// order of movingGeneration_, movingLayout_ (movingIndex())
    std::vector<std::size_t> moving_;
    std::uint64_t movingGeneration_ = ~std::uint64_t(0);
    std::uint64_t movingLayout_ = ~std::uint64_t(0);
    std::size_t movingOf_ = 0;
    std::vector<char> wallOnScratch_;
    std::vector<long> newIndexScratch_; ///< compactRemoved, sortParticles
    // sortParticles: keys and the gather buffers of each array type
    std::vector<std::pair<std::uint64_t, std::uint32_t>> sortKeys_;
    std::vector<std::uint64_t> frozenSortKey_;            ///< per particle: its key at the last sort test
    std::uint64_t sortKeyLayout_ = ~std::uint64_t(0);     ///< the layout_ they were made for
    std::uint64_t sortKeyGeneration_ = ~std::uint64_t(0); ///< and generation_
    double sortKeyInv_ = 0;                               ///< and the inverse cell size
    double sortRMax_ = 0;                                 ///< and the largest radius
    std::size_t frozenDescents_ = 0; ///< the descents of the keys between two frozen particles
    std::vector<Vec3> sortVec_;
    std::vector<double> sortDouble_;
    std::vector<int> sortInt_;
    std::vector<std::int64_t> sortId_;
    std::vector<char> sortChar_;
    std::vector<ContactHistory> sortHist_;
    std::vector<Vec3> wallPointScratch_;
    /// Wall contacts of one thread's particles: the batch for the kernel
    /// and the results in the order (particle, wall).
    std::vector<detail::WallWork> wallWork_;
    /// The barrier and per-thread results of the time step's threads.
    std::unique_ptr<detail::StepTeam> team_;
    std::vector<Vec3> accForce_; ///< pair force sums (one thread, or the split sums of more)
    std::vector<Vec3> accTorque_;
    bool entriesValid_ = false; ///< per-entry results of the last evaluation kept
    bool accClean_ = false;     ///< accForce_, accTorque_ all zero

    double time_ = 0;
    long step_ = 0;
    double dt_ = 0;
    double skin_ = 0;
    int nThreads_ = 1;
    bool threadsChosen_ = false; ///< nThreads_ chosen for the particles present
    bool particlesChanged_ = true;
    bool forcesValid_ = false;
    std::uint64_t generation_ = 0; ///< bumped when the particle set changes
    /// bumped when particles change their indices without a change of
    /// generation_ (a removal, a reordering, a sub-domain's redistribution)
    std::uint64_t layout_ = 0;
    /// indexOfId's view: by id (dense ids), or (id, index) sorted by id
    mutable std::vector<long> idIndex_;
    mutable std::vector<std::pair<std::int64_t, long>> idSorted_;
    mutable std::uint64_t idIndexGeneration_ = ~std::uint64_t(0);
    mutable std::uint64_t idIndexLayout_ = ~std::uint64_t(0);
    mutable std::size_t idIndexSize_ = 0;
    std::int64_t nextId_ = 0;
    SystemStats stats_;
};

} // namespace dem

// The DEM divided among sub-domains: each owns the particles in its box
// (recursive coordinate bisection, weighted by cost) and holds copies
// (ghosts) of the others' particles within reach of its own; they meet
// once a step (the ghosts' state and the step's flags) and at each
// neighbour-list rebuild (particles sent to their new owners with their
// contact histories by id, the ghosts chosen again, the boxes rebalanced
// when the load is uneven). The messages go through a Communicator: the
// in-process one here (sub-domains in threads of one process, for tests
// and for one machine), or one over MPI.
#pragma once

#include "demLib/Error.hpp"
#include "demLib/System.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace dem
{

/// Thrown in a sub-domain that stops because another one failed (a bad
/// state there, an error it threw); the other's error says what.
class SubdomainStopped : public SimulationError
{
public:
    using SimulationError::SimulationError;
};

/// The messages between the sub-domains of a decomposed run. Every call is
/// collective: made by every rank, in the same order.
class Communicator
{
public:
    virtual ~Communicator() = default;
    virtual int rank() const = 0;
    virtual int size() const = 0;
    /// out[r]: the bytes for rank r (out.size() == size(), out[rank()]
    /// included); returns in[r], the bytes rank r sent to this one.
    virtual std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& out) = 0;
    /// mine to every rank: in[r] is what rank r gave (in[rank()] == mine).
    /// The vectors of in are refilled, their memory kept from call to call
    /// (the whole state gathered after every outer step: fresh pages each
    /// time cost more than the copy). By default through exchange.
    virtual void allGather(const std::vector<char>& mine, std::vector<std::vector<char>>& in);
    /// Messages with some ranks only, the peers (a symmetric relation: q
    /// lists this rank where this rank lists q): out[k] to peers[k], and
    /// in[k], sized by the caller to what peers[k] sends, filled from it.
    /// Called by every rank at the same point. By default through exchange.
    virtual void exchangeWithPeers(
        const std::vector<int>& peers, const std::vector<std::vector<char>>& out, std::vector<std::vector<char>>& in);
    /// Element-wise maximum and sum over the ranks, the same bits on every
    /// rank (the sum in the order of the ranks).
    virtual void maxOver(std::vector<double>& v) = 0;
    virtual void sumOver(std::vector<double>& v) = 0;
};

/// Runs body(communicator) for n sub-domains of this process, each in a
/// thread of its own, and returns when all have returned. An exception in
/// one stops the others at their next exchange (SubdomainStopped); the
/// first other error, by rank, is rethrown here.
void runInProcess(int n, const std::function<void(Communicator&)>& body);

/// A box of the DEM domain.
struct DomainBox
{
    Vec3 lo = Vec3::Zero();
    Vec3 hi = Vec3::Zero();
    /// Distance from x to the box (0 inside).
    double distance(const Vec3& x) const;
};

/// The division of the DEM domain into boxes: a tree of cuts, each
/// splitting a box in two along one axis.
class Bisection
{
public:
    /// One box, the whole domain.
    Bisection(const Vec3& lo, const Vec3& hi);
    /// Recursive coordinate bisection of [lo, hi] into parts boxes: each
    /// cut along the box's longest side, where the weights of the points on
    /// either side are in the ratio of the parts on either side.
    /// fallAxis (0, 1 or 2; -1: none) is the axis of gravity: a box is cut
    /// across it only when it is more than fallCutRatio times as long along
    /// it as along every other axis (particles falling through a bed cross
    /// a cut across gravity all, one along it by their lateral spread only).
    static Bisection recursive(const std::vector<Vec3>& x, const std::vector<double>& weight, int parts,
        const Vec3& lo, const Vec3& hi, int fallAxis = -1);
    /// How much longer along gravity than across a box must be to be cut
    /// across gravity (recursive).
    static constexpr double fallCutRatio = 4.0;
    /// The axis gravity g points along (its largest component), -1 if g is zero.
    static int fallAxisOf(const Vec3& g);
    /// Slabs along an axis at the given cuts (ascending): cuts.size() + 1 boxes.
    static Bisection slabs(int axis, const std::vector<double>& cuts, const Vec3& lo, const Vec3& hi);

    int parts() const { return int(boxes_.size()); }
    const std::vector<DomainBox>& boxes() const { return boxes_; }
    /// The box that holds x (below a cut: the lower side; points outside
    /// the domain: the box of the nearest side).
    int owner(const Vec3& x) const;

private:
    struct Node
    {
        int axis = -1; ///< -1: a leaf, box `part`
        double cut = 0;
        int lower = -1;
        int upper = -1;
        int part = -1;
    };
    int split(const std::vector<Vec3>& x, const std::vector<double>& w, std::vector<std::size_t>& index,
        std::size_t begin, std::size_t end, int parts, const DomainBox& box, int fallAxis);
    std::vector<Node> nodes_;
    std::vector<DomainBox> boxes_;
};

/// Counters of a sub-domain, for the log.
struct DecompositionStats
{
    std::size_t owned = 0;
    std::size_t ghosts = 0;
    long redistributions = 0;
    long localRebuilds = 0; ///< rebuilds that moved no particle between ranks
    std::size_t redistributionMessages = 0; ///< messages to other ranks at redistributions
    long rebalances = 0;
    std::size_t bytesSent = 0;     ///< every message since the start
    std::size_t messagesSent = 0;  ///< non-empty messages to other ranks
    std::size_t lastStepBytes = 0; ///< the ghosts' exchange of the last ordinary step
};

/// One sub-domain of a decomposed run.
class DecomposedSystem
{
public:
    /// The particles of serial, a system that every rank built the same
    /// (the same input and seeds: the same state bit for bit), divided
    /// among the ranks of comm by a recursive coordinate bisection of the
    /// particles (a frozen one weighs frozenWeight, a mobile one 1), or by
    /// the given division. The serial system may have stepped or been read
    /// from a checkpoint (its forces and contact histories are taken over)
    /// or not (the first forces are computed here, as a first step would).
    /// Collective.
    DecomposedSystem(Communicator& comm, const System& serial, double frozenWeight = 0.1);
    DecomposedSystem(Communicator& comm, const System& serial, const Bisection& division);
    ~DecomposedSystem();
    DecomposedSystem(const DecomposedSystem&) = delete;
    DecomposedSystem& operator=(const DecomposedSystem&) = delete;

    /// Advance n steps (collective). Throws as System::step; a bad state
    /// or an exit in one sub-domain is known to all in the same step.
    void step(long n = 1);
    double time() const;
    long stepCount() const;
    double timeStep() const;
    /// Particles added to the run (a feed) without dividing it again: those
    /// of view from index first on, view being the system this one was
    /// divided from (or gathered into), the same on every rank. Each rank
    /// keeps the new ones in its box; their ghosts are sent and every list
    /// rebuilt now, and the forces computed as a serial run's first step
    /// after an insertion does (collective). When the new particles change
    /// the time step, the skin or the largest radius, every particle is
    /// sent again with the new reach.
    void insert(const System& view, std::size_t first);

    /// The sub-domain's system: its own particles and the ghosts.
    const System& local() const { return *local_; }
    /// Whether particle i of local() is a ghost.
    bool isGhost(std::size_t i) const;
    const Bisection& division() const { return division_; }
    /// Rebalance at a rebuild when the most loaded rank carries more than
    /// this times the mean (default 1.2; <= 0: never).
    void setRebalanceRatio(double ratio) { rebalanceRatio_ = ratio; }
    /// How far, in skins, an own particle may go outside its box before it
    /// changes owner; ghosts are sent as much farther than needed (default
    /// 0: a dense bed's ghost layer is then as thin as it can be; a slack
    /// makes fewer redistributions for more ghosts). Every particle is
    /// sent again at the next step (collective then: every rank alike).
    void setSlack(double skins);
    const DecompositionStats& stats() const { return stats_; }
    Communicator& communicator() const { return comm_; }

    /// Every rank's own particles, ordered by id, on every rank (collective).
    Particles gather() const;
    /// The exits of every rank, ordered by time and id (collective).
    std::vector<ExitEvent> gatherExits() const;
    /// Kinetic energy of the mobile particles of every rank (collective).
    double kineticEnergy() const;
    /// The pairs of this sub-domain's neighbour list with at least one own
    /// particle, as (lower id, higher id).
    std::vector<std::pair<std::int64_t, std::int64_t>> ownPairs() const;
    /// The whole state into view, a system of the same case on every rank
    /// (collective): every particle in the order of the ids with its
    /// state, the exits, the time and the counters; with histories also
    /// the neighbour list and the contact histories, so that view is a
    /// serial system that continues the run (a checkpoint of it restarts
    /// it). For outputs, statistics and the coupling, which read view.
    void gatherInto(System& view, bool histories) const;
    /// The mobile particles' state into view, a system that holds every
    /// particle of the run (the one this was divided from or gathered into
    /// last, with the particles inserted since), in any order: each mobile
    /// particle's state replaced by id, the ones that left removed (the
    /// others keep their order), the frozen ones kept as they are (they do
    /// not move; their contact forces are those of the last gatherInto).
    /// What the coupling and the statistics read after every outer step,
    /// at the cost of the mobile particles; gatherInto before an output
    /// (collective).
    void gatherMobileInto(System& view) const;
    /// After gatherMobileInto or gatherInto: the rank that owns the
    /// particle of this id, -1 if none is known (a particle fed since: it
    /// goes to its box's, division().owner(x)): a mobile particle's sender
    /// at the last gather, a frozen one's box. The rank whose
    /// setExternalForces (or insert) sets its external force at the next
    /// step. By id: the view may be reordered in between (its spatial sort
    /// at a rebuild of its list).
    int ownerOf(std::int64_t id) const;
    /// The external forces (the coupling's) of the own particles set from
    /// those of view (every particle; found by id).
    void setExternalForces(const System& view);
    /// The whole state as one serial checkpoint (collective; written by
    /// rank 0), which a serial run or a decomposed run on any number of
    /// ranks continues.
    void writeCheckpoint(const std::string& path) const;

private:
    struct Hook;
    friend struct Hook;
    void setUp(const System& serial);
    void afterDrift(detail::DriftFlags& flags, bool& anyLeaving);
    void redistribute();
    void afterRebuild();
    void afterExits();
    /// A new division when the load is uneven (collective); returns
    /// whether it was made.
    bool maybeRebalance();
    /// How far an own particle may be outside its box before it changes
    /// owner (and how much farther than the reach a ghost is sent).
    double slack() const;
    /// The distance from a box within which a particle must be a ghost
    /// there, beyond its radius.
    double reach() const;
    /// Whether local particle i is within reach of rank q's box.
    bool reaches(std::size_t i, int q) const;
    /// Whether local particle i is to be sent to rank q as a ghost (within
    /// the reach and the slack).
    bool held(std::size_t i, int q) const;
    /// The other ranks whose boxes a redistribution without a new division
    /// may send to from this one (and receive from: symmetric).
    std::vector<int> nearRanks() const;
    /// A redistribution's messages out[r] to every rank r, received in
    /// return (collective): point to point with the near ranks, unless
    /// full or a message goes farther.
    std::vector<std::vector<char>> exchangeNear(const std::vector<std::vector<char>>& out, bool full);
    /// This rank's own particles (their whole state) and, with histories,
    /// the contact histories of their pairs, as a message.
    void packOwn(bool histories, std::vector<char>& into) const;
    /// s made of the messages of packOwn: the particles in the order of
    /// the ids, this run's clock and step; with histories the list built.
    /// owners: record the rank each particle came from (ownerOf)
    void assemble(System& s, const std::vector<std::vector<char>>& in, bool histories, bool owners = false) const;
    /// view's clock, step, skin and next id from this run, its list reset
    void takeClock(System& view) const;
    /// view's exits and contact counters from every rank (collective)
    void gatherCounters(System& view) const;

    Communicator& comm_;
    Bisection division_;
    double frozenWeight_ = 0.1;
    double rebalanceRatio_ = 1.2;
    double slackSkins_ = 0; ///< the slack in skins
    double rMax_ = 0; ///< the largest radius of all particles
    std::unique_ptr<System> local_;
    // the messages of gatherInto, kept between calls (their memory reused)
    mutable std::vector<char> packed_;
    mutable std::vector<std::vector<char>> gathered_;
    mutable std::vector<int> ownerById_;
    void setOwner(std::int64_t id, int rank) const;
    std::unique_ptr<detail::DomainHook> hook_;
    /// The ghosts' exchange by id, from the last redistribution:
    /// sendIds_[r] the own mobile particles rank r holds as ghosts,
    /// recvIds_[r] the ghosts of rank r's mobile particles here (ascending)
    std::vector<std::vector<std::int64_t>> sendIds_;
    std::vector<std::vector<std::int64_t>> recvIds_;
    /// The ghosts' exchange: sendIndex_[r] the own particles rank r holds
    /// as ghosts (local indices, in the order of the ids), and
    /// recvIndex_[r] the ghosts of rank r's particles here (the same order).
    std::vector<std::vector<std::size_t>> sendIndex_;
    std::vector<std::vector<std::size_t>> recvIndex_;
    std::unordered_map<std::int64_t, std::size_t> mobileGhostScratch_; ///< scratch of redistribute
    std::vector<long> keptGhostScratch_;                                ///< scratch of redistribute
    /// The ranks either list is not empty for, and the messages of the
    /// ghosts' exchange with them (kept from step to step)
    std::vector<int> peers_;
    std::vector<std::vector<char>> peerOut_;
    std::vector<std::vector<char>> peerIn_;
    std::vector<double> stepFlags_; ///< the step's flags, reduced over the ranks
    /// contact histories received: (own id, partner id, history on own)
    struct PairHistory
    {
        std::int64_t a;
        std::int64_t b;
        ContactHistory h;
    };
    std::vector<PairHistory> pendingHistories_;
    std::size_t exitsBefore_ = 0;
    bool pendingRedistribution_ = false;
    /// this step's rebuild keeps the particles where they are (no owner or
    /// ghost changed)
    bool skipRedistribution_ = false;
    std::vector<double> changedFlag_;
    /// Whether an own mobile particle has left this box or the reach of a
    /// rank that holds it as a ghost, or come within reach of another one
    bool ownersOrGhostsChanged() const;
    bool fullRedistribution_ = false; ///< the next one sends every particle again
    DecompositionStats stats_;
};

} // namespace dem

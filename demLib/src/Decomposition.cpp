// dem::DecomposedSystem: a sub-domain of a decomposed run (its own
// particles, the ghosts, the exchanges of System::step) and the recursive
// coordinate bisection of the domain.
#include "demLib/Decomposition.hpp"

#include "NeighbourList.hpp"
#include "StepParts.hpp"
#include "Text.hpp"
#include "demLib/Error.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <type_traits>
#include <unordered_map>

namespace dem
{

using detail::fmt;

namespace
{

/// Bytes appended to a message.
struct Writer
{
    std::vector<char>& b;
    template<class T>
    void put(const T& v)
    {
        const char* p = reinterpret_cast<const char*>(&v);
        b.insert(b.end(), p, p + sizeof(T));
    }
};

/// Bytes read from a message, in the order written; a short message is an
/// error (a sender and a receiver that disagree), not a crash.
struct Reader
{
    const std::vector<char>& b;
    std::size_t o = 0;
    template<class T>
    T get()
    {
        if (o + sizeof(T) > b.size())
        {
            throw SimulationError("decomposed run: a message between sub-domains is shorter than its content");
        }
        T v;
        std::memcpy(static_cast<void*>(&v), b.data() + o, sizeof(T));
        o += sizeof(T);
        return v;
    }
};

/// frozen_ of a ghost: of a mobile particle, of a frozen one (which never
/// moves: it stays a ghost where it is until the boxes change)
constexpr char ghostOfMobile = 2;
constexpr char ghostOfFrozen = 3;

bool nonZero(const ContactHistory& h)
{
    return h.tangential.x() != 0 || h.tangential.y() != 0 || h.tangential.z() != 0 || h.rolling.x() != 0
           || h.rolling.y() != 0 || h.rolling.z() != 0;
}

ContactHistory negated(const ContactHistory& h)
{
    ContactHistory o;
    o.tangential = -h.tangential;
    o.rolling = -h.rolling;
    return o;
}

/// The entry of the pair (a, b) in a neighbour list: row a, or row b
/// (reversed: the history is the negation); npos if not listed.
std::size_t findEntry(const NeighbourList& L, std::size_t a, std::size_t b, bool& reversed)
{
    const auto inRow = [&](std::size_t i, std::size_t j) -> std::size_t
    {
        if (i + 1 >= L.start.size())
        {
            return std::size_t(-1);
        }
        const auto first = L.nbr.begin() + std::ptrdiff_t(L.start[i]);
        const auto last = L.nbr.begin() + std::ptrdiff_t(L.start[i + 1]);
        const auto it = std::lower_bound(first, last, int(j));
        return (it != last && *it == int(j)) ? std::size_t(it - L.nbr.begin()) : std::size_t(-1);
    };
    reversed = false;
    std::size_t k = inRow(a, b);
    if (k == std::size_t(-1))
    {
        k = inRow(b, a);
        reversed = k != std::size_t(-1);
    }
    return k;
}

} // namespace

// ---- boxes ----

double DomainBox::distance(const Vec3& x) const
{
    const Vec3 d = (lo - x).cwiseMax(x - hi).cwiseMax(Vec3::Zero());
    return d.norm();
}

Bisection::Bisection(const Vec3& lo, const Vec3& hi)
{
    Node leaf;
    leaf.part = 0;
    nodes_.push_back(leaf);
    boxes_.push_back({lo, hi});
}

int Bisection::fallAxisOf(const Vec3& g)
{
    if (g == Vec3::Zero())
    {
        return -1;
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
    {
        if (std::abs(g[a]) > std::abs(g[axis]))
        {
            axis = a;
        }
    }
    return axis;
}

Bisection Bisection::recursive(const std::vector<Vec3>& x, const std::vector<double>& weight, int parts,
    const Vec3& lo, const Vec3& hi, int fallAxis)
{
    if (parts < 1)
    {
        throw ParameterError("subDomains", "must be >= 1, got " + std::to_string(parts));
    }
    if (weight.size() != x.size())
    {
        throw ParameterError("weight", "one weight per point expected");
    }
    Bisection b(lo, hi);
    b.nodes_.clear();
    b.boxes_.clear();
    std::vector<std::size_t> index(x.size());
    std::iota(index.begin(), index.end(), std::size_t(0));
    if (fallAxis < -1 || fallAxis > 2)
    {
        throw ParameterError("fallAxis", "must be -1, 0, 1 or 2, got " + std::to_string(fallAxis));
    }
    b.split(x, weight, index, 0, x.size(), parts, DomainBox{lo, hi}, fallAxis);
    return b;
}

int Bisection::split(const std::vector<Vec3>& x, const std::vector<double>& w, std::vector<std::size_t>& index,
    std::size_t begin, std::size_t end, int parts, const DomainBox& box, int fallAxis)
{
    const int me = int(nodes_.size());
    nodes_.emplace_back();
    if (parts == 1)
    {
        nodes_[std::size_t(me)].part = int(boxes_.size());
        boxes_.push_back(box);
        return me;
    }
    const int lowerParts = parts / 2;
    const Vec3 extent = box.hi - box.lo;
    // the longest side across gravity, unless the box is much longer along it
    int axis = -1;
    for (int a = 0; a < 3; ++a)
    {
        if (a != fallAxis && (axis < 0 || extent[a] > extent[axis]))
        {
            axis = a;
        }
    }
    if (fallAxis >= 0 && extent[fallAxis] > fallCutRatio * extent[axis])
    {
        axis = fallAxis;
    }
    // the points along the axis (ties by index: the same order everywhere)
    std::sort(index.begin() + std::ptrdiff_t(begin), index.begin() + std::ptrdiff_t(end),
        [&](std::size_t a, std::size_t b) { return x[a][axis] < x[b][axis] || (x[a][axis] == x[b][axis] && a < b); });
    double total = 0;
    for (std::size_t k = begin; k < end; ++k)
    {
        total += w[index[k]];
    }
    const double target = total * double(lowerParts) / double(parts);
    // the lower side: the first points whose weight comes closest to the target
    std::size_t k = begin;
    double acc = 0;
    while (k < end && std::abs(acc + w[index[k]] - target) <= std::abs(acc - target))
    {
        acc += w[index[k]];
        ++k;
    }
    double cut;
    if (begin == end)
    {
        cut = box.lo[axis] + extent[axis] * double(lowerParts) / double(parts);
    }
    else
    {
        const double below = k > begin ? x[index[k - 1]][axis] : box.lo[axis];
        const double above = k < end ? x[index[k]][axis] : box.hi[axis];
        cut = 0.5 * (below + above);
    }
    cut = std::clamp(cut, box.lo[axis], box.hi[axis]);
    DomainBox lower = box;
    DomainBox upper = box;
    lower.hi[axis] = cut;
    upper.lo[axis] = cut;
    // the points below the cut go down (owner()), the others up
    std::size_t mid = begin;
    while (mid < end && x[index[mid]][axis] < cut)
    {
        ++mid;
    }
    const int l = split(x, w, index, begin, mid, lowerParts, lower, fallAxis);
    const int u = split(x, w, index, mid, end, parts - lowerParts, upper, fallAxis);
    Node& n = nodes_[std::size_t(me)];
    n.axis = axis;
    n.cut = cut;
    n.lower = l;
    n.upper = u;
    return me;
}

Bisection Bisection::slabs(int axis, const std::vector<double>& cuts, const Vec3& lo, const Vec3& hi)
{
    if (axis < 0 || axis > 2)
    {
        throw ParameterError("axis", "must be 0, 1 or 2, got " + std::to_string(axis));
    }
    if (!std::is_sorted(cuts.begin(), cuts.end()))
    {
        throw ParameterError("cuts", "must be ascending");
    }
    Bisection b(lo, hi);
    b.nodes_.clear();
    b.boxes_.clear();
    DomainBox rest{lo, hi};
    for (std::size_t c = 0; c <= cuts.size(); ++c)
    {
        const int me = int(b.nodes_.size());
        b.nodes_.emplace_back();
        DomainBox slab = rest;
        if (c < cuts.size())
        {
            slab.hi[axis] = cuts[c];
            rest.lo[axis] = cuts[c];
        }
        if (c == cuts.size())
        {
            b.nodes_[std::size_t(me)].part = int(b.boxes_.size());
            b.boxes_.push_back(slab);
            break;
        }
        // this node: the slab below, the rest above (the next node)
        Node leaf;
        leaf.part = int(b.boxes_.size());
        b.boxes_.push_back(slab);
        b.nodes_.push_back(leaf);
        Node& n = b.nodes_[std::size_t(me)];
        n.axis = axis;
        n.cut = cuts[c];
        n.lower = me + 1;
        n.upper = me + 2;
    }
    return b;
}

int Bisection::owner(const Vec3& x) const
{
    int n = 0;
    while (nodes_[std::size_t(n)].axis >= 0)
    {
        const Node& node = nodes_[std::size_t(n)];
        n = x[node.axis] < node.cut ? node.lower : node.upper;
    }
    return nodes_[std::size_t(n)].part;
}

void Communicator::allGather(const std::vector<char>& mine, std::vector<std::vector<char>>& in)
{
    in = exchange(std::vector<std::vector<char>>(std::size_t(size()), mine));
}

void Communicator::exchangeWithPeers(
    const std::vector<int>& peers, const std::vector<std::vector<char>>& out, std::vector<std::vector<char>>& in)
{
    std::vector<std::vector<char>> all(static_cast<std::size_t>(size()));
    for (std::size_t k = 0; k < peers.size(); ++k)
    {
        all[std::size_t(peers[k])] = out[k];
    }
    const std::vector<std::vector<char>> got = exchange(all);
    for (std::size_t k = 0; k < peers.size(); ++k)
    {
        const std::vector<char>& m = got[std::size_t(peers[k])];
        if (m.size() != in[k].size())
        {
            throw SimulationError("exchange with rank " + std::to_string(peers[k]) + ": " + std::to_string(m.size())
                                  + " bytes received, " + std::to_string(in[k].size()) + " expected");
        }
        in[k] = m;
    }
}

// ---- the sub-domain ----

struct DecomposedSystem::Hook : detail::DomainHook
{
    explicit Hook(DecomposedSystem& d) : d(d) {}
    void afterDrift(detail::DriftFlags& flags, bool& anyLeaving) override { d.afterDrift(flags, anyLeaving); }
    void redistribute() override { d.redistribute(); }
    void afterRebuild() override { d.afterRebuild(); }
    void afterExits() override { d.afterExits(); }
    DecomposedSystem& d;
};

namespace
{

/// v with the elements whose keep flag is set only (kept of them), in their
/// order; every element before first is kept (those stay where they are).
template<class V>
void keepMarked(V& v, const std::vector<char>& keep, std::size_t kept, std::size_t first = 0)
{
    std::size_t o = first;
    for (std::size_t i = first; i < keep.size(); ++i)
    {
        if (keep[i])
        {
            v[o++] = v[i];
        }
    }
    v.resize(kept);
}

/// Every per-particle array of the state of particle i (the checkpoint's
/// arrays: those of Particles, the position at the build, the frozen flag,
/// the wall histories) appended to a message.
template<class S>
void packParticle(Writer& w, S& forEach, std::size_t i)
{
    forEach([&](const auto& v) { w.put(v[i]); });
}

} // namespace

DecomposedSystem::DecomposedSystem(Communicator& comm, const System& serial, double frozenWeight)
    : comm_(comm), division_(serial.sim_.domainMin, serial.sim_.domainMax), frozenWeight_(frozenWeight)
{
    if (!(frozenWeight > 0))
    {
        throw ParameterError("frozenWeight", "must be > 0, got " + fmt(frozenWeight));
    }
    std::vector<double> w(serial.p_.size());
    for (std::size_t i = 0; i < w.size(); ++i)
    {
        w[i] = serial.frozen_[i] ? frozenWeight_ : 1.0;
    }
    division_ = Bisection::recursive(serial.p_.x, w, comm.size(), serial.sim_.domainMin, serial.sim_.domainMax,
        Bisection::fallAxisOf(serial.sim_.gravity));
    setUp(serial);
}

DecomposedSystem::DecomposedSystem(Communicator& comm, const System& serial, const Bisection& division)
    : comm_(comm), division_(division)
{
    if (division.parts() != comm.size())
    {
        throw ParameterError("division", "has " + std::to_string(division.parts()) + " boxes for "
                                             + std::to_string(comm.size()) + " ranks");
    }
    setUp(serial);
}

DecomposedSystem::~DecomposedSystem()
{
    if (local_)
    {
        local_->hook_ = nullptr;
    }
}

void DecomposedSystem::setUp(const System& serial)
{
    const int me = comm_.rank();
    SimulationParams sim = serial.sim_;
    if (sim.threads <= 0)
    {
        sim.threads = 1; // a thread per sub-domain unless asked
    }
    local_ = std::make_unique<System>(sim, serial.materials_, serial.groups_, serial.walls_, serial.exit_);
    System& L = *local_;
    const bool initialised = serial.forcesValid_ && !serial.particlesChanged_;
    L.dt_ = initialised ? serial.dt_ : serial.timeStep();
    L.skin_ = initialised ? serial.skin_ : serial.skinForParticles();
    L.time_ = serial.time_;
    L.step_ = serial.step_;
    L.nextId_ = serial.nextId_;
    rMax_ = 0;
    for (double r : serial.p_.radius)
    {
        rMax_ = std::max(rMax_, r);
    }

    // own particles first, then the ghosts, each in the serial order
    const std::size_t n = serial.p_.size();
    const DomainBox& box = division_.boxes()[std::size_t(me)];
    std::vector<char> message;
    Writer w{message};
    std::vector<std::size_t> own;
    std::vector<std::size_t> ghost;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (division_.owner(serial.p_.x[i]) == me)
        {
            own.push_back(i);
        }
        else if (box.distance(serial.p_.x[i]) < serial.p_.radius[i] + reach() + slack())
        {
            ghost.push_back(i);
        }
    }
    // the ghosts' exchange: each mobile particle from its owner to every
    // rank that holds it (every rank sees the same serial state)
    sendIds_.assign(std::size_t(comm_.size()), {});
    recvIds_.assign(std::size_t(comm_.size()), {});
    for (std::size_t i = 0; i < n; ++i)
    {
        if (serial.frozen_[i])
        {
            continue;
        }
        const int o = division_.owner(serial.p_.x[i]);
        for (int q = 0; q < comm_.size(); ++q)
        {
            const double d = division_.boxes()[std::size_t(q)].distance(serial.p_.x[i]);
            if (q == o || !(d < serial.p_.radius[i] + reach() + slack()))
            {
                continue;
            }
            if (o == me)
            {
                sendIds_[std::size_t(q)].push_back(serial.p_.id[i]);
            }
            if (q == me)
            {
                recvIds_[std::size_t(o)].push_back(serial.p_.id[i]);
            }
        }
    }
    for (auto& v : sendIds_)
    {
        std::sort(v.begin(), v.end());
    }
    for (auto& v : recvIds_)
    {
        std::sort(v.begin(), v.end());
    }
    const auto forEachConst = [&](auto&& f) { serial.forEachStateArray(f); };
    for (std::size_t i : own)
    {
        packParticle(w, forEachConst, i);
    }
    for (std::size_t i : ghost)
    {
        packParticle(w, forEachConst, i);
    }
    Reader r{message};
    const auto unpack = [&](bool isGhost)
    {
        L.forEachStateArray(
            [&](auto& v)
            {
                using T = typename std::decay_t<decltype(v)>::value_type;
                v.push_back(r.get<T>());
            });
        if (isGhost)
        {
            L.frozen_.back() = L.frozen_.back() ? ghostOfFrozen : ghostOfMobile;
        }
    };
    for (std::size_t k = 0; k < own.size(); ++k)
    {
        unpack(false);
    }
    for (std::size_t k = 0; k < ghost.size(); ++k)
    {
        unpack(true);
    }
    // the contact histories of a system that has stepped (of the pairs of
    // its last list: particles added since have none)
    pendingHistories_.clear();
    {
        const NeighbourList& S = *serial.list_;
        for (std::size_t i = 0; i + 1 < S.start.size() && i < n; ++i)
        {
            for (std::size_t k = S.start[i]; k < S.start[i + 1]; ++k)
            {
                if (nonZero(S.hist[k]) && std::size_t(S.nbr[k]) < n)
                {
                    pendingHistories_.push_back({serial.p_.id[i], serial.p_.id[std::size_t(S.nbr[k])], S.hist[k]});
                }
            }
        }
    }

    // the exits so far, once (gatherExits collects every rank's)
    if (me == 0)
    {
        L.exits_ = serial.exits_;
    }
    L.hook_ = nullptr;
    hook_ = std::make_unique<Hook>(*this);
    L.particlesChanged_ = false;
    L.chooseThreads();
    L.list_->reset();
    ++L.generation_;
    L.rebuildNeighbours();
    afterRebuild();
    if (!initialised)
    {
        L.computeForces(0.0, false);
    }
    L.forcesValid_ = true;
    L.hook_ = hook_.get();
    exitsBefore_ = L.exits_.size();
}

void DecomposedSystem::setSlack(double skins)
{
    if (!(skins >= 0) || !std::isfinite(skins))
    {
        throw ParameterError("slack", "must be >= 0 skins, got " + fmt(skins));
    }
    slackSkins_ = skins;
    fullRedistribution_ = true; // the ghosts chosen again with it, at the next step
    pendingRedistribution_ = true;
}

double DecomposedSystem::slack() const
{
    return slackSkins_ * local_->skin_;
}

double DecomposedSystem::reach() const
{
    // a pair is listed within r_i + r_j + skin, and an own particle may be
    // up to the slack outside its box: its partner within
    // r_i + rMax + skin + slack of the box (a margin for the round-off)
    return rMax_ + local_->skin_ * (1 + 1e-6) + slack();
}

bool DecomposedSystem::reaches(std::size_t i, int q) const
{
    const System& L = *local_;
    return division_.boxes()[std::size_t(q)].distance(L.p_.x[i]) < L.p_.radius[i] + reach();
}

bool DecomposedSystem::held(std::size_t i, int q) const
{
    // sent as a ghost within the reach and a slack more: it may move that
    // far before the holder needs it and does not have it
    const System& L = *local_;
    return division_.boxes()[std::size_t(q)].distance(L.p_.x[i]) < L.p_.radius[i] + reach() + slack();
}

bool DecomposedSystem::isGhost(std::size_t i) const
{
    return local_->frozen_.at(i) >= 2;
}

double DecomposedSystem::time() const
{
    return local_->time_;
}

long DecomposedSystem::stepCount() const
{
    return local_->step_;
}

double DecomposedSystem::timeStep() const
{
    return local_->dt_;
}

void DecomposedSystem::step(long n)
{
    local_->step(n);
}

void DecomposedSystem::insert(const System& view, std::size_t first)
{
    System& L = *local_;
    const int me = comm_.rank();
    const std::size_t n = view.p_.size();
    if (first > n)
    {
        throw ParameterError("first", "index " + std::to_string(first) + " beyond the view's " + std::to_string(n)
                                          + " particles");
    }
    // the step and skin a serial run takes after the insertion
    const double dt = view.timeStep();
    const double skin = view.skinForParticles();
    double rMax = rMax_;
    for (std::size_t i = first; i < n; ++i)
    {
        rMax = std::max(rMax, view.p_.radius[i]);
    }
    fullRedistribution_ = dt != L.dt_ || skin != L.skin_ || rMax != rMax_;
    L.dt_ = dt;
    L.skin_ = skin;
    rMax_ = rMax;
    // the new particles in this rank's box, after its own and ghosts
    std::vector<char> message;
    Writer w{message};
    std::size_t count = 0;
    const auto forEachView = [&](auto&& f) { view.forEachStateArray(f); };
    for (std::size_t i = first; i < n; ++i)
    {
        if (division_.owner(view.p_.x[i]) == me)
        {
            packParticle(w, forEachView, i);
            ++count;
        }
    }
    Reader rd{message};
    for (std::size_t c = 0; c < count; ++c)
    {
        L.forEachStateArray(
            [&](auto& v)
            {
                using T = typename std::decay_t<decltype(v)>::value_type;
                v.push_back(rd.get<T>());
            });
        L.forEachDerivedArray(
            [&](auto& v)
            {
                using T = typename std::decay_t<decltype(v)>::value_type;
                v.push_back(T());
            });
        L.wallNear_.back() = ~std::uint64_t(0);
        L.guardNear_.back() = 1;
    }
    L.nextId_ = std::max(L.nextId_, view.nextId_);
    std::size_t canLeave = 0;
    for (std::size_t i = L.p_.size() - count; i < L.p_.size(); ++i)
    {
        canLeave += L.exitGroup_[std::size_t(L.p_.group[i])] ? 1 : 0;
    }
    L.exits_.reserve(L.exits_.size() + canLeave);
    // the coupling's forces on the particles this rank owns now (they go
    // with those that change owner); then as at a rebuild in a step: the
    // particles where they belong, the lists, the histories of the pairs
    // that moved; then the forces
    setExternalForces(view);
    redistribute();
    L.rebuildNeighbours();
    afterRebuild();
    L.computeForces(0.0, false);
    L.forcesValid_ = true;
}

void DecomposedSystem::afterDrift(detail::DriftFlags& flags, bool& anyLeaving)
{
    System& L = *local_;
    const int nRanks = comm_.size();
    const int me = comm_.rank();
    exitsBefore_ = L.exits_.size();
    // the step's flags from every rank, in one reduction: a rebuild due
    // (or a redistribution after exits), an exit, the first rank with a
    // bad state
    std::vector<double>& f = stepFlags_;
    f.assign({flags.need || pendingRedistribution_ ? 1.0 : 0.0, flags.leaving ? 1.0 : 0.0,
        flags.bad ? -double(me) : -double(nRanks)});
    comm_.maxOver(f);
    const int need = f[0] > 0 ? 1 : 0;
    const int leaving = f[1] > 0 ? 1 : 0;
    const int badRank = -f[2] < double(nRanks) ? int(-f[2]) : -1;
    // A rebuild redistributes only when a particle changes owner or the
    // ranks that hold it as a ghost (or after exits, an insertion): else
    // the lists are made again where they are, the ghosts moved as in any
    // step (a frozen bed whose fines stay inside their boxes costs its fines)
    skipRedistribution_ = false;
    if (need && !pendingRedistribution_ && badRank < 0)
    {
        std::vector<double>& c = changedFlag_;
        c.assign({ownersOrGhostsChanged() ? 1.0 : 0.0});
        comm_.maxOver(c);
        skipRedistribution_ = c[0] == 0;
    }
    if (!need || skipRedistribution_)
    {
        // the ghosts' state, with the ranks that share ghosts with this
        // one only (their counts known on both sides since the rebuild)
        std::size_t bytes = 0;
        for (std::size_t k = 0; k < peers_.size(); ++k)
        {
            const std::size_t q = std::size_t(peers_[k]);
            std::vector<char>& m = peerOut_[k];
            m.clear();
            Writer w{m};
            for (std::size_t i : sendIndex_[q])
            {
                w.put(L.p_.x[i]);
                w.put(L.p_.v[i]);
                w.put(L.p_.omega[i]);
            }
            bytes += m.size();
            peerIn_[k].resize(recvIndex_[q].size() * 3 * sizeof(Vec3));
        }
        stats_.bytesSent += bytes;
        stats_.messagesSent += peers_.size();
        comm_.exchangeWithPeers(peers_, peerOut_, peerIn_);
        for (std::size_t k = 0; k < peers_.size(); ++k)
        {
            Reader rd{peerIn_[k]};
            for (std::size_t i : recvIndex_[std::size_t(peers_[k])])
            {
                L.p_.x[i] = rd.get<Vec3>();
                L.p_.v[i] = rd.get<Vec3>();
                L.p_.omega[i] = rd.get<Vec3>();
            }
        }
        stats_.lastStepBytes = bytes;
    }
    flags.need = need;
    anyLeaving = leaving != 0;
    if (badRank >= 0 && !flags.bad)
    {
        throw SubdomainStopped("stopped at t = " + fmt(L.time_) + " s, step " + std::to_string(L.step_)
                              + ": sub-domain " + std::to_string(badRank)
                              + " has a particle out of the domain or not a number (its own message says which)");
    }
}

bool DecomposedSystem::ownersOrGhostsChanged() const
{
    // since the last redistribution: an own mobile particle more than the
    // slack outside this box, or within reach of a rank that does not hold
    // it (sendIds_ in the order of the ids)
    const System& L = *local_;
    const int me = comm_.rank();
    const int nRanks = comm_.size();
    const DomainBox& box = division_.boxes()[std::size_t(me)];
    const double out = slack();
    for (std::size_t i : L.mobile_)
    {
        if (box.distance(L.p_.x[i]) > out)
        {
            return true;
        }
        for (int q = 0; q < nRanks; ++q)
        {
            if (q != me && reaches(i, q))
            {
                const std::vector<std::int64_t>& ids = sendIds_[std::size_t(q)];
                if (!std::binary_search(ids.begin(), ids.end(), L.p_.id[i]))
                {
                    return true;
                }
            }
        }
    }
    return false;
}

bool DecomposedSystem::maybeRebalance()
{
    const int nRanks = comm_.size();
    if (rebalanceRatio_ <= 0 || nRanks == 1)
    {
        return false;
    }
    const System& L = *local_;
    double load = 0;
    for (std::size_t i = 0; i < L.p_.size(); ++i)
    {
        if (L.frozen_[i] < 2)
        {
            load += L.frozen_[i] ? frozenWeight_ : 1.0;
        }
    }
    std::vector<double> most{load};
    std::vector<double> sum{load};
    comm_.maxOver(most);
    comm_.sumOver(sum);
    if (!(most[0] > rebalanceRatio_ * sum[0] / double(nRanks)))
    {
        return false;
    }
    // every rank's own points and weights, in the order of the ranks
    std::vector<char> mine;
    Writer w{mine};
    for (std::size_t i = 0; i < L.p_.size(); ++i)
    {
        if (L.frozen_[i] < 2)
        {
            w.put(L.p_.x[i]);
            w.put(L.frozen_[i] ? frozenWeight_ : 1.0);
        }
    }
    std::vector<std::vector<char>> in;
    comm_.allGather(mine, in);
    std::vector<Vec3> x;
    std::vector<double> weight;
    for (const auto& m : in)
    {
        Reader rd{m};
        while (rd.o < m.size())
        {
            x.push_back(rd.get<Vec3>());
            weight.push_back(rd.get<double>());
        }
    }
    division_ = Bisection::recursive(
        x, weight, nRanks, L.sim_.domainMin, L.sim_.domainMax, Bisection::fallAxisOf(L.sim_.gravity));
    ++stats_.rebalances;
    return true;
}

void DecomposedSystem::redistribute()
{
    // After a new division every particle goes again where it belongs;
    // otherwise the own particles that stay and the ghosts of frozen ones
    // (which do not move) stay where they are, and only the particles that
    // change owner and the ghosts of mobile ones are sent. An own particle
    // changes owner when it is more than the slack outside its box.
    if (skipRedistribution_)
    {
        skipRedistribution_ = false;
        ++stats_.localRebuilds;
        return;
    }
    const bool full = maybeRebalance() || fullRedistribution_;
    fullRedistribution_ = false;
    System& L = *local_;
    const int nRanks = comm_.size();
    const int me = comm_.rank();
    const std::size_t n = L.p_.size();
    const DomainBox& box = division_.boxes()[std::size_t(me)];
    // where each own particle goes: its owner (the first entry), and the
    // ranks that are to hold it as a ghost
    std::vector<std::size_t> destStart(n + 1, 0);
    std::vector<int> dest;
    for (std::size_t i = 0; i < n; ++i)
    {
        // a frozen particle keeps its owner and its ghosts while the
        // division stands
        if (L.frozen_[i] == 0 || (full && L.frozen_[i] == 1))
        {
            const bool keep = !full && L.frozen_[i] == 0 && !(box.distance(L.p_.x[i]) > slack());
            const int o = keep ? me : division_.owner(L.p_.x[i]);
            dest.push_back(o);
            for (int q = 0; q < nRanks; ++q)
            {
                if (q != o && held(i, q))
                {
                    dest.push_back(q);
                }
            }
        }
        destStart[i + 1] = dest.size();
    }
    // what stays here, and what is sent where (not to itself what stays)
    std::vector<char> stays(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (full)
        {
            continue;
        }
        if (L.frozen_[i] == 0)
        {
            stays[i] = dest[destStart[i]] == me ? 1 : 0;
        }
        else
        {
            stays[i] = L.frozen_[i] == 1 || L.frozen_[i] == ghostOfFrozen ? 1 : 0;
        }
    }
    // the ghosts' exchange from now: the own mobile particles that stay,
    // to the ranks that hold them (those received: their lists come with them)
    for (auto& v : sendIds_)
    {
        v.clear();
    }
    for (auto& v : recvIds_)
    {
        v.clear();
    }
    sendIds_.resize(std::size_t(nRanks));
    recvIds_.resize(std::size_t(nRanks));
    std::vector<char> sent(n, 0);
    std::vector<std::vector<std::size_t>> ownTo(static_cast<std::size_t>(nRanks));
    std::vector<std::vector<std::size_t>> ghostTo(static_cast<std::size_t>(nRanks));
    for (std::size_t i = 0; i < n; ++i)
    {
        for (std::size_t d = destStart[i]; d < destStart[i + 1]; ++d)
        {
            const int q = dest[d];
            const bool owner = d == destStart[i];
            if (!full && !owner && L.frozen_[i] == 0 && dest[destStart[i]] == me)
            {
                // (after a new division every particle comes with its list,
                // to itself too)
                sendIds_[std::size_t(q)].push_back(L.p_.id[i]);
            }
            if (!full && ((owner && q == me) || (!owner && L.frozen_[i] == 1)))
            {
                continue; // stays here, or a frozen ghost that stays there
            }
            (owner ? ownTo : ghostTo)[std::size_t(q)].push_back(i);
            sent[i] = 1;
        }
    }
    // the contact histories of the pairs of the particles sent, on the own one
    std::vector<std::vector<PairHistory>> histTo(static_cast<std::size_t>(nRanks));
    const NeighbourList& NL = *L.list_;
    for (std::size_t i : NL.rows) // the rows with entries (not a frozen packing's empty ones)
    {
        for (std::size_t k = NL.start[i]; k < NL.start[i + 1]; ++k)
        {
            if (!nonZero(NL.hist[k]))
            {
                continue;
            }
            const std::size_t j = std::size_t(NL.nbr[k]);
            if (L.frozen_[i] < 2 && sent[i])
            {
                for (std::size_t d = destStart[i]; d < destStart[i + 1]; ++d)
                {
                    histTo[std::size_t(dest[d])].push_back({L.p_.id[i], L.p_.id[j], NL.hist[k]});
                }
            }
            if (L.frozen_[j] < 2 && sent[j])
            {
                for (std::size_t d = destStart[j]; d < destStart[j + 1]; ++d)
                {
                    histTo[std::size_t(dest[d])].push_back({L.p_.id[j], L.p_.id[i], negated(NL.hist[k])});
                }
            }
        }
    }
    // each own particle with the ranks that are to hold it as a ghost, each
    // ghost with its owner
    std::vector<std::vector<char>> out(static_cast<std::size_t>(nRanks));
    const auto forEachConst = [&](auto&& f) { static_cast<const System&>(L).forEachStateArray(f); };
    for (int q = 0; q < nRanks; ++q)
    {
        Writer w{out[std::size_t(q)]};
        w.put(std::uint64_t(ownTo[std::size_t(q)].size()));
        for (std::size_t i : ownTo[std::size_t(q)])
        {
            packParticle(w, forEachConst, i);
            w.put(std::uint32_t(destStart[i + 1] - destStart[i] - 1));
            for (std::size_t d = destStart[i] + 1; d < destStart[i + 1]; ++d)
            {
                w.put(std::int32_t(dest[d]));
            }
        }
        w.put(std::uint64_t(ghostTo[std::size_t(q)].size()));
        for (std::size_t i : ghostTo[std::size_t(q)])
        {
            packParticle(w, forEachConst, i);
            w.put(std::int32_t(dest[destStart[i]]));
        }
        w.put(std::uint64_t(histTo[std::size_t(q)].size()));
        for (const PairHistory& h : histTo[std::size_t(q)])
        {
            w.put(h);
        }
    }
    const std::vector<std::vector<char>> in = exchangeNear(out, full);

    // The ghosts of mobile particles received again keep their places here
    // with their state refreshed (so that the arrays are compacted only
    // when a particle leaves this sub-domain): found by id in each rank's
    // ghosts, after its own particles.
    std::size_t particleBytes = 0;
    static_cast<const System&>(L).forEachStateArray(
        [&](const auto& v) { particleBytes += sizeof(typename std::decay_t<decltype(v)>::value_type); });
    std::unordered_map<std::int64_t, std::size_t>& mobileGhost = mobileGhostScratch_;
    mobileGhost.clear();
    for (std::size_t i = 0; i < n && !full; ++i)
    {
        if (L.frozen_[i] == ghostOfMobile)
        {
            mobileGhost.emplace(L.p_.id[i], i);
        }
    }
    std::vector<long>& keptAt = keptGhostScratch_; // per ghost received: its place here, or -1
    keptAt.clear();
    std::size_t appended = 0;
    for (int q = 0; q < nRanks; ++q)
    {
        Reader rd{in[std::size_t(q)]};
        const std::uint64_t count = rd.get<std::uint64_t>();
        for (std::uint64_t c = 0; c < count; ++c)
        {
            rd.o += particleBytes;
            rd.o += std::size_t(rd.get<std::uint32_t>()) * sizeof(std::int32_t);
        }
        appended += count;
        const std::uint64_t ghosts = rd.get<std::uint64_t>();
        for (std::uint64_t c = 0; c < ghosts; ++c)
        {
            const auto it = mobileGhost.find(Reader{in[std::size_t(q)], rd.o}.get<std::int64_t>());
            if (it != mobileGhost.end())
            {
                keptAt.push_back(long(it->second));
                stays[it->second] = 1;
            }
            else
            {
                keptAt.push_back(-1);
                ++appended;
            }
            rd.o += particleBytes + sizeof(std::int32_t);
        }
    }

    // what stays, compacted (the list renumbered with it: the histories of
    // its pairs kept, the cells of a frozen packing too), then what came:
    // own particles from every rank in the order of the ranks, the ghosts.
    // The particles before the first one that goes keep their places (a
    // frozen packing in front of its fines: the compaction at the cost of
    // the particles from there on)
    const std::size_t first = std::size_t(std::find(stays.begin(), stays.end(), char(0)) - stays.begin());
    const bool compacted = !full && first < n;
    if (full || compacted || appended > 0)
    {
        ++L.layout_;
    }
    std::vector<long>& newIndex = L.newIndexScratch_;
    if (full)
    {
        L.forEachStateArray([](auto& v) { v.clear(); });
        L.forEachDerivedArray([](auto& v) { v.clear(); });
        L.list_->reset();
        ++L.generation_;
    }
    else if (compacted)
    {
        newIndex.resize(n);
        std::iota(newIndex.begin(), newIndex.begin() + std::ptrdiff_t(first), 0L);
        std::size_t m = first;
        for (std::size_t i = first; i < n; ++i)
        {
            newIndex[i] = stays[i] ? long(m++) : -1;
        }
        const auto compact = [&](auto& v) { keepMarked(v, stays, m, first); };
        L.forEachStateArray(compact);
        L.forEachDerivedArray(compact);
        L.list_->renumber(newIndex, m);
    }
    std::vector<Reader> readers;
    readers.reserve(static_cast<std::size_t>(nRanks));
    const auto unpack = [&](Reader& rd, bool isGhost)
    {
        L.forEachStateArray(
            [&](auto& v)
            {
                using T = typename std::decay_t<decltype(v)>::value_type;
                v.push_back(rd.get<T>());
            });
        L.forEachDerivedArray(
            [&](auto& v)
            {
                using T = typename std::decay_t<decltype(v)>::value_type;
                v.push_back(T());
            });
        if (isGhost)
        {
            L.frozen_.back() = L.frozen_.back() ? ghostOfFrozen : ghostOfMobile;
        }
    };
    for (int q = 0; q < nRanks; ++q)
    {
        readers.push_back(Reader{in[std::size_t(q)]});
        Reader& rd = readers.back();
        const std::uint64_t count = rd.get<std::uint64_t>();
        for (std::uint64_t c = 0; c < count; ++c)
        {
            unpack(rd, false);
            const std::uint32_t holders = rd.get<std::uint32_t>();
            for (std::uint32_t h = 0; h < holders; ++h)
            {
                const std::int32_t r = rd.get<std::int32_t>();
                if (L.frozen_.back() == 0)
                {
                    sendIds_[std::size_t(r)].push_back(L.p_.id.back());
                }
            }
        }
    }
    pendingHistories_.clear();
    std::size_t g = 0;
    for (int q = 0; q < nRanks; ++q)
    {
        Reader& rd = readers[std::size_t(q)];
        const std::uint64_t count = rd.get<std::uint64_t>();
        for (std::uint64_t c = 0; c < count; ++c, ++g)
        {
            std::size_t k;
            if (keptAt[g] < 0)
            {
                unpack(rd, true);
                k = L.p_.size() - 1;
            }
            else
            {
                // a ghost kept: its state refreshed in place
                k = compacted ? std::size_t(newIndex[std::size_t(keptAt[g])]) : std::size_t(keptAt[g]);
                L.forEachStateArray(
                    [&](auto& v)
                    {
                        using T = typename std::decay_t<decltype(v)>::value_type;
                        v[k] = rd.get<T>();
                    });
                L.frozen_[k] = ghostOfMobile;
            }
            const std::int32_t owner = rd.get<std::int32_t>();
            if (L.frozen_[k] == ghostOfMobile)
            {
                recvIds_[std::size_t(owner)].push_back(L.p_.id[k]);
            }
        }
        const std::uint64_t histories = rd.get<std::uint64_t>();
        for (std::uint64_t c = 0; c < histories; ++c)
        {
            pendingHistories_.push_back(rd.get<PairHistory>());
        }
    }
    for (auto& v : sendIds_)
    {
        std::sort(v.begin(), v.end());
    }
    for (auto& v : recvIds_)
    {
        std::sort(v.begin(), v.end());
    }
    // the histories received are set by id after the build
    L.accClean_ = false;
    L.entriesValid_ = false;
    pendingRedistribution_ = false;
    ++stats_.redistributions;
}

std::vector<int> DecomposedSystem::nearRanks() const
{
    // An own particle is at most the slack and half a skin outside this box
    // at a redistribution (it was within the slack at the last rebuild): it
    // goes to the box that holds it, and as a ghost to the boxes within
    // its radius, the reach and the slack of it. The same boxes and the same
    // distance on every rank: a symmetric relation.
    const int me = comm_.rank();
    const DomainBox& a = division_.boxes()[std::size_t(me)];
    const double d = rMax_ + reach() + 2 * slack() + local_->skin_;
    std::vector<int> near;
    for (int q = 0; q < comm_.size(); ++q)
    {
        if (q == me)
        {
            continue;
        }
        const DomainBox& b = division_.boxes()[std::size_t(q)];
        const Vec3 gap = (b.lo - a.hi).cwiseMax(a.lo - b.hi).cwiseMax(0.0);
        if (gap.norm() < d)
        {
            near.push_back(q);
        }
    }
    return near;
}

std::vector<std::vector<char>> DecomposedSystem::exchangeNear(const std::vector<std::vector<char>>& out, bool full)
{
    // A redistribution's messages: after a new division with every rank;
    // otherwise with the ranks whose boxes are near this one only (point to
    // point: the sizes, then the messages), unless a rank has something
    // for one farther away (then, decided together, with every rank). A
    // rank not written to gets an empty message: no particle, ghost or
    // history (three zero counts).
    const int me = comm_.rank();
    const int nRanks = comm_.size();
    constexpr std::size_t emptyBytes = 3 * sizeof(std::uint64_t);
    std::vector<int> near;
    bool everyRank = full;
    if (!full)
    {
        near = nearRanks();
        std::vector<char> isNear(std::size_t(nRanks), 0);
        for (int q : near)
        {
            isNear[std::size_t(q)] = 1;
        }
        bool farther = false;
        for (int q = 0; q < nRanks; ++q)
        {
            farther = farther || (q != me && !isNear[std::size_t(q)] && out[std::size_t(q)].size() > emptyBytes);
        }
        std::vector<double> f{farther ? 1.0 : 0.0};
        comm_.maxOver(f);
        everyRank = f[0] > 0;
    }
    if (everyRank)
    {
        for (int q = 0; q < nRanks; ++q)
        {
            if (q != me)
            {
                stats_.bytesSent += out[std::size_t(q)].size();
                stats_.messagesSent += 1;
                stats_.redistributionMessages += 1;
            }
        }
        return comm_.exchange(out);
    }
    std::vector<std::vector<char>> sizeOut(near.size()), sizeIn(near.size(), std::vector<char>(sizeof(std::uint64_t)));
    std::vector<std::vector<char>> nearOut(near.size()), nearIn(near.size());
    for (std::size_t k = 0; k < near.size(); ++k)
    {
        nearOut[k] = out[std::size_t(near[k])];
        Writer w{sizeOut[k]};
        w.put(std::uint64_t(nearOut[k].size()));
        stats_.bytesSent += nearOut[k].size();
        stats_.messagesSent += 1;
        stats_.redistributionMessages += 1;
    }
    comm_.exchangeWithPeers(near, sizeOut, sizeIn);
    for (std::size_t k = 0; k < near.size(); ++k)
    {
        nearIn[k].resize(std::size_t(Reader{sizeIn[k]}.get<std::uint64_t>()));
    }
    comm_.exchangeWithPeers(near, nearOut, nearIn);
    std::vector<std::vector<char>> in(std::size_t(nRanks), std::vector<char>(emptyBytes, 0));
    in[std::size_t(me)] = out[std::size_t(me)];
    for (std::size_t k = 0; k < near.size(); ++k)
    {
        in[std::size_t(near[k])] = std::move(nearIn[k]);
    }
    return in;
}

void DecomposedSystem::afterRebuild()
{
    System& L = *local_;
    const int nRanks = comm_.size();
    const std::size_t n = L.p_.size();
    // The ghosts' exchange: each own mobile particle to the ranks that hold
    // it, each ghost of a mobile one from its owner, both in the order of
    // the ids (the lists made at the last redistribution; the places found
    // again after this build). A frozen particle does not move: its ghosts
    // need no refresh (a frozen bed costs its fines).
    std::size_t ghosts = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        ghosts += L.frozen_[i] >= 2 ? 1 : 0;
    }
    sendIndex_.resize(std::size_t(nRanks));
    recvIndex_.resize(std::size_t(nRanks));
    const auto place = [&](const std::vector<std::int64_t>& ids, std::vector<std::size_t>& at)
    {
        at.clear();
        for (std::int64_t id : ids)
        {
            const long i = L.indexOfId(id);
            if (i < 0)
            {
                throw SimulationError("decomposed run: particle " + std::to_string(id)
                                      + " of the ghosts' exchange is not in sub-domain "
                                      + std::to_string(comm_.rank()));
            }
            at.push_back(std::size_t(i));
        }
    };
    for (int q = 0; q < nRanks; ++q)
    {
        place(sendIds_[std::size_t(q)], sendIndex_[std::size_t(q)]);
        place(recvIds_[std::size_t(q)], recvIndex_[std::size_t(q)]);
    }
    peers_.clear();
    for (int q = 0; q < nRanks; ++q)
    {
        if (!sendIndex_[std::size_t(q)].empty() || !recvIndex_[std::size_t(q)].empty())
        {
            peers_.push_back(q);
        }
    }
    peerOut_.resize(peers_.size());
    peerIn_.resize(peers_.size());
    NeighbourList& NL = *L.list_;
    for (const PairHistory& h : pendingHistories_)
    {
        const long a = L.indexOfId(h.a);
        const long b = L.indexOfId(h.b);
        if (a < 0 || b < 0)
        {
            continue;
        }
        bool reversed = false;
        const std::size_t k = findEntry(NL, std::size_t(a), std::size_t(b), reversed);
        if (k != std::size_t(-1))
        {
            NL.hist[k] = reversed ? negated(h.h) : h.h;
        }
    }
    pendingHistories_.clear();
    stats_.owned = n - ghosts;
    stats_.ghosts = ghosts;
}

void DecomposedSystem::afterExits()
{
    System& L = *local_;
    std::vector<char> mine;
    Writer w{mine};
    for (std::size_t e = exitsBefore_; e < L.exits_.size(); ++e)
    {
        w.put(L.exits_[e].id);
    }
    exitsBefore_ = L.exits_.size();
    std::vector<std::vector<char>> in;
    comm_.allGather(mine, in);
    std::vector<std::int64_t> gone;
    for (const auto& m : in)
    {
        Reader rd{m};
        while (rd.o < m.size())
        {
            gone.push_back(rd.get<std::int64_t>());
        }
    }
    std::sort(gone.begin(), gone.end());
    // the ghosts of the particles that left go with their forces on the
    // own particles (as the serial run's removal takes them)
    L.removed_.assign(L.p_.size(), 0);
    bool any = false;
    for (std::size_t i = 0; i < L.p_.size(); ++i)
    {
        if (L.frozen_[i] >= 2 && std::binary_search(gone.begin(), gone.end(), L.p_.id[i]))
        {
            L.removed_[i] = 1;
            any = true;
        }
    }
    if (any)
    {
        L.compactRemoved();
    }
    // the local indices changed: the next step redistributes
    pendingRedistribution_ = true;
}

Particles DecomposedSystem::gather() const
{
    const System& L = *local_;
    std::vector<char> mine;
    Writer w{mine};
    for (std::size_t i = 0; i < L.p_.size(); ++i)
    {
        if (L.frozen_[i] < 2)
        {
            L.p_.forEachArray([&](const auto& v) { w.put(v[i]); });
        }
    }
    std::vector<std::vector<char>> in;
    comm_.allGather(mine, in);
    Particles all;
    for (const auto& m : in)
    {
        Reader rd{m};
        while (rd.o < m.size())
        {
            all.forEachArray(
                [&](auto& v)
                {
                    using T = typename std::decay_t<decltype(v)>::value_type;
                    v.push_back(rd.get<T>());
                });
        }
    }
    std::vector<std::size_t> order(all.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return all.id[a] < all.id[b]; });
    Particles sorted;
    all.forEachArray(
        [&](auto& v)
        {
            auto copy = v;
            for (std::size_t k = 0; k < order.size(); ++k)
            {
                copy[k] = v[order[k]];
            }
            v.swap(copy);
        });
    sorted = std::move(all);
    return sorted;
}

std::vector<ExitEvent> DecomposedSystem::gatherExits() const
{
    const System& L = *local_;
    std::vector<char> mine;
    Writer w{mine};
    for (const ExitEvent& e : L.exits_)
    {
        w.put(e);
    }
    std::vector<std::vector<char>> in;
    comm_.allGather(mine, in);
    std::vector<ExitEvent> all;
    for (const auto& m : in)
    {
        Reader rd{m};
        while (rd.o < m.size())
        {
            all.push_back(rd.get<ExitEvent>());
        }
    }
    std::sort(all.begin(), all.end(),
        [](const ExitEvent& a, const ExitEvent& b) { return a.time < b.time || (a.time == b.time && a.id < b.id); });
    return all;
}

double DecomposedSystem::kineticEnergy() const
{
    std::vector<double> e{local_->kineticEnergy()};
    comm_.sumOver(e);
    return e[0];
}

std::vector<std::pair<std::int64_t, std::int64_t>> DecomposedSystem::ownPairs() const
{
    const System& L = *local_;
    const NeighbourList& NL = *L.list_;
    std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
    for (std::size_t i = 0; i + 1 < NL.start.size(); ++i)
    {
        for (std::size_t k = NL.start[i]; k < NL.start[i + 1]; ++k)
        {
            const std::size_t j = std::size_t(NL.nbr[k]);
            if (L.frozen_[i] >= 2 && L.frozen_[j] >= 2)
            {
                continue;
            }
            const std::int64_t a = L.p_.id[i];
            const std::int64_t b = L.p_.id[j];
            pairs.emplace_back(std::min(a, b), std::max(a, b));
        }
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

void DecomposedSystem::packOwn(bool histories, std::vector<char>& mine) const
{
    // every own particle's state, then the histories of its pairs
    const System& L = *local_;
    mine.clear();
    Writer w{mine};
    std::uint64_t own = 0;
    for (std::size_t i = 0; i < L.p_.size(); ++i)
    {
        own += L.frozen_[i] < 2 ? 1 : 0;
    }
    w.put(own);
    const auto forEachConst = [&](auto&& f) { L.forEachStateArray(f); };
    for (std::size_t i = 0; i < L.p_.size(); ++i)
    {
        if (L.frozen_[i] < 2)
        {
            packParticle(w, forEachConst, i);
        }
    }
    std::vector<PairHistory> hist;
    const NeighbourList& NL = *L.list_;
    for (std::size_t i = 0; histories && i + 1 < NL.start.size(); ++i)
    {
        for (std::size_t k = NL.start[i]; k < NL.start[i + 1]; ++k)
        {
            const std::size_t j = std::size_t(NL.nbr[k]);
            // a pair with a ghost comes from both owners: either copy is
            // the pair's history (the same to round-off)
            if (nonZero(NL.hist[k]) && (L.frozen_[i] < 2 || L.frozen_[j] < 2))
            {
                hist.push_back({L.p_.id[i], L.p_.id[j], NL.hist[k]});
            }
        }
    }
    w.put(std::uint64_t(hist.size()));
    for (const PairHistory& h : hist)
    {
        w.put(h);
    }
}

void DecomposedSystem::assemble(System& s, const std::vector<std::vector<char>>& in, bool histories, bool owners) const
{
    s.forEachStateArray([](auto& v) { v.clear(); });
    s.forEachDerivedArray([](auto& v) { v.clear(); });
    std::vector<PairHistory> all;
    for (std::size_t r = 0; r < in.size(); ++r)
    {
        Reader rd{in[r]};
        const std::uint64_t count = rd.get<std::uint64_t>();
        for (std::uint64_t c = 0; c < count; ++c)
        {
            s.forEachStateArray(
                [&](auto& v)
                {
                    using T = typename std::decay_t<decltype(v)>::value_type;
                    v.push_back(rd.get<T>());
                });
        }
        if (owners)
        {
            for (std::size_t i = s.p_.size() - std::size_t(count); i < s.p_.size(); ++i)
            {
                setOwner(s.p_.id[i], int(r));
            }
        }
        const std::uint64_t n = rd.get<std::uint64_t>();
        for (std::uint64_t c = 0; c < n; ++c)
        {
            all.push_back(rd.get<PairHistory>());
        }
    }
    // in the order of the ids, whatever the ranks
    std::vector<std::size_t> order(s.p_.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.p_.id[a] < s.p_.id[b]; });
    s.forEachStateArray(
        [&](auto& v)
        {
            auto copy = v;
            for (std::size_t k = 0; k < order.size(); ++k)
            {
                copy[k] = v[order[k]];
            }
            v.swap(copy);
        });
    s.resetDerivedArrays();
    s.chooseThreads();
    takeClock(s);
    if (histories)
    {
        s.rebuildNeighbours();
        std::unordered_map<std::int64_t, std::size_t> at;
        at.reserve(2 * s.p_.size());
        for (std::size_t i = 0; i < s.p_.size(); ++i)
        {
            at.emplace(s.p_.id[i], i);
        }
        for (const PairHistory& h : all)
        {
            bool reversed = false;
            const std::size_t k = findEntry(*s.list_, at.at(h.a), at.at(h.b), reversed);
            if (k != std::size_t(-1))
            {
                s.list_->hist[k] = reversed ? negated(h.h) : h.h;
            }
        }
    }
    else
    {
        s.xAtBuild_ = s.p_.x;
        s.refreshMobileIndex();
    }
    s.forcesValid_ = true;
}

void DecomposedSystem::gatherInto(System& view, bool histories) const
{
    local_->refreshFrozenContactForces(); // of the own frozen particles, from this rank's pairs
    packOwn(histories, packed_);
    comm_.allGather(packed_, gathered_);
    assemble(view, gathered_, histories, true);
    gatherCounters(view);
}

void DecomposedSystem::takeClock(System& view) const
{
    // this run's clock, step and skin; the list made again when read
    const System& L = *local_;
    view.dt_ = L.dt_;
    view.skin_ = L.skin_;
    view.time_ = L.time_;
    view.step_ = L.step_;
    view.nextId_ = std::max(view.nextId_, L.nextId_);
    view.particlesChanged_ = false;
    view.accClean_ = false;
    view.entriesValid_ = false;
    ++view.generation_;
    view.list_->reset();
}

void DecomposedSystem::gatherCounters(System& view) const
{
    view.exits_ = gatherExits();
    view.frozenForcesGathered_ = true;
    std::vector<double> counts{double(local_->stats_.activeContacts), double(local_->stats_.wallContacts)};
    comm_.sumOver(counts);
    std::vector<double> builds{double(local_->stats_.neighbourBuilds)};
    comm_.maxOver(builds);
    view.stats_.activeContacts = std::size_t(counts[0]);
    view.stats_.wallContacts = std::size_t(counts[1]);
    view.stats_.neighbourBuilds = long(builds[0]);
}

void DecomposedSystem::gatherMobileInto(System& view) const
{
    const System& L = *local_;
    packed_.clear();
    Writer w{packed_};
    std::uint64_t own = 0;
    for (std::size_t i = 0; i < L.p_.size(); ++i)
    {
        own += L.frozen_[i] == 0 ? 1 : 0;
    }
    w.put(own);
    const auto forEachConst = [&](auto&& f) { L.forEachStateArray(f); };
    for (std::size_t i = 0; i < L.p_.size(); ++i)
    {
        if (L.frozen_[i] == 0)
        {
            packParticle(w, forEachConst, i);
        }
    }
    comm_.allGather(packed_, gathered_);
    // each particle received over its copy in view, found by id
    const std::size_t n = view.p_.size();
    std::vector<char>& seen = view.removed_;
    seen.assign(n, 0);
    std::size_t received = 0;
    for (std::size_t from = 0; from < gathered_.size(); ++from)
    {
        const auto& m = gathered_[from];
        Reader rd{m};
        const std::uint64_t count = rd.get<std::uint64_t>();
        for (std::uint64_t c = 0; c < count; ++c)
        {
            const std::int64_t id = Reader{m, rd.o}.get<std::int64_t>();
            const long k = view.indexOfId(id);
            if (k < 0 || view.frozen_[std::size_t(k)])
            {
                throw SimulationError("decomposed run: mobile particle " + std::to_string(id)
                                      + " is not a mobile particle of the view");
            }
            view.forEachStateArray(
                [&](auto& v)
                {
                    using T = typename std::decay_t<decltype(v)>::value_type;
                    v[std::size_t(k)] = rd.get<T>();
                });
            seen[std::size_t(k)] = 1;
            setOwner(id, int(from));
            ++received;
        }
    }
    // the mobile particles not received have left: removed, the others in
    // their order
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        seen[i] = seen[i] || view.frozen_[i] ? 1 : 0;
        kept += std::size_t(seen[i]);
        if (view.frozen_[i])
        {
            // a frozen particle stays with the owner of its box while the
            // division stands (redistribute)
            setOwner(view.p_.id[i], division_.owner(view.p_.x[i]));
        }
    }
    if (kept < n)
    {
        view.forEachStateArray([&](auto& v) { keepMarked(v, seen, kept); });
        ++view.layout_;
    }
    view.removed_.clear();
    view.resetDerivedArrays();
    view.xAtBuild_ = view.p_.x;
    takeClock(view);
    view.refreshMobileIndex();
    view.forcesValid_ = true;
    gatherCounters(view);
}

void DecomposedSystem::setOwner(std::int64_t id, int rank) const
{
    const std::size_t k = std::size_t(id);
    if (k >= ownerById_.size())
    {
        ownerById_.resize(std::max(k + 1, 2 * ownerById_.size()), -1);
    }
    ownerById_[k] = rank;
}

int DecomposedSystem::ownerOf(std::int64_t id) const
{
    return id >= 0 && std::size_t(id) < ownerById_.size() ? ownerById_[std::size_t(id)] : -1;
}

void DecomposedSystem::setExternalForces(const System& view)
{
    // each own particle's force from the view, found by id (the view's
    // index of the ids is kept while its particle set and order are: no
    // table of a frozen bed's 10^5 ids made at every outer step)
    System& L = *local_;
    for (std::size_t i = 0; i < L.p_.size(); ++i)
    {
        if (L.frozen_[i] >= 2)
        {
            continue;
        }
        const long k = view.indexOfId(L.p_.id[i]);
        if (k < 0)
        {
            throw SimulationError("decomposed run: particle " + std::to_string(L.p_.id[i]) + " is not in the view");
        }
        L.p_.externalForce[i] = view.p_.externalForce[std::size_t(k)];
    }
}

void DecomposedSystem::writeCheckpoint(const std::string& path) const
{
    const int nRanks = comm_.size();
    std::vector<std::vector<char>> out(static_cast<std::size_t>(nRanks));
    packOwn(true, out[0]);
    const std::vector<std::vector<char>> in = comm_.exchange(out);
    if (comm_.rank() != 0)
    {
        // the write's outcome
        const std::vector<std::vector<char>> outcome = comm_.exchange(std::vector<std::vector<char>>(std::size_t(nRanks)));
        if (!outcome[0].empty())
        {
            throw IoError(std::string(outcome[0].begin(), outcome[0].end()));
        }
        return;
    }
    std::string error;
    try
    {
        System s(local_->sim_, local_->materials_, local_->groups_, local_->walls_, local_->exit_);
        assemble(s, in, true);
        s.writeCheckpoint(path);
    }
    catch (const std::exception& e)
    {
        error = e.what();
    }
    std::vector<std::vector<char>> outcome(std::size_t(nRanks), std::vector<char>(error.begin(), error.end()));
    comm_.exchange(outcome);
    if (!error.empty())
    {
        throw IoError(error);
    }
}

} // namespace dem

// dem::System: construction, initialisation before the first step, the
// neighbour list and the walls each particle can reach, the state counters.
#include "demLib/System.hpp"

#include "StepParts.hpp"
#include "WallGeometry.hpp"
#include "NeighbourList.hpp"
#include "Text.hpp"
#include "demLib/Error.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>

namespace dem
{

using detail::fmt;
using detail::joinNames;
using detail::WallContact;
using detail::wallContact;
using detail::wallNear;
using detail::wallNormalAt;

System::System(SimulationParams sim, std::vector<MaterialParams> materials, std::vector<GroupParams> groups,
    std::vector<WallParams> walls, ExitParams exit)
    : sim_(std::move(sim)), materials_(std::move(materials)), groups_(std::move(groups)), walls_(std::move(walls)),
      exit_(std::move(exit)), list_(std::make_unique<NeighbourList>())
{
    validate();
    setupPairConstants();
    list_->clear();
    wallHistory_.resize(walls_.size());
    team_ = std::make_unique<detail::StepTeam>();
    chooseThreads();
    threadsChosen_ = false; // again at the first step, for its particles
}

void System::chooseThreads()
{
    threadsChosen_ = true;
    if (sim_.threads > 0)
    {
        setThreadCount(sim_.threads);
        return;
    }
    // 0: measured when there is a choice, else one thread (a sub-domain of
    // a divided run is given its count)
    const int most = omp_get_max_threads();
    if (most > 1 && !hook_ && count(-1) >= measuredThreadsFrom)
    {
        if (!tuner_)
        {
            tuner_ = std::make_unique<ThreadTuner>(most);
        }
        setThreadCount(tuner_->threads());
        return;
    }
    tuner_.reset();
    setThreadCount(1);
}

void System::setThreadCount(int threads)
{
    if (threads == nThreads_)
    {
        return;
    }
    nThreads_ = threads;
    makeThreadShares(); // the next step's shares (none before the first build)
}

void System::setThreads(int threads)
{
    if (threads < 0)
    {
        throw ParameterError("simulation.threads", "must be >= 0 (0: measured, one thread against the OpenMP maximum)");
    }
    sim_.threads = threads;
    chooseThreads();
}

int System::threads() const
{
    return sim_.threads > 0 ? sim_.threads : nThreads_;
}

System::~System() = default;

int System::groupIndex(const std::string& name) const
{
    for (std::size_t g = 0; g < groups_.size(); ++g)
    {
        if (groups_[g].name == name)
        {
            return int(g);
        }
    }
    return -1;
}

void System::invalidateNeighbours()
{
    particlesChanged_ = true;
    ++generation_;
}

void System::setTime(double t)
{
    if (!std::isfinite(t))
    {
        throw ParameterError("time", "must be finite");
    }
    time_ = t;
}

void System::ensureInitialised()
{
    if (particlesChanged_ || !threadsChosen_)
    {
        chooseThreads();
    }
    if (!particlesChanged_ && forcesValid_)
    {
        return;
    }
    if (p_.size() == 0)
    {
        throw SimulationError("no particles to simulate");
    }
    if (particlesChanged_)
    {
        dt_ = timeStep();
        skin_ = skinForParticles();
        particlesChanged_ = false;
        // room for every particle that can leave (no allocation in the loop)
        std::size_t canLeave = 0;
        for (std::size_t i = 0; i < p_.size(); ++i)
        {
            canLeave += exitGroup_[std::size_t(p_.group[i])] ? 1 : 0;
        }
        exits_.reserve(exits_.size() + canLeave);
        rebuildNeighbours();
    }
    if (!(dt_ > 0))
    {
        throw SimulationError("time step is zero: no mobile particle and no timeStep given");
    }
    computeForces(0.0, false);
    forcesValid_ = true;
}

double System::skinForParticles() const
{
    double dMin = 0;
    bool anyMobile = false;
    for (std::size_t i = 0; i < p_.size(); ++i)
    {
        anyMobile = anyMobile || !frozen_[i];
    }
    for (std::size_t i = 0; i < p_.size(); ++i)
    {
        if (anyMobile && frozen_[i])
        {
            continue;
        }
        const double d = 2 * p_.radius[i];
        dMin = (dMin == 0) ? d : std::min(dMin, d);
    }
    return sim_.skinFraction * dMin;
}

void System::rebuildNeighbours()
{
    if (sim_.spatialSortFrom > 0 && p_.size() >= std::size_t(sim_.spatialSortFrom))
    {
        sortParticles();
    }
    list_->build(p_.x, p_.radius, frozen_, movingIndex(), skin_, nThreads_, generation_);
    // A frozen particle does not move, and its position at the build goes
    // with it through every reordering: copied once per particle set, then
    // the moving particles' only (a frozen bed of 10^5 spheres copied all
    // at every rebuild)
    if (xAtBuildGeneration_ == generation_ && xAtBuild_.size() == p_.size())
    {
        for (std::size_t i : movingIndex())
        {
            xAtBuild_[i] = p_.x[i];
        }
    }
    else
    {
        xAtBuild_ = p_.x;
        xAtBuildGeneration_ = generation_;
    }
    refreshMobileIndex();
    updateWallNear(true);
    ++stats_.neighbourBuilds;
    stats_.neighbourPairs = list_->size();
}

const std::vector<std::size_t>& System::movingIndex()
{
    const std::size_t n = p_.size();
    if (movingGeneration_ != generation_ || movingLayout_ != layout_ || movingOf_ != n)
    {
        moving_.clear();
        for (std::size_t i = 0; i < n; ++i)
        {
            if ((frozen_[i] & 1) == 0)
            {
                moving_.push_back(i);
            }
        }
        movingGeneration_ = generation_;
        movingLayout_ = layout_;
        movingOf_ = n;
    }
    return moving_;
}

void System::refreshMobileIndex()
{
    mobile_.clear();
    mobileOf_ = p_.size();
    for (std::size_t i : movingIndex())
    {
        if (!frozen_[i])
        {
            mobile_.push_back(i);
        }
    }
    pairRows_.clear();
    pairRowsOf_ = p_.size();
    const NeighbourList& L = *list_;
    if (L.start.size() == p_.size() + 1)
    {
        // room for every row at once (the count moves from build to build)
        if (pairRows_.capacity() < L.rows.size())
        {
            pairRows_.reserve(p_.size());
        }
        pairRows_.assign(L.rows.begin(), L.rows.end());
    }
    makeThreadShares();
}

void System::makeThreadShares()
{
    shareBounds_.clear();
    pairFirst_.clear();
    shareEntries_.clear();
    splitSum_.clear();
    const int nt = nThreads_;
    const std::size_t nm = mobile_.size();
    const std::size_t n = p_.size();
    const NeighbourList& L = *list_;
    // Only for a short list of rows (the fines of a frozen bed): with two
    // chunks or more of rows per thread the pair pass's dynamic schedule
    // evens out the threads better than fixed shares (measured on the
    // mobile beds: a core of the shared machine slowed by others' work
    // leaves its partner waiting at every step), with fewer it cannot, and
    // only moves the rows, with the state of their particles, between the
    // cores from step to step.
    // (and only for the particles at hand: a restored checkpoint remakes
    // the walls within reach before the mobile index)
    if (nt <= 1 || L.start.size() != n + 1 || mobileOf_ != n || pairRows_.size() > 2 * pairChunk * std::size_t(nt))
    {
        return;
    }
    list_->ensureTransposed();
    const bool all = nm == n;
    const std::size_t entries = L.start[n];
    // Each thread the same share of the mobile particles in every pass,
    // cut at equal work, so that a particle's state stays on one core.
    // Work of a mobile particle, in about a sixth of a contact's: its
    // closing pass, its walls within reach, the entries of its row and of
    // the rows of the frozen particles up to the next mobile one (the pair
    // pass takes them with it), the entries whose partner it is (a gather).
    std::vector<std::size_t>& w = shareWork_;
    w.assign(nm + 1, 0);
    for (std::size_t k = 0; k < nm; ++k)
    {
        const std::size_t i = all ? k : mobile_[k];
        const std::size_t first = k == 0 ? 0 : i;
        const std::size_t next = k + 1 < nm ? (all ? k + 1 : mobile_[k + 1]) : n;
        const std::size_t rowEntries = L.start[next] - L.start[first];
        const std::size_t partnerOf = L.tStart[i + 1] - L.tStart[i];
        const std::size_t walls = i < wallNear_.size() ? std::size_t(__builtin_popcountll(wallNear_[i])) : 0;
        w[k + 1] = w[k] + 8 + 6 * rowEntries + partnerOf + 8 * walls;
    }
    shareBounds_.assign(std::size_t(nt) + 1, nm);
    shareBounds_[0] = 0;
    pairFirst_.assign(std::size_t(nt) + 1, n);
    pairFirst_[0] = 0;
    for (int t = 1; t < nt; ++t)
    {
        const std::size_t target = w[nm] * std::size_t(t) / std::size_t(nt);
        std::size_t& b = shareBounds_[std::size_t(t)];
        b = std::size_t(std::lower_bound(w.begin(), w.end(), target) - w.begin());
        b = std::min(nm, std::max(b, shareBounds_[std::size_t(t) - 1]));
        // its rows: from the first particle of its share on
        pairFirst_[std::size_t(t)] = b < nm ? (all ? b : mobile_[b]) : n;
    }
    // Thread t's rows are those of the particles from pairFirst_[t] on. A
    // mobile particle is summed by its rows' thread as the results come
    // when no row of a lower thread holds it as a partner (its first
    // transposed entry is in its thread's rows or later): the sum then has
    // the order of one thread, the results of the higher threads' rows
    // added last. Else it gathers its results after the pair pass.
    shareEntries_.assign(std::size_t(nt) + 1, entries);
    for (int t = 0; t < nt; ++t)
    {
        shareEntries_[std::size_t(t)] = L.start[pairFirst_[std::size_t(t)]];
    }
    splitSum_.assign(n, 0);
    std::size_t t = 0;
    for (std::size_t k = 0; k < nm; ++k)
    {
        const std::size_t i = all ? k : mobile_[k];
        while (i >= pairFirst_[t + 1])
        {
            ++t;
        }
        const bool lowerRow = L.tStart[i] < L.tSplit[i] && L.tEntry[L.tStart[i]] < shareEntries_[t];
        splitSum_[i] = lowerRow ? 0 : std::uint16_t(1 + t);
    }
}

void System::updateWallNear(bool clearFar)
{
    // Walls a particle can reach before the next rebuild (it moves less
    // than half the skin until then): the force evaluation skips the
    // others. Their history is cleared here, as the evaluation would have
    // done (no contact now, none until the next rebuild). A moving wall,
    // and any wall beyond the 64 of the mask, is always evaluated.
    // A frozen particle does not move: its walls and guards are those of
    // the last build while the particle set and the skin are unchanged
    // (the arrays follow removals; a reordering remakes them all).
    const std::size_t n = p_.size();
    const std::size_t nw = walls_.size();
    const bool frozenKept =
        nearGeneration_ == generation_ && nearSkin_ == skin_ && wallNear_.size() == n && guardNear_.size() == n;
    // a frozen particle (1) or the ghost of one (3): the odd flags
    const char* const fz = frozen_.data();
    const auto keep = [fz, frozenKept](std::size_t i) { return frozenKept && (fz[i] & 1) != 0; };
    // with them kept, the loops run over the moving particles only
    const std::size_t* const moving = frozenKept ? movingIndex().data() : nullptr;
    const std::size_t count = frozenKept ? movingIndex().size() : n;
    wallNear_.resize(n);
    for (std::size_t q = 0; q < count; ++q)
    {
        const std::size_t i = moving != nullptr ? moving[q] : q;
        if (keep(i))
        {
            continue;
        }
        std::uint64_t near = 0;
        const std::size_t g = std::size_t(p_.group[i]);
        for (std::size_t w = 0; w < nw; ++w)
        {
            const bool moving = walls_[w].velocity != Vec3::Zero();
            if (w >= 64 || moving
                || (wallActsOn_[w][g] && wallNear(walls_[w], walls_[w].point, xAtBuild_[i], p_.radius[i], skin_)))
            {
                if (w < 64)
                {
                    near |= std::uint64_t(1) << w;
                }
                continue;
            }
            ContactHistory& h = wallHistory_[w][i];
            if (clearFar
                && (h.tangential.x() != 0 || h.tangential.y() != 0 || h.tangential.z() != 0 || h.rolling.x() != 0
                    || h.rolling.y() != 0 || h.rolling.z() != 0))
            {
                h = ContactHistory();
            }
        }
        wallNear_[i] = near;
    }

    // The domain's bounds and the exit: within a skin at the build (twice
    // what a particle moves before the next rebuild, so a margin for the
    // round-off) the tests are done every step, farther only at a rebuild.
    guardNear_.resize(n);
    const Vec3 lo = sim_.domainMin;
    const Vec3 hi = sim_.domainMax;
    const double margin = skin_ + 1e-9 * (hi - lo).norm();
    for (std::size_t q = 0; q < count; ++q)
    {
        const std::size_t i = moving != nullptr ? moving[q] : q;
        if (keep(i))
        {
            continue;
        }
        const Vec3& x = xAtBuild_[i];
        const bool nearBox = !((x.array() - lo.array() > margin).all() && (hi.array() - x.array() > margin).all());
        const bool nearExit = exit_.enabled && exitGroup_[std::size_t(p_.group[i])]
                              && !((x - exit_.point).dot(exit_.normal) > margin * exit_.normal.norm());
        guardNear_[i] = (nearBox || nearExit) ? 1 : 0;
    }
    nearGeneration_ = generation_;
    nearSkin_ = skin_;
    makeThreadShares(); // with the walls now within reach
}

bool System::wallActive(std::size_t w) const
{
    return time_ >= walls_[w].activeFrom && time_ < walls_[w].activeUntil;
}

Vec3 System::wallPoint(std::size_t w) const
{
    return walls_[w].point + walls_[w].velocity * time_;
}

double System::kineticEnergy(int g) const
{
    double e = 0;
    for (std::size_t i = 0; i < p_.size(); ++i)
    {
        if (frozen_[i] || (g >= 0 && p_.group[i] != g))
        {
            continue;
        }
        const double m = p_.mass[i];
        const double r = p_.radius[i];
        e += 0.5 * m * p_.v[i].squaredNorm() + 0.5 * 0.4 * m * r * r * p_.omega[i].squaredNorm();
    }
    return e;
}

std::size_t System::count(int g) const
{
    if (g < 0)
    {
        return std::size_t(std::count(frozen_.begin(), frozen_.end(), char(0)));
    }
    return std::size_t(std::count(p_.group.begin(), p_.group.end(), g));
}

std::size_t System::memoryBytes() const
{
    std::size_t s = 0;
    const auto add = [&](const auto& v) { s += v.capacity() * sizeof(v[0]); };
    forEachStateArray(add);
    add(wallNear_);
    add(guardNear_);
    add(accForce_);
    add(accTorque_);
    add(sortKeys_);
    add(frozenSortKey_);
    add(idIndex_);
    add(shareBounds_);
    add(shareWork_);
    add(pairFirst_);
    add(shareEntries_);
    add(splitSum_);
    add(moving_);
    add(idSorted_);
    add(sortVec_);
    add(sortDouble_);
    add(sortInt_);
    add(sortId_);
    add(sortChar_);
    add(sortHist_);
    add(newIndexScratch_);
    return s + list_->memoryBytes();
}

} // namespace dem

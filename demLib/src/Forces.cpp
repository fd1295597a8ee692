// dem::System: one evaluation of the forces by the threads of a team: the
// pair and wall passes (PairForces.cpp, WallForces.cpp), a barrier, the
// closing pass, a barrier; its setup before the parallel region and the
// overlap guard after it.
#include "demLib/System.hpp"

#include "ContactKernel.hpp"
#include "StepParts.hpp"
#include "WallGeometry.hpp"
#include "NeighbourList.hpp"
#include "Text.hpp"
#include "demLib/Error.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>
#include <string>
#include <type_traits>

namespace dem
{

using detail::fmt;
using detail::joinNames;
using detail::WallContact;
using detail::wallContact;
using detail::wallNear;
using detail::wallNormalAt;

detail::Evaluation System::prepareEvaluation(double kickHalf, bool advanceHistory, bool record, bool driftNext)
{
    const std::size_t n = p_.size();
    detail::Evaluation e;
    // a refresh (no step taken) evaluates the laws without loading the springs
    e.dt = advanceHistory ? dt_ : 0.0;
    e.kickHalf = kickHalf;
    e.overlapLimit = sim_.maxOverlapFraction;
    // The overlaps are compared with the limit with a margin, without a
    // division; only when one comes close is the largest overlap / smaller
    // radius found (worstPairOverlap).
    e.suspectFraction = e.overlapLimit * (1.0 - 1e-9);

    // One thread: the pair forces are summed per particle as they are
    // computed (in the order of the entries); with more, each particle
    // gathers them from the per-entry arrays afterwards in the same order
    // (the transposed entries of the rows before its own, its own, those of
    // the rows after), so the sums are the same bit for bit.
    e.direct = nThreads_ == 1;
    if (pairRowsOf_ != n || mobileOf_ != n)
    {
        refreshMobileIndex(); // particles added or removed since (a safety net: they rebuild first)
    }
    // More threads on fixed shares: each thread sums its own particles as
    // one thread would, in the same order (with the results of the higher
    // threads' rows added after its own); only the particles that a lower
    // thread's row holds as partners gather theirs.
    e.split = !e.direct && splitSum_.size() == n && shareEntries_.size() == std::size_t(nThreads_) + 1;
    // The per-entry results are needed by the gather (two threads), and
    // after the step by a removal (exits) and the frozen particles' output
    // forces (refreshFrozenContactForces): kept when recorded; entries that
    // separated while they were not kept are cleared when they are again.
    e.record = record;
    e.keep = record || !(e.direct || e.split);
    e.refresh = e.keep && !entriesValid_;
    e.driftNext = driftNext;
    if ((e.direct || e.split) && !(accClean_ && accForce_.size() == n))
    {
        accForce_.assign(n, Vec3::Zero());
        accTorque_.assign(n, Vec3::Zero());
    }
    accClean_ = false;

    NeighbourList& L = *list_;
    if (L.batches.size() < std::size_t(nThreads_))
    {
        L.batches.resize(std::size_t(nThreads_));
    }
    if (!e.direct)
    {
        L.ensureTransposed(); // the gather of the sums
    }
    if (wallWork_.size() < std::size_t(nThreads_))
    {
        wallWork_.resize(std::size_t(nThreads_));
    }
    team_->resize(nThreads_);
    team_->rows[0].next.store(0, std::memory_order_relaxed);
    team_->rows[1].next.store(0, std::memory_order_relaxed);
    prepareWallState(time_);
    return e;
}

void System::prepareWallState(double t)
{
    const std::size_t nw = walls_.size();
    wallOnScratch_.resize(nw);
    wallPointScratch_.resize(nw);
    for (std::size_t w = 0; w < nw; ++w)
    {
        wallOnScratch_[w] = (t >= walls_[w].activeFrom && t < walls_[w].activeUntil) ? 1 : 0;
        wallPointScratch_[w] = walls_[w].point + walls_[w].velocity * t;
    }
}

void System::evaluate(const detail::Evaluation& e, detail::EvaluationResult& r, int& parity)
{
    detail::StepTeam& team = *team_;
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    std::vector<detail::ThreadShare>& shares = team.shares[parity];
    // more threads and a long list of rows: the rows in chunks from a
    // shared counter (a short one: each thread those of its particles)
    std::atomic<std::size_t>* const claim =
        (nt > 1 && !e.split) ? &team.rows[parity].next : nullptr;
    std::atomic<std::size_t>& otherRows = team.rows[1 - parity].next;
    parity = 1 - parity;
    detail::ThreadShare& mine = shares[std::size_t(t)];
    mine = detail::ThreadShare();
    if (e.direct)
    {
        // the pair sums first, the walls added after them in their order
        pairPass(e, mine, claim);
        wallPass(e, mine);
    }
    else
    {
        // each thread its share of the mobile particles (threadShare):
        // their walls, then the pair rows of its range of particles
        wallPass(e, mine);
        pairPass(e, mine, claim);
    }
    team.barrier.wait();
    // every row was handed out: the next evaluation's counter made zero
    if (t == 0)
    {
        otherRows.store(0, std::memory_order_relaxed);
    }

    // every overlap is known: combined in the order of the threads (the
    // largest ratio, the lowest particle among equal ones)
    r = detail::EvaluationResult();
    bool suspect = false;
    for (int q = 0; q < nt; ++q)
    {
        const detail::ThreadShare& s = shares[std::size_t(q)];
        r.pairContacts += s.pairContacts;
        r.wallContacts += s.wallContacts;
        suspect = suspect || s.suspect;
        if (s.worstRatio > r.worstWallRatio
            || (s.worstRatio == r.worstWallRatio && s.worstParticle >= 0 && s.worstParticle < r.worstWallParticle))
        {
            r.worstWallRatio = s.worstRatio;
            r.worstWallParticle = s.worstParticle;
        }
    }
    if (suspect)
    {
#pragma omp single
        worstPairOverlap(team.worstPairRatio, team.worstPairEntry);
        r.worstPairRatio = team.worstPairRatio;
        r.worstPairEntry = team.worstPairEntry;
    }
    // the next step's drift is done in the closing pass when the
    // evaluation does not fail
    r.drifted = e.driftNext && r.worstPairRatio <= e.overlapLimit && r.worstWallRatio <= e.overlapLimit;
    closingPass(e, r.drifted, mine);
    if (t == 0 && e.prepareNextWalls && r.drifted)
    {
        prepareWallState(time_ + dt_);
    }
    team.barrier.wait();
    for (int q = 0; q < nt; ++q)
    {
        const detail::DriftFlags& d = shares[std::size_t(q)].drift;
        r.drift.bad |= d.bad;
        r.drift.need |= d.need;
        r.drift.leaving |= d.leaving;
    }
}

void System::finishEvaluation(const detail::EvaluationResult& r, bool kept, bool direct)
{
    stats_.activeContacts = r.pairContacts;
    entriesValid_ = kept;
    stats_.wallContacts = r.wallContacts;
    accClean_ = direct;
    const double overlapLimit = sim_.maxOverlapFraction;
    if (r.worstPairRatio > overlapLimit || r.worstWallRatio > overlapLimit)
    {
        throwOverlapError(r.worstPairRatio, r.worstPairEntry, r.worstWallRatio, r.worstWallParticle);
    }
}

bool System::computeForces(double kickHalf, bool advanceHistory, bool record, DriftFlags* next)
{
    const detail::Evaluation e = prepareEvaluation(kickHalf, advanceHistory, record, next != nullptr);
    detail::StepTeam& team = *team_;
#pragma omp parallel num_threads(nThreads_)
    {
        if (team.barrier.size() != omp_get_num_threads())
        {
#pragma omp barrier
#pragma omp single
            team.barrier.reset(omp_get_num_threads());
        }
        int parity = 0;
        detail::EvaluationResult r;
        evaluate(e, r, parity);
        if (omp_get_thread_num() == 0)
        {
            team.result = r;
        }
    }
    const detail::EvaluationResult& r = team.result;
    finishEvaluation(r, e.keep, e.direct || e.split);
    if (next != nullptr)
    {
        *next = r.drift;
    }
    return r.drifted;
}

} // namespace dem

// dem::System: the particle-particle contact forces of a step. The pairs of
// the neighbour list that touch are collected in batches, evaluated by the
// vectorised law (ContactKernel), and their results written back: the
// contact history, the forces and torques per entry (when kept) and, with
// one thread, their sums per particle.
#include "demLib/System.hpp"

#include "ContactKernel.hpp"
#include "NeighbourList.hpp"
#include "PairGather.hpp"
#include "StepParts.hpp"

#include <algorithm>
#include <cstdint>
#include <omp.h>
#include <type_traits>

namespace dem
{

namespace
{

/// Where the results of a batch go.
struct PairOutputs
{
    ContactHistory* history; ///< per entry
    Vec3* forceOnI;          ///< per entry (kept results)
    Vec3* torqueOnI;
    Vec3* torqueOnJ;
    Vec3* forceSum; ///< per particle (one thread, or split)
    Vec3* torqueSum;
    const PairConstants* pairConstants;
    const std::uint16_t* splitSum; ///< split: 1 + the thread that sums each particle
    std::uint16_t me;              ///< split: 1 + this thread
};

/// The results of lanes [0, count) of an evaluated batch: for given
/// (EPSD rolling, results kept per entry, sums per particle, sums of
/// this thread's particles only with the others' results kept).
template<bool withEpsd, bool keeping, bool summing, bool split = false>
void writeBack(const detail::ContactBatch& b, int count, double dt, const PairOutputs& out)
{
    // locals: every store would otherwise reload the pointers
    ContactHistory* const hist = out.history;
    Vec3* const fi = out.forceOnI;
    Vec3* const tiOut = out.torqueOnI;
    Vec3* const tjOut = out.torqueOnJ;
    Vec3* const af = out.forceSum;
    Vec3* const at = out.torqueSum;
    for (int l = 0; l < count; ++l)
    {
        const std::size_t k = b.entry[l];
        ContactHistory& h = hist[k];
        h.tangential = Vec3(b.hx[l], b.hy[l], b.hz[l]);
        Vec3 m(b.mx[l], b.my[l], b.mz[l]);
        const double ri = b.ri[l];
        const double rj = b.rj[l];
        if constexpr (withEpsd)
        {
            ContactGeometry g;
            g.n = Vec3(b.nx[l], b.ny[l], b.nz[l]);
            g.nHalf = Vec3(b.hnx[l], b.hny[l], b.hnz[l]);
            g.overlap = b.overlap[l];
            g.omegaRel = Vec3(b.wix[l] - b.wjx[l], b.wiy[l] - b.wjy[l], b.wiz[l] - b.wjz[l]);
            const double invMi = b.invMi[l];
            const double invMj = b.invMj[l];
            g.iStar = 1.0 / (invMi / (1.4 * ri * ri) + invMj / (1.4 * rj * rj));
            PairConstants c;
            c.muR = b.muR[l];
            c.etaR = out.pairConstants[b.pair[l]].etaR;
            m = epsdRolling(g, c, b.fcn[l], h, dt);
        }
        const Vec3 tanTorque(b.ttx[l], b.tty[l], b.ttz[l]);
        const Vec3 f(b.fx[l], b.fy[l], b.fz[l]);
        const Vec3 ti = ri * tanTorque + m;
        const Vec3 tj = rj * tanTorque - m;
        if constexpr (keeping)
        {
            fi[k] = f;
            tiOut[k] = ti;
            tjOut[k] = tj;
        }
        if constexpr (split)
        {
            // this thread's own sums; a result another thread adds (its
            // particle's or a gathered one) is kept for it (when not all are)
            const std::size_t i = std::size_t(b.self[l]);
            const std::size_t j = std::size_t(b.partner[l]);
            const bool sumI = (b.invMi[l] != 0) & (out.splitSum[i] == out.me);
            const bool sumJ = (b.invMj[l] != 0) & (out.splitSum[j] == out.me);
            if (!keeping && (((b.invMi[l] != 0) & !sumI) || ((b.invMj[l] != 0) & !sumJ)))
            {
                fi[k] = f;
                tiOut[k] = ti;
                tjOut[k] = tj;
            }
            if (sumI)
            {
                af[i] += f;
                at[i] += ti;
            }
            if (sumJ)
            {
                af[j] -= f;
                at[j] += tj;
            }
        }
        else if constexpr (summing)
        {
            // frozen particles (inverse mass 0) need no sum
            if (b.invMi[l] != 0)
            {
                const std::size_t i = std::size_t(b.self[l]);
                af[i] += f;
                at[i] += ti;
            }
            if (b.invMj[l] != 0)
            {
                const std::size_t j = std::size_t(b.partner[l]);
                af[j] -= f; // the reaction on j
                at[j] += tj;
            }
        }
    }
}

/// writeBack for the case at hand; the usual one (one thread, constant
/// torque, between recorded steps) without the tests of the others.
void writeBackBatch(const detail::ContactBatch& b, int count, double dt, const PairOutputs& out, bool epsd, bool keep,
    bool direct, bool split)
{
    using yes = std::true_type;
    using no = std::false_type;
    const auto run = [&](auto withEpsd, auto keeping, auto summing)
    { writeBack<decltype(withEpsd)::value, decltype(keeping)::value, decltype(summing)::value>(b, count, dt, out); };
    if (split)
    {
        const auto runSplit = [&](auto withEpsd, auto keeping)
        { writeBack<decltype(withEpsd)::value, decltype(keeping)::value, false, true>(b, count, dt, out); };
        if (epsd)
        {
            keep ? runSplit(yes(), yes()) : runSplit(yes(), no());
        }
        else
        {
            keep ? runSplit(no(), yes()) : runSplit(no(), no());
        }
        return;
    }
    if (!epsd && !keep && direct)
    {
        run(no(), no(), yes());
    }
    else if (epsd)
    {
        if (keep)
        {
            direct ? run(yes(), yes(), yes()) : run(yes(), yes(), no());
        }
        else
        {
            run(yes(), no(), yes());
        }
    }
    else
    {
        direct ? run(no(), yes(), yes()) : run(no(), yes(), no());
    }
}

} // namespace

void System::pairPass(const detail::Evaluation& e, detail::ThreadShare& mine, std::atomic<std::size_t>* claim)
{
    const double dt = e.dt;
    const bool keep = e.keep;
    const bool refresh = e.refresh;
    const bool direct = e.direct;
    const bool split = e.split;
    const double suspectFraction = e.suspectFraction;
    const std::size_t materials = materials_.size();
    const bool single = materials == 1;
    const bool constantTorque = sim_.rollingModel == RollingModel::constantTorque;
    const bool epsd = sim_.rollingModel == RollingModel::epsd;
    NeighbourList& L = *list_;
    PairOutputs out{L.hist.data(), L.forceI.data(), L.torqueI.data(), L.torqueJ.data(), accForce_.data(),
        accTorque_.data(), pairConstants_.data(), splitSum_.data(), std::uint16_t(1 + omp_get_thread_num())};
    // The arrays through local pointers, shared by the threads: stores into
    // the batch and the flags (char) would otherwise make the compiler
    // reload every vector's data pointer after each store.
    const Vec3* __restrict position = p_.x.data();
    const Vec3* __restrict velocity = p_.v.data();
    const Vec3* __restrict spin = p_.omega.data();
    const double* __restrict radius = p_.radius.data();
    const double* __restrict invMass = p_.invMass.data();
    const int* __restrict group = p_.group.data();
    const int* __restrict groupMaterial = groupMaterial_.data();
    const PairConstants* __restrict pairConstants = pairConstants_.data();
    const std::size_t* __restrict rowStart = L.start.data();
    const std::size_t* __restrict rows = pairRows_.data();
    const std::size_t nRows = pairRows_.size();
    const int* __restrict neighbour = L.nbr.data();
    ContactHistory* __restrict history = L.hist.data();
    char* __restrict touching = L.touching.data();
    Vec3* __restrict forceOnI = L.forceI.data();
    Vec3* __restrict torqueOnI = L.torqueI.data();
    Vec3* __restrict torqueOnJ = L.torqueJ.data();
    // the calling thread: its batch, its share of the rows, its counters
    {
        bool mySuspect = false;
        std::size_t myContacts = 0;
        detail::ContactBatch& b = L.batches[std::size_t(omp_get_thread_num())];
        int count = 0;
        if (single)
        {
            // one material: every lane holds the constants of pair type 0
            for (int l = 0; l < detail::ContactBatch::capacity; ++l)
            {
                detail::setLaneConstants(b, l, 0, pairConstants);
            }
        }
        // the batch evaluated by the vectorised law and written back
        const auto flush = [&]()
        {
            mySuspect = detail::contactKernel(b, count, dt, constantTorque, suspectFraction) || mySuspect;
            writeBackBatch(b, count, dt, out, epsd, keep, direct, split);
            myContacts += std::size_t(count);
            count = 0;
        };
        // the rows with entries, ascending (a frozen packing's rows are
        // mostly empty: the pairs of two frozen particles are not listed).
        // With more threads: a long list in chunks handed out from a shared
        // counter (claim); a short one (split: the thread shares made for
        // it, makeThreadShares) each thread the rows of the particles from
        // the first of its share of the mobile ones to the first of the
        // next share's, so that the closing pass reads and writes in the
        // same thread what this pass read (a particle's state and its
        // entries stay on one core). A team smaller than the shares (an
        // OpenMP thread limit, a nested region) takes them in turn: share
        // q by thread q mod the team's size, its particles summed as share
        // q's.
        const std::size_t nt = std::size_t(omp_get_num_threads());
        const std::size_t shares = split ? pairFirst_.size() - 1 : 0;
        std::size_t share = std::size_t(omp_get_thread_num());
        std::size_t r0 = 0;
        std::size_t r1 = nRows;
        const auto rowsOfShare = [&](std::size_t q)
        {
            r0 = std::size_t(std::lower_bound(rows, rows + nRows, pairFirst_[q]) - rows);
            r1 = std::size_t(std::lower_bound(rows, rows + nRows, pairFirst_[q + 1]) - rows);
            out.me = std::uint16_t(1 + q);
        };
        if (claim != nullptr)
        {
            r0 = std::min(nRows, claim->fetch_add(pairChunk, std::memory_order_relaxed));
            r1 = std::min(nRows, r0 + pairChunk);
        }
        else if (split)
        {
            r0 = r1 = 0;
            if (share < shares)
            {
                rowsOfShare(share);
            }
        }
        for (;;)
        {
            for (std::size_t r = r0; r < r1; ++r)
            {
                const std::size_t i = rows[r];
                const std::size_t k0 = rowStart[i];
                const std::size_t k1 = rowStart[i + 1];
                const Vec3 xi = position[i];
                const Vec3 vi = velocity[i];
                const Vec3 wi = spin[i];
                const double ri = radius[i];
                const double invMi = invMass[i];
                const std::size_t mati = std::size_t(groupMaterial[std::size_t(group[i])]);
                constexpr std::size_t cap = std::size_t(detail::ContactBatch::capacity);
                for (std::size_t kb = k0; kb < k1; kb += cap)
                {
                    const std::size_t ke = std::min(k1, kb + cap);
                    if (std::size_t(count) + (ke - kb) > cap)
                    {
                        flush();
                    }
                    // the pairs in contact, appended to the batch without a
                    // branch on contact (it is not predictable)
                    int end = count;
                    for (std::size_t k = kb; k < ke; ++k)
                    {
                        const std::size_t j = std::size_t(neighbour[k]);
                        const Vec3 d = position[j] - xi;
                        const double rj = radius[j];
                        const double rs = ri + rj;
                        const double dist2 = d.squaredNorm();
                        const bool touch = dist2 < rs * rs;
                        if ((!touch) & ((touching[k] != 0) | refresh))
                        {
                            // separation: written once (most pairs of the list
                            // never touch); the history of a pair already apart is zero
                            history[k] = ContactHistory();
                            if (keep)
                            {
                                forceOnI[k].setZero();
                                torqueOnI[k].setZero();
                                torqueOnJ[k].setZero();
                            }
                        }
                        touching[k] = touch ? 1 : 0;
                        b.entry[end] = k;
                        b.partner[end] = int(j);
                        b.dx[end] = d.x();
                        b.dy[end] = d.y();
                        b.dz[end] = d.z();
                        b.dist2[end] = dist2;
                        b.rj[end] = rj;
                        end += touch ? 1 : 0;
                    }
                    if (!single)
                    {
                        for (int l = count; l < end; ++l)
                        {
                            const std::size_t j = std::size_t(b.partner[l]);
                            detail::setLaneConstants(b, l,
                                mati * materials + std::size_t(groupMaterial[std::size_t(group[j])]), pairConstants);
                        }
                    }
                    for (int l = count; l < end; ++l)
                    {
                        const std::size_t k = b.entry[l];
                        const std::size_t j = std::size_t(b.partner[l]);
                        const Vec3 dv = vi - velocity[j];
                        const Vec3& wj = spin[j]; // read in place (a copy goes through the stack)
                        const Vec3& ht = history[k].tangential;
                        b.self[l] = int(i);
                        b.ri[l] = ri;
                        b.invMi[l] = invMi;
                        b.invMj[l] = invMass[j];
                        b.vx[l] = dv.x();
                        b.vy[l] = dv.y();
                        b.vz[l] = dv.z();
                        b.wix[l] = wi.x();
                        b.wiy[l] = wi.y();
                        b.wiz[l] = wi.z();
                        b.wjx[l] = wj.x();
                        b.wjy[l] = wj.y();
                        b.wjz[l] = wj.z();
                        b.hx[l] = ht.x();
                        b.hy[l] = ht.y();
                        b.hz[l] = ht.z();
                    }
                    count = end;
                    if (count == int(cap))
                    {
                        flush();
                    }
                }
            }
            if (claim != nullptr)
            {
                r0 = std::min(nRows, claim->fetch_add(pairChunk, std::memory_order_relaxed));
                r1 = std::min(nRows, r0 + pairChunk);
                if (r0 < r1)
                {
                    continue;
                }
            }
            else if (split && share + nt < shares)
            {
                // the batch written back as this share's before the next
                share += nt;
                if (count > 0)
                {
                    flush();
                }
                rowsOfShare(share);
                continue;
            }
            break;
        }
        if (count > 0)
        {
            flush();
        }
        mine.pairContacts = myContacts;
        mine.suspect = mySuspect;
    }
}

void System::worstPairOverlap(double& worstRatio, long& worstEntry) const
{
    // the largest overlap / smaller radius of the pairs in contact and its
    // first entry, from the geometry as the contact kernel computes it
    const NeighbourList& L = *list_;
    worstRatio = 0;
    worstEntry = -1;
    for (std::size_t i = 0; i + 1 < L.start.size(); ++i)
    {
        for (std::size_t k = L.start[i]; k < L.start[i + 1]; ++k)
        {
            const std::size_t j = std::size_t(L.nbr[k]);
            const Vec3 d = p_.x[j] - p_.x[i];
            const double ri = p_.radius[i];
            const double rj = p_.radius[j];
            const double rs = ri + rj;
            const double dist2 = d.squaredNorm();
            if (!(dist2 < rs * rs))
            {
                continue;
            }
            const double ratio = (rs - std::sqrt(dist2)) / (ri < rj ? ri : rj);
            if (ratio > worstRatio)
            {
                worstRatio = ratio;
                worstEntry = long(k);
            }
        }
    }
}

void System::refreshFrozenContactForces()
{
    NeighbourList& L = *list_;
    if (L.particles() != p_.size() || frozenForcesGathered_)
    {
        return;
    }
    L.ensureTransposed();
#pragma omp parallel for num_threads(nThreads_) schedule(static)
    for (std::size_t i = 0; i < p_.size(); ++i)
    {
        if (!frozen_[i])
        {
            continue;
        }
        Vec3 f = Vec3::Zero();
        Vec3 t = Vec3::Zero();
        gatherPairForces(i, f, t);
        p_.contactForce[i] = f;
        p_.force[i] = f;
        p_.torque[i] = t;
    }
}

} // namespace dem

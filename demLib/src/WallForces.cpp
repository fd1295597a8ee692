// dem::System: the sphere-wall contact forces of a step and the closing
// pass over the particles: the sums of the pair and wall forces, gravity,
// body and external forces, the closing half kick of velocity Verlet and,
// when the evaluation did not fail, the opening kick and drift of the next
// step (with its tests).
#include "demLib/System.hpp"

#include "ContactKernel.hpp"
#include "NeighbourList.hpp"
#include "PairGather.hpp"
#include "StepParts.hpp"
#include "WallGeometry.hpp"

#include <algorithm>
#include <type_traits>
#include <omp.h>

namespace dem
{

namespace
{

/// The walls of a step: whether each is active, and where.
struct WallState
{
    const std::vector<WallParams>& walls;
    const std::vector<std::vector<char>>& actsOn; ///< [wall][group]
    const std::vector<int>& material;             ///< per wall
    const char* active;                           ///< per wall
    const Vec3* point;                            ///< per wall, now
};

/// One thread's pass over its particles' wall contacts: collected in the
/// batch, evaluated by the vectorised law when it is full, written back
/// (history, EPSD rolling, the sums of one thread or the thread's list in
/// the order (particle, wall) for more), and the largest overlap / radius.
class WallPass
{
public:
    WallPass(detail::WallWork& work, const WallState& walls, std::vector<std::vector<ContactHistory>>& history,
        const Particles& p, const std::uint64_t* wallNear, const char* frozen, const int* groupMaterial,
        const PairConstants* pairConstants, std::size_t materials, double dt, RollingModel rolling, bool direct,
        Vec3* forceSum, Vec3* torqueSum)
        : work_(work), walls_(walls), history_(history), p_(p), wallNear_(wallNear), frozen_(frozen),
          groupMaterial_(groupMaterial), pairConstants_(pairConstants), materials_(materials), dt_(dt),
          rolling_(rolling), direct_(direct), forceSum_(forceSum), torqueSum_(torqueSum)
    {
        work_.clear();
    }

    /// The wall contacts of particle i (mobile, with a wall within reach:
    /// the caller tests that, inline); returns their number.
    std::size_t particle(std::size_t i);

    void finish()
    {
        if (count_ > 0)
        {
            flush();
        }
    }

    double worstRatio() const { return worst_; }
    long worstParticle() const { return worstParticle_; }

private:
    void flush();

    detail::WallWork& work_;
    const WallState& walls_;
    std::vector<std::vector<ContactHistory>>& history_;
    const Particles& p_;
    const std::uint64_t* wallNear_;
    const char* frozen_;
    const int* groupMaterial_;
    const PairConstants* pairConstants_;
    const std::size_t materials_;
    const double dt_;
    const RollingModel rolling_;
    const bool direct_;
    Vec3* forceSum_;
    Vec3* torqueSum_;
    int count_ = 0;
    double worst_ = 0;
    long worstParticle_ = -1;
};

void WallPass::flush()
{
    detail::WallBatch& b = work_.batch;
    detail::wallContactKernel(b, count_, dt_, rolling_ == RollingModel::constantTorque);
    for (int l = 0; l < count_; ++l)
    {
        const std::size_t i = b.particle[l];
        const std::size_t w = b.wall[l];
        ContactHistory& h = history_[w][i];
        h.tangential = Vec3(b.hx[l], b.hy[l], b.hz[l]);
        Vec3 m(b.mx[l], b.my[l], b.mz[l]);
        const double ri = b.r[l];
        if (rolling_ == RollingModel::epsd)
        {
            ContactGeometry g;
            g.n = Vec3(b.nx[l], b.ny[l], b.nz[l]);
            g.nHalf = Vec3(b.hnx[l], b.hny[l], b.hnz[l]);
            g.overlap = b.overlap[l];
            g.omegaRel = Vec3(b.wx[l], b.wy[l], b.wz[l]);
            g.iStar = 1.4 * b.mass[l] * ri * ri;
            m = epsdRolling(g, pairConstants_[b.pair[l]], b.fcn[l], h, dt_);
        }
        const Vec3 wf(b.fx[l], b.fy[l], b.fz[l]);
        const Vec3 wt = ri * Vec3(b.ttx[l], b.tty[l], b.ttz[l]) + m;
        if (direct_)
        {
            // after the pair forces, in the order of the walls (as the
            // sums of the closing pass add the kept results)
            forceSum_[i] += wf;
            torqueSum_[i] += wt;
        }
        else
        {
            work_.particle.push_back(i);
            work_.force.push_back(wf);
            work_.torque.push_back(wt);
        }
        const double ratio = b.overlap[l] / ri;
        if (ratio > worst_)
        {
            worst_ = ratio;
            worstParticle_ = long(i);
        }
    }
    count_ = 0;
}

std::size_t WallPass::particle(std::size_t i)
{
    const std::uint64_t near = wallNear_[i];
    const std::size_t nw = walls_.walls.size();
    const int gi = p_.group[i];
    const double ri = p_.radius[i];
    const Vec3 xi = p_.x[i];
    const Vec3 vi = p_.v[i];
    const Vec3 wi = p_.omega[i];
    const std::size_t mati = std::size_t(groupMaterial_[std::size_t(gi)]);
    const double halfDt = 0.5 * dt_;
    detail::WallBatch& b = work_.batch;
    std::size_t contacts = 0;
    for (std::size_t w = 0; w < nw; ++w)
    {
        if (w < 64 && ((near >> w) & 1) == 0)
        {
            continue;
        }
        ContactHistory& h = history_[w][i];
        const WallParams& wall = walls_.walls[w];
        detail::WallContact wc;
        if (!walls_.active[w] || !walls_.actsOn[w][std::size_t(gi)]
            || !detail::wallContact(wall, walls_.point[w], xi, ri, wc))
        {
            if (h.tangential.x() != 0 || h.tangential.y() != 0 || h.tangential.z() != 0 || h.rolling.x() != 0
                || h.rolling.y() != 0 || h.rolling.z() != 0)
            {
                h = ContactHistory();
            }
            continue;
        }
        ++contacts;
        const std::size_t pc = mati * materials_ + std::size_t(walls_.material[w]);
        const int l = count_;
        b.particle[l] = i;
        b.wall[l] = w;
        b.nx[l] = wc.n.x();
        b.ny[l] = wc.n.y();
        b.nz[l] = wc.n.z();
        // the normal half a step earlier, the time of the velocities
        const Vec3 nHalf = detail::wallNormalAt(wall, walls_.point[w] - halfDt * wall.velocity, xi - halfDt * vi, wc.n);
        b.hnx[l] = nHalf.x();
        b.hny[l] = nHalf.y();
        b.hnz[l] = nHalf.z();
        b.overlap[l] = wc.overlap;
        b.r[l] = ri;
        b.mass[l] = p_.mass[i];
        b.vx[l] = vi.x();
        b.vy[l] = vi.y();
        b.vz[l] = vi.z();
        b.vwx[l] = wall.velocity.x();
        b.vwy[l] = wall.velocity.y();
        b.vwz[l] = wall.velocity.z();
        b.wx[l] = wi.x();
        b.wy[l] = wi.y();
        b.wz[l] = wi.z();
        detail::setLaneConstants(b, l, pc, pairConstants_);
        b.hx[l] = h.tangential.x();
        b.hy[l] = h.tangential.y();
        b.hz[l] = h.tangential.z();
        ++count_;
        if (count_ == detail::WallBatch::capacity)
        {
            flush();
        }
    }
    return contacts;
}

/// The closing pass over one particle (not frozen): its force and torque
/// sums, the closing half kick and, with drift, the opening kick and drift
/// of the next step with its tests.
struct ClosingPass
{
    const detail::KickDrift kickDrift;
    Vec3* force;
    Vec3* torque;
    Vec3* contactForce;
    Vec3* position;
    Vec3* velocity;
    Vec3* spin;
    const Vec3* externalForce;
    const double* mass;
    const double* invMass;
    const double* invInertia;
    const int* group;
    const std::vector<GroupParams>& groups;
    Vec3 gravity;
    double kickHalf;
    bool record;
    bool drift;
    /// no group with a body force or a weight fraction: their terms left
    /// out (adding a zero to a sum that started from +0 changes no bit)
    bool weightOnly;

    /// Particle i's total force from its contact force f: its weight, its
    /// group's body force less its weight fraction (none when weightOnly),
    /// the external force (the gas's).
    template<bool weightOnlyHere>
    [[gnu::always_inline]] inline Vec3 totalForce(std::size_t i, const Vec3& f) const
    {
        const double mi = mass[i];
        if constexpr (weightOnlyHere)
        {
            return f + mi * gravity + externalForce[i];
        }
        else
        {
            const GroupParams& grp = groups[std::size_t(group[i])];
            return f + mi * gravity + grp.bodyForce - grp.weightFraction * mi * gravity + externalForce[i];
        }
    }

    [[gnu::always_inline]] inline void operator()(
        std::size_t i, Vec3 f, const Vec3& t, int& bad, int& need, int& leaving) const
    {
        if (record)
        {
            contactForce[i] = f;
        }
        const Vec3 fTotal = weightOnly ? totalForce<true>(i, f) : totalForce<false>(i, f);
        force[i] = fTotal;
        torque[i] = t;
        // second half kick of velocity Verlet (0 when only forces are wanted)
        Vec3 v = velocity[i] + (kickHalf * invMass[i]) * fTotal;
        Vec3 w = spin[i] + (kickHalf * invInertia[i]) * t;
        if (drift)
        {
            Vec3 x = position[i];
            kickDrift(i, v, w, x, fTotal, t, bad, need, leaving);
            position[i] = x;
        }
        velocity[i] = v;
        spin[i] = w;
    }

    /// The usual case of operator() (not recorded, the next step's drift,
    /// whose half kick is the closing one's; weightOnly as its member):
    /// each factor of the two half kicks computed once (the same products,
    /// so the same bits).
    template<bool weightOnlyHere>
    [[gnu::always_inline]] inline void closeAndDrift(
        std::size_t i, const Vec3& f, const Vec3& t, int& bad, int& need, int& leaving) const
    {
        const Vec3 fTotal = totalForce<weightOnlyHere>(i, f);
        force[i] = fTotal;
        torque[i] = t;
        const double kv = kickHalf * invMass[i];
        const double kw = kickHalf * kickDrift.II[i];
        const Vec3 v = (velocity[i] + kv * fTotal) + kv * fTotal;
        const Vec3 w = (spin[i] + kw * t) + kw * t;
        const Vec3 x = position[i] + kickDrift.dt * v;
        const double ws = (w.x() + w.y()) + w.z();
        const double moved2 = (x - kickDrift.XB[i]).squaredNorm() + 0.0 * ws;
        need |= int(!(moved2 <= kickDrift.lim2));
        if (kickDrift.GN[i])
        {
            kickDrift.exact(i, x, v, w, bad, leaving);
        }
        position[i] = x;
        velocity[i] = v;
        spin[i] = w;
    }
};

} // namespace

void System::wallPass(const detail::Evaluation& e, detail::ThreadShare& mine)
{
    const std::size_t nw = walls_.size();
    const WallState wallState{walls_, wallActsOn_, wallMaterial_, wallOnScratch_.data(), wallPointScratch_.data()};
    Vec3* const forceSum = accForce_.data();
    Vec3* const torqueSum = accTorque_.data();
    const char* const frozen = frozen_.data();
    // every particle mobile: the loop runs over the indices themselves
    const std::size_t nm = mobile_.size();
    const std::size_t* const mobile = nm == p_.size() ? nullptr : mobile_.data();
    const std::uint64_t* const wallNearMask = wallNear_.data();
    detail::WallWork& work = wallWork_[std::size_t(omp_get_thread_num())];
    // the loop over the mobile particles, over their index list or, with
    // every particle mobile, over the indices themselves (no indirection);
    // the pass and the counter local to it (in registers)
    const auto loop = [&](auto index)
    {
        WallPass pass(work, wallState, wallHistory_, p_, wallNearMask, frozen, groupMaterial_.data(),
            pairConstants_.data(), materials_.size(), e.dt, sim_.rollingModel, e.direct, forceSum, torqueSum);
        std::size_t wallContacts = 0;
        std::size_t k0, k1;
        threadShare(omp_get_thread_num(), omp_get_num_threads(), k0, k1);
        for (std::size_t k = k0; k < k1; ++k)
        {
            const std::size_t i = index(k);
            if (wallNearMask[i] == 0 && nw <= 64)
            {
                continue;
            }
            wallContacts += pass.particle(i);
        }
        pass.finish();
        mine.wallContacts = wallContacts;
        mine.worstRatio = pass.worstRatio();
        mine.worstParticle = pass.worstParticle();
    };
    if (mobile != nullptr)
    {
        loop([mobile](std::size_t k) { return mobile[k]; });
    }
    else
    {
        loop([](std::size_t k) { return k; });
    }
}

void System::closingPass(const detail::Evaluation& e, bool drift, detail::ThreadShare& mine)
{
    Vec3* const forceSum = accForce_.data();
    Vec3* const torqueSum = accTorque_.data();
    const bool direct = e.direct;
    const bool split = e.split;
    const std::uint16_t* const splitSum = splitSum_.data();
    const bool weightOnly = std::all_of(groups_.begin(), groups_.end(),
        [](const GroupParams& g) { return g.bodyForce == Vec3::Zero() && g.weightFraction == 0; });
    const ClosingPass closingTemplate{kickDrift(), p_.force.data(), p_.torque.data(), p_.contactForce.data(), p_.x.data(),
        p_.v.data(), p_.omega.data(), p_.externalForce.data(), p_.mass.data(), p_.invMass.data(), p_.invInertia.data(),
        p_.group.data(), groups_, sim_.gravity, e.kickHalf, e.record, drift, weightOnly};
    const std::size_t nm = mobile_.size();
    const std::size_t* const mobile = nm == p_.size() ? nullptr : mobile_.data();
    const detail::WallWork& work = wallWork_[std::size_t(omp_get_thread_num())];
    // Each loop takes the same static partition of the mobile particles as
    // the wall pass; frozen particles need no force
    // (refreshFrozenContactForces), their sums stay zero.
    // A particle's pair and wall forces (f, t from zero; its thread's wall
    // results at c of nc, in the order of the particles): its sum (one thread;
    // split: with the results of the later shares' rows), or its gather
    const std::size_t laterEnd = split ? shareEntries_.back() : 0;
    const auto pairAndWallForces = [&](auto splitOnly, std::size_t i, std::size_t& c, std::size_t nc, Vec3& f, Vec3& t)
    {
        constexpr bool onlySplit = decltype(splitOnly)::value; // known: split, not direct
        if ((!onlySplit && direct) || ((onlySplit || split) && splitSum[i] != 0))
        {
            // read and cleared for the next evaluation
            f = forceSum[i];
            t = torqueSum[i];
            forceSum[i].setZero();
            torqueSum[i].setZero();
            // the rows of the shares after the one that summed it come
            // after (the closing pass's shares need not be the pair pass's)
            const std::size_t later = (onlySplit || split) ? shareEntries_[splitSum[i]] : laterEnd;
            if (later < laterEnd)
            {
                addLaterPairForces(i, later, f, t);
            }
        }
        else
        {
            gatherPairForces(i, f, t);
        }
        for (; c < nc && work.particle[c] == i; ++c)
        {
            f += work.force[c];
            t += work.torque[c];
        }
    };
    // one thread, the usual step: the sums read and cleared, the closing
    // kick and the next drift in one
    const bool fused = drift && !e.record && e.kickHalf == closingTemplate.kickDrift.half;
    const bool usual = direct && fused;
    const auto usualLoop = [&](auto index, auto weightOnlyHere)
    {
        const ClosingPass closing = closingTemplate;
        int bad = 0;
        int need = 0;
        int leaving = 0;
        const std::size_t nm1 = mobile_.size();
        for (std::size_t k = 0; k < nm1; ++k)
        {
            const std::size_t i = index(k);
            const Vec3 f = forceSum[i];
            const Vec3 t = torqueSum[i];
            forceSum[i].setZero();
            torqueSum[i].setZero();
            closing.closeAndDrift<decltype(weightOnlyHere)::value>(i, f, t, bad, need, leaving);
        }
        mine.drift.bad = bad;
        mine.drift.need = need;
        mine.drift.leaving = leaving;
    };
    // more threads on shares, the usual step: a particle's sum and the
    // results of the later shares' rows, or its gather; its walls; the
    // closing kick and the next drift in one
    const auto splitLoop = [&](auto index, auto weightOnlyHere)
    {
        const ClosingPass closing = closingTemplate;
        int bad = 0;
        int need = 0;
        int leaving = 0;
        std::size_t c = 0;
        const std::size_t nc = work.particle.size();
        std::size_t k0, k1;
        threadShare(omp_get_thread_num(), omp_get_num_threads(), k0, k1);
        for (std::size_t k = k0; k < k1; ++k)
        {
            const std::size_t i = index(k);
            Vec3 f = Vec3::Zero();
            Vec3 t = Vec3::Zero();
            pairAndWallForces(std::true_type(), i, c, nc, f, t);
            closing.closeAndDrift<decltype(weightOnlyHere)::value>(i, f, t, bad, need, leaving);
        }
        mine.drift.bad = bad;
        mine.drift.need = need;
        mine.drift.leaving = leaving;
    };
    if (usual || (split && fused))
    {
        const auto listed = [mobile](std::size_t k) { return mobile[k]; };
        const auto all = [](std::size_t k) { return k; };
        const auto run = [&](auto weightOnlyHere)
        {
            if (usual)
            {
                mobile != nullptr ? usualLoop(listed, weightOnlyHere) : usualLoop(all, weightOnlyHere);
            }
            else
            {
                mobile != nullptr ? splitLoop(listed, weightOnlyHere) : splitLoop(all, weightOnlyHere);
            }
        };
        weightOnly ? run(std::true_type()) : run(std::false_type());
        return;
    }
    const auto loop = [&](auto index)
    {
        ClosingPass closing = closingTemplate; // in registers (not re-read after each store)
        int bad = 0;
        int need = 0;
        int leaving = 0;
        std::size_t c = 0;
        const std::size_t nc = work.particle.size();
        std::size_t k0, k1;
        threadShare(omp_get_thread_num(), omp_get_num_threads(), k0, k1);
        for (std::size_t k = k0; k < k1; ++k)
        {
            const std::size_t i = index(k);
            Vec3 f = Vec3::Zero();
            Vec3 t = Vec3::Zero();
            pairAndWallForces(std::false_type(), i, c, nc, f, t);
            closing(i, f, t, bad, need, leaving);
        }
        mine.drift.bad = bad;
        mine.drift.need = need;
        mine.drift.leaving = leaving;
    };
    if (mobile != nullptr)
    {
        loop([mobile](std::size_t k) { return mobile[k]; });
    }
    else
    {
        loop([](std::size_t k) { return k; });
    }
}

} // namespace dem

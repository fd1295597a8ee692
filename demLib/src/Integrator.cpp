// dem::System: the velocity-Verlet time step (kick, drift, forces, kick) and
// the settling of a packing.
#include "demLib/System.hpp"

#include "StepParts.hpp"
#include "NeighbourList.hpp"
#include "Text.hpp"
#include "demLib/Error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <omp.h>

namespace dem
{

detail::KickDrift System::kickDrift() const
{
    detail::KickDrift k;
    k.XB = xAtBuild_.data();
    k.GN = guardNear_.data();
    k.IM = p_.invMass.data();
    k.II = p_.invInertia.data();
    k.G = p_.group.data();
    k.EG = exitGroup_.data();
    k.exits = exit_.enabled;
    k.exitPoint = exit_.point;
    k.exitNormal = exit_.normal;
    k.lo = sim_.domainMin;
    k.hi = sim_.domainMax;
    k.dt = dt_;
    k.half = 0.5 * dt_;
    k.lim2 = 0.25 * skin_ * skin_;
    return k;
}

void System::stepTests(DriftFlags& flags) const
{
    const detail::KickDrift kd = kickDrift();
    const std::size_t n = p_.size();
    int bad = flags.bad;
    int leaving = flags.leaving;
    // over the mobile particles (their index list, or every particle)
    const bool listed = mobileOf_ == n;
    const std::size_t count = listed ? mobile_.size() : n;
    const std::size_t* const mobile = mobile_.data();
#pragma omp parallel for num_threads(nThreads_) schedule(static) reduction(|| : bad, leaving)
    for (std::size_t k = 0; k < count; ++k)
    {
        const std::size_t i = listed ? mobile[k] : k;
        if (!frozen_[i])
        {
            kd.exact(i, p_.x[i], p_.v[i], p_.omega[i], bad, leaving);
        }
    }
    flags.bad = bad;
    flags.leaving = leaving;
}

void System::step(long n)
{
    ensureInitialised();
    if (!tuner_)
    {
        advance(n);
        return;
    }
    // simulation.threads 0: the steps in pieces, each on the thread count
    // the tuner asks for and timed (the result does not depend on the
    // count, nor on where a call is cut)
    while (n > 0)
    {
        const long k = tuner_->stepsToRun(n);
        setThreadCount(tuner_->threads());
        const auto start = std::chrono::steady_clock::now();
        advance(k);
        tuner_->record(k, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        n -= k;
    }
}

void System::advance(long n)
{
    ensureInitialised();
    frozenForcesGathered_ = false;
    // The opening kick and drift of a step are done in the closing pass of
    // the step before (same operations, one pass over the particles less)
    // unless that step ends the call, has exits or fails.
    DriftFlags flags;
    bool moved = false;
    long s = 0;
    while (s < n)
    {
        if (moved && !flags.bad && !flags.need && !flags.leaving && !hook_)
        {
            // the ordinary steps (no rebuild, exit or state check due) in
            // one parallel region, two barriers a step
            s += teamSteps(n - s, flags, moved);
            continue;
        }
        const double dt = dt_;
        const double half = 0.5 * dt;
        if (!moved)
        {
            // kick, drift, and in the same pass: state check, rebuild and exit tests
            const std::size_t np = p_.size();
            const detail::KickDrift kd = kickDrift();
            Vec3* __restrict X = p_.x.data();
            Vec3* __restrict V = p_.v.data();
            Vec3* __restrict W = p_.omega.data();
            const Vec3* __restrict F = p_.force.data();
            const Vec3* __restrict T = p_.torque.data();
            const char* __restrict FZ = frozen_.data();
            int bad = 0;
            int need = 0;
            int leaving = 0;
#pragma omp parallel for num_threads(nThreads_) schedule(static) reduction(|| : bad, need, leaving)
            for (std::size_t i = 0; i < np; ++i)
            {
                if (FZ[i])
                {
                    continue;
                }
                Vec3 v = V[i];
                Vec3 w = W[i];
                Vec3 x = X[i];
                kd(i, v, w, x, F[i], T[i], bad, need, leaving);
                V[i] = v;
                W[i] = w;
                X[i] = x;
            }
            flags.bad = bad;
            flags.need = need;
            flags.leaving = leaving;
        }
        if (flags.need)
        {
            stepTests(flags);
        }
        time_ += dt;
        ++step_;
        // a decomposed run: the flags of every sub-domain, the ghosts moved
        bool anyLeaving = flags.leaving != 0;
        if (hook_)
        {
            hook_->afterDrift(flags, anyLeaving);
        }
        const int leaving = flags.leaving;
        if (flags.bad)
        {
            checkState();
        }
        if (flags.need)
        {
            if (hook_)
            {
                hook_->redistribute();
            }
            rebuildNeighbours();
            if (hook_)
            {
                hook_->afterRebuild();
            }
        }
        // the last step of the call and a step with exits keep the
        // per-entry results (what is read after it; in a decomposed run an
        // exit anywhere: the ghosts that leave are removed with their forces)
        const bool last = s + 1 == n;
        const bool keep = last || leaving || anyLeaving;
        moved = computeForces(half, true, keep, keep ? nullptr : &flags);
        // exits after the closing kick: the event has the velocity at its time
        if (leaving)
        {
            applyExits();
        }
        if (hook_ && anyLeaving)
        {
            hook_->afterExits();
        }
        ++s;
    }
}

long System::teamSteps(long count, DriftFlags& flags, bool& moved)
{
    // the clock of the first step (the next ones: thread 0, after each step)
    const double dt = dt_;
    time_ += dt;
    ++step_;
    const detail::Evaluation first = prepareEvaluation(0.5 * dt, true, count == 1, count > 1);
    detail::StepTeam& team = *team_;
    const bool entriesValid0 = entriesValid_;
#pragma omp parallel num_threads(nThreads_)
    {
        if (team.barrier.size() != omp_get_num_threads())
        {
#pragma omp barrier
#pragma omp single
            team.barrier.reset(omp_get_num_threads());
        }
        const bool master = omp_get_thread_num() == 0;
        int parity = 0;
        bool entriesValid = entriesValid0;
        detail::Evaluation e = first;
        detail::EvaluationResult r;
        for (long s = 0; s < count; ++s)
        {
            // every thread decides the same from its copies
            const bool last = s + 1 == count;
            e.record = last;
            e.keep = last || !(e.direct || e.split);
            e.refresh = e.keep && !entriesValid;
            e.driftNext = !last;
            e.prepareNextWalls = !last;
            evaluate(e, r, parity);
            entriesValid = e.keep;
            const bool stop = !r.drifted || r.drift.bad || r.drift.need || r.drift.leaving;
            if (stop)
            {
                if (master)
                {
                    team.result = r;
                    team.steps = s + 1;
                    team.kept = e.keep;
                }
                break;
            }
            if (master)
            {
                // no other thread reads the clock in the region; the wall
                // state at this time was prepared in the closing pass
                time_ += dt;
                ++step_;
            }
        }
    }
    finishEvaluation(team.result, team.kept, first.direct || first.split);
    flags = team.result.drift;
    moved = team.result.drifted;
    return team.steps;
}

bool System::settle(double threshold, double maxTime, long checkInterval, const std::function<void(double)>& afterCheck)
{
    if (!(threshold > 0))
    {
        throw ParameterError("settle.threshold", "must be > 0 (J per particle)");
    }
    checkInterval = std::max(1L, checkInterval);
    const double t0 = time_;
    std::size_t mobile = 0;
    for (std::size_t i = 0; i < p_.size(); ++i)
    {
        mobile += frozen_[i] ? 0 : 1;
    }
    if (mobile == 0)
    {
        return true;
    }
    while (time_ - t0 < maxTime)
    {
        step(checkInterval);
        mobile = 0;
        for (std::size_t i = 0; i < p_.size(); ++i)
        {
            mobile += frozen_[i] ? 0 : 1;
        }
        const double perParticle = mobile == 0 ? 0.0 : kineticEnergy() / double(mobile);
        if (mobile == 0 || perParticle < threshold)
        {
            return true;
        }
        if (afterCheck)
        {
            afterCheck(perParticle);
        }
    }
    return false;
}

} // namespace dem

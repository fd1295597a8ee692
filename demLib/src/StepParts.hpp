// The parts of a time step shared by the integrator (Integrator.cpp) and
// the force evaluation (Forces.cpp): the flags of the per-step tests, the
// opening kick and drift of one particle, and each thread's wall contacts.
#pragma once

#include "demLib/System.hpp"

#include "ContactKernel.hpp"
#include "TeamBarrier.hpp"

#include <atomic>
#include <vector>

namespace dem
{
namespace detail
{

struct WallWork
{
    detail::WallBatch batch;
    std::vector<std::size_t> particle;
    std::vector<Vec3> force;
    std::vector<Vec3> torque;

    void clear()
    {
        particle.clear();
        force.clear();
        torque.clear();
    }
};

struct DriftFlags
{
    int bad = 0;     ///< a particle non-finite or out of the domain
    int need = 0;    ///< a particle moved half the skin since the last build
    int leaving = 0; ///< a particle crossed the exit
};

/// What a sub-domain of a decomposed run (Decomposition.cpp) does inside
/// System::step, at the points where the sub-domains meet.
struct DomainHook
{
    virtual ~DomainHook() = default;
    /// After the opening kick and drift (and the exact tests where a
    /// rebuild is due here): the flags made those of every sub-domain
    /// (need: a rebuild anywhere; bad: thrown here when the bad state is
    /// another sub-domain's; anyLeaving: an exit anywhere), and without a
    /// rebuild the ghosts set to their owners' state.
    virtual void afterDrift(DriftFlags& flags, bool& anyLeaving) = 0;
    /// Before a rebuild: the particles sent to the sub-domains that own
    /// them or hold them as ghosts, this sub-domain's set received.
    virtual void redistribute() = 0;
    /// After the rebuild: the contact histories received set by id, the
    /// lists of the ghosts' exchange made.
    virtual void afterRebuild() = 0;
    /// After the exits of a step with exits anywhere: the ghosts of the
    /// particles that left removed everywhere.
    virtual void afterExits() = 0;
};

struct KickDrift
{
    const Vec3* XB;
    const char* GN;
    const double* IM;
    const double* II;
    const int* G;
    const char* EG;
    bool exits;
    Vec3 exitPoint;
    Vec3 exitNormal;
    Vec3 lo;
    Vec3 hi;
    double dt;
    double half;
    double lim2;

    /// Particle i (not frozen) with velocity v, spin w, position x, under
    /// force f and torque t of the last evaluation.
    [[gnu::always_inline]] inline void operator()(
        std::size_t i, Vec3& v, Vec3& w, Vec3& x, const Vec3& f, const Vec3& t, int& bad, int& need, int& leaving) const
    {
        v = v + (half * IM[i]) * f;
        w = w + (half * II[i]) * t;
        x = x + dt * v;
        // A rebuild is needed beyond half the skin, and for a state that is
        // not a number (a velocity that is not makes the position not one;
        // the spin enters through 0 * its sum): System::stepTests then does
        // the exact tests below for every particle. Without a rebuild only
        // the particles within a skin of the domain's bounds or of the exit
        // at the build can reach them.
        const double ws = (w.x() + w.y()) + w.z();
        const double moved2 = (x - XB[i]).squaredNorm() + 0.0 * ws;
        need |= int(!(moved2 <= lim2));
        if (GN[i])
        {
            exact(i, x, v, w, bad, leaving);
        }
    }

    /// The tests of the domain, the state and the exit.
    [[gnu::always_inline]] inline void exact(
        std::size_t i, const Vec3& x, const Vec3& v, const Vec3& w, int& bad, int& leaving) const
    {
        if (!x.allFinite() || !v.allFinite() || !w.allFinite() || (x.array() < lo.array()).any()
            || (x.array() > hi.array()).any())
        {
            bad = 1;
        }
        if (exits && EG[std::size_t(G[i])] && (x - exitPoint).dot(exitNormal) < 0)
        {
            leaving = 1;
        }
    }
};

/// What one force evaluation does: the same for every thread of the team.
struct Evaluation
{
    double dt = 0;       ///< the step of the contact springs (0: a refresh)
    double kickHalf = 0; ///< the closing half kick (0: forces only)
    bool direct = false; ///< one thread: the sums per particle as the results come
    /// more threads on fixed shares of the particles (System::splitSum_):
    /// each thread sums its particles' pairs as the results come, those
    /// with a partner in a lower thread's rows gather theirs after
    bool split = false;
    bool keep = false;   ///< the per-entry results kept
    bool refresh = false; ///< the entries of pairs apart cleared
    bool record = false;  ///< the contact forces written (and the results kept)
    bool driftNext = false; ///< the next step's kick and drift in the closing pass
    /// the wall state of the next step's time prepared (thread 0, in the
    /// closing pass, where no thread reads it)
    bool prepareNextWalls = false;
    double suspectFraction = 0;
    double overlapLimit = 0;
};

/// The outcome of an evaluation, the same in every thread of the team.
struct EvaluationResult
{
    std::size_t pairContacts = 0;
    std::size_t wallContacts = 0;
    double worstPairRatio = 0; ///< largest overlap / smaller radius (known when near the limit)
    long worstPairEntry = -1;
    double worstWallRatio = 0;
    long worstWallParticle = -1;
    bool drifted = false; ///< the next step's kick and drift were done
    DriftFlags drift;     ///< their tests
};

/// One thread's part of an evaluation, on cache lines of its own.
struct alignas(64) ThreadShare
{
    std::size_t pairContacts = 0;
    bool suspect = false;
    std::size_t wallContacts = 0;
    double worstRatio = 0;
    long worstParticle = -1;
    DriftFlags drift;
};

/// The team of threads of the time step: its barrier and the threads'
/// shares, in two sets used in turn by successive evaluations (a thread
/// writes the next one's while another still reads the last one's).
struct StepTeam
{
    TeamBarrier barrier;
    std::vector<ThreadShare> shares[2];
    /// The next pair row to hand out, one counter per set of shares (the
    /// other is made zero while this one is in use)
    struct alignas(64) RowCounter
    {
        std::atomic<std::size_t> next{0};
    };
    RowCounter rows[2];
    double worstPairRatio = 0; ///< of the single thread that looked for it
    long worstPairEntry = -1;
    EvaluationResult result; ///< of the last evaluation of a run of steps
    long steps = 0;          ///< the steps of that run
    bool kept = false;       ///< its last evaluation kept the per-entry results

    void resize(int threads)
    {
        for (auto& s : shares)
        {
            if (s.size() < std::size_t(threads))
            {
                s.resize(std::size_t(threads));
            }
        }
    }
};

} // namespace detail
} // namespace dem

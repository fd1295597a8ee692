/*---------------------------------------------------------------------------*\
Class
    Foam::demDomains

Description
    The DEM of a parallel run divided among the ranks (simulation.parallel
    domains): each rank advances the particles of its box of the DEM
    domain (dem::DecomposedSystem over MPI), and after each outer step the
    state is gathered into the solver's dem::System on every rank
    (the view), which the coupling, the statistics and the outputs read as
    in a serial run: the mobile particles' state only, the frozen ones
    staying in the view as they are (their contact forces gathered before
    an output). The decomposition is made from the view at the first
    step (with simulation.parallel auto: at the first outer step that
    starts with parallelFrom mobile particles a rank; before it every rank
    advances the view itself); particles fed into the view later join the
    sub-domains where they are (dem::DecomposedSystem::insert).

    After an outer step the view has every particle's state but not the
    neighbour list and contact histories (their gathering and the view's
    list build cost some 30 DEM steps of the whole bed); completeView adds
    them where they are read: before a checkpoint is written.

SourceFiles
    demDomains.C

\*---------------------------------------------------------------------------*/

#ifndef demDomains_H
#define demDomains_H

#include "demLib/Decomposition.hpp"
#include "demLib/System.hpp"

#include <memory>
#include <vector>

namespace Foam
{

class demDomains
{
public:
    //- automaticFrom > 0: every rank advances every particle (as
    //  replicated) until the mobile particles are at least automaticFrom
    //  per rank at the start of an outer step; divided from then on
    explicit demDomains(long automaticFrom = 0);
    ~demDomains();

    //- Advance the view's particles n steps on the ranks' sub-domains and
    //  gather the state back into it (collective). appended: particles
    //  added to the view since the last call (a feed), its last ones.
    void advance(dem::System& view, long n, long appended);

    //- The neighbour list and contact histories gathered into the view, if
    //  the last advance left them out (collective; the view unchanged since)
    void completeView(dem::System& view);

    //- Whether the view holds the contact histories (a checkpoint of it
    //  continues the run exactly)
    bool viewComplete() const { return viewComplete_; }

    //- Whether the DEM is divided (known after the first step)
    bool divided() const { return divided_; }

    //- The rank that advances each particle of the view (by its index) in
    //  the next advance(view, n, appended), whose view alone needs the
    //  particle's coupling force; null if every rank's does (the DEM
    //  replicated or not divided yet, or to be divided again)
    const std::vector<int>* forceOwners(const dem::System& view, long appended);

    //- The counters of this rank's sub-domain (none before the first step)
    const dem::DecompositionStats* stats() const;

    //- One line per rank: its particles, ghosts and bytes sent (collective)
    void report() const;

private:
    std::unique_ptr<dem::Communicator> comm_;
    std::unique_ptr<dem::DecomposedSystem> domain_;
    bool reported_ = false;
    long automaticFrom_ = 0;
    bool decided_ = false;
    bool divided_ = true;
    //- The view holds the contact histories of the sub-domains' state
    bool viewComplete_ = true;
    std::vector<int> owners_;

    //- Whether advance(view, n, appended) divides the view anew
    bool dividesAnew(const dem::System& view, long appended) const;
};

} // End namespace Foam

#endif

/*---------------------------------------------------------------------------*\
    demDomains: the DEM divided among the ranks, over MPI
\*---------------------------------------------------------------------------*/

#include "demDomains.H"

#include "demLib/Error.hpp"
#include "demLib/MpiCommunicator.hpp"

#include "Pstream.H"
#include "IOstreams.H"

#include <string>
#include <vector>


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demDomains::demDomains(long automaticFrom)
:
    comm_(new dem::MpiCommunicator()),
    automaticFrom_(automaticFrom)
{}


Foam::demDomains::~demDomains() = default;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demDomains::advance(dem::System& view, long n, long appended)
{
    // auto: replicated while the mobile particles are too few to share,
    // divided from the outer step they reach the threshold on (a fed bed
    // starts empty); the view is the same on every rank, so is the choice
    if (!decided_ || !divided_)
    {
        const long perRank = long(view.count(-1))/comm_->size();
        const bool first = !decided_;
        decided_ = true;
        divided_ = automaticFrom_ <= 0 || perRank >= automaticFrom_;
        if (automaticFrom_ > 0 && (first || divided_))
        {
            Info<< "DEM: simulation.parallel auto: " << label(perRank)
                << " mobile particles per rank at t = " << view.time()
                << " s, "
                << (
                       divided_
                     ? "the DEM divided among the ranks from now on"
                     : "every rank advances every particle (replicated)"
                       " until there are more"
                   )
                << " (divided from " << label(automaticFrom_)
                << " mobile per rank on)" << nl << endl;
        }
    }
    if (!divided_)
    {
        view.step(n);
        return;
    }
    // Fed particles join the sub-domains where they are
    if (dividesAnew(view, appended))
    {
        domain_.reset(new dem::DecomposedSystem(*comm_, view));
    }
    else if (appended > 0)
    {
        domain_->insert(view, view.particles().size() - std::size_t(appended));
    }
    else
    {
        domain_->setExternalForces(view);
    }
    domain_->step(n);
    // the frozen particles stay in the view as they are
    domain_->gatherMobileInto(view);
    viewComplete_ = false;
    if (!reported_)
    {
        report();
        reported_ = true;
    }
}


bool Foam::demDomains::dividesAnew
(
    const dem::System& view,
    long appended
) const
{
    // the division is made again only at the first step, or when the
    // view's clock has moved on without the sub-domains: everything had left
    return
        !domain_
     || (
            appended > 0
         && (
                domain_->stepCount() != view.stepCount()
             || domain_->time() != view.time()
            )
        );
}


const std::vector<int>* Foam::demDomains::forceOwners
(
    const dem::System& view,
    long appended
)
{
    if (!decided_ || !divided_ || dividesAnew(view, appended))
    {
        return nullptr;
    }
    // the owners at the last gather (by id: the view may have been sorted
    // since), and a fed particle's box
    const dem::Particles& p = view.particles();
    owners_.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const int o = domain_->ownerOf(p.id[i]);
        owners_[i] = o >= 0 ? o : domain_->division().owner(p.x[i]);
    }
    return &owners_;
}


void Foam::demDomains::completeView(dem::System& view)
{
    if (domain_ && divided_ && !viewComplete_)
    {
        domain_->gatherInto(view, true);
        viewComplete_ = true;
    }
}


const dem::DecompositionStats* Foam::demDomains::stats() const
{
    return domain_ ? &domain_->stats() : nullptr;
}


void Foam::demDomains::report() const
{
    if (!domain_)
    {
        return;
    }
    const dem::DecompositionStats& s = domain_->stats();
    std::vector<double> mine
    {
        double(s.owned), double(s.ghosts), double(s.bytesSent),
        double(s.lastStepBytes), double(s.redistributions),
        double(s.rebalances), double(s.localRebuilds)
    };
    std::vector<std::vector<char>> out
    (
        std::size_t(comm_->size()),
        std::vector<char>
        (
            reinterpret_cast<const char*>(mine.data()),
            reinterpret_cast<const char*>(mine.data() + mine.size())
        )
    );
    const std::vector<std::vector<char>> in = comm_->exchange(out);
    Info<< "DEM sub-domains (simulation.parallel domains):" << nl;
    for (std::size_t r = 0; r < in.size(); ++r)
    {
        std::vector<double> v(mine.size());
        std::copy
        (
            in[r].begin(), in[r].end(), reinterpret_cast<char*>(v.data())
        );
        Info<< "    rank " << label(r) << ": " << label(v[0])
            << " particles, " << label(v[1]) << " ghosts, "
            << label(v[4]) << " redistributions, " << label(v[6])
            << " rebuilds in place, " << label(v[5])
            << " rebalances; " << v[2]/1e6 << " MB sent, ";
        if (v[3] > 0)
        {
            Info<< label(v[3]) << " bytes in the last step's ghost exchange";
        }
        else
        {
            // the frozen ghosts are not sent: nothing to exchange
            Info<< "no moving ghost in the last step";
        }
        // its box (to match with the mesh's decomposition)
        const dem::DomainBox& b = domain_->division().boxes()[r];
        Info<< "; box (" << b.lo.x() << " " << b.lo.y() << " " << b.lo.z()
            << ") - (" << b.hi.x() << " " << b.hi.y() << " " << b.hi.z()
            << ") m" << nl;
    }
    Info<< endl;
}


// ************************************************************************* //

/*---------------------------------------------------------------------------*\
    gasPhase::updateVoidFraction: the gas volume fraction of each cell from
    the particles' satellite points (the divided method), bounded below by
    minVoidFraction
\*---------------------------------------------------------------------------*/

#include "gasPhase.H"

#include "demLib/DragLaws.hpp"
#include "demLib/System.hpp"
#include "demLib/VoidFraction.hpp"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::gasPhase::updateVoidFraction(const dem::System& system)
{
    const dem::Particles& p = system.particles();
    const std::size_t nPts = points_.size();
    const scalarField& V = mesh_.V();
    scalarField solid(mesh_.nCells(), 0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const scalar r = p.radius[i];
        const scalar vPoint = 4.0/3.0*constant::mathematical::pi*r*r*r/nPts;
        for (label u = 0; u < nParticleCells_[i]; ++u)
        {
            const cellShare& share = particleCells_[i*nPts + u];
            solid[share.cell] += vPoint*share.weight;
        }
    }

    scalarField& eps = eps_.primitiveFieldRef();
    nBounded_ = 0;
    forAll(eps, celli)
    {
        bool bounded = false;
        eps[celli] =
            dem::boundedVoidFraction
            (
                solid[celli],
                V[celli],
                params_.minVoidFraction,
                bounded
            );
        nBounded_ += bounded;
    }
    eps_.correctBoundaryConditions();
}


// ************************************************************************* //

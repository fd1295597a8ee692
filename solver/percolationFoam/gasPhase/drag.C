/*---------------------------------------------------------------------------*\
    gasPhase::updateDrag: each particle's drag coefficient beta from its
    slip and its group's drag law, and the gas's implicit (Kd) and explicit
    (KdUp) drag of each cell
\*---------------------------------------------------------------------------*/

#include "gasPhase.H"

#include "demLib/DragLaws.hpp"
#include "demLib/System.hpp"
#include "demLib/VoidFraction.hpp"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::gasPhase::updateDrag(const dem::System& system)
{
    const dem::Particles& p = system.particles();
    const std::size_t nPts = points_.size();
    const scalarField& V = mesh_.V();
    const scalar rho = params_.properties.density;
    const vectorField& U = U_.primitiveField();
    const scalarField& eps = eps_.primitiveField();

    scalarField& Kd = Kd_.primitiveFieldRef();
    vectorField& KdUp = KdUp_.primitiveFieldRef();
    Kd = 0;
    KdUp = Zero;
    beta_.assign(p.size(), 0);

    // The gas velocity and void fraction each particle sees: sums over its
    // satellite points inside the mesh (in parallel, over those in this
    // rank's cells, then added over the ranks with points of it)
    const std::size_t n = p.size();
    // (kept between the gas steps: no fresh pages for 10^5 particles)
    std::vector<scalar>& seen = seen_;
    seen.resize(5*n);
    for (std::size_t i = 0; i < n; ++i)
    {
        label nIn = 0;
        vector u(Zero);
        scalar epsP = 0;
        for (label m = 0; m < nParticleCells_[i]; ++m)
        {
            const label c = particleCells_[i*nPts + m].cell;
            const label w = particleCells_[i*nPts + m].weight;
            u += w*U[c];
            epsP += w*eps[c];
            nIn += w;
        }
        seen[5*i] = u.x();
        seen[5*i + 1] = u.y();
        seen[5*i + 2] = u.z();
        seen[5*i + 3] = epsP;
        seen[5*i + 4] = nIn;
    }
    exchangeSums(system, seen.data(), 5, true);

    for (std::size_t i = 0; i < n; ++i)
    {
        // Their means
        const scalar nIn = seen[5*i + 4];
        if (nIn == 0)
        {
            continue;
        }
        const vector u(vector(seen[5*i], seen[5*i + 1], seen[5*i + 2])/nIn);
        const scalar epsP = seen[5*i + 3]/nIn;
        const vector v(toFoam(p.v[i]));
        const scalar beta =
            dem::dragCoefficient
            (
                groupLaw_[p.group[i]],
                params_.properties,
                2*p.radius[i],
                mag(u - v),
                epsP
            );
        beta_[i] = beta;

        const scalar wBeta = beta/(nPts*rho);
        for (label m = 0; m < nParticleCells_[i]; ++m)
        {
            const label c = particleCells_[i*nPts + m].cell;
            const scalar w = wBeta*particleCells_[i*nPts + m].weight/V[c];
            Kd[c] += w;
            KdUp[c] += w*v;
        }
    }
    Kd_.correctBoundaryConditions();
    KdUp_.correctBoundaryConditions();
}


// ************************************************************************* //

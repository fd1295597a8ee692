/*---------------------------------------------------------------------------*\
    gasPhase::setParticleForces: the drag and pressure-gradient force of each
    particle from the new gas state, and the coupling's balances
    (postProcessing/pressureDrop, couplingForces, groupForces);
    gasPhase::vtpArrays: the two forces for the particle output
\*---------------------------------------------------------------------------*/

#include "gasPhase.H"

#include "demLib/DragLaws.hpp"
#include "demLib/System.hpp"
#include "demLib/VoidFraction.hpp"

#include "OSspecific.H"

#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::gasPhase::setParticleForces
(
    dem::System& system,
    const std::vector<int>* owners
)
{
    dem::Particles& p = system.particles();
    const std::size_t nPts = points_.size();
    const scalar rho = params_.properties.density;
    const vectorField& U = U_.primitiveField();
    const vectorField& gradp = gradp_.primitiveField();

    vector dragSum(Zero);
    vector pressureSum(Zero);
    const scalar gMag = mag(g_);
    const vector up(gMag > 0 ? -g_/gMag : vector(0, 0, 1));
    const std::size_t nGroups = system.groups().size();
    std::vector<label> groupN(nGroups, 0);
    std::vector<scalar> groupDrag(nGroups, 0);
    std::vector<scalar> groupPressure(nGroups, 0);
    std::vector<scalar> groupFe(nGroups, 0);
    forceId_.assign(p.id.begin(), p.id.end());
    drag_.resize(p.size());
    pressureForce_.resize(p.size());
    // The slip and pressure gradient each particle sees: sums over its
    // satellite points in the mesh (in parallel, over those in this rank's
    // cells, then added over the ranks with points of it)
    const std::size_t n = p.size();
    const bool parallel = Pstream::parRun();
    std::vector<scalar>& seen = seen_;
    seen.resize(7*n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const vector v(toFoam(p.v[i]));
        vector slip(Zero);
        vector gp(Zero);
        label nIn = 0;
        for (label m = 0; m < nParticleCells_[i]; ++m)
        {
            const label c = particleCells_[i*nPts + m].cell;
            const label w = particleCells_[i*nPts + m].weight;
            slip += w*(U[c] - v);
            gp += w*gradp[c];
            nIn += w;
        }
        for (direction d = 0; d < 3; ++d)
        {
            seen[7*i + d] = slip[d];
            seen[7*i + 3 + d] = gp[d];
        }
        seen[7*i + 6] = nIn;
    }
    exchangeSums(system, seen.data(), 7, false);

    for (std::size_t i = 0; i < n; ++i)
    {
        const vector slip(seen[7*i], seen[7*i + 1], seen[7*i + 2]);
        const vector gp(seen[7*i + 3], seen[7*i + 4], seen[7*i + 5]);
        const bool seenByGas = seen[7*i + 6] > 0;
        const scalar r = p.radius[i];
        const scalar vP = 4.0/3.0*constant::mathematical::pi*r*r*r;
        const vector drag(beta_[i]/nPts*slip);
        const vector pressure(-rho*vP/nPts*gp);
        p.externalForce[i] = toDem(drag + pressure);
        drag_[i] = toDem(drag);
        pressureForce_[i] = toDem(pressure);
        if (parallel && !responsible_[i])
        {
            // in the balances of the lowest rank with points of it
            continue;
        }
        dragSum += drag;
        pressureSum += pressure;
        if (seenByGas)
        {
            const int gi = p.group[i];
            ++groupN[gi];
            groupDrag[gi] += drag & up;
            groupPressure[gi] += pressure & up;
            groupFe[gi] +=
                ((drag + pressure) & up)/max(p.mass[i]*gMag, VSMALL);
        }
    }

    if (parallel)
    {
        // The balances over the ranks; the forces to the ranks that advance
        // the particles
        List<scalar> sums(6 + 4*nGroups, 0);
        for (direction d = 0; d < 3; ++d)
        {
            sums[d] = dragSum[d];
            sums[3 + d] = pressureSum[d];
        }
        for (std::size_t gi = 0; gi < nGroups; ++gi)
        {
            sums[6 + 4*gi] = groupN[gi];
            sums[7 + 4*gi] = groupDrag[gi];
            sums[8 + 4*gi] = groupPressure[gi];
            sums[9 + 4*gi] = groupFe[gi];
        }
        Pstream::listCombineGather(sums, plusEqOp<scalar>());
        Pstream::listCombineScatter(sums);
        for (direction d = 0; d < 3; ++d)
        {
            dragSum[d] = sums[d];
            pressureSum[d] = sums[3 + d];
        }
        for (std::size_t gi = 0; gi < nGroups; ++gi)
        {
            groupN[gi] = label(sums[6 + 4*gi]);
            groupDrag[gi] = sums[7 + 4*gi];
            groupPressure[gi] = sums[8 + 4*gi];
            groupFe[gi] = sums[9 + 4*gi];
        }
        sendForces(system, owners);
        ++couplingSteps_;
    }

    // Per group: the means over the particles in the mesh, upward (-g)
    if (groupFile_.valid())
    {
        OFstream& gf = groupFile_();
        gf  << mesh_.time().value();
        for (std::size_t gi = 0; gi < nGroups; ++gi)
        {
            const scalar nG = max(scalar(groupN[gi]), scalar(1));
            gf  << tab << groupN[gi] << tab << groupDrag[gi]/nG
                << tab << groupPressure[gi]/nG << tab << groupFe[gi]/nG;
        }
        gf  << endl;
    }

    // The momentum the gas received in this step: rho V (Kd <v> - Kd U)
    const vectorField source
    (
        rho*mesh_.V()*(KdUp_.primitiveField() - Kd_.primitiveField()*U)
    );
    const vector sourceSum(gSum(source));
    const scalar imbalance =
        mag(dragSum + sourceSum)/max(mag(dragSum), VSMALL);

    const scalar t = mesh_.time().value();
    const scalar pIn = rho*patchMeanP(inletPatch_);
    const scalar pOut = rho*patchMeanP(outletPatch_);
    const scalarField& phiIn = phi_.boundaryField()[inletPatch_];
    const scalarField& epsIn = eps_.boundaryField()[inletPatch_];
    const scalar areaIn = gSum(mesh_.magSf().boundaryField()[inletPatch_]);
    const scalar u0 = -gSum(phiIn*epsIn)/max(areaIn, VSMALL);
    const scalarField& phiOut = phi_.boundaryField()[outletPatch_];
    const scalarField& epsOut = eps_.boundaryField()[outletPatch_];
    const scalar areaOut =
        gSum(mesh_.magSf().boundaryField()[outletPatch_]);
    const scalar u0Out = gSum(phiOut*epsOut)/max(areaOut, VSMALL);

    // The hydrostatic head of the gas between the two patches, rho g.(xOut -
    // xIn): what is left of the drop is the bed's (and the empty column's)
    const scalar head =
        rho*(g_ & (patchCentre(outletPatch_) - patchCentre(inletPatch_)));

    if (dpFile_.valid())
    {
        OFstream& dp = dpFile_();
        dp  << t << tab << pIn << tab << pOut << tab << pIn - pOut
            << tab << pIn - pOut + head << tab << u0
            << tab << u0Out << tab << u0*areaIn - u0Out*areaOut << endl;
    }
    if (forceFile_.valid())
    {
        OFstream& f = forceFile_();
        f   << t
            << tab << dragSum.x() << tab << dragSum.y() << tab << dragSum.z()
            << tab << sourceSum.x() << tab << sourceSum.y()
            << tab << sourceSum.z()
            << tab << pressureSum.x() << tab << pressureSum.y()
            << tab << pressureSum.z()
            << tab << imbalance << endl;
    }

    const label nBounded = returnReduce(nBounded_, sumOp<label>());
    Info<< "Gas: voidfraction " << gMin(eps_.primitiveField()) << " to "
        << gMax(eps_.primitiveField());
    if (nBounded > 0)
    {
        Info<< " (bounded to minVoidFraction " << params_.minVoidFraction
            << " in " << nBounded << " cells)";
    }
    Info<< nl
        << "    drag on the particles " << dragSum << " N, pressure-gradient"
        << " force " << pressureSum << " N, exchange imbalance "
        << imbalance << nl
        << "    pressure drop " << params_.inletPatch << " - "
        << params_.outletPatch << " " << pIn - pOut << " Pa ("
        << pIn - pOut + head << " Pa without the gas head), superficial"
        << " velocity at " << params_.inletPatch << " " << u0 << " m/s"
        << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::vector<dem::VtpVectorArray> Foam::gasPhase::vtpArrays
(
    const dem::System& system
)
{
    if (!outputLocally_)
    {
        gatherOutputForces();
    }
    const dem::Particles& p = system.particles();
    const std::size_t n = p.size();
    dragOut_.assign(n, dem::Vec3::Zero());
    pressureForceOut_.assign(n, dem::Vec3::Zero());
    // Particles leave (exit plane) or are reordered (spatial sorting) in
    // between: matched by id (demLib's view from id to index)
    for (std::size_t j = 0; j < forceId_.size(); ++j)
    {
        const long i = system.indexOfId(forceId_[j]);
        if (i < 0)
        {
            continue;
        }
        dragOut_[std::size_t(i)] = drag_[j];
        pressureForceOut_[std::size_t(i)] = pressureForce_[j];
    }
    return
    {
        {"drag", &dragOut_},
        {"pressureGradientForce", &pressureForceOut_}
    };
}


// ************************************************************************* //

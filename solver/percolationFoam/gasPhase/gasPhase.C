/*---------------------------------------------------------------------------*\
    gasPhase: the gas of the coupled mode (volume-averaged Navier-Stokes,
    model A) and its momentum exchange with the particles
\*---------------------------------------------------------------------------*/

#include "gasPhase.H"

#include "demLib/DragLaws.hpp"
#include "demLib/System.hpp"
#include "demLib/VoidFraction.hpp"

#include "constrainHbyA.H"
#include "constrainPressure.H"
#include "adjustPhi.H"
#include "zeroGradientFvPatchFields.H"
#include "OSspecific.H"

#include <cmath>
#include <unordered_map>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::gasPhase::patchIndex
(
    const word& name,
    const char* keyword
) const
{
    const label patchi = mesh_.boundaryMesh().findPatchID(name);
    if (patchi < 0)
    {
        FatalErrorInFunction
            << "gasCoeffs." << keyword << " " << name << " in"
            << " constant/demProperties: no such patch" << nl
            << "    valid: " << mesh_.boundaryMesh().names() << nl
            << exit(FatalError);
    }
    return patchi;
}


Foam::scalar Foam::gasPhase::patchMeanP(label patchi) const
{
    const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
    return
        gSum(p_.boundaryField()[patchi]*magSf)/max(gSum(magSf), VSMALL);
}


Foam::vector Foam::gasPhase::patchCentre(label patchi) const
{
    const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
    const vectorField& Cf = mesh_.Cf().boundaryField()[patchi];
    return gSum(Cf*magSf)/max(gSum(magSf), VSMALL);
}


void Foam::gasPhase::mapParticles(const dem::System& system)
{
    const dem::Particles& p = system.particles();
    const std::size_t n = p.size();
    const std::size_t nPts = points_.size();
    if (mappedId_.size() != n || mappedId_ != p.id)
    {
        // Particles left (exit plane), were added, or demLib reordered them
        // (spatial sorting at a neighbour rebuild): keep the points of those
        // still present, found by id, and remap the rest
        std::unordered_map<std::int64_t, std::size_t> old;
        old.reserve(mappedId_.size());
        for (std::size_t k = 0; k < mappedId_.size(); ++k)
        {
            old.emplace(mappedId_[k], k);
        }
        std::vector<std::int64_t> id(n, -2);
        std::vector<dem::Vec3> x(n, dem::Vec3::Zero());
        std::vector<scalar> r(n, 0);
        std::vector<label> cells(n*nPts, -1);
        for (std::size_t i = 0; i < n; ++i)
        {
            const auto it = old.find(p.id[i]);
            if (it == old.end())
            {
                continue;
            }
            const std::size_t k = it->second;
            id[i] = mappedId_[k];
            x[i] = mappedX_[k];
            r[i] = mappedR_[k];
            std::copy
            (
                pointCell_.begin() + k*nPts,
                pointCell_.begin() + (k + 1)*nPts,
                cells.begin() + i*nPts
            );
        }
        mappedId_.swap(id);
        mappedX_.swap(x);
        mappedR_.swap(r);
        pointCell_.swap(cells);
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        if
        (
            mappedId_[i] == p.id[i]
         && mappedR_[i] == p.radius[i]
         && mappedX_[i] == p.x[i]
        )
        {
            continue;
        }
        if (2*p.radius[i] < pointDiameter_)
        {
            // Small against the cells: the centre's cell for every point
            const label c = mesh_.findCell(toFoam(p.x[i]));
            std::fill
            (
                pointCell_.begin() + i*nPts,
                pointCell_.begin() + (i + 1)*nPts,
                c
            );
        }
        else
        {
            for (std::size_t k = 0; k < nPts; ++k)
            {
                const dem::Vec3 x = p.x[i] + p.radius[i]*points_[k];
                pointCell_[i*nPts + k] = mesh_.findCell(toFoam(x));
            }
        }
        mappedId_[i] = p.id[i];
        mappedR_[i] = p.radius[i];
        mappedX_[i] = p.x[i];
    }
}


void Foam::gasPhase::updateVoidFraction(const dem::System& system)
{
    mapParticles(system);

    const dem::Particles& p = system.particles();
    const std::size_t nPts = points_.size();
    const scalarField& V = mesh_.V();
    scalarField solid(mesh_.nCells(), 0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const scalar r = p.radius[i];
        const scalar vPoint = 4.0/3.0*constant::mathematical::pi*r*r*r/nPts;
        for (std::size_t k = 0; k < nPts; ++k)
        {
            const label c = pointCell_[i*nPts + k];
            if (c >= 0)
            {
                solid[c] += vPoint;
            }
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

    for (std::size_t i = 0; i < p.size(); ++i)
    {
        // The gas velocity and void fraction the particle sees: means over
        // its satellite points inside the mesh
        label nIn = 0;
        vector u(Zero);
        scalar epsP = 0;
        for (std::size_t k = 0; k < nPts; ++k)
        {
            const label c = pointCell_[i*nPts + k];
            if (c >= 0)
            {
                u += U[c];
                epsP += eps[c];
                ++nIn;
            }
        }
        if (nIn == 0)
        {
            continue;
        }
        u /= nIn;
        epsP /= nIn;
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
        for (std::size_t k = 0; k < nPts; ++k)
        {
            const label c = pointCell_[i*nPts + k];
            if (c >= 0)
            {
                Kd[c] += wBeta/V[c];
                KdUp[c] += wBeta/V[c]*v;
            }
        }
    }
    Kd_.correctBoundaryConditions();
    KdUp_.correctBoundaryConditions();
}


void Foam::gasPhase::solve()
{
    const dimensionedScalar nu
    (
        "nu",
        dimViscosity,
        params_.properties.viscosity/params_.properties.density
    );
    const dimensionedVector g("g", dimAcceleration, g_);

    const surfaceScalarField epsf("voidfractionf", fvc::interpolate(eps_));
    alphaPhi_ = epsf*phi_;

    while (pimple_.loop())
    {
        fvVectorMatrix UEqn
        (
            fvm::ddt(eps_, U_) + fvm::div(alphaPhi_, U_)
          - fvm::Sp(fvc::ddt(eps_) + fvc::div(alphaPhi_), U_)
          - fvm::laplacian(epsf*nu, U_)
          - fvc::div(eps_*nu*dev2(T(fvc::grad(U_))))
          + fvm::Sp(Kd_, U_)
         ==
            KdUp_
        );
        UEqn.relax();

        const volScalarField rAU(1.0/UEqn.A());
        const volScalarField rAUeps("rAUeps", eps_*rAU);
        const surfaceScalarField rAUepsf("Dp", fvc::interpolate(rAUeps));
        const surfaceScalarField phig(rAUepsf*(g & mesh_.Sf()));

        if (pimple_.momentumPredictor())
        {
            Foam::solve(UEqn == eps_*(g - fvc::grad(p_)));
        }

        while (pimple_.correct())
        {
            volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U_, p_));
            surfaceScalarField phiHbyA
            (
                "phiHbyA",
                fvc::flux(HbyA)
              + fvc::interpolate(eps_.oldTime()*rAU)*fvc::ddtCorr(U_, phi_)
            );
            if (p_.needReference())
            {
                adjustPhi(phiHbyA, U_, p_);
            }
            phiHbyA += phig;

            constrainPressure(p_, U_, phiHbyA, rAUepsf);

            while (pimple_.correctNonOrthogonal())
            {
                fvScalarMatrix pEqn
                (
                    fvm::laplacian(epsf*rAUepsf, p_)
                 ==
                    fvc::ddt(eps_) + fvc::div(epsf*phiHbyA)
                );
                pEqn.setReference(pRefCell_, pRefValue_);
                pEqn.solve(mesh_.solver(p_.select(pimple_.finalInnerIter())));

                if (pimple_.finalNonOrthogonalIter())
                {
                    phi_ = phiHbyA - pEqn.flux()/epsf;
                    p_.relax();
                    // The cell velocity from the cell gradient (as
                    // pimpleFoam and CFDEM's model A): the DPMFoam form,
                    // rAUeps*reconstruct((phig - pEqn.flux()/epsf)/rAUepsf),
                    // blew up within 5 steps on an O-grid of the column,
                    // even with no particles (radial velocities of 30 m/s
                    // in the outer blocks at the first step)
                    U_ = HbyA + rAUeps*(g - fvc::grad(p_));
                    U_.correctBoundaryConditions();
                }
            }
            alphaPhi_ = epsf*phi_;

            const volScalarField contErr
            (
                fvc::ddt(eps_) + fvc::div(alphaPhi_)
            );
            const scalar dt = mesh_.time().deltaTValue();
            const scalar local =
                dt*mag(contErr)().weightedAverage(mesh_.V()).value();
            const scalar global =
                dt*contErr.weightedAverage(mesh_.V()).value();
            cumulativeContErr_ += global;
            Info<< "time step continuity errors : sum local = " << local
                << ", global = " << global
                << ", cumulative = " << cumulativeContErr_ << endl;
        }
    }
    gradp_ = fvc::grad(p_);
}


void Foam::gasPhase::setParticleForces(dem::System& system)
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
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const vector v(toFoam(p.v[i]));
        vector slip(Zero);
        vector gp(Zero);
        bool seen = false;
        for (std::size_t k = 0; k < nPts; ++k)
        {
            const label c = pointCell_[i*nPts + k];
            if (c >= 0)
            {
                slip += U[c] - v;
                gp += gradp[c];
                seen = true;
            }
        }
        const scalar r = p.radius[i];
        const scalar vP = 4.0/3.0*constant::mathematical::pi*r*r*r;
        const vector drag(beta_[i]/nPts*slip);
        const vector pressure(-rho*vP/nPts*gp);
        p.externalForce[i] = toDem(drag + pressure);
        drag_[i] = toDem(drag);
        pressureForce_[i] = toDem(pressure);
        dragSum += drag;
        pressureSum += pressure;
        if (seen)
        {
            const int gi = p.group[i];
            ++groupN[gi];
            groupDrag[gi] += drag & up;
            groupPressure[gi] += pressure & up;
            groupFe[gi] +=
                ((drag + pressure) & up)/max(p.mass[i]*gMag, VSMALL);
        }
    }

    // Per group: the means over the particles in the mesh, upward (-g)
    OFstream& gf = groupFile_();
    gf  << mesh_.time().value();
    for (std::size_t gi = 0; gi < nGroups; ++gi)
    {
        const scalar n = max(scalar(groupN[gi]), scalar(1));
        gf  << tab << groupN[gi] << tab << groupDrag[gi]/n
            << tab << groupPressure[gi]/n << tab << groupFe[gi]/n;
    }
    gf  << endl;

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

    OFstream& dp = dpFile_();
    dp  << t << tab << pIn << tab << pOut << tab << pIn - pOut
        << tab << pIn - pOut + head << tab << u0
        << tab << u0Out << tab << u0*areaIn - u0Out*areaOut << endl;
    OFstream& f = forceFile_();
    f   << t
        << tab << dragSum.x() << tab << dragSum.y() << tab << dragSum.z()
        << tab << sourceSum.x() << tab << sourceSum.y() << tab << sourceSum.z()
        << tab << pressureSum.x() << tab << pressureSum.y()
        << tab << pressureSum.z()
        << tab << imbalance << endl;

    Info<< "Gas: voidfraction " << gMin(eps_.primitiveField()) << " to "
        << gMax(eps_.primitiveField());
    if (nBounded_ > 0)
    {
        Info<< " (bounded to minVoidFraction " << params_.minVoidFraction
            << " in " << nBounded_ << " cells)";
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


std::vector<dem::VtpVectorArray> Foam::gasPhase::vtpArrays
(
    const dem::System& system
)
{
    const dem::Particles& p = system.particles();
    const std::size_t n = p.size();
    dragOut_.assign(n, dem::Vec3::Zero());
    pressureForceOut_.assign(n, dem::Vec3::Zero());
    // Particles leave (exit plane) or are reordered (spatial sorting) in
    // between: match by id
    std::unordered_map<std::int64_t, std::size_t> at;
    at.reserve(forceId_.size());
    for (std::size_t j = 0; j < forceId_.size(); ++j)
    {
        at.emplace(forceId_[j], j);
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto it = at.find(p.id[i]);
        if (it == at.end())
        {
            continue;
        }
        dragOut_[i] = drag_[it->second];
        pressureForceOut_[i] = pressureForce_[it->second];
    }
    return
    {
        {"drag", &dragOut_},
        {"pressureGradientForce", &pressureForceOut_}
    };
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::gasPhase::gasPhase
(
    fvMesh& mesh,
    const demProperties& dict,
    const dem::System& system
)
:
    mesh_(mesh),
    params_(dict.gasParams()),
    g_(toFoam(dict.simulation().gravity)),
    pimple_(mesh),
    U_
    (
        IOobject
        (
            "U",
            mesh.time().timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        mesh
    ),
    p_
    (
        IOobject
        (
            "p",
            mesh.time().timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        mesh
    ),
    eps_
    (
        IOobject
        (
            "voidfraction",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        zeroGradientFvPatchScalarField::typeName
    ),
    phi_
    (
        IOobject
        (
            "phi",
            mesh.time().timeName(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        fvc::flux(U_)
    ),
    alphaPhi_
    (
        IOobject
        (
            "alphaPhi",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        phi_
    ),
    Kd_
    (
        IOobject
        (
            "Kd",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar("zero", dimless/dimTime, 0.0),
        zeroGradientFvPatchScalarField::typeName
    ),
    KdUp_
    (
        IOobject
        (
            "KdUp",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedVector("zero", dimAcceleration, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    gradp_
    (
        IOobject
        (
            "gradp",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        fvc::grad(p_)
    ),
    pRefCell_(0),
    pRefValue_(0),
    cumulativeContErr_(0),
    inletPatch_(patchIndex(params_.inletPatch, "inletPatch")),
    outletPatch_(patchIndex(params_.outletPatch, "outletPatch")),
    points_(dem::dividedPoints(params_.divisions)),
    pointDiameter_(0),
    nBounded_(0)
{
    groupLaw_.assign(system.groups().size(), params_.dragLaw);
    for (const demGasParams::groupDragLaw& gl : params_.groupDragLaws)
    {
        groupLaw_[system.groupIndex(gl.group)] = gl.law;
    }

    setRefCell(p_, pimple_.dict(), pRefCell_, pRefValue_);
    mesh.setFluxRequired(p_.name());


    const fileName top(mesh.time().path()/"postProcessing");
    const word t0(mesh.time().timeName());
    mkDir(top/"pressureDrop"/t0);
    mkDir(top/"couplingForces"/t0);
    mkDir(top/"groupForces"/t0);
    groupFile_.reset(new OFstream(top/"groupForces"/t0/"groupForces.dat"));
    groupFile_().precision(10);
    groupFile_()
        << "# Per particle group, each gas step: the particles in the mesh,"
        << " their mean drag and mean pressure-gradient force upward (along"
        << " -g), and the mean of (drag + pressure-gradient force) upward"
        << " over the particle's weight m |g|: the weightFraction f_e of the"
        << " equivalent constant force (gas off)" << nl
        << "# time [s]";
    for (const dem::GroupParams& grp : system.groups())
    {
        const std::string& n = grp.name;
        groupFile_()
            << "\t" << n.c_str() << ":n\t" << n.c_str() << ":drag [N]\t"
            << n.c_str() << ":pressureForce [N]\t" << n.c_str() << ":fe";
    }
    groupFile_() << endl;

    // Spheres much smaller than the cells are points for the void fraction
    scalar vMin = GREAT;
    forAll(mesh_.V(), celli)
    {
        vMin = min(vMin, mesh_.V()[celli]);
    }
    pointDiameter_ = 0.2*std::cbrt(returnReduce(vMin, minOp<scalar>()));

    updateVoidFraction(system);
    eps_.oldTime();
    phi_.oldTime();
    alphaPhi_ = fvc::interpolate(eps_)*phi_;

    dpFile_.reset(new OFstream(top/"pressureDrop"/t0/"pressureDrop.dat"));
    forceFile_.reset
    (
        new OFstream(top/"couplingForces"/t0/"couplingForces.dat")
    );
    // Enough digits for the balances to be checked to round-off
    dpFile_().precision(12);
    forceFile_().precision(17);
    dpFile_()
        << "# Pressure drop of the gas between the patches "
        << params_.inletPatch << " and " << params_.outletPatch
        << " (area means of p, hydrostatic part included; dpNoHead without"
        << " the gas head rho g.(xOut - xIn)), superficial"
        << " velocities (eps U.n) at the two, volume flow in minus out"
        << nl
        << "# time [s]\tpInlet [Pa]\tpOutlet [Pa]\tdp [Pa]"
        << "\tdpNoHead [Pa]"
        << "\tU0in [m/s]\tU0out [m/s]\tQin - Qout [m3/s]" << endl;
    forceFile_()
        << "# Momentum exchange of each gas step: drag on the particles"
        << " (sum of beta (u - v)), the drag source the gas received"
        << " (sum of rho V (Kd <v> - Kd U)), the pressure-gradient force on"
        << " the particles (sum of -V_p grad p), and"
        << " |drag + source|/|drag|" << nl
        << "# time [s]\tdragX [N]\tdragY [N]\tdragZ [N]"
        << "\tgasSourceX [N]\tgasSourceY [N]\tgasSourceZ [N]"
        << "\tpressureForceX [N]\tpressureForceY [N]\tpressureForceZ [N]"
        << "\timbalance" << endl;

    Info<< "Gas: on, volume-averaged incompressible Navier-Stokes (model A:"
        << " the gas feels -eps grad p), laminar" << nl
        << "    drag law " << params_.dragLawName;
    for (const demGasParams::groupDragLaw& gl : params_.groupDragLaws)
    {
        Info<< " (group " << gl.group << ": " << gl.lawName << ")";
    }
    Info<< ", density "
        << params_.properties.density << " kg/m3, viscosity "
        << params_.properties.viscosity << " Pa s" << nl
        << "    void fraction: " << label(points_.size())
        << " satellite points per particle (divisions "
        << params_.divisions << "; one point, the centre, for spheres"
        << " below " << pointDiameter_ << " m, 0.2 x the smallest cell"
        << " width), bounded to [" << params_.minVoidFraction
        << ", 1]; " << mesh.nCells() << " cells, voidfraction "
        << gMin(eps_.primitiveField()) << " to "
        << gMax(eps_.primitiveField()) << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::gasPhase::evolve(dem::System& system)
{
    updateVoidFraction(system);
    updateDrag(system);
    solve();
    setParticleForces(system);
}


// ************************************************************************* //

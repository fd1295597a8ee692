/*---------------------------------------------------------------------------*\
    gasPhase: the gas of the coupled mode (volume-averaged Navier-Stokes,
    model A) and its momentum exchange with the particles
\*---------------------------------------------------------------------------*/

#include "gasPhase.H"
#include "demOutput.H"

#include "demLib/DragLaws.hpp"
#include "demLib/System.hpp"
#include "demLib/VoidFraction.hpp"

#include "zeroGradientFvPatchFields.H"
#include "OSspecific.H"

#include <chrono>
#include <cmath>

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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::gasPhase::gasPhase
(
    fvMesh& mesh,
    const demProperties& dict,
    const dem::System& system,
    bool restart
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
    nBounded_(0),
    pointReach_(1),
    couplingBytes_(0),
    couplingSteps_(0),
    outputLocally_(false),
    wallLocate_(0),
    wallVoidFraction_(0),
    wallDrag_(0),
    wallSolve_(0),
    wallForces_(0)
{
    groupLaw_.assign(system.groups().size(), params_.dragLaw);
    for (const demGasParams::groupDragLaw& gl : params_.groupDragLaws)
    {
        groupLaw_[system.groupIndex(gl.group)] = gl.law;
    }

    setRefCell(p_, pimple_.dict(), pRefCell_, pRefValue_);
    mesh.setFluxRequired(p_.name());


    // The series files (demOutput::openSeries): on a restart they continue
    // in the folder of the run, their rows after the restart time dropped
    const Time& runTime = mesh.time();
    {
        std::string columns = "time [s]";
        for (const dem::GroupParams& grp : system.groups())
        {
            const std::string& n = grp.name;
            columns += "\t" + n + ":n\t" + n + ":drag [N]\t" + n
                + ":pressureForce [N]\t" + n + ":fe";
        }
        groupFile_ = demOutput::openSeries
        (
            demOutput::seriesDir(runTime, "groupForces", restart)
           /"groupForces.dat",
            runTime,
            restart,
            0,
            {
                "Per particle group, each gas step: the particles in the"
                " mesh, their mean drag and mean pressure-gradient force"
                " upward (along -g), and the mean of (drag + pressure-gradient"
                " force) upward over the particle's weight m |g|: the"
                " weightFraction f_e of the equivalent constant force (gas"
                " off)",
                columns
            }
        );
        if (groupFile_.valid())
        {
            groupFile_().precision(10);
        }
    }

    // Spheres much smaller than the cells are points for the void fraction
    scalar vMin = GREAT;
    forAll(mesh_.V(), celli)
    {
        vMin = min(vMin, mesh_.V()[celli]);
    }
    pointDiameter_ = 0.2*std::cbrt(returnReduce(vMin, minOp<scalar>()));
    if (Pstream::parRun())
    {
        setRankBoxes();
        // The mesh's search builds its face decomposition at its first use,
        // collectively (processor faces): built here on every rank, as a
        // rank may have no particle to locate
        mesh_.tetBasePtIs();
    }

    mapParticles(system);
    updateVoidFraction(system);
    // the void fraction of the start time in its folder too, beside U and p
    // (for readers such as ParaView's, which open every time folder)
    eps_.write();
    eps_.oldTime();
    phi_.oldTime();
    alphaPhi_ = fvc::interpolate(eps_)*phi_;

    dpFile_ = demOutput::openSeries
    (
        demOutput::seriesDir(runTime, "pressureDrop", restart)
       /"pressureDrop.dat",
        runTime,
        restart,
        0,
        {
            "Pressure drop of the gas between the patches "
          + std::string(params_.inletPatch) + " and "
          + std::string(params_.outletPatch)
          + " (area means of p, hydrostatic part included; dpNoHead without"
            " the gas head rho g.(xOut - xIn)), superficial velocities"
            " (eps U.n) at the two, volume flow in minus out",
            "time [s]\tpInlet [Pa]\tpOutlet [Pa]\tdp [Pa]\tdpNoHead [Pa]"
            "\tU0in [m/s]\tU0out [m/s]\tQin - Qout [m3/s]"
        }
    );
    forceFile_ = demOutput::openSeries
    (
        demOutput::seriesDir(runTime, "couplingForces", restart)
       /"couplingForces.dat",
        runTime,
        restart,
        0,
        {
            "Momentum exchange of each gas step: drag on the particles (sum"
            " of beta (u - v)), the drag source the gas received (sum of"
            " rho V (Kd <v> - Kd U)), the pressure-gradient force on the"
            " particles (sum of -V_p grad p), and |drag + source|/|drag|",
            "time [s]\tdragX [N]\tdragY [N]\tdragZ [N]"
            "\tgasSourceX [N]\tgasSourceY [N]\tgasSourceZ [N]"
            "\tpressureForceX [N]\tpressureForceY [N]\tpressureForceZ [N]"
            "\timbalance"
        }
    );
    // Enough digits for the balances to be checked to round-off
    if (dpFile_.valid())
    {
        dpFile_().precision(12);
        forceFile_().precision(17);
    }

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
        << ", 1]; " << returnReduce(mesh.nCells(), sumOp<label>())
        << " cells, voidfraction "
        << gMin(eps_.primitiveField()) << " to "
        << gMax(eps_.primitiveField()) << nl;
    if (Pstream::parRun())
    {
        Info<< "    parallel coupling: every gas step, the sums of a particle"
            << " with satellite points in the cells of more than one of the "
            << Pstream::nProcs() << " ranks exchanged among those ranks, and"
            << " its force sent to the rank that advances it" << nl;
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::gasPhase::evolve
(
    dem::System& system,
    const std::vector<int>* owners
)
{
    using clock = std::chrono::steady_clock;
    auto seconds = [](clock::time_point a, clock::time_point b)
    {
        return std::chrono::duration<double>(b - a).count();
    };
    const clock::time_point t0 = clock::now();
    mapParticles(system);
    const clock::time_point t1 = clock::now();
    updateVoidFraction(system);
    const clock::time_point t2 = clock::now();
    updateDrag(system);
    const clock::time_point t3 = clock::now();
    solve();
    const clock::time_point t4 = clock::now();
    setParticleForces(system, owners);
    const clock::time_point t5 = clock::now();
    wallLocate_ += seconds(t0, t1);
    wallVoidFraction_ += seconds(t1, t2);
    wallDrag_ += seconds(t2, t3);
    wallSolve_ += seconds(t3, t4);
    wallForces_ += seconds(t4, t5);
}


// ************************************************************************* //

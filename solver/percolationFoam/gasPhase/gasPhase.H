/*---------------------------------------------------------------------------*\
Class
    Foam::gasPhase

Description
    The gas of the coupled mode (gas on): incompressible volume-averaged
    Navier-Stokes in the form where the gas feels -eps grad(p) ("model A",
    the form of demLib's drag laws), laminar:

        d(eps U)/dt + div(eps phi U) - div(eps nu grad U)
          = -eps grad(p) + eps g - (1/rho) f_drag

    with U the interstitial velocity, p the kinematic pressure (p/rho, the
    hydrostatic part included) and f_drag the particles' drag per unit
    volume. Each particle gets -V_p grad(p) (rho) + beta (u - v).

    Why form A and not B: in form B the gas feels the whole -grad(p) and
    the particles the drag only, with the drag divided by eps, which holds
    for a steady uniform suspension but not here: a fine in the pores of a
    packed bed sits in a strong pressure gradient the bed sets, and in form A
    it gets that force (-V_p grad p, buoyancy in still gas) explicitly,
    whatever the law. The correlations of demLib (Ergun/Gidaspow, Di
    Felice, Beetstra) are written for form A: with it, Gidaspow's law gives
    Ergun's pressure drop through a fixed bed (fixedBedErgun test).

    Void fraction by the divided method: each particle is a set of
    satellite points of equal volume filling the sphere (dem::dividedPoints,
    an n^3 lattice), each point in the cell that contains it. The same
    weights split the particle's volume, its drag coefficient and its
    velocity among the cells and give the gas velocity, void fraction and
    pressure gradient it sees, so the momentum the gas receives is minus the
    particle drag to round-off. Points outside the mesh carry no volume and
    no drag.

    Drag coupling: beta of each particle from its slip at the start of the
    gas step; the gas momentum equation takes the drag implicitly,
    fvm::Sp(Kd) with Kd = sum w beta / (rho V), and explicitly Kd <v>;
    after the PIMPLE/PISO step each particle's drag beta (u_new - v) and
    pressure-gradient force are set as its external force and held constant
    (not interpolated) over the couplingInterval DEM steps that follow; the
    particle velocity v is that of the start of the gas step.

    Output: voidfraction, U, p in the time directories;
    postProcessing/pressureDrop/<t0>/pressureDrop.dat (a restart continues
    the series, as the other outputs),
    postProcessing/couplingForces/<t0>/couplingForces.dat and
    postProcessing/groupForces/<t0>/groupForces.dat (per group: the mean
    drag, pressure-gradient force and equivalent weightFraction f_e).

SourceFiles
    gasPhase.C

\*---------------------------------------------------------------------------*/

#ifndef gasPhase_H
#define gasPhase_H

#include "demProperties.H"

#include "demLib/VtkWriter.hpp"

#include "fvCFD.H"
#include "pimpleControl.H"

#include <string>
#include <utility>
#include <vector>

namespace dem
{
class System;
}

namespace Foam
{

class gasPhase
{
    // Private data

        fvMesh& mesh_;
        const demGasParams params_;
        const vector g_;

        pimpleControl pimple_;

        volVectorField U_;
        volScalarField p_;
        volScalarField eps_;
        surfaceScalarField phi_;
        surfaceScalarField alphaPhi_;

        //- Implicit drag coefficient, 1/s
        volScalarField Kd_;
        //- Explicit drag source Kd <v>, m/s2
        volVectorField KdUp_;
        //- grad(p) of the last step (kinematic), m/s2
        volVectorField gradp_;

        label pRefCell_;
        scalar pRefValue_;
        scalar cumulativeContErr_;

        label inletPatch_;
        label outletPatch_;

        //- Drag law of each particle group (dragLaw, or groupDragLaws)
        std::vector<dem::DragLaw> groupLaw_;

        //- Satellite points of the unit sphere
        std::vector<dem::Vec3> points_;

        //- Spheres smaller than this (0.2 x the smallest cell width) are
        //- points: every satellite point in the cell of the centre
        scalar pointDiameter_;

        //- Cell of satellite point k of particle i: [i*nPoints + k] (-1:
        //- outside the mesh), and the position it was found for
        std::vector<label> pointCell_;

        //- A cell of a particle and the number of its points in it
        struct cellShare
        {
            label cell;
            label weight;
        };

        //- The same, per particle, as distinct cells with the number of its
        //- points in each: particleCells_[i*nPoints + u] for u <
        //- nParticleCells_[i] (the loops of the coupling run over these: a
        //- sphere's 81 points fall in a few cells, whose cells and weights
        //- side by side a loop reads from one cache line)
        std::vector<cellShare> particleCells_;
        std::vector<label> nParticleCells_;
        std::vector<dem::Vec3> mappedX_;
        std::vector<std::int64_t> mappedId_;
        std::vector<scalar> mappedR_;

        //- The arrays above of the previous mapping, swapped with them when
        //- the particles are reordered (their memory reused)
        struct spareMaps
        {
            std::vector<std::int64_t> id;
            std::vector<dem::Vec3> x;
            std::vector<scalar> r;
            std::vector<label> pointCell;
            std::vector<cellShare> particleCells;
            std::vector<label> nParticleCells;
        };
        spareMaps spare_;

        //- Drag coefficient of each particle (kg/s) of the current step
        std::vector<scalar> beta_;

        //- Drag and pressure-gradient force of each particle as set by the
        //- last gas step (N), with the particle ids of that step
        std::vector<std::int64_t> forceId_;
        std::vector<dem::Vec3> drag_;
        std::vector<dem::Vec3> pressureForce_;

        //- The two aligned with the current particles (for the .vtp)
        std::vector<dem::Vec3> dragOut_;
        std::vector<dem::Vec3> pressureForceOut_;

        //- Cells where minVoidFraction acted in the last update
        label nBounded_;

        //- Parallel: the bounding box of each rank's piece of the mesh
        //- (slightly inflated); a particle's satellite points can lie in a
        //- rank's cells only if its sphere overlaps that rank's box
        List<boundBox> rankBox_;

        //- The satellite points' largest distance from the centre, in
        //- radii (at least 1)
        scalar pointReach_;

        //- Parallel, each gas step: the other ranks this rank sends the
        //- sums of particle i to, partner_[partnerStart_[i] ...
        //- partnerStart_[i + 1]) (none if it has no points of i)
        std::vector<std::size_t> partnerStart_;
        std::vector<label> partner_;

        //- Parallel, each gas step: whether this rank is the lowest with
        //- points of particle i (it sends i's force where it is needed and
        //- counts i in the balances)
        std::vector<char> responsible_;

        //- The per-particle sums of the coupling (5 or 7 values a
        //- particle), and for the parallel exchange the particles shared
        //- with other ranks: slot of particle i (-1: none), the particles,
        //- their sums in the ranks' order
        std::vector<scalar> seen_;
        std::vector<label> sharedSlot_;
        std::vector<label> shared_;
        std::vector<scalar> sharedSum_;

        //- Parallel: bytes this rank sent in the coupling's messages
        scalar couplingBytes_;
        label couplingSteps_;

        //- Whether vtpArrays gathers the forces to the master (not on the
        //- error path)
        bool outputLocally_;

        //- Wall-clock seconds spent in each part of the gas steps (this
        //- run): locating the satellite points, the void fraction, the
        //- drag coefficients and drag sources, the gas solve, the particle
        //- forces and balances
        scalar wallLocate_;
        scalar wallVoidFraction_;
        scalar wallDrag_;
        scalar wallSolve_;
        scalar wallForces_;

        autoPtr<OFstream> dpFile_;
        autoPtr<OFstream> forceFile_;
        autoPtr<OFstream> groupFile_;


    // Private Member Functions

        //- Locate the satellite points of the particles that moved
        void mapParticles(const dem::System& system);

        //- The maps of the particles still present moved in place when
        //  none was reordered (removals and appended particles only);
        //  false, and nothing changed, otherwise
        bool keepOrder(const dem::System& system);

        //- eps from the particles located by mapParticles (bounded to
        //- [minVoidFraction, 1])
        void updateVoidFraction(const dem::System& system);

        //- Kd and KdUp from the particles, beta from their slip
        void updateDrag(const dem::System& system);

        //- One PIMPLE step of the gas
        void solve();

        //- Particle forces from the new gas state; writes the totals
        void setParticleForces
        (
            dem::System& system,
            const std::vector<int>* owners
        );

        label patchIndex(const word& name, const char* keyword) const;

        //- Whether particle x, r can have satellite points in the cells of
        //- rank proci (its sphere overlaps the rank's box)
        bool sphereMeetsRank
        (
            label proci,
            const dem::Vec3& x,
            scalar r
        ) const;

        //- rankBox_ of every rank (collective)
        void setRankBoxes();

        //- Parallel: to each other rank q the particle indices index[q]
        //- and their rows, and from each the same into inIndex[q],
        //- inRows[q] (collective; empty from a rank that sent nothing)
        void exchangeRows
        (
            const List<DynamicList<label>>& index,
            const List<DynamicList<scalar>>& rows,
            List<labelList>& inIndex,
            List<scalarList>& inRows
        );

        //- Parallel: the per-particle sums (width values a particle) of
        //- this rank's cells added to those of the other ranks with points
        //- of the particle, in the ranks' order (each rank with points of a
        //- particle, or whose box its sphere overlaps, gets the same bits;
        //- the others keep zeros); first: the partners and the ranks
        //- answering for each particle found (the first exchange of a gas
        //- step). A serial run leaves the sums as they are.
        void exchangeSums
        (
            const dem::System& system,
            scalar* seen,
            label width,
            bool first
        );

        //- Parallel: each particle's external force sent by the rank that
        //- answers for it to the rank that advances it (owners, by the
        //- view's index; null: every rank) if that rank has not computed
        //- it itself
        void sendForces
        (
            dem::System& system,
            const std::vector<int>* owners
        );

        //- Parallel: the drag and pressure-gradient force of every particle
        //- to the master, which writes them (collective)
        void gatherOutputForces();

        //- Mean of p (kinematic) over a patch, area-weighted
        scalar patchMeanP(label patchi) const;

        //- Area-weighted centre of a patch
        vector patchCentre(label patchi) const;


public:

    //- Read U and p of the start time and set the void fraction from the
    //- particles present
    //- (restart: the series of postProcessing continue, as demOutput's)
    gasPhase
    (
        fvMesh& mesh,
        const demProperties& dict,
        const dem::System& system,
        bool restart
    );


    // Member Functions

        const volScalarField& voidFraction() const { return eps_; }

        //- The wall-clock seconds of the parts of the gas steps so far:
        //- (name, seconds) for locate, voidFraction, drag, gasSolve,
        //- particleForces
        std::vector<std::pair<std::string, scalar>> wallTimes() const
        {
            return
            {
                {"locate", wallLocate_},
                {"voidFraction", wallVoidFraction_},
                {"drag", wallDrag_},
                {"gasSolve", wallSolve_},
                {"particleForces", wallForces_}
            };
        }

        //- The .vtp arrays "drag" and "pressureGradientForce" of the
        //- particles present (zero for a particle the gas has not seen)
        std::vector<dem::VtpVectorArray> vtpArrays(const dem::System& system);

        //- One gas step (the run time already advanced): void fraction and
        //- drag from the particles, the gas solved, the particles' fluid
        //- forces set (held over the following DEM steps). Parallel:
        //- owners[i], the rank that advances particle i of the view in the
        //- next DEM steps, the only one whose view needs its force set
        //- (null: every rank's, as when the DEM is replicated)
        void evolve
        (
            dem::System& system,
            const std::vector<int>* owners = nullptr
        );

        //- From now on, the .vtp arrays of this rank's forces only (no
        //- gather to the master: the path of an error that may stop one
        //- rank alone)
        void outputLocally() { outputLocally_ = true; }

        //- Parallel: the mean bytes sent per gas step in the coupling's
        //- messages by this rank (0 serially)
        scalar couplingBytesPerStep() const
        {
            return couplingSteps_ > 0 ? couplingBytes_/couplingSteps_ : 0;
        }
};


} // End namespace Foam

#endif

// ************************************************************************* //

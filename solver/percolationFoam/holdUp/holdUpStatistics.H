/*---------------------------------------------------------------------------*\
Class
    Foam::holdUpStatistics

Description
    The continuous feed and its hold-up (constant/demProperties feed { ... }
    and holdUp { ... }).

    Feed: before each outer step, the particles of the feed due by the
    step's end (dem::feedCount: floor(rate (t - from)), a function of the
    time alone) are inserted in the feed region without overlap
    (dem::System::insertRandom, a seed of their own each step), at rest or
    at the feed's velocity. A feed that cannot place its particles stops the
    run with the DEM's message (the region is full).

    Hold-up: every interval, postProcessing/holdUp/<t0>/holdUp.dat, one row:
    time; fed (the feed's particles so far); the group's particles present,
    in the bed (zBottom <= z <= zTop), at rest there (speed below
    staticSpeed: the static hold-up), moving there (the dynamic hold-up),
    above and below the bed, exited (the exit plane); balance = (present at
    the start + fed) - (present + exited), zero when no particle is lost or
    made; the masses in the bed, at rest and moving (kg), the same per
    cubic metre of bed (kg/m3; with holdUp.column, a cylinder wall: pi R^2
    (zTop - zBottom); else nan); the feed and outflow rates over the last
    window (least-squares slopes of fed and exited, 1/s) and steady (1 when
    they agree within tolerance: dem::steadyState). The log says when the
    run first becomes steady. A restart continues the series (rows after
    the restart time dropped); its steady-state window starts again at the
    restart.

    With it, in the same folder (bins and planes: holdUp.heightBins,
    radialBins, fluxPlanes; demProperties.example):
    - heightProfile.dat and radialProfile.dat, every interval a block of
      one row a bin (slabs of the bed over the column's section; annuli
      of the column over the bed's height), an empty line after each
      block: the particles at rest and moving by the bin of their centre,
      their masses, the same per m3 of bin, the bed's void fraction in the
      bin (from the spheres of holdUp.packing: dem::sphereVolumeInBins)
      and the fractions of that void the particles at rest and moving fill
      (their own volume over the void's); nan where the column or the
      packing is not given. The slabs add up to inBed of holdUp.dat, as do
      the annuli in a column of that radius;
    - planeFlux.dat, every interval: per plane the crossings down and up
      since the last row, their masses and the net downward mass flux per
      m2 of column section (nan without column), from the heights of the
      particles by id after every outer step (dem::PlaneCrossings: the net
      crossings exact, a particle crossing a plane more than once within
      one outer step counted by its net crossing);
    - fed.dat (each particle fed: the time, the DEM clock at the start of
      the outer step that fed it, and its id), residenceByParticle.dat
      (each particle of the feed that left: id, fed at, exited at,
      residence time) and residence.dat, every interval: the distribution
      of the residence times so far (count, mean, standard deviation, the
      extremes and holdUp.residenceQuantiles). A restart reads the feed
      times back from fed.dat (the rows before the restart time: those
      fed at it follow its checkpoint) and the exits from the checkpoint,
      so that it gives the statistics of the uninterrupted run. The rows
      of planeFlux.dat after a restart count from the restart: the same
      as the uninterrupted run's when the restart time is a time of a row
      (writeInterval a multiple of interval).

SourceFiles
    holdUpStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef holdUpStatistics_H
#define holdUpStatistics_H

#include "demProperties.H"

#include "demLib/HoldUpProfile.hpp"
#include "demLib/PlaneFlux.hpp"

#include "OFstream.H"
#include "Time.H"
#include "autoPtr.H"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace dem
{
class System;
}

namespace Foam
{

class holdUpStatistics
{
    // Private data

        const Time& runTime_;
        const demFeedParams feed_;
        const demHoldUpParams params_;

        //- The group of the hold-up (-1: no holdUp dictionary)
        int group_;

        //- The feed's particles due by the last feed (dem::feedCount)
        long fedDue_;

        //- The group's particles present + exited - fed at the start
        long initial_;

        //- The bed's volume, m3 (0: not known)
        scalar bedVolume_;

        //- Outer steps since the last sample
        label stepsSinceSample_;

        //- This run's rows, for the steady state
        std::vector<double> times_;
        std::vector<double> fedSeries_;
        std::vector<double> outSeries_;
        bool steadyReported_;

        autoPtr<OFstream> file_;

        //- The profiles' bins (radius 0: no column)
        dem::HoldUpBins bins_;

        //- The bed's group (-1: none given), its volume by bin when frozen
        int packingGroup_;
        bool packingFrozen_;
        dem::BinVolumes packingVolume_;

        //- The column's section, m2 (0: not known)
        scalar section_;

        //- The crossings of the flux planes since the last row
        dem::PlaneCrossings crossings_;
        scalar lastRowTime_;

        //- System::exits() already counted
        std::size_t exitsSeen_;

        //- The feed time by id of the group's particles fed (the writing
        //- process)
        std::unordered_map<std::int64_t, double> fedAt_;

        autoPtr<OFstream> heightFile_;
        autoPtr<OFstream> radialFile_;
        autoPtr<OFstream> fluxFile_;
        autoPtr<OFstream> fedFile_;
        autoPtr<OFstream> passedFile_;
        autoPtr<OFstream> residenceFile_;


    // Private Member Functions

        void writeSample(const dem::System& system);

        //- Open the files of the profiles, fluxes and residence times
        void openProfileFiles(bool restart);

        //- Read the feed times of fed.dat back (restart)
        void readFeedTimes(const fileName& path);

        //- The crossings and exits of the last outer step
        void trackExits(const dem::System& system);

        void writeProfiles(const dem::System& system);
        void writeFluxes();
        void writeResidence(const dem::System& system);


public:

    //- Set up at the release or on a restart (the feed's count follows
    //- from the start time)
    holdUpStatistics
    (
        const Time& runTime,
        const demProperties& dict,
        const dem::System& system,
        bool restart
    );


    // Member Functions

        //- Insert the feed's particles due by the end of the current outer
        //- step (the run time already advanced); returns how many
        long feed(dem::System& system);

        //- After an outer step: a row every interval
        void sample(const dem::System& system);

        //- At the end of the run, a last row unless just written
        void sampleFinal(const dem::System& system);
};


} // End namespace Foam

#endif

// ************************************************************************* //

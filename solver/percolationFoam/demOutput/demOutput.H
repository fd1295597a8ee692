/*---------------------------------------------------------------------------*\
Class
    Foam::demOutput

Description
    Output of the DEM side, OpenFOAM conventions:
    - particles for ParaView: VTK/particles_<timeIndex>.vtp per write time
      and the series VTK/particles.pvd (kept across restarts);
    - the full DEM state (contact history included) in <time>/dem/state.bin
      at each write time, read back on restart;
    - exit events in postProcessing/exits/<startTime>/exits.dat
      (id group time x y z vx vy vz, '#' header, gnuplot-ready).

    Parallel runs (-parallel): the DEM is the same on every rank, and the
    master alone writes, into the case itself (VTK/, postProcessing/,
    <time>/dem/state.bin beside the time folders that reconstructPar
    fills), not into processor<N>/: the outputs are those of a serial run.

    Times are run times: the DEM clock is set to the start time once the
    particles are prepared (insertion, settling, trimming), so that the
    release is at the start time.

    A postProcessing series (exits, percolation statistics) lives in one
    folder, postProcessing/<name>/<t0>/ with t0 the start time of the run
    that began it; a restart continues it there, keeping the rows up to the
    restart time (OpenFOAM's function objects would open a new folder per
    restart; one folder keeps the series whole for the post-processing).

SourceFiles
    demOutput.C

\*---------------------------------------------------------------------------*/

#ifndef demOutput_H
#define demOutput_H

#include "demLib/VtkWriter.hpp"

#include "OFstream.H"
#include "Pstream.H"
#include "Time.H"
#include "autoPtr.H"

#include <functional>
#include <string>
#include <vector>

namespace dem
{
class System;
}

namespace Foam
{

class demOutput
{
    // Private data

        const Time& runTime_;

        //- Folder of the .vtp files and the .pvd series
        const fileName vtkDir_;

        dem::PvdSeries pvd_;

        //- Extra .vtp arrays (empty: none)
        std::function
        <
            std::vector<dem::VtpVectorArray>(const dem::System&)
        > extraArrays_;

        //- Exit events file; null when no exit plane is enabled
        autoPtr<OFstream> exitsFile_;

        //- Number of System::exits() already written
        std::size_t exitsWritten_;


    // Private Member Functions

        //- Read the entries of an existing .pvd up to the start time
        void restorePvd();


public:

    // Static Member Functions

        //- The case folder of the DEM outputs: the case itself, in a
        //- parallel run too (whose Time::path() is processor<N>)
        static fileName casePath(const Time& runTime)
        {
            return runTime.globalPath();
        }

        //- Whether this process writes the DEM outputs: the master (every
        //- rank holds the same DEM state)
        static bool writes()
        {
            return Pstream::master();
        }

        //- The folder of series name: postProcessing/<name>/<startTime>, or
        //- on restart the latest existing postProcessing/<name>/<t0> with
        //- t0 <= the start time
        static fileName seriesDir
        (
            const Time& runTime,
            const word& name,
            bool restart
        );

        //- A series file ready for new rows: on restart its '#' lines and
        //- the rows whose time (column timeColumn, from 0) is not after
        //- the start time are kept (before: the rows whose time is before
        //- it, for events at the start of a step, which follow the
        //- checkpoint of that time), with the empty lines after a kept row
        //- (the blocks of a profile), else header (lines without the '#')
        //- is written. Null on the processes that do not write (writes())
        static autoPtr<OFstream> openSeries
        (
            const fileName& path,
            const Time& runTime,
            bool restart,
            label timeColumn,
            const std::vector<std::string>& header,
            bool before = false
        );


    //- Set up; on restart keep the .pvd entries up to the start time and
    //- skip the exit events already in the checkpoint
    demOutput(const Time& runTime, const dem::System& system, bool restart);


    // Member Functions

        //- The checkpoint of the current time:
        //- <case>/<time>/dem/state.bin
        static fileName checkpointPath(const Time& runTime);

        //- The checkpoint of time folder timeName
        static fileName checkpointPath
        (
            const Time& runTime,
            const word& timeName
        );

        //- Extra point-data arrays of the .vtp (the gas drag of each
        //  particle in the coupled mode), called at each .vtp write
        void setExtraArrays
        (
            std::function
            <
                std::vector<dem::VtpVectorArray>(const dem::System&)
            > extra
        )
        {
            extraArrays_ = std::move(extra);
        }

        //- Particles at the current time: .vtp, added to the .pvd
        //  (refreshes the contact forces of frozen particles first)
        void writeParticles(dem::System& system);

        //- Full DEM state at the current time (checkpointPath)
        void writeCheckpoint(const dem::System& system) const;

        //- Both, at a write time
        void write(dem::System& system);

        //- Append the exit events since the last call
        void writeExits(const dem::System& system);
};


} // End namespace Foam

#endif

// ************************************************************************* //

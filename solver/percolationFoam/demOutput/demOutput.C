/*---------------------------------------------------------------------------*\
    demOutput: particles (.vtp/.pvd), checkpoints and exit events
\*---------------------------------------------------------------------------*/

#include "demOutput.H"

#include "demProperties.H"

#include "demLib/AtomicFile.hpp"
#include "demLib/Error.hpp"
#include "demLib/System.hpp"

#include "OSspecific.H"

#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demOutput::restorePvd()
{
    const fileName pvdPath(vtkDir_/"particles.pvd");
    std::ifstream in(pvdPath);
    if (!in)
    {
        return;
    }

    // Entries written before this run's start time are kept
    const scalar tStart = runTime_.startTime().value();
    const scalar tol = 1e-9*max(runTime_.deltaTValue(), SMALL);

    const std::regex timeAttr("timestep=\"([^\"]*)\"");
    const std::regex fileAttr("file=\"([^\"]*)\"");
    std::string line;
    label kept = 0;
    while (std::getline(in, line))
    {
        std::smatch t;
        std::smatch f;
        if
        (
            std::regex_search(line, t, timeAttr)
         && std::regex_search(line, f, fileAttr)
        )
        {
            const scalar time = std::stod(t[1].str());
            if (time <= tStart + tol)
            {
                pvd_.add(time, f[1].str());
                ++kept;
            }
        }
    }
    Info<< "DEM output: kept " << kept << " entries of " << pvdPath
        << " up to time " << tStart << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demOutput::demOutput
(
    const Time& runTime,
    const dem::System& system,
    bool restart
)
:
    runTime_(runTime),
    vtkDir_(casePath(runTime)/"VTK"),
    pvd_(vtkDir_/"particles.pvd"),
    exitsFile_(nullptr),
    exitsWritten_(system.exits().size())
{
    if (writes())
    {
        mkDir(vtkDir_);
    }
    if (restart && writes())
    {
        restorePvd();
    }

    const dem::ExitParams& exit = system.exitParams();
    if (exit.enabled)
    {
        std::string groups;
        for (const std::string& g : exit.groups)
        {
            groups += (groups.empty() ? "" : " ") + g;
        }
        std::ostringstream where;
        where.precision(12);
        where
            << "Particles whose centre crossed the exit plane, point ("
            << exit.point.x() << ' ' << exit.point.y() << ' '
            << exit.point.z() << "), normal (" << exit.normal.x() << ' '
            << exit.normal.y() << ' ' << exit.normal.z() << "), groups ("
            << (groups.empty() ? std::string("all") : groups) << ")";
        exitsFile_ =
            openSeries
            (
                seriesDir(runTime, "exits", restart)/"exits.dat",
                runTime,
                restart,
                2,
                {
                    where.str(),
                    "time: run time (s); the release of the particles"
                    " prepared by the insertion stages is at the start time",
                    "id group time[s] x[m] y[m] z[m] vx[m/s] vy[m/s] vz[m/s]"
                }
            );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::demOutput::seriesDir
(
    const Time& runTime,
    const word& name,
    bool restart
)
{
    const fileName top(casePath(runTime)/"postProcessing"/name);
    const scalar tStart = runTime.startTime().value();
    word folder(runTime.timeName(tStart));
    if (restart)
    {
        const scalar tol = 1e-9*max(runTime.deltaTValue(), SMALL);
        scalar best = -GREAT;
        for (const fileName& dir : readDir(top, fileName::DIRECTORY))
        {
            scalar t0;
            if (readScalar(dir, t0) && t0 <= tStart + tol && t0 > best)
            {
                best = t0;
                folder = dir;
            }
        }
    }
    if (writes())
    {
        mkDir(top/folder);
    }
    return top/folder;
}


Foam::autoPtr<Foam::OFstream> Foam::demOutput::openSeries
(
    const fileName& path,
    const Time& runTime,
    bool restart,
    label timeColumn,
    const std::vector<std::string>& header,
    bool before
)
{
    if (!writes())
    {
        return nullptr;
    }

    // Lines kept from an existing file (restart): '#' lines, the rows up to
    // the start time (before: the rows before it) and the empty lines that
    // follow a kept row (the ends of blocks)
    std::vector<std::string> kept;
    label dropped = 0;
    if (restart)
    {
        std::ifstream in(path);
        std::string text
        (
            (std::istreambuf_iterator<char>(in)),
            std::istreambuf_iterator<char>()
        );
        // A last line without its newline was cut short (a kill while the
        // row was written): dropped
        if (!text.empty() && text.back() != '\n')
        {
            text.erase(text.find_last_of('\n') == std::string::npos ? 0 : text.find_last_of('\n') + 1);
            ++dropped;
        }
        std::istringstream lines(text);
        const scalar tStart = runTime.startTime().value();
        const scalar tol = 1e-9*max(runTime.deltaTValue(), SMALL);
        std::string line;
        bool rowKept = true;
        while (std::getline(lines, line))
        {
            std::istringstream ss(line);
            std::string col;
            for (label i = 0; i <= timeColumn && (ss >> col); ++i)
            {}
            if ((line.empty() && rowKept) || (!line.empty() && line[0] == '#'))
            {
                kept.push_back(line);
                continue;
            }
            double t = 0;
            std::istringstream ts(col);
            rowKept =
                !line.empty() && bool(ts >> t)
             && (before ? t < tStart - tol : t <= tStart + tol);
            if (rowKept)
            {
                kept.push_back(line);
            }
            else if (!line.empty())
            {
                ++dropped;
            }
        }
    }

    // The kept lines (or the header) replace the file crash-safe, then the
    // rows are appended to it
    std::string start;
    const bool continued = !kept.empty();
    if (!continued)
    {
        for (const std::string& line : header)
        {
            start += "# " + line + "\n";
        }
    }
    else
    {
        for (const std::string& line : kept)
        {
            start += line + "\n";
        }
    }
    try
    {
        dem::writeFileAtomically(path, start);
    }
    catch (const dem::IoError& err)
    {
        FatalErrorInFunction
            << err.what() << exit(FatalError);
    }
    autoPtr<OFstream> osPtr
    (
        new OFstream
        (
            path,
            IOstream::ASCII,
            IOstream::currentVersion,
            IOstream::UNCOMPRESSED,
            true
        )
    );
    OFstream& os = osPtr();
    os.precision(12);
    if (continued)
    {
        Info<< "DEM output: continuing " << path << " (kept "
            << label(kept.size()) << " lines, dropped " << dropped
            << " rows after the start time)" << endl;
    }
    return osPtr;
}


Foam::fileName Foam::demOutput::checkpointPath(const Time& runTime)
{
    return checkpointPath(runTime, runTime.timeName());
}


Foam::fileName Foam::demOutput::checkpointPath
(
    const Time& runTime,
    const word& timeName
)
{
    return casePath(runTime)/timeName/"dem"/"state.bin";
}


void Foam::demOutput::writeParticles(dem::System& system)
{
    // On every rank (it sets state the DEM step reads, and extraArrays_ may
    // be collective)
    system.refreshFrozenContactForces();
    const word vtpName
    (
        "particles_" + Foam::name(runTime_.timeIndex()) + ".vtp"
    );
    std::vector<dem::VtpVectorArray> extra;
    if (extraArrays_)
    {
        extra = extraArrays_(system);
    }
    if (!writes())
    {
        return;
    }
    if (extraArrays_)
    {
        dem::writeVtp(vtkDir_/vtpName, system, extra);
    }
    else
    {
        dem::writeVtp(vtkDir_/vtpName, system);
    }
    pvd_.truncateAfter(runTime_.value());
    pvd_.add(runTime_.value(), vtpName);
    Info<< "DEM output: VTK/" << vtpName << endl;
}


void Foam::demOutput::writeCheckpoint(const dem::System& system) const
{
    if (!writes())
    {
        return;
    }
    const fileName checkpoint(checkpointPath(runTime_));
    mkDir(checkpoint.path());
    system.writeCheckpoint(checkpoint);
    Info<< "DEM output: "
        << (runTime_.timeName()/"dem"/"state.bin").c_str() << endl;
}


void Foam::demOutput::write(dem::System& system)
{
    writeParticles(system);
    writeCheckpoint(system);
}


void Foam::demOutput::writeExits(const dem::System& system)
{
    const std::vector<dem::ExitEvent>& events = system.exits();
    if (!exitsFile_.valid() || events.size() <= exitsWritten_)
    {
        exitsWritten_ = std::min(exitsWritten_, events.size());
        return;
    }

    OFstream& os = exitsFile_();
    for (std::size_t i = exitsWritten_; i < events.size(); ++i)
    {
        const dem::ExitEvent& e = events[i];
        os  << label(e.id) << ' '
            << system.groups()[e.group].name.c_str() << ' '
            << e.time << ' '
            << e.position.x() << ' ' << e.position.y() << ' '
            << e.position.z() << ' '
            << e.velocity.x() << ' ' << e.velocity.y() << ' '
            << e.velocity.z() << nl;
    }
    os.flush();
    exitsWritten_ = events.size();
}


// ************************************************************************* //

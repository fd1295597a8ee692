/*---------------------------------------------------------------------------*\
    holdUpStatistics: the continuous feed and the hold-up series
\*---------------------------------------------------------------------------*/

#include "holdUpStatistics.H"
#include "demOutput.H"

#include "demLib/HoldUp.hpp"
#include "demLib/ResidenceTime.hpp"
#include "demLib/System.hpp"

#include "mathematicalConstants.H"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::holdUpStatistics::writeSample(const dem::System& system)
{
    const dem::HoldUpSample s =
        dem::sampleHoldUp
        (
            system.particles(),
            system.exits(),
            group_,
            params_.zBottom,
            params_.zTop,
            params_.staticSpeed
        );
    const scalar t = runTime_.value();
    const long fed = feed_.enabled ? fedDue_ : 0;
    const long balance = (initial_ + fed) - (s.present + s.exited);

    times_.push_back(t);
    fedSeries_.push_back(double(fed));
    outSeries_.push_back(double(s.exited));
    dem::SteadyState steady;
    if (params_.window > 0)
    {
        steady =
            dem::steadyState
            (
                times_,
                fedSeries_,
                outSeries_,
                params_.window,
                params_.tolerance
            );
        if (steady.steady && !steadyReported_)
        {
            steadyReported_ = true;
            Info<< "Hold-up: steady at time " << t << " s: over the last "
                << params_.window << " s, fed " << steady.feedRate
                << " /s, out " << steady.outRate << " /s (within "
                << params_.tolerance << "); in the bed " << label(s.inBed)
                << " (at rest " << label(s.staticInBed) << ")" << endl;
        }
    }

    if (balance != 0)
    {
        WarningInFunction
            << "Hold-up of group " << params_.group << " at time " << t
            << ": particles present + exited differ from those at the start"
            << " + fed by " << label(balance) << endl;
    }

    if (!file_.valid())
    {
        return;     // not the writing process (parallel)
    }
    const scalar nan = std::numeric_limits<scalar>::quiet_NaN();
    const scalar V = bedVolume_;
    OFstream& os = file_();
    os  << t << ' ' << label(fed) << ' ' << label(s.present) << ' '
        << label(s.inBed) << ' ' << label(s.staticInBed) << ' '
        << label(s.dynamicInBed) << ' ' << label(s.above) << ' '
        << label(s.below) << ' ' << label(s.exited) << ' '
        << label(balance) << ' '
        << s.massInBed << ' ' << s.massStatic << ' ' << s.massDynamic << ' '
        << (V > 0 ? s.massStatic/V : nan) << ' '
        << (V > 0 ? s.massDynamic/V : nan) << ' '
        << (params_.window > 0 ? steady.feedRate : nan) << ' '
        << (params_.window > 0 ? steady.outRate : nan) << ' '
        << (steady.steady ? 1 : 0) << nl;
    os.flush();

    writeProfiles(system);
    writeFluxes();
    writeResidence(system);
}


void Foam::holdUpStatistics::openProfileFiles(bool restart)
{
    const fileName dir(demOutput::seriesDir(runTime_, "holdUp", restart));
    const std::string group(params_.group);
    // A number for the headers, to 10 digits
    auto num = [](scalar v)
    {
        std::ostringstream os;
        os.precision(10);
        os << v;
        return os.str();
    };
    const std::string binColumns =
        " atRest moving massAtRest[kg] massMoving[kg] holdUpAtRest[kg/m3]"
        " holdUpMoving[kg/m3] voidFraction atRestOfVoid movingOfVoid";
    const std::string perBin =
        "per m3 of bin: nan without holdUp.column; voidFraction: the bed's"
        " void in the bin, 1 - (the spheres of holdUp.packing in it)/(its"
        " volume), nan without packing; atRestOfVoid, movingOfVoid: the"
        " particles' own volume over the bin's void";
    heightFile_ =
        demOutput::openSeries
        (
            dir/"heightProfile.dat",
            runTime_,
            restart,
            0,
            {
                "Hold-up profile of group " + group + " along the height: "
                + std::to_string(bins_.heightBins) + " slabs of "
                + num(bins_.binHeight()) + " m from z = "
                + num(bins_.zBottom) + " m, each over the column's"
                " section; at rest below "
                + num(params_.staticSpeed) + " m/s; a block of"
                " rows every interval, an empty line after each",
                perBin,
                "time[s] bin zLow[m] zHigh[m]" + binColumns
            }
        );
    if (bins_.radialBins > 0)
    {
        radialFile_ =
            demOutput::openSeries
            (
                dir/"radialProfile.dat",
                runTime_,
                restart,
                0,
                {
                    "Hold-up profile of group " + group + " along the"
                    " radius: " + std::to_string(bins_.radialBins)
                    + " annuli of " + num(bins_.binWidth())
                    + " m about the axis of " + std::string(params_.column)
                    + " at (" + num(bins_.axisX) + ", "
                    + num(bins_.axisY) + "), each over the bed "
                    + num(bins_.zBottom) + " <= z <= "
                    + num(bins_.zTop) + " m; a block of rows every"
                    " interval, an empty line after each",
                    perBin,
                    "time[s] bin rLow[m] rHigh[m]" + binColumns
                }
            );
    }

    std::string planes;
    std::string fluxColumns;
    for (std::size_t k = 0; k < params_.fluxPlanes.size(); ++k)
    {
        const std::string n(std::to_string(k + 1));
        planes += (k ? ", " : "") + num(params_.fluxPlanes[k]);
        fluxColumns +=
            " down" + n + " up" + n + " massDown" + n + "[kg] massUp" + n
          + "[kg] flux" + n + "[kg/(m2 s)]";
    }
    fluxFile_ =
        demOutput::openSeries
        (
            dir/"planeFlux.dat",
            runTime_,
            restart,
            0,
            {
                "Particles of group " + group + " crossing the planes z = "
                + planes + " m (1, 2, ...) since the row before (interval:"
                " the time since it); a particle above (z >= the plane's"
                " height) after one outer step and below after the next has"
                " crossed down, the other way up; the exited at the height"
                " of their exit",
                "flux: (massDown - massUp)/(section x interval), the net"
                " downward mass flux per m2 of column section (nan without"
                " holdUp.column)",
                "time[s] interval[s]" + fluxColumns
            }
        );

    fedFile_ =
        demOutput::openSeries
        (
            dir/"fed.dat",
            runTime_,
            restart,
            0,
            {
                "Particles of group " + group + " fed: the time (the DEM"
                " clock at the start of the outer step that fed them) and"
                " their id",
                "fedAt[s] id"
            },
            true
        );
    if (restart && fedFile_.valid())
    {
        readFeedTimes(dir/"fed.dat");
    }
    passedFile_ =
        demOutput::openSeries
        (
            dir/"residenceByParticle.dat",
            runTime_,
            restart,
            2,
            {
                "Particles of group " + group + " fed and exited: their id,"
                " the time each was fed and the time it crossed the exit"
                " plane, and the residence time between",
                "id fedAt[s] exitedAt[s] residence[s]"
            }
        );
    std::string quantiles;
    for (const scalar q : params_.residenceQuantiles)
    {
        quantiles += " q" + num(100*q) + "[s]";
    }
    residenceFile_ =
        demOutput::openSeries
        (
            dir/"residence.dat",
            runTime_,
            restart,
            0,
            {
                "Residence times of the particles of group " + group
                + " fed and exited so far (residenceByParticle.dat): their"
                " count, mean, sample standard deviation, extremes and"
                " quantiles (q10: 10 %, linear between order statistics);"
                " unknown: exits without a feed time (present before the"
                " feed); nan: none yet",
                "time[s] passed unknown mean[s] standardDeviation[s] min[s]"
                + quantiles + " max[s]"
            }
        );
    for (autoPtr<OFstream>* f :
        {
            &heightFile_, &radialFile_, &fluxFile_, &fedFile_, &passedFile_,
            &residenceFile_
        })
    {
        if (f->valid())
        {
            (*f)().precision(10);
        }
    }
}


void Foam::holdUpStatistics::readFeedTimes(const fileName& path)
{
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#')
        {
            continue;
        }
        std::istringstream row(line);
        double t = 0;
        long long id = -1;
        if (row >> t >> id)
        {
            fedAt_[std::int64_t(id)] = t;
        }
    }
    Info<< "Hold-up: " << label(fedAt_.size()) << " feed times read back"
        << " from " << path << endl;
}


void Foam::holdUpStatistics::trackExits(const dem::System& system)
{
    const std::vector<dem::ExitEvent>& exits = system.exits();
    crossings_.update(system.particles(), group_, exits, exitsSeen_);
    if (passedFile_.valid())
    {
        OFstream& os = passedFile_();
        for (std::size_t e = exitsSeen_; e < exits.size(); ++e)
        {
            const auto fed = fedAt_.find(exits[e].id);
            if (exits[e].group == group_ && fed != fedAt_.end())
            {
                os  << label(exits[e].id) << ' ' << fed->second << ' '
                    << exits[e].time << ' ' << exits[e].time - fed->second
                    << nl;
            }
        }
        os.flush();
    }
    exitsSeen_ = exits.size();
}


void Foam::holdUpStatistics::writeProfiles(const dem::System& system)
{
    if (!heightFile_.valid())
    {
        return;
    }
    const dem::HoldUpProfile prof =
        dem::sampleHoldUpProfile
        (
            system.particles(),
            group_,
            bins_,
            params_.staticSpeed
        );
    if (packingGroup_ >= 0 && !packingFrozen_)
    {
        packingVolume_ =
            dem::sphereVolumeInBins(system.particles(), packingGroup_, bins_);
    }
    const scalar nan = std::numeric_limits<scalar>::quiet_NaN();
    const scalar t = runTime_.value();
    auto rows =
        [&]
        (
            OFstream& os,
            const std::vector<dem::HoldUpBin>& bin,
            const std::vector<double>& solid,
            scalar lowest,
            scalar width,
            const std::vector<scalar>& volume
        )
    {
        for (std::size_t k = 0; k < bin.size(); ++k)
        {
            const dem::HoldUpBin& b = bin[k];
            // no comparison with a nan (FOAM_SIGFPE traps it)
            const scalar V = volume[k];
            const bool known = V > 0 && solid.size() > k;
            const scalar eps = known ? 1 - solid[k]/V : nan;
            const scalar voidV = known ? V*eps : 0;
            os  << t << ' ' << label(k) << ' ' << lowest + k*width << ' '
                << lowest + (k + 1)*width << ' ' << label(b.atRest) << ' '
                << label(b.moving) << ' ' << b.massAtRest << ' '
                << b.massMoving << ' '
                << (V > 0 ? b.massAtRest/V : nan) << ' '
                << (V > 0 ? b.massMoving/V : nan) << ' ' << eps << ' '
                << (voidV > 0 ? b.volumeAtRest/voidV : nan) << ' '
                << (voidV > 0 ? b.volumeMoving/voidV : nan) << nl;
        }
        os  << nl;
        os.flush();
    };
    rows
    (
        heightFile_(),
        prof.height,
        packingVolume_.height,
        bins_.zBottom,
        bins_.binHeight(),
        std::vector<scalar>(prof.height.size(), bins_.heightBinVolume())
    );
    if (radialFile_.valid())
    {
        std::vector<scalar> volume(prof.radial.size());
        for (std::size_t k = 0; k < volume.size(); ++k)
        {
            volume[k] = bins_.radialBinVolume(int(k));
        }
        rows
        (
            radialFile_(),
            prof.radial,
            packingVolume_.radial,
            0,
            bins_.binWidth(),
            volume
        );
    }
}


void Foam::holdUpStatistics::writeFluxes()
{
    const scalar t = runTime_.value();
    const scalar dt = t - lastRowTime_;
    if (fluxFile_.valid() && dt > 0)
    {
        const scalar nan = std::numeric_limits<scalar>::quiet_NaN();
        OFstream& os = fluxFile_();
        os  << t << ' ' << dt;
        for (const dem::PlaneCrossings::Plane& pl : crossings_.planes())
        {
            os  << ' ' << label(pl.down) << ' ' << label(pl.up) << ' '
                << pl.massDown << ' ' << pl.massUp << ' '
                << (section_ > 0 ? pl.netMassDown()/(section_*dt) : nan);
        }
        os  << nl;
        os.flush();
    }
    crossings_.clearCounts();
    lastRowTime_ = t;
}


void Foam::holdUpStatistics::writeResidence(const dem::System& system)
{
    if (!residenceFile_.valid())
    {
        return;
    }
    long unknown = 0;
    const dem::ResidenceStatistics r =
        dem::residenceStatistics
        (
            dem::residenceTimes(system.exits(), group_, fedAt_, unknown),
            params_.residenceQuantiles
        );
    OFstream& os = residenceFile_();
    os  << runTime_.value() << ' ' << label(r.count) << ' ' << label(unknown)
        << ' ' << r.mean << ' ' << r.standardDeviation << ' ' << r.min;
    for (const double q : r.quantiles)
    {
        os  << ' ' << q;
    }
    os  << ' ' << r.max << nl;
    os.flush();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::holdUpStatistics::holdUpStatistics
(
    const Time& runTime,
    const demProperties& dict,
    const dem::System& system,
    bool restart
)
:
    runTime_(runTime),
    feed_(dict.feed()),
    params_(dict.holdUp()),
    group_(params_.enabled ? system.groupIndex(params_.group) : -1),
    fedDue_
    (
        feed_.enabled
      ? dem::feedCount(feed_.rate, feed_.from, feed_.until, runTime.value())
      : 0
    ),
    initial_(0),
    bedVolume_(0),
    stepsSinceSample_(0),
    steadyReported_(false),
    packingGroup_
    (
        params_.packing.empty() ? -1 : system.groupIndex(params_.packing)
    ),
    packingFrozen_(false),
    section_(0),
    crossings_(params_.fluxPlanes),
    lastRowTime_(runTime.value()),
    exitsSeen_(system.exits().size())
{
    if (feed_.enabled)
    {
        Info<< "Feed: group " << feed_.insertion.group.c_str() << ", "
            << feed_.rate << " particles/s from " << feed_.from << " s";
        if (feed_.until < GREAT)
        {
            Info<< " until " << feed_.until << " s";
        }
        Info<< " (" << label(fedDue_) << " due by the start time "
            << runTime.value() << " s)" << endl;
    }
    if (!params_.enabled)
    {
        return;
    }

    // The particles of the group at the start that the feed did not bring
    {
        const dem::HoldUpSample s =
            dem::sampleHoldUp
            (
                system.particles(),
                system.exits(),
                group_,
                params_.zBottom,
                params_.zTop,
                params_.staticSpeed
            );
        const long fed = feed_.enabled ? fedDue_ : 0;
        initial_ = s.present + s.exited - fed;
    }
    bins_.zBottom = params_.zBottom;
    bins_.zTop = params_.zTop;
    bins_.heightBins = params_.heightBins;
    for (const dem::WallParams& w : system.walls())
    {
        if (w.name == params_.column)
        {
            section_ = constant::mathematical::pi*w.radius*w.radius;
            bedVolume_ = section_*(params_.zTop - params_.zBottom);
            bins_.axisX = w.point.x();
            bins_.axisY = w.point.y();
            bins_.radius = w.radius;
            bins_.radialBins = params_.radialBins;
        }
    }
    crossings_.trackGroup(system.particles(), group_);
    if (packingGroup_ >= 0)
    {
        // A frozen bed's void by bin once
        const dem::Particles& p = system.particles();
        packingFrozen_ = true;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (p.group[i] == packingGroup_ && p.invMass[i] != 0)
            {
                packingFrozen_ = false;
            }
        }
        packingVolume_ = dem::sphereVolumeInBins(p, packingGroup_, bins_);
    }

    file_ =
        demOutput::openSeries
        (
            demOutput::seriesDir(runTime, "holdUp", restart)/"holdUp.dat",
            runTime,
            restart,
            0,
            {
                "Hold-up of group " + std::string(params_.group) + " in the"
                " bed " + std::to_string(params_.zBottom) + " <= z <= "
                + std::to_string(params_.zTop) + " m, at rest below "
                + std::to_string(params_.staticSpeed) + " m/s, every "
                + std::to_string(params_.interval) + " s",
                "balance = (present at the start + fed) - (present +"
                " exited): 0 when no particle is lost; per m3 of bed: nan"
                " without holdUp.column; rates over the last window "
                + std::to_string(params_.window) + " s (nan: no window)",
                "time[s] fed present inBed static dynamic above below exited"
                " balance massInBed[kg] massStatic[kg] massDynamic[kg]"
                " holdUpStatic[kg/m3] holdUpDynamic[kg/m3] feedRate[1/s]"
                " outRate[1/s] steady"
            }
        );
    if (file_.valid())
    {
        file_().precision(10);
    }
    openProfileFiles(restart);
    Info<< "Hold-up statistics of group " << params_.group << " every "
        << params_.interval << " s, bed " << params_.zBottom << " to "
        << params_.zTop << " m: "
        << demOutput::seriesDir(runTime, "holdUp", restart) << endl;
    if (!restart)
    {
        writeSample(system);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

long Foam::holdUpStatistics::feed(dem::System& system)
{
    if (!feed_.enabled)
    {
        return 0;
    }
    const long due =
        dem::feedCount(feed_.rate, feed_.from, feed_.until, runTime_.value());
    const long count = due - fedDue_;
    if (count <= 0)
    {
        return 0;
    }
    dem::InsertionParams ins(feed_.insertion);
    ins.count = count;
    // A seed of its own each outer step (the same on a restart)
    ins.seed =
        feed_.insertion.seed*6364136223846793005ULL
      + std::uint64_t(runTime_.timeIndex())*1442695040888963407ULL + 1;
    const double fedAt = system.time();
    const long inserted = system.insertRandom(ins);
    fedDue_ = due;

    // The new particles, the last ones: tracked through the planes from
    // where they are placed, their feed time kept for their residence
    const dem::Particles& p = system.particles();
    if (params_.enabled && group_ == system.groupIndex(ins.group))
    {
        const std::size_t first = p.size() - std::size_t(inserted);
        for (std::size_t i = first; i < p.size(); ++i)
        {
            crossings_.track(p.id[i], p.x[i].z(), p.mass[i]);
            if (fedFile_.valid())
            {
                fedAt_[p.id[i]] = fedAt;
                fedFile_() << fedAt << ' ' << label(p.id[i]) << nl;
            }
        }
        if (fedFile_.valid())
        {
            fedFile_().flush();
        }
    }
    return inserted;
}


void Foam::holdUpStatistics::sample(const dem::System& system)
{
    if (!params_.enabled)
    {
        return;
    }
    trackExits(system);
    if (++stepsSinceSample_ >= params_.stepsPerSample)
    {
        stepsSinceSample_ = 0;
        writeSample(system);
    }
}


void Foam::holdUpStatistics::sampleFinal(const dem::System& system)
{
    if (params_.enabled && stepsSinceSample_ != 0)
    {
        stepsSinceSample_ = 0;
        writeSample(system);
    }
    if (params_.enabled && residenceFile_.valid())
    {
        long unknown = 0;
        const dem::ResidenceStatistics r =
            dem::residenceStatistics
            (
                dem::residenceTimes(system.exits(), group_, fedAt_, unknown),
                params_.residenceQuantiles
            );
        Info<< "Hold-up: residence time of the " << label(r.count)
            << " particles fed and exited: mean " << r.mean << " s, standard"
            << " deviation " << r.standardDeviation << " s, quantiles";
        for (std::size_t k = 0; k < r.quantiles.size(); ++k)
        {
            Info<< ' ' << 100*params_.residenceQuantiles[k] << " %: "
                << r.quantiles[k] << " s";
        }
        Info<< endl;
    }
}


// ************************************************************************* //

/*---------------------------------------------------------------------------*\
    demProperties: the continuous feed (feed) and the hold-up statistics
    (holdUp)
\*---------------------------------------------------------------------------*/

#include "demProperties.H"
#include "checkedDict.H"

#include "demLib/System.hpp"

#include <cmath>

using namespace Foam::demPropertiesReader;

// * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

void Foam::demProperties::readFeed(const dictionary& dict)
{
    const checkedDict d(dict, "feed");
    d.checkKeywords
    (
        {
            "group", "rate", "region", "from", "until", "seed", "velocity",
            "maxAttemptsPerParticle"
        },
        "continuous feed"
    );
    demFeedParams& f = feed_;
    f.enabled = true;
    dem::InsertionParams& p = f.insertion;
    p.group = d.nameOf("group", groupNames(), "particle group");
    f.rate = d.positive("rate", "(particles per second)");
    d.require("rate", f.rate, std::isfinite(f.rate), "finite (1/s)");
    f.from = d.getOrDefault<scalar>("from", f.from);
    d.require("from", f.from, std::isfinite(f.from), "a time (s)");
    f.until = d.getOrDefault<scalar>("until", f.until);
    d.require("until", f.until, f.until > f.from, "a time after from (s)");

    // The region: a box or a vertical cylinder, as an insertion stage's
    readRegion(checkedDict(d.subDict("region")), "box", {}, "feed", p.region);

    const label seed = d.getOrDefault<label>("seed", label(p.seed));
    d.require("seed", seed, seed >= 0, ">= 0");
    p.seed = static_cast<std::uint64_t>(seed);
    p.velocity = d.vectorOrDefault("velocity", p.velocity);
    const label attempts =
        d.getOrDefault<label>
        (
            "maxAttemptsPerParticle",
            label(p.maxAttemptsPerParticle)
        );
    d.require("maxAttemptsPerParticle", attempts, attempts > 0, "> 0");
    p.maxAttemptsPerParticle = attempts;
}


void Foam::demProperties::readHoldUp
(
    const dictionary& dict,
    scalar outerDeltaT
)
{
    const checkedDict d(dict, "holdUp");
    d.checkKeywords
    (
        {
            "group", "zBottom", "zTop", "column", "staticSpeed", "interval",
            "window", "tolerance", "heightBins", "radialBins", "packing",
            "fluxPlanes", "residenceQuantiles"
        },
        "hold-up statistics"
    );
    demHoldUpParams& h = holdUp_;
    h.enabled = true;
    if (d.found("group") || !feed_.enabled)
    {
        h.group = d.nameOf("group", groupNames(), "particle group");
    }
    else
    {
        h.group = feed_.insertion.group;
    }
    h.zBottom = d.get<scalar>("zBottom");
    d.require("zBottom", h.zBottom, std::isfinite(h.zBottom), "a height (m)");
    h.zTop = d.get<scalar>("zTop");
    d.require("zTop", h.zTop, h.zTop > h.zBottom, "a height above zBottom (m)");
    h.staticSpeed =
        d.positiveOrDefault("staticSpeed", h.staticSpeed, "(m/s)");

    h.interval = d.positive("interval", "(s, a multiple of deltaT)");
    h.stepsPerSample = label(std::llround(h.interval/outerDeltaT));
    d.require
    (
        "interval",
        h.interval,
        h.stepsPerSample >= 1
     && mag(h.stepsPerSample*outerDeltaT - h.interval) <= 1e-6*outerDeltaT,
        "a multiple of deltaT = " + std::to_string(outerDeltaT)
      + " s of system/controlDict (s)"
    );
    h.window = d.nonNegativeOrDefault("window", h.window, "(s; 0: off)");
    h.tolerance =
        d.positiveOrDefault("tolerance", h.tolerance, "(relative)");

    if (d.found("column"))
    {
        wordList cylinders;
        for (const dem::WallParams& w : walls_)
        {
            if
            (
                w.type == dem::WallType::cylinder
             && w.axis.cross(dem::Vec3(0, 0, 1)).norm() < 1e-9
            )
            {
                cylinders.append(w.name);
            }
        }
        h.column = d.nameOf("column", cylinders, "vertical cylinder wall");
    }

    // The profiles: slabs over the bed, annuli over the column's radius
    h.heightBins = d.getOrDefault<label>("heightBins", h.heightBins);
    d.require
    (
        "heightBins",
        h.heightBins,
        h.heightBins >= 1 && h.heightBins <= 10000,
        "1 to 10000 slabs"
    );
    if (d.found("radialBins") || !h.column.empty())
    {
        h.radialBins = d.getOrDefault<label>("radialBins", h.radialBins);
        d.require
        (
            "radialBins",
            h.radialBins,
            h.radialBins >= 0 && h.radialBins <= 10000
         && (h.radialBins == 0 || !h.column.empty()),
            h.column.empty()
          ? std::string
            (
                "0 without holdUp.column (the annuli need the column's"
                " radius)"
            )
          : std::string("0 to 10000 annuli")
        );
    }
    else
    {
        h.radialBins = 0;
    }
    if (d.found("packing"))
    {
        wordList others;
        for (const word& g : groupNames())
        {
            if (g != h.group)
            {
                others.append(g);
            }
        }
        h.packing =
            d.nameOf
            (
                "packing",
                others,
                "particle group (the bed's, not holdUp.group)"
            );
    }

    // The planes of the fluxes: default the bed's top, middle and bottom
    const scalarList planes =
        d.getOrDefault<scalarList>
        (
            "fluxPlanes",
            scalarList({h.zTop, 0.5*(h.zBottom + h.zTop), h.zBottom})
        );
    d.require
    (
        "fluxPlanes",
        planes,
        planes.size() >= 1,
        "a list of at least one height (m)"
    );
    for (const scalar z : planes)
    {
        d.require
        (
            "fluxPlanes",
            planes,
            std::isfinite(z),
            "a list of finite heights (m)"
        );
        h.fluxPlanes.push_back(z);
    }

    const scalarList quantiles =
        d.getOrDefault<scalarList>
        (
            "residenceQuantiles",
            scalarList({0.1, 0.5, 0.9})
        );
    h.residenceQuantiles.clear();
    for (const scalar q : quantiles)
    {
        d.require
        (
            "residenceQuantiles",
            quantiles,
            q >= 0 && q <= 1,
            "a list of fractions between 0 and 1 (0.5: the median)"
        );
        h.residenceQuantiles.push_back(q);
    }
}


// ************************************************************************* //
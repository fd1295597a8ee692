/*---------------------------------------------------------------------------*\
    demProperties: simulation, materials and particle groups
\*---------------------------------------------------------------------------*/

#include "demProperties.H"
#include "checkedDict.H"

#include "demLib/System.hpp"

#include "OSspecific.H"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

using namespace Foam::demPropertiesReader;

// * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

void Foam::demProperties::readSimulation(const dictionary& dict)
{
    const checkedDict d(dict, "simulation");
    d.checkKeywords
    (
        {
            "gravity", "rollingModel", "timeStep", "rayleighFraction",
            "skinFraction", "domainMin", "domainMax", "maxOverlapFraction",
            "threads", "spatialSortFrom", "parallel", "parallelFrom"
        },
        "DEM simulation settings"
    );

    dem::SimulationParams& s = simulation_;

    s.gravity = d.vectorOrDefault("gravity", s.gravity);

    const wordList models(toWordList(dem::rollingModelNames()));
    const word model =
        d.getOrDefault<word>
        (
            "rollingModel",
            models[static_cast<label>(s.rollingModel)]
        );
    d.checkName("rollingModel", model, models, "rolling model");
    s.rollingModel = dem::rollingModelFromName(model, d.key("rollingModel"));

    s.timeStep =
        d.nonNegativeOrDefault
        (
            "timeStep",
            s.timeStep,
            "s (0: rayleighFraction x Rayleigh time)"
        );

    s.rayleighFraction =
        d.getOrDefault<scalar>("rayleighFraction", s.rayleighFraction);
    d.require
    (
        "rayleighFraction",
        s.rayleighFraction,
        s.rayleighFraction > 0 && s.rayleighFraction <= 1,
        "in (0, 1]"
    );

    s.skinFraction =
        d.positiveOrDefault
        (
            "skinFraction",
            s.skinFraction,
            "(fraction of the smallest mobile diameter)"
        );

    s.domainMin = d.vectorOrDefault("domainMin", s.domainMin);
    s.domainMax = d.vectorOrDefault("domainMax", s.domainMax);
    d.require
    (
        "domainMax",
        toFoam(s.domainMax),
        (s.domainMin.array() < s.domainMax.array()).all(),
        "every component > domainMin " + std::string("(m)")
    );

    s.maxOverlapFraction =
        d.getOrDefault<scalar>("maxOverlapFraction", s.maxOverlapFraction);
    d.require
    (
        "maxOverlapFraction",
        s.maxOverlapFraction,
        s.maxOverlapFraction > 0 && s.maxOverlapFraction <= 1,
        "in (0, 1] (fraction of the smaller radius)"
    );

    const label threads = d.getOrDefault<label>("threads", s.threads);
    d.require
    (
        "threads",
        threads,
        threads >= 0 && threads <= maxThreads,
        "0 to " + std::to_string(maxThreads) + " (0: one thread and the OpenMP"
        " maximum timed against each other during the run, the faster kept)"
    );
    s.threads = threads;

    const label sortFrom =
        d.getOrDefault<label>("spatialSortFrom", label(s.spatialSortFrom));
    d.require
    (
        "spatialSortFrom",
        sortFrom,
        sortFrom >= 0,
        ">= 0 (particles; 0: never sort)"
    );
    s.spatialSortFrom = long(sortFrom);

    parallel_ = d.getOrDefault<word>("parallel", "auto");
    d.checkName
    (
        "parallel",
        parallel_,
        wordList({"auto", "domains", "replicated"}),
        "DEM mode of a parallel run"
    );
    parallelFrom_ =
        d.getOrDefault<label>("parallelFrom", label(demParallelDomainsFrom));
    d.require
    (
        "parallelFrom",
        parallelFrom_,
        parallelFrom_ >= 1,
        ">= 1 (mobile particles per rank from which parallel auto divides"
        " the DEM)"
    );
}


void Foam::demProperties::readMaterials(const dictionary& dict)
{
    const checkedDict top(*this, "");
    const checkedDict all(dict, "materials");
    const wordList names(subDictNames(all, "material"));
    if (names.empty())
    {
        top.error(readerName, "materials")
            << "No material in materials { name { youngModulus ...; } }"
            << nl << exit(FatalIOError);
    }

    for (const word& name : names)
    {
        const checkedDict d(dict.subDict(name), all.key(name));
        d.checkKeywords
        (
            {
                "youngModulus", "poissonRatio", "density",
                "slidingFriction", "rollingFriction", "dampingNormal",
                "dampingTangential", "rollingDamping"
            },
            "material properties"
        );

        dem::MaterialParams m;
        m.name = name;
        m.youngModulus = d.positive("youngModulus", "(Pa)");
        m.poissonRatio = d.getOrDefault<scalar>("poissonRatio", m.poissonRatio);
        d.require
        (
            "poissonRatio",
            m.poissonRatio,
            m.poissonRatio >= 0 && m.poissonRatio < 0.5,
            "in [0, 0.5)"
        );
        m.density = d.positiveOrDefault("density", m.density, "(kg/m3)");
        m.slidingFriction =
            d.nonNegativeOrDefault("slidingFriction", m.slidingFriction, "");
        m.rollingFriction =
            d.nonNegativeOrDefault
            (
                "rollingFriction",
                m.rollingFriction,
                "(m, a length: 0.001 D to 0.1 D)"
            );
        m.dampingNormal =
            d.nonNegativeOrDefault("dampingNormal", m.dampingNormal, "");
        m.dampingTangential =
            d.nonNegativeOrDefault
            (
                "dampingTangential",
                m.dampingTangential,
                ""
            );
        m.rollingDamping =
            d.nonNegativeOrDefault("rollingDamping", m.rollingDamping, "");
        materials_.push_back(m);
    }
}


void Foam::demProperties::readGroups(const dictionary& dict)
{
    const checkedDict top(*this, "");
    const checkedDict all(dict, "groups");
    const wordList names(subDictNames(all, "particle group"));
    if (names.empty())
    {
        top.error(readerName, "groups")
            << "No particle group in groups { name { material ...; "
            << "diameter ...; } }" << nl << exit(FatalIOError);
    }
    const wordList materials(materialNames());

    for (const word& name : names)
    {
        const checkedDict d(dict.subDict(name), all.key(name));
        d.checkKeywords
        (
            {
                "material", "diameter", "diameterMin", "diameterMax",
                "bodyForce", "weightFraction", "frozen"
            },
            "particle group"
        );

        dem::GroupParams g;
        g.name = name;
        if (materials.size() == 1 && !d.found("material"))
        {
            g.material = materials[0];
        }
        else
        {
            g.material = d.nameOf("material", materials, "material");
        }

        const bool range = d.found("diameterMin") || d.found("diameterMax");
        if (range)
        {
            if (d.found("diameter"))
            {
                d.error(readerName, "diameter")
                    << "Give either " << d.key("diameter").c_str()
                    << " (one size) or diameterMin and diameterMax"
                    << " (uniform distribution), not both" << nl
                    << exit(FatalIOError);
            }
            g.diameterMin = d.positive("diameterMin", "(m)");
            g.diameterMax = d.get<scalar>("diameterMax");
            d.require
            (
                "diameterMax",
                g.diameterMax,
                g.diameterMax >= g.diameterMin,
                ">= diameterMin (m)"
            );
        }
        else
        {
            g.diameter = d.positive("diameter", "(m)");
        }

        g.bodyForce = d.vectorOrDefault("bodyForce", g.bodyForce);
        g.weightFraction =
            d.getOrDefault<scalar>("weightFraction", g.weightFraction);
        d.require
        (
            "weightFraction",
            g.weightFraction,
            std::isfinite(g.weightFraction),
            "a finite number (multiple of the weight, against gravity)"
        );
        g.frozen = d.getOrDefault<bool>("frozen", g.frozen);
        groups_.push_back(g);
    }
}


// ************************************************************************* //

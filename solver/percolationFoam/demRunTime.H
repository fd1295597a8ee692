/*---------------------------------------------------------------------------*\
Class
    Foam::demRunTime

Description
    OpenFOAM's Time with one addition: the start time can be moved to an
    earlier time folder before anything is read from the start folder (the
    mesh, the gas fields, the DEM checkpoint). Used when the start folder's
    DEM checkpoint is damaged (selectStartTime.H): the run then starts from
    the newest earlier folder whose checkpoint is intact, exactly as if
    controlDict had said startFrom startTime; startTime <that time>.

\*---------------------------------------------------------------------------*/

#ifndef demRunTime_H
#define demRunTime_H

#include "Time.H"
#include "IOdictionary.H"
#include "instant.H"

namespace Foam
{

class demRunTime
:
    public Time
{
public:

    using Time::Time;

    //- Start at time folder t instead: what Time::setControls does for
    //- startFrom startTime (the time state, the time index and deltaT0 of
    //- t/uniform/time)
    void moveStartTo(const instant& t)
    {
        startTime_ = t.value();
        setTime(startTime_, 0);
        readDict();
        deltaTSave_ = deltaT_;
        deltaT0_ = deltaT_;

        IOdictionary timeDict
        (
            IOobject
            (
                "time",
                timeName(),
                "uniform",
                *this,
                IOobject::READ_IF_PRESENT,
                IOobject::NO_WRITE,
                false
            )
        );
        if (controlDict().lookupOrDefault("adjustTimeStep", false))
        {
            if (timeDict.readIfPresent("deltaT", deltaT_))
            {
                deltaTSave_ = deltaT_;
                deltaT0_ = deltaT_;
            }
        }
        timeDict.readIfPresent("deltaT0", deltaT0_);
        startTimeIndex_ = 0;
        timeIndex_ = 0;
        if (timeDict.readIfPresent("index", startTimeIndex_))
        {
            timeIndex_ = startTimeIndex_;
        }
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //

/*---------------------------------------------------------------------------*\
Description
    Why a run ends before endTime (stopWhen in constant/demProperties): no
    particle of the watched group is left, or none has left for noExitFor
    seconds (the rest are trapped in the bed); or a signal of stopOnSignals
    was received.

\*---------------------------------------------------------------------------*/

#ifndef stopCondition_H
#define stopCondition_H

namespace Foam
{

enum class stopCondition
{
    none,       //- not reached: go on
    groupEmpty, //- stopWhen groupEmpty: no particle of the group is left
    noExit,     //- stopWhen noExitFor: none has left for noExitFor seconds
    signal      //- a signal of stopOnSignals was received
};

} // End namespace Foam

#endif

// dem::System: a particle's pair forces from the per-entry results of the
// neighbour list, added in the order in which one thread sums them as it
// goes through the entries (PairForces.cpp); inline for the closing pass
// (WallForces.cpp), which calls them for every particle that gathers.
#pragma once

#include "demLib/System.hpp"

#include "NeighbourList.hpp"

namespace dem
{

inline void System::gatherPairForces(std::size_t i, Vec3& f, Vec3& t) const
{
    // the order in which one thread adds them as it goes through the
    // entries; the pairs apart at the evaluation are not added (one thread
    // does not add them; their results need not have been kept)
    const NeighbourList& L = *list_;
    const char* const touching = L.touching.data();
    for (std::size_t q = L.tStart[i]; q < L.tSplit[i]; ++q)
    {
        const std::size_t k = L.tEntry[q];
        if (touching[k] != 0)
        {
            f -= L.forceI[k];
            t += L.torqueJ[k];
        }
    }
    for (std::size_t k = L.start[i]; k < L.start[i + 1]; ++k)
    {
        if (touching[k] != 0)
        {
            f += L.forceI[k];
            t += L.torqueI[k];
        }
    }
    addLaterPairForces(i, 0, f, t);
}

inline void System::addLaterPairForces(std::size_t i, std::size_t kFrom, Vec3& f, Vec3& t) const
{
    // the entries of the rows after i's (ascending), from entry kFrom on
    const NeighbourList& L = *list_;
    const char* const touching = L.touching.data();
    for (std::size_t q = L.tSplit[i]; q < L.tStart[i + 1]; ++q)
    {
        const std::size_t k = L.tEntry[q];
        if ((k >= kFrom) & (touching[k] != 0))
        {
            f -= L.forceI[k];
            t += L.torqueJ[k];
        }
    }
}

} // namespace dem

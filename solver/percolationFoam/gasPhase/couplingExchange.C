/*---------------------------------------------------------------------------*\
    gasPhase: the parallel coupling's messages. A particle's satellite
    points lie in the cells of one rank or a few (those whose piece of the
    mesh its sphere overlaps): its sums (the gas it sees) are exchanged
    among those ranks only, and its force goes from the lowest of them to
    the rank that advances it; the .vtp's forces go to the master when it
    writes.
\*---------------------------------------------------------------------------*/

#include "gasPhase.H"

#include "demLib/System.hpp"

#include "PstreamBuffers.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::gasPhase::sphereMeetsRank
(
    label proci,
    const dem::Vec3& x,
    scalar r
) const
{
    // the satellite points reach pointReach_ r from the centre
    const boundBox& b = rankBox_[proci];
    r *= pointReach_;
    for (direction d = 0; d < 3; ++d)
    {
        if (x[d] + r < b.min()[d] || x[d] - r > b.max()[d])
        {
            return false;
        }
    }
    return true;
}


void Foam::gasPhase::setRankBoxes()
{
    pointReach_ = 1;
    for (const dem::Vec3& pt : points_)
    {
        pointReach_ = max(pointReach_, pt.norm());
    }
    rankBox_.setSize(Pstream::nProcs());
    // this rank's piece of the mesh, a little larger (a point on a face of
    // the box may be found in one of its cells)
    boundBox mine(mesh_.points(), false);
    mine.inflate(1e-6);
    rankBox_[Pstream::myProcNo()] = mine;
    Pstream::gatherList(rankBox_);
    Pstream::scatterList(rankBox_);
}


void Foam::gasPhase::exchangeRows
(
    const List<DynamicList<label>>& index,
    const List<DynamicList<scalar>>& rows,
    List<labelList>& inIndex,
    List<scalarList>& inRows
)
{
    const label me = Pstream::myProcNo();
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    forAll(index, q)
    {
        if (q != me && index[q].size())
        {
            UOPstream to(q, buffers);
            to << index[q] << rows[q];
            couplingBytes_ += index[q].byteSize() + rows[q].byteSize();
        }
    }
    labelList sizes;
    buffers.finishedSends(sizes);
    forAll(inIndex, q)
    {
        if (q != me && sizes[q] > 0)
        {
            UIPstream from(q, buffers);
            from >> inIndex[q] >> inRows[q];
        }
    }
}


void Foam::gasPhase::exchangeSums
(
    const dem::System& system,
    scalar* seen,
    label width,
    bool first
)
{
    if (!Pstream::parRun())
    {
        return;
    }
    const dem::Particles& p = system.particles();
    const label n = label(p.size());
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

    // The ranks this rank sends each of its particles' sums to: those whose
    // mesh the sphere overlaps (found once a gas step, at its first
    // exchange: the particles do not move in between)
    if (first)
    {
        partnerStart_.assign(std::size_t(n) + 1, 0);
        partner_.clear();
        for (label i = 0; i < n; ++i)
        {
            if (nParticleCells_[i] > 0)
            {
                for (label q = 0; q < nProcs; ++q)
                {
                    if (q != me && sphereMeetsRank(q, p.x[i], p.radius[i]))
                    {
                        partner_.push_back(q);
                    }
                }
            }
            partnerStart_[i + 1] = partner_.size();
        }
    }

    List<labelList> inIndex(nProcs);
    List<scalarList> inRows(nProcs);
    {
        List<DynamicList<label>> index(nProcs);
        List<DynamicList<scalar>> rows(nProcs);
        for (label i = 0; i < n; ++i)
        {
            for (std::size_t k = partnerStart_[i]; k < partnerStart_[i + 1]; ++k)
            {
                const label q = partner_[k];
                index[q].append(i);
                for (label c = 0; c < width; ++c)
                {
                    rows[q].append(seen[width*i + c]);
                }
            }
        }
        exchangeRows(index, rows, inIndex, inRows);
    }

    // A particle whose sums go to or come from another rank is shared: its
    // sums added in the order of the ranks from zero (the same bits on
    // every rank that adds them); the others keep this rank's sums, as in a
    // serial run. The lowest rank with points of a particle answers for it
    // (its force, its share of the balances).
    sharedSlot_.assign(std::size_t(n), -1);
    shared_.clear();
    auto share = [this](label i)
    {
        if (sharedSlot_[i] < 0)
        {
            sharedSlot_[i] = label(shared_.size());
            shared_.push_back(i);
        }
    };
    for (label i = 0; i < n; ++i)
    {
        if (partnerStart_[i + 1] > partnerStart_[i])
        {
            share(i);
        }
    }
    for (label q = 0; q < nProcs; ++q)
    {
        for (const label i : inIndex[q])
        {
            share(i);
        }
    }
    if (first)
    {
        responsible_.assign(std::size_t(n), 0);
        for (label i = 0; i < n; ++i)
        {
            responsible_[i] = nParticleCells_[i] > 0;
        }
    }
    sharedSum_.assign(shared_.size()*width, 0);
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me)
        {
            for (std::size_t k = 0; k < shared_.size(); ++k)
            {
                const label i = shared_[k];
                if (nParticleCells_[i] > 0)
                {
                    for (label c = 0; c < width; ++c)
                    {
                        sharedSum_[width*k + c] += seen[width*i + c];
                    }
                }
            }
            continue;
        }
        const labelList& index = inIndex[q];
        const scalarList& rows = inRows[q];
        forAll(index, k)
        {
            const label slot = sharedSlot_[index[k]];
            for (label c = 0; c < width; ++c)
            {
                sharedSum_[width*slot + c] += rows[width*k + c];
            }
            if (first && q < me)
            {
                // a lower rank has points of it
                responsible_[index[k]] = 0;
            }
        }
    }
    for (std::size_t k = 0; k < shared_.size(); ++k)
    {
        std::copy_n
        (
            sharedSum_.begin() + width*k,
            width,
            seen + width*shared_[k]
        );
    }
}


void Foam::gasPhase::sendForces
(
    dem::System& system,
    const std::vector<int>* owners
)
{
    if (!Pstream::parRun())
    {
        return;
    }
    dem::Particles& p = system.particles();
    const label n = label(p.size());
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

    // Every rank whose mesh the sphere overlaps has the particle's sums, so
    // its force; the lowest with points sends it to the rank that advances
    // the particle (with the DEM replicated: to every other rank)
    List<labelList> inIndex(nProcs);
    List<scalarList> inRows(nProcs);
    {
        List<DynamicList<label>> index(nProcs);
        List<DynamicList<scalar>> rows(nProcs);
        auto add = [&](label q, label i)
        {
            index[q].append(i);
            for (direction d = 0; d < 3; ++d)
            {
                rows[q].append(p.externalForce[i][d]);
            }
        };
        for (label i = 0; i < n; ++i)
        {
            if (!responsible_[i])
            {
                continue;
            }
            if (owners)
            {
                const label q = (*owners)[i];
                if (q != me && !sphereMeetsRank(q, p.x[i], p.radius[i]))
                {
                    add(q, i);
                }
            }
            else
            {
                for (label q = 0; q < nProcs; ++q)
                {
                    // every other rank that has not computed it
                    const bool lacks =
                        q != me && !sphereMeetsRank(q, p.x[i], p.radius[i]);
                    if (lacks)
                    {
                        add(q, i);
                    }
                }
            }
        }
        exchangeRows(index, rows, inIndex, inRows);
    }
    for (label q = 0; q < nProcs; ++q)
    {
        const labelList& index = inIndex[q];
        const scalarList& rows = inRows[q];
        forAll(index, k)
        {
            p.externalForce[index[k]] =
                dem::Vec3(rows[3*k], rows[3*k + 1], rows[3*k + 2]);
        }
    }
}


void Foam::gasPhase::gatherOutputForces()
{
    if (!Pstream::parRun())
    {
        return;
    }
    // The master has the forces of the particles with points in its
    // cells; the others' come from the lowest rank with points of them
    const label master = Pstream::masterNo();
    DynamicList<label> index;
    DynamicList<scalar> rows;
    if (!Pstream::master())
    {
        for (std::size_t i = 0; i < forceId_.size(); ++i)
        {
            if (responsible_[i])
            {
                index.append(label(i));
                for (direction d = 0; d < 3; ++d)
                {
                    rows.append(drag_[i][d]);
                }
                for (direction d = 0; d < 3; ++d)
                {
                    rows.append(pressureForce_[i][d]);
                }
            }
        }
    }
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    if (!Pstream::master())
    {
        UOPstream to(master, buffers);
        to << index << rows;
    }
    buffers.finishedSends();
    if (Pstream::master())
    {
        for (label q = 1; q < Pstream::nProcs(); ++q)
        {
            UIPstream from(q, buffers);
            labelList index(from);
            scalarList rows(from);
            forAll(index, k)
            {
                const scalar* r = rows.cdata() + 6*k;
                drag_[index[k]] = dem::Vec3(r[0], r[1], r[2]);
                pressureForce_[index[k]] = dem::Vec3(r[3], r[4], r[5]);
            }
        }
    }
}


// ************************************************************************* //

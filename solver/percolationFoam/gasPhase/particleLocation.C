/*---------------------------------------------------------------------------*\
    gasPhase::mapParticles: the cell of each satellite point of each particle
    (the divided void fraction), kept for particles that did not move
\*---------------------------------------------------------------------------*/

#include "gasPhase.H"

#include "demLib/DragLaws.hpp"
#include "demLib/System.hpp"
#include "demLib/VoidFraction.hpp"


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::gasPhase::keepOrder(const dem::System& system)
{
    // Whether the mapped particles still present are, in their order, the
    // first ones of the system's (particles removed, others appended, none
    // reordered); if so, their maps moved to their new indices in place
    // and the appended ones left to be located
    const dem::Particles& p = system.particles();
    const std::size_t n = p.size();
    const std::size_t old = mappedId_.size();
    std::size_t i = 0;
    for (std::size_t k = 0; k < old; ++k)
    {
        if (i < n && mappedId_[k] == p.id[i])
        {
            ++i;
        }
        else if (system.indexOfId(mappedId_[k]) >= 0)
        {
            return false; // present elsewhere: reordered
        }
    }
    const std::size_t nPts = points_.size();
    i = 0;
    for (std::size_t k = 0; k < old; ++k)
    {
        if (i < n && mappedId_[k] == p.id[i])
        {
            if (k != i)
            {
                mappedId_[i] = mappedId_[k];
                mappedX_[i] = mappedX_[k];
                mappedR_[i] = mappedR_[k];
                std::copy_n(pointCell_.begin() + k*nPts, nPts, pointCell_.begin() + i*nPts);
                std::copy_n(particleCells_.begin() + k*nPts, nPts, particleCells_.begin() + i*nPts);
                nParticleCells_[i] = nParticleCells_[k];
            }
            ++i;
        }
    }
    // the rest: not located yet (id -2 matches none)
    mappedId_.resize(i);
    mappedId_.resize(n, -2);
    mappedX_.resize(n, dem::Vec3::Zero());
    mappedR_.resize(n, 0);
    pointCell_.resize(i*nPts);
    pointCell_.resize(n*nPts, -1);
    particleCells_.resize(i*nPts);
    particleCells_.resize(n*nPts, cellShare{-1, 0});
    nParticleCells_.resize(i);
    nParticleCells_.resize(n, 0);
    return true;
}


void Foam::gasPhase::mapParticles(const dem::System& system)
{
    const dem::Particles& p = system.particles();
    const std::size_t n = p.size();
    const std::size_t nPts = points_.size();
    if (mappedId_.size() != n || mappedId_ != p.id)
    {
        if (keepOrder(system))
        {
            // fed particles at the end, exited ones gone, the rest in
            // their order: the maps moved up in place (a furnace-sector
            // bed fed every gas step has 10^5 particles of 125 points)
        }
        else
        {
        // Particles left (exit plane), were added, or demLib reordered them
        // (spatial sorting at a neighbour rebuild): the points of those
        // still present move to their new places (demLib's view from id to
        // index), the rest are located below. The first ones still at
        // their places stay where they are: a sort of the fines of a
        // frozen bed moves those after the packing only.
        // (into the spare arrays of the last time: no fresh pages, which
        // cost more than the copy for 10^5 particles)
        std::size_t same = 0;
        while
        (
            same < std::min(mappedId_.size(), n)
         && mappedId_[same] == p.id[same]
        )
        {
            ++same;
        }
        const std::size_t m = n - same;
        std::vector<std::int64_t>& id = spare_.id;
        std::vector<dem::Vec3>& x = spare_.x;
        std::vector<scalar>& r = spare_.r;
        std::vector<label>& cells = spare_.pointCell;
        std::vector<cellShare>& pCells = spare_.particleCells;
        std::vector<label>& nPCells = spare_.nParticleCells;
        id.assign(m, -2);
        x.assign(m, dem::Vec3::Zero());
        r.assign(m, 0);
        cells.assign(m*nPts, -1);
        pCells.assign(m*nPts, cellShare{-1, 0});
        nPCells.assign(m, 0);
        for (std::size_t k = same; k < mappedId_.size(); ++k)
        {
            const long at = system.indexOfId(mappedId_[k]);
            if (at < long(same))
            {
                continue;
            }
            const std::size_t i = std::size_t(at) - same;
            id[i] = mappedId_[k];
            x[i] = mappedX_[k];
            r[i] = mappedR_[k];
            std::copy
            (
                pointCell_.begin() + k*nPts,
                pointCell_.begin() + (k + 1)*nPts,
                cells.begin() + i*nPts
            );
            const label mk = nParticleCells_[k];
            std::copy
            (
                particleCells_.begin() + k*nPts,
                particleCells_.begin() + k*nPts + mk,
                pCells.begin() + i*nPts
            );
            nPCells[i] = mk;
        }
        if (same == 0)
        {
            mappedId_.swap(id);
            mappedX_.swap(x);
            mappedR_.swap(r);
            pointCell_.swap(cells);
            particleCells_.swap(pCells);
            nParticleCells_.swap(nPCells);
        }
        else
        {
            // the moved ones copied back after those that stayed
            const auto place = [same](auto& to, const auto& from, std::size_t per)
            {
                to.resize(same*per);
                to.insert(to.end(), from.begin(), from.end());
            };
            place(mappedId_, id, 1);
            place(mappedX_, x, 1);
            place(mappedR_, r, 1);
            place(pointCell_, cells, nPts);
            place(particleCells_, pCells, nPts);
            place(nParticleCells_, nPCells, 1);
        }
        }
    }

    // The cell of a point that moved: most often still the cell it was in
    // (a cheap test), else the mesh's search (an octree)
    auto locate = [this](const dem::Vec3& x, label previous)
    {
        const point pt(toFoam(x));
        if (previous >= 0 && mesh_.pointInCell(pt, previous))
        {
            return previous;
        }
        return mesh_.findCell(pt);
    };

    // In parallel, a sphere that does not overlap this rank's piece of the
    // mesh has no point in its cells: not searched
    const bool parallel = Pstream::parRun();
    const label me = Pstream::myProcNo();
    for (std::size_t i = 0; i < n; ++i)
    {
        if
        (
            mappedId_[i] == p.id[i]
         && mappedR_[i] == p.radius[i]
         && mappedX_[i] == p.x[i]
        )
        {
            continue;
        }
        label* cells = pointCell_.data() + i*nPts;
        if (parallel && !sphereMeetsRank(me, p.x[i], p.radius[i]))
        {
            std::fill(cells, cells + nPts, -1);
            nParticleCells_[i] = 0;
            mappedId_[i] = p.id[i];
            mappedR_[i] = p.radius[i];
            mappedX_[i] = p.x[i];
            continue;
        }
        if (2*p.radius[i] < pointDiameter_)
        {
            // Small against the cells: the centre's cell for every point
            const label c = locate(p.x[i], cells[0]);
            std::fill(cells, cells + nPts, c);
        }
        else
        {
            for (std::size_t k = 0; k < nPts; ++k)
            {
                cells[k] =
                    locate(p.x[i] + p.radius[i]*points_[k], cells[k]);
            }
        }

        // The distinct cells in the mesh, in the order of their first point
        cellShare* pc = particleCells_.data() + i*nPts;
        label m = 0;
        for (std::size_t k = 0; k < nPts; ++k)
        {
            const label c = cells[k];
            if (c < 0)
            {
                continue;
            }
            label u = 0;
            while (u < m && pc[u].cell != c)
            {
                ++u;
            }
            if (u == m)
            {
                pc[m] = cellShare{c, 0};
                ++m;
            }
            ++pc[u].weight;
        }
        nParticleCells_[i] = m;

        mappedId_[i] = p.id[i];
        mappedR_[i] = p.radius[i];
        mappedX_[i] = p.x[i];
    }
}


// ************************************************************************* //

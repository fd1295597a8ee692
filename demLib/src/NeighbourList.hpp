// Verlet neighbour list built from cell lists, one grid per size class, so
// that the search stays O(N) at size ratios of 50 (cells are sized by the
// largest sphere of their class, not by the largest sphere of the system).
// The list is a half list in CSR form; the contact history lives in it, once
// per pair, and is carried over when the list is rebuilt.
#pragma once

#include "ContactKernel.hpp"
#include "demLib/ContactLaw.hpp"
#include "demLib/Vec.hpp"

#include <cstddef>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace dem
{

namespace detail
{

constexpr std::int64_t keyOffset = std::int64_t(1) << 20;

inline std::uint64_t cellKey(std::int64_t cx, std::int64_t cy, std::int64_t cz)
{
    return (std::uint64_t(cx + keyOffset) << 42) | (std::uint64_t(cy + keyOffset) << 21)
           | std::uint64_t(cz + keyOffset);
}

/// Room for n elements and an eighth more, so that a list that grows
/// slowly (a bed compacting) is reallocated rarely in the time loop.
template<class V>
void reserveFor(V& v, std::size_t n)
{
    if (n > v.capacity())
    {
        v.reserve(n + n / 8);
    }
}

inline std::uint64_t mix(std::uint64_t k)
{
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    k *= 0xc4ceb9fe1a85ec53ULL;
    k ^= k >> 33;
    return k;
}

/// Cells of one size class: members sorted by cell, an open-addressing
/// table from cell key to the members' range.
struct LevelGrid
{
    double h = 0;
    double rMax = 0;
    bool staticValid = false;     ///< cells of frozen particles, reusable
    std::uint64_t generation = 0; ///< particle-set generation they were built for
    double rMaxAll = 0;
    double skin = 0;
    std::vector<int> members;
    std::vector<std::uint64_t> memberKeys;
    std::vector<std::uint64_t> tableKey;
    std::vector<std::uint32_t> tableBegin;
    std::vector<std::uint32_t> tableEnd;
    std::uint64_t mask = 0;
    /// Dense table (a packing, whose box of cells is not much larger than
    /// its count): the cells of the box lo..lo+extent-1, row by row, in
    /// tableBegin/tableEnd; otherwise the open-addressing table.
    bool dense = false;
    std::int64_t lo[3] = {0, 0, 0};
    std::int64_t extent[3] = {0, 0, 0};

    /// Cell of a point; cells are fixed in space (origin 0).
    void cell(const Vec3& x, std::int64_t& cx, std::int64_t& cy, std::int64_t& cz) const
    {
        const double inv = 1.0 / h;
        cx = std::int64_t(std::floor(x.x() * inv));
        cy = std::int64_t(std::floor(x.y() * inv));
        cz = std::int64_t(std::floor(x.z() * inv));
    }

    std::uint64_t key(const Vec3& x) const
    {
        std::int64_t cx, cy, cz;
        cell(x, cx, cy, cz);
        return cellKey(cx, cy, cz);
    }

    void buildTable()
    {
        std::size_t cells = 0;
        for (std::size_t m = 0; m < members.size(); ++m)
        {
            if (m == 0 || memberKeys[m] != memberKeys[m - 1])
            {
                ++cells;
            }
        }
        // the box of the occupied cells (the key holds the three indices)
        std::int64_t hi[3] = {0, 0, 0};
        for (std::size_t m = 0; m < members.size(); ++m)
        {
            const std::uint64_t k = memberKeys[m];
            const std::int64_t c[3] = {std::int64_t(k >> 42) - keyOffset,
                std::int64_t((k >> 21) & 0x1fffff) - keyOffset, std::int64_t(k & 0x1fffff) - keyOffset};
            for (int a = 0; a < 3; ++a)
            {
                lo[a] = m == 0 ? c[a] : std::min(lo[a], c[a]);
                hi[a] = m == 0 ? c[a] : std::max(hi[a], c[a]);
            }
        }
        double boxCells = 1;
        for (int a = 0; a < 3; ++a)
        {
            extent[a] = members.empty() ? 0 : hi[a] - lo[a] + 1;
            boxCells *= double(extent[a]);
        }
        dense = !members.empty() && boxCells <= 8.0 * double(cells) + 4096.0;
        if (dense)
        {
            tableBegin.assign(std::size_t(boxCells), 0);
            tableEnd.assign(std::size_t(boxCells), 0);
            std::size_t m = 0;
            while (m < members.size())
            {
                std::size_t e = m + 1;
                while (e < members.size() && memberKeys[e] == memberKeys[m])
                {
                    ++e;
                }
                const std::uint64_t k = memberKeys[m];
                const std::size_t slot = denseSlot(std::int64_t(k >> 42) - keyOffset,
                    std::int64_t((k >> 21) & 0x1fffff) - keyOffset, std::int64_t(k & 0x1fffff) - keyOffset);
                tableBegin[slot] = std::uint32_t(m);
                tableEnd[slot] = std::uint32_t(e);
                m = e;
            }
            return;
        }
        std::size_t cap = 16;
        while (cap < 2 * cells)
        {
            cap <<= 1;
        }
        mask = cap - 1;
        tableKey.assign(cap, ~std::uint64_t(0));
        tableBegin.assign(cap, 0);
        tableEnd.assign(cap, 0);
        std::size_t m = 0;
        while (m < members.size())
        {
            std::size_t e = m + 1;
            while (e < members.size() && memberKeys[e] == memberKeys[m])
            {
                ++e;
            }
            std::uint64_t slot = mix(memberKeys[m]) & mask;
            while (tableKey[slot] != ~std::uint64_t(0))
            {
                slot = (slot + 1) & mask;
            }
            tableKey[slot] = memberKeys[m];
            tableBegin[slot] = std::uint32_t(m);
            tableEnd[slot] = std::uint32_t(e);
            m = e;
        }
    }

    std::size_t denseSlot(std::int64_t cx, std::int64_t cy, std::int64_t cz) const
    {
        return std::size_t(((cx - lo[0]) * extent[1] + (cy - lo[1])) * extent[2] + (cz - lo[2]));
    }

    /// forCells over the cells a sphere of radius reach around x can reach
    /// along each axis.
    template<class F>
    void forCellsWithin(const Vec3& x, double reach, F&& f) const
    {
        std::int64_t lx, ly, lz, hx, hy, hz;
        cell(x - Vec3::Constant(reach), lx, ly, lz);
        cell(x + Vec3::Constant(reach), hx, hy, hz);
        forCells(lx, ly, lz, hx, hy, hz, std::forward<F>(f));
    }

    /// f(b, e) for the members [b, e) of each occupied cell of the box of
    /// cells lx..hx, ly..hy, lz..hz, in the order of (cx, cy, cz); the
    /// box of a dense table cut to its cells (not tested per cell), the
    /// key of a row of cells made once.
    template<class F>
    void forCells(std::int64_t lx, std::int64_t ly, std::int64_t lz, std::int64_t hx, std::int64_t hy, std::int64_t hz,
        F&& f) const
    {
        if (dense)
        {
            lx = std::max(lx, lo[0]);
            ly = std::max(ly, lo[1]);
            lz = std::max(lz, lo[2]);
            hx = std::min(hx, lo[0] + extent[0] - 1);
            hy = std::min(hy, lo[1] + extent[1] - 1);
            hz = std::min(hz, lo[2] + extent[2] - 1);
            for (std::int64_t cx = lx; cx <= hx; ++cx)
            {
                for (std::int64_t cy = ly; cy <= hy; ++cy)
                {
                    std::size_t slot = lz <= hz ? denseSlot(cx, cy, lz) : 0;
                    for (std::int64_t cz = lz; cz <= hz; ++cz, ++slot)
                    {
                        const std::uint32_t b = tableBegin[slot];
                        const std::uint32_t e = tableEnd[slot];
                        if (b != e)
                        {
                            f(b, e);
                        }
                    }
                }
            }
            return;
        }
        for (std::int64_t cx = lx; cx <= hx; ++cx)
        {
            for (std::int64_t cy = ly; cy <= hy; ++cy)
            {
                // cellKey(cx, cy, cz): the row's bits, then those of cz
                const std::uint64_t row = cellKey(cx, cy, -keyOffset);
                for (std::int64_t cz = lz; cz <= hz; ++cz)
                {
                    const std::uint64_t key = row | std::uint64_t(cz + keyOffset);
                    std::uint64_t slot = mix(key) & mask;
                    while (true)
                    {
                        const std::uint64_t k = tableKey[slot];
                        if (k == key)
                        {
                            f(tableBegin[slot], tableEnd[slot]);
                            break;
                        }
                        if (k == ~std::uint64_t(0))
                        {
                            break;
                        }
                        slot = (slot + 1) & mask;
                    }
                }
            }
        }
    }
};

/// A still candidate partner of a moving particle: its centre (it does
/// not move) and the square of the pair's cut.
struct StillCandidate
{
    double x, y, z;
    double cut2;
    int j;
};

/// A moving candidate partner: the square of the pair's cut.
struct MovingCandidate
{
    double cut2;
    int j;
};

/// The candidate partners of a moving particle (NeighbourList::build).
struct Candidates
{
    std::vector<StillCandidate> still;
    std::vector<MovingCandidate> moving;
};

} // namespace detail

class NeighbourList
{
public:
    /// A moving particle's candidates are found again when it has moved
    /// this many skins since they were last found.
    static constexpr double candidateRefresh = 1.0;

    /// Build the pairs (i, j) whose surfaces are closer than skin (half the
    /// skin for a moving and a still particle: the still one never moves),
    /// from positions x and radii r; pairs of two frozen particles are left out.
    /// moving: the particles that move (frozen flag 0 or 2), ascending.
    /// History of pairs already in the list is kept.
    void build(const std::vector<Vec3>& x, const std::vector<double>& r, const std::vector<char>& frozen,
        const std::vector<std::size_t>& moving, double skin, int threads, std::uint64_t generation);

    /// Renumber particles after removals: newIndex[old] (-1: removed).
    void renumber(const std::vector<long>& newIndex, std::size_t newSize);

    /// Renumber particles after a reordering, newIndex[old] a permutation:
    /// the pairs and their history are kept (for the next build), the
    /// per-entry forces are not (the next build resets them).
    /// first > 0: the particles before it keep their places (newIndex[i]
    /// == i): only the rows from it on are moved, those before renumbered
    /// where they hold a later particle (the passes at the cost of the
    /// moved ones and their partners).
    void permute(const std::vector<long>& newIndex, std::size_t first = 0);

    void clear();
    /// clear() and the cells of every size class: for a particle set
    /// replaced as a whole (a sub-domain's at a redistribution).
    void reset()
    {
        clear();
        grids_.clear();
        levelGeneration_ = ~std::uint64_t(0);
        stillValid_ = false;
        candValid_ = false;
    }

    /// After start, nbr and hist were restored from a checkpoint.
    void finishRestore()
    {
        forceI.assign(nbr.size(), Vec3::Zero());
        torqueI.assign(nbr.size(), Vec3::Zero());
        torqueJ.assign(nbr.size(), Vec3::Zero());
        touching.assign(nbr.size(), 1);
        findRows();
        transposedValid_ = false;
        candValid_ = false;
        reserveSpare();
    }

    /// The transposed entries (tStart, tPos, tSplit, tEntry) of the list,
    /// made when first needed after a change of the list: by the gather of
    /// the sums with more threads and the frozen particles' output forces.
    void ensureTransposed()
    {
        if (!transposedValid_)
        {
            buildTransposed();
        }
    }

    std::size_t size() const { return nbr.size(); }
    std::size_t particles() const { return start.empty() ? 0 : start.size() - 1; }

    /// Entries of particle i: [start[i], start[i+1]); partner nbr[k].
    std::vector<std::size_t> start;
    /// The particles whose rows have entries, ascending.
    std::vector<std::size_t> rows;
    std::vector<int> nbr;
    std::vector<ContactHistory> hist;
    /// Transposed order: the entries k with nbr[k] == j are at positions
    /// q = tStart[j] .. tStart[j+1]-1 (in increasing k); tPos[k] = q.
    std::vector<std::size_t> tStart;
    std::vector<std::size_t> tPos;
    /// tStart[j] <= tSplit[j] <= tStart[j+1]: the transposed entries of j
    /// from rows before j, then those from rows after it.
    std::vector<std::size_t> tSplit;
    /// Per-entry results of the last force evaluation.
    std::vector<Vec3> forceI;  ///< contact force on i
    std::vector<Vec3> torqueI; ///< torque on i
    std::vector<Vec3> torqueJ; ///< torque on the partner j
    /// Transposed order: tEntry[q] = k for tPos[k] = q (the entries of
    /// partner j are read through it when the forces are gathered).
    std::vector<std::size_t> tEntry;
    std::vector<char> touching; ///< the pair touched at the last evaluation
    /// Work space of the force evaluation, one batch per thread.
    std::vector<detail::ContactBatch> batches;

    std::size_t memoryBytes() const;

private:
    /// Find partner j among the entries of i of a list; returns index or npos.
    static std::size_t find(const std::vector<std::size_t>& start, const std::vector<int>& nbr, int i, int j);
    void buildTransposed();
    /// rows from start.
    void findRows();
    /// permute with the particles before first in their places
    void permuteFrom(const std::vector<long>& newIndex, std::size_t first);
    /// Capacity in the spare buffers for a list of the current size.
    void reserveSpare();
    /// The pairs of the moving particles (one size class, the still ones
    /// coarser) from their candidates, rows ascending, each sorted.
    void searchCandidates(const std::vector<Vec3>& x, const std::vector<double>& r, const std::vector<char>& frozen,
        const std::vector<std::size_t>& moving, double skin, int movingClass, double rMaxAll, std::uint64_t generation,
        int threads, std::vector<std::pair<int, int>>& out);
    /// The candidates renumbered: newIndex[old] (-1: removed; the
    /// particles before first keep their places).
    void remapCandidates(const std::vector<long>& newIndex, std::size_t first, std::size_t newSize);

    // work arrays, kept to avoid reallocation in the time loop
    std::vector<std::size_t> count_;
    std::vector<std::size_t> prevStart_; ///< the list before (build), scratch (renumber)
    std::vector<int> prevNbr_;
    std::vector<ContactHistory> prevHist_;
    std::vector<std::pair<std::uint64_t, int>> kv_;
    std::vector<std::vector<int>> mine_; ///< per thread
    std::vector<std::vector<std::pair<int, int>>> found_;
    std::vector<detail::LevelGrid> grids_;
    std::vector<int> level_;                            ///< size class per particle
    std::vector<int> levelScratch_;                     ///< permute's buffer
    std::vector<std::size_t> workPrefix_;               ///< the search's work up to each particle (threads' ranges)
    std::uint64_t levelGeneration_ = ~std::uint64_t(0); ///< the particle set level_ was made for
    double levelRMax_ = 0;                              ///< and its largest radius
    /// per size class: its frozen members (frozen flag 1 or 3), ascending,
    /// for the particle set and the order of level_ (a permutation or a
    /// removal makes them again)
    std::vector<std::vector<int>> still_;
    bool stillValid_ = false;
    /// Per particle (a moving one's, when candOk_): its candidates
    /// (searchCandidates), found when it was at candX_, for the particle
    /// set candGeneration_ with the skin candSkin_ and largest radius
    /// candRMax_ (renumbered with the particles).
    std::vector<detail::Candidates> candOf_;
    std::vector<Vec3> candX_;
    std::vector<char> candOk_;
    std::vector<std::uint64_t> candStamp_; ///< the search at which they were found
    std::uint64_t candSearches_ = 0;
    std::uint64_t candGeneration_ = ~std::uint64_t(0);
    double candSkin_ = 0;
    double candRMax_ = 0;
    bool candValid_ = false;
    std::vector<int> candPos_; ///< -1, or a moving particle's place in moving (during a search)
    std::vector<std::vector<std::pair<int, int>>> candPairs_; ///< per thread
    std::vector<std::size_t> candRowStart_;
    std::vector<std::size_t> candRowFill_;
    std::vector<int> candRowNbr_;
    std::vector<detail::Candidates> candOfScratch_;
    std::vector<Vec3> candXScratch_;
    std::vector<char> candOkScratch_;
    std::vector<std::uint64_t> candStampScratch_;
    bool transposedValid_ = false; ///< tStart, tPos, tSplit, tEntry those of the list
};

} // namespace dem

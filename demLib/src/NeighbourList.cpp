#include "NeighbourList.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <omp.h>
#include <stdexcept>

namespace dem
{

namespace
{

constexpr int maxLevels = 16;
constexpr std::size_t npos = static_cast<std::size_t>(-1);
using detail::cellKey;
using detail::LevelGrid;

/// Entries [b, e) of a row sorted by partner, their histories with them
/// (insertion sort: a row holds a few entries).
void sortRow(std::vector<int>& nbr, std::vector<ContactHistory>& hist, std::size_t b, std::size_t e)
{
    for (std::size_t a = b + 1; a < e; ++a)
    {
        const int key = nbr[a];
        const ContactHistory hk = hist[a];
        std::size_t c = a;
        while (c > b && nbr[c - 1] > key)
        {
            nbr[c] = nbr[c - 1];
            hist[c] = hist[c - 1];
            --c;
        }
        nbr[c] = key;
        hist[c] = hk;
    }
}

/// Sort v by insertion while it takes at most budget moves; false (v then
/// partly sorted, still a permutation of itself) when it would take more.
template<class T>
bool insertionSorted(std::vector<T>& v, std::size_t budget)
{
    std::size_t moves = 0;
    for (std::size_t a = 1; a < v.size(); ++a)
    {
        const T e = v[a];
        std::size_t b = a;
        while (b > 0 && e < v[b - 1])
        {
            v[b] = v[b - 1];
            --b;
            ++moves;
        }
        v[b] = e;
        if (moves > budget)
        {
            return false;
        }
    }
    return true;
}

} // namespace

void NeighbourList::clear()
{
    candValid_ = false;
    start.assign(1, 0);
    nbr.clear();
    hist.clear();
    tStart.assign(1, 0);
    tPos.clear();
    tSplit.clear();
    forceI.clear();
    torqueI.clear();
    torqueJ.clear();
    tEntry.clear();
    touching.clear();
    rows.clear();
    transposedValid_ = true;
}

std::size_t NeighbourList::find(const std::vector<std::size_t>& start, const std::vector<int>& nbr, int i, int j)
{
    if (std::size_t(i) + 1 >= start.size())
    {
        return npos;
    }
    const auto b = nbr.begin() + std::ptrdiff_t(start[i]);
    const auto e = nbr.begin() + std::ptrdiff_t(start[i + 1]);
    const auto it = std::lower_bound(b, e, j);
    if (it != e && *it == j)
    {
        return std::size_t(it - nbr.begin());
    }
    return npos;
}

void NeighbourList::build(const std::vector<Vec3>& x, const std::vector<double>& r, const std::vector<char>& frozen,
    const std::vector<std::size_t>& moving, double skin, int threads, std::uint64_t generation)
{
    const std::size_t n = x.size();
    std::vector<int>& level = level_;
    // The frozen members of each size class are kept with the classes
    // while the particle set and its order are: a build then passes over
    // the moving particles only (a frozen packing is classed, counted and
    // searched once).
    const bool stillKept = stillValid_ && levelGeneration_ == generation && level.size() == n;

    // Size classes: level l holds radii in (rMax/2^(l+1), rMax/2^l].
    double rMaxAll = levelRMax_;
    if (!stillKept)
    {
        rMaxAll = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            rMaxAll = std::max(rMaxAll, r[i]);
        }
    }
    // The size classes of the particles are kept while the particle set
    // and the largest radius are (they follow the permutations and
    // removals, permute and renumber): a frozen packing is not classed
    // again at every build.
    const bool levelsKept = levelGeneration_ == generation && levelRMax_ == rMaxAll && level.size() == n;
    if (!levelsKept)
    {
        level.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            level[i] = std::clamp(int(std::floor(std::log2(rMaxAll / r[i]))), 0, maxLevels - 1);
        }
        levelGeneration_ = generation;
        levelRMax_ = rMaxAll;
        stillValid_ = false;
    }
    still_.resize(maxLevels);
    if (!stillValid_)
    {
        for (auto& s : still_)
        {
            s.clear();
        }
        for (std::size_t i = 0; i < n; ++i)
        {
            // a ghost of a mobile particle of a decomposed run (2) moves
            if ((frozen[i] & 1) != 0)
            {
                still_[std::size_t(level[i])].push_back(int(i));
            }
        }
        stillValid_ = true;
    }
    std::size_t memberCount[maxLevels] = {};
    std::size_t mobileCount[maxLevels] = {};
    for (std::size_t i : moving)
    {
        ++mobileCount[level[i]];
    }
    for (int l = 0; l < maxLevels; ++l)
    {
        memberCount[l] = still_[std::size_t(l)].size() + mobileCount[l];
    }
    grids_.resize(maxLevels);
    LevelGrid* grids = grids_.data();
    for (int l = 0; l < maxLevels; ++l)
    {
        LevelGrid& g = grids[l];
        // A level of frozen particles only keeps its cells while the
        // particle set is unchanged.
        if (mobileCount[l] == 0 && g.staticValid && g.generation == generation && g.rMaxAll == rMaxAll
            && g.members.size() == memberCount[l] && g.skin == skin)
        {
            continue;
        }
        // The members of the last build, in the order of their cells then,
        // when the class has the same particles (renumbered by a sort, none
        // removed: a removal leaves -1): their new keys then barely change
        // their order, which an insertion sort restores.
        const bool sameMembers = levelsKept && g.generation == generation && g.members.size() == memberCount[l]
                                 && memberCount[l] > 0 && *std::min_element(g.members.begin(), g.members.end()) >= 0;
        g.staticValid = false;
        g.rMax = 0;
        if (memberCount[l] == 0)
        {
            g.members.clear();
            g.memberKeys.clear();
            continue;
        }
        // its frozen members, then its moving ones (the cells sort them)
        Vec3 boxLo = Vec3::Zero();
        Vec3 boxHi = Vec3::Zero();
        bool first = true;
        const auto extend = [&](std::size_t i)
        {
            boxLo = first ? x[i] : Vec3(boxLo.cwiseMin(x[i]));
            boxHi = first ? x[i] : Vec3(boxHi.cwiseMax(x[i]));
            first = false;
            g.rMax = std::max(g.rMax, r[i]);
        };
        if (sameMembers)
        {
            for (const int i : g.members)
            {
                extend(std::size_t(i));
            }
        }
        else
        {
            g.members.clear();
            const auto add = [&](std::size_t i)
            {
                extend(i);
                g.members.push_back(int(i));
            };
            for (int i : still_[std::size_t(l)])
            {
                add(std::size_t(i));
            }
            if (mobileCount[l] > 0)
            {
                for (std::size_t i : moving)
                {
                    if (level[i] == l)
                    {
                        add(i);
                    }
                }
            }
        }
        // Cells as wide as the largest cut-off of the class; twice that for
        // a class thinly spread through its box (fines dispersed in a bed:
        // 8 cells searched instead of 27, still mostly empty). The pairs
        // found do not depend on the cells.
        g.h = 2.0 * g.rMax + skin;
        const Vec3 span = (boxHi - boxLo).cwiseMax(Vec3::Constant(g.h));
        if (double(g.members.size()) * g.h * g.h * g.h < 0.125 * span.x() * span.y() * span.z())
        {
            g.h *= 2;
        }
        std::vector<std::pair<std::uint64_t, int>>& kv = kv_;
        kv.resize(g.members.size());
        for (std::size_t m = 0; m < g.members.size(); ++m)
        {
            const int i = g.members[m];
            kv[m] = {g.key(x[i]), i};
        }
        // (key, index) pairs are distinct: either sort gives the same order
        if (!(sameMembers && insertionSorted(kv, 4 * kv.size() + 64)))
        {
            std::sort(kv.begin(), kv.end());
        }
        g.memberKeys.resize(kv.size());
        for (std::size_t m = 0; m < kv.size(); ++m)
        {
            g.memberKeys[m] = kv[m].first;
            g.members[m] = kv[m].second;
        }
        g.buildTable();
        g.staticValid = mobileCount[l] == 0;
        g.generation = generation;
        g.rMaxAll = rMaxAll;
        g.skin = skin;
    }

    // Find the pairs. Thread t handles a contiguous range of i, so the
    // concatenated result is ordered by i whatever the thread count.
    const int nThreads = std::max(1, threads);
    auto& found = found_;
    found.resize(std::size_t(nThreads));
    for (auto& f : found)
    {
        f.clear();
    }
    mine_.resize(std::size_t(nThreads));
    // The particles searched: the moving ones, and every particle when a
    // frozen one has moving ones in its class or a coarser one (a particle
    // searches its class and the coarser ones; a frozen particle needs
    // moving partners).
    bool coarserMobile[maxLevels] = {};
    bool frozenSearch = false;
    for (int l = 0, any = 0; l < maxLevels; ++l)
    {
        any |= mobileCount[l] > 0 ? 1 : 0;
        coarserMobile[l] = any != 0;
        frozenSearch = frozenSearch || (coarserMobile[l] && !still_[std::size_t(l)].empty());
    }
    const std::size_t searched = frozenSearch ? n : moving.size();
    const std::size_t* const movingIndex = moving.data();
    // With more threads, the ranges of i cut at equal shares of the work: a
    // frozen particle whose coarser classes hold no mobile one has nothing
    // to search, a mobile one the cells of its classes (the fines of a
    // frozen bed, at the end of the arrays, would otherwise all fall to
    // the last thread)
    std::vector<std::size_t>& work = workPrefix_;
    work.clear();
    if (nThreads > 1 && frozenSearch)
    {
        work.resize(n + 1);
        work[0] = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            work[i + 1] = work[i] + ((frozen[i] && !coarserMobile[level[i]]) ? 1 : 16);
        }
    }
    // The moving particles of one size class among still ones, all in
    // coarser classes (a frozen bed's fines): the pairs from the moving
    // particles' candidates (searchCandidates). Where every particle moves,
    // the cells as before (the candidates' margins would hold five times
    // the pairs there, for few builds).
    int movingClass = -1;
    bool oneMovingClass = true;
    bool anyStill = false;
    for (int l = 0; l < maxLevels; ++l)
    {
        if (mobileCount[l] > 0)
        {
            oneMovingClass = oneMovingClass && movingClass < 0;
            movingClass = l;
        }
        anyStill = anyStill || !still_[std::size_t(l)].empty();
    }
    if (!frozenSearch && oneMovingClass && movingClass >= 0 && anyStill)
    {
        searchCandidates(x, r, frozen, moving, skin, movingClass, rMaxAll, generation, nThreads, found[0]);
    }
    else
    {
        candValid_ = false;
#pragma omp parallel num_threads(nThreads)
        {
            const int t = omp_get_thread_num();
            const int nt = omp_get_num_threads();
            std::size_t p0 = searched * std::size_t(t) / std::size_t(nt);
            std::size_t p1 = searched * std::size_t(t + 1) / std::size_t(nt);
            if (nt > 1 && work.size() == n + 1)
            {
                const auto at = [&](int q)
                {
                    const std::size_t target = work[n] * std::size_t(q) / std::size_t(nt);
                    return std::size_t(std::lower_bound(work.begin(), work.end(), target) - work.begin());
                };
                p0 = t == 0 ? 0 : std::min(n, at(t));
                p1 = t + 1 == nt ? n : std::min(n, at(t + 1));
            }
            auto& out = found[t];
            std::vector<int>& mine = mine_[std::size_t(t)];
            for (std::size_t p = p0; p < p1; ++p)
            {
                const std::size_t i = frozenSearch ? p : movingIndex[p];
                mine.clear();
                const Vec3 xi = x[i];
                const double ri = r[i];
                const int li = level[i];
                for (int b = 0; b <= li; ++b)
                {
                    const LevelGrid& g = grids[b];
                    // a frozen particle needs mobile partners only
                    if (g.members.empty() || (frozen[i] && mobileCount[b] == 0))
                    {
                        continue;
                    }
                    // the cells the partners' centres can be in: within the
                    // largest cut-off of the class along each axis (a sphere
                    // much smaller than the class's cells, a fine near the
                    // packing, meets 8 to 12 of the 27 around its own), with a
                    // margin for the round-off of the cell index
                    const double reach = (ri + g.rMax + skin) * (1 + 1e-12);
                    const double halfSkin = 0.5 * skin;
                    const bool sameClass = b == li;
                    const bool frozenI = frozen[i] != 0;
                    const bool stillI = (frozen[i] & 1) != 0;
                    const int self = int(i);
                    const int* const members = g.members.data();
                    g.forCellsWithin(xi, reach,
                        [&](std::uint32_t mb, std::uint32_t me)
                        {
                            for (std::uint32_t m = mb; m < me; ++m)
                            {
                                const int j = members[m];
                                if ((sameClass && j <= self) || (frozenI && frozen[j]))
                                {
                                    continue;
                                }
                                // a still partner (frozen, or a ghost of a frozen
                                // particle) never moves: the pair closes by at most
                                // what the moving one moves before the next build,
                                // half the skin (the rebuild test), so half the skin
                                // lists every pair that can touch
                                const bool stillJ = (frozen[j] & 1) != 0;
                                const double cut = ri + r[j] + (stillI != stillJ ? halfSkin : skin);
                                if ((x[j] - xi).squaredNorm() < cut * cut)
                                {
                                    mine.push_back(j);
                                }
                            }
                        });
                }
                std::sort(mine.begin(), mine.end());
                for (int j : mine)
                {
                    out.emplace_back(int(i), j);
                }
            }
        }
    }

    // New CSR, history carried over from the old list, which is kept in
    // prev*_ (its buffers hold the next list: no allocation once the sizes
    // have settled).
    prevStart_.swap(start);
    prevNbr_.swap(nbr);
    prevHist_.swap(hist);

    std::size_t total = 0;
    for (const auto& f : found)
    {
        total += f.size();
    }
    start.resize(n + 1);
    detail::reserveFor(nbr, total);
    detail::reserveFor(hist, total);
    nbr.resize(total);
    hist.resize(total);
    if (rows.capacity() < n)
    {
        rows.reserve(n);
    }
    rows.clear();
    {
        // the start of each row written once: the rows up to one with
        // entries (those before it empty) begin where it does
        std::size_t k = 0;
        std::size_t next = 0;
        for (const auto& f : found)
        {
            for (const auto& pr : f)
            {
                const std::size_t i = std::size_t(pr.first);
                if (i >= next)
                {
                    std::fill(start.begin() + std::ptrdiff_t(next), start.begin() + std::ptrdiff_t(i + 1), k);
                    next = i + 1;
                    rows.push_back(i);
                }
                nbr[k++] = pr.second;
            }
        }
        std::fill(start.begin() + std::ptrdiff_t(next), start.end(), k);
    }

    // Look the pairs up in the old list.
    const std::vector<std::size_t>& oldStart = prevStart_;
    const std::vector<int>& oldNbr = prevNbr_;
    const std::vector<ContactHistory>& oldHist = prevHist_;
    const bool haveOld = oldStart.size() >= 2;
    const std::size_t nRows = rows.size();
#pragma omp parallel for num_threads(nThreads) schedule(dynamic, 128)
    for (std::size_t q = 0; q < nRows; ++q)
    {
        const std::size_t i = rows[q];
        // the old row of i walked along the new one (both ascending)
        std::size_t o0 = 0;
        std::size_t o1 = 0;
        if (haveOld && i + 1 < oldStart.size())
        {
            o0 = oldStart[i];
            o1 = oldStart[i + 1];
        }
        for (std::size_t k = start[i]; k < start[i + 1]; ++k)
        {
            ContactHistory h;
            if (haveOld)
            {
                const int j = nbr[k];
                while (o0 < o1 && oldNbr[o0] < j)
                {
                    ++o0;
                }
                std::size_t o = (o0 < o1 && oldNbr[o0] == j) ? o0 : npos;
                if (o == npos)
                {
                    o = find(oldStart, oldNbr, j, int(i));
                    if (o != npos)
                    {
                        // stored the other way round: history of j on i
                        h.tangential = -oldHist[o].tangential;
                        h.rolling = -oldHist[o].rolling;
                    }
                }
                else
                {
                    h = oldHist[o];
                }
            }
            hist[k] = h;
        }
    }

    detail::reserveFor(forceI, total);
    detail::reserveFor(torqueI, total);
    detail::reserveFor(torqueJ, total);
    detail::reserveFor(touching, total);
    forceI.assign(total, Vec3::Zero());
    torqueI.assign(total, Vec3::Zero());
    torqueJ.assign(total, Vec3::Zero());
    touching.assign(total, 1);
    transposedValid_ = false;
    reserveSpare();
}

void NeighbourList::searchCandidates(const std::vector<Vec3>& x, const std::vector<double>& r,
    const std::vector<char>& frozen, const std::vector<std::size_t>& moving, double skin, int movingClass,
    double rMaxAll, std::uint64_t generation, int threads, std::vector<std::pair<int, int>>& out)
{
    // A moving particle's candidates are the partners found within the
    // pair's cut and a margin when it was at candX_: 3 refresh distances
    // for a moving partner, one for a still one. They are found again when
    // it has moved more than the refresh distance d since. Of a pair of
    // moving particles a and b, let a be the one whose candidates were
    // found last: since then a has moved at most d, b at most 2 d (it was
    // within d of its own candX_ then and is now), so a pair that touches
    // now within its cut was within its cut and 3 d then, and is among a's
    // candidates; a still partner does not move. The pairs are those that
    // pass the test of the cells' search, in the same order.
    const std::size_t n = x.size();
    const double d = candidateRefresh * skin;
    const double d2 = d * d;
    // above the round-off of any distance here
    const double stillMargin = d * (1 + 1e-6);
    const double movingMargin = 3 * d * (1 + 1e-6);
    if (!candValid_ || candGeneration_ != generation || candSkin_ != skin || candRMax_ != rMaxAll
        || candOf_.size() != n)
    {
        candOf_.resize(n);
        candX_.resize(n);
        candOk_.assign(n, 0);
        candStamp_.assign(n, 0);
        candGeneration_ = generation;
        candSkin_ = skin;
        candRMax_ = rMaxAll;
    }
    candValid_ = true;
    ++candSearches_;
    if (candPos_.size() != n)
    {
        candPos_.assign(n, -1);
    }
    const double halfSkin = skin / 2; // a still partner's cut, as in the cells' search
    const detail::LevelGrid* const grids = grids_.data();
    const std::size_t nm = moving.size();
    for (std::size_t p = 0; p < nm; ++p)
    {
        candPos_[moving[p]] = int(p);
    }
    const int nThreads = std::max(1, threads);
    // every thread's pairs cleared here: a team smaller than asked (an
    // OpenMP limit, a nested region) leaves some of them unused
    candPairs_.resize(std::size_t(nThreads));
    for (auto& pairs : candPairs_)
    {
        pairs.clear();
    }
#pragma omp parallel num_threads(nThreads)
    {
        // each thread a share of the candidates found again, then of the tests
#pragma omp for schedule(dynamic, 16)
        for (std::size_t p = 0; p < nm; ++p)
        {
            const std::size_t i = moving[p];
            const Vec3 xi = x[i];
            if (candOk_[i] && (xi - candX_[i]).squaredNorm() <= d2)
            {
                continue;
            }
            // the candidates of i found again, by the cells
            detail::Candidates& c = candOf_[i];
            c.still.clear();
            c.moving.clear();
            const double ri = r[i];
            const bool stillI = (frozen[i] & 1) != 0;
            const bool frozenI = frozen[i] != 0;
            for (int b = 0; b <= movingClass; ++b)
            {
                const detail::LevelGrid& g = grids[b];
                if (g.members.empty())
                {
                    continue;
                }
                // the coarser classes hold still particles only
                const double reach =
                    (ri + g.rMax + skin + (b == movingClass ? movingMargin : stillMargin)) * (1 + 1e-12);
                const int self = int(i);
                const int* const members = g.members.data();
                g.forCellsWithin(xi, reach,
                    [&](std::uint32_t mb, std::uint32_t me)
                    {
                        for (std::uint32_t m = mb; m < me; ++m)
                        {
                            // as in the cells' search: a ghost of a moving
                            // particle (frozen flag 2) pairs only with the
                            // sub-domain's own moving particles
                            const int j = members[m];
                            if (j == self || (frozenI && frozen[j]))
                            {
                                continue;
                            }
                            const bool stillJ = (frozen[j] & 1) != 0;
                            // the cut of the pair's test, and the candidates'
                            const double pairCut = ri + r[j] + (stillI != stillJ ? halfSkin : skin);
                            const double cut = pairCut + (stillJ ? stillMargin : movingMargin);
                            if ((x[j] - xi).squaredNorm() < cut * cut)
                            {
                                if (stillJ)
                                {
                                    c.still.push_back({x[j].x(), x[j].y(), x[j].z(), pairCut * pairCut, j});
                                }
                                else
                                {
                                    c.moving.push_back({pairCut * pairCut, j});
                                }
                            }
                        }
                    });
            }
            candX_[i] = xi;
            candOk_[i] = 1;
            candStamp_[i] = candSearches_;
        }
        // the pairs within their cut now, each in the row the cells' search
        // puts it in: a still partner in the moving particle's row, two moving
        // ones (one class) in the row of the lower index (each pair found once)
        std::vector<std::pair<int, int>>& pairs = candPairs_[std::size_t(omp_get_thread_num())];
#pragma omp for schedule(static)
        for (std::size_t p = 0; p < nm; ++p)
        {
            const std::size_t i = moving[p];
            const Vec3 xi = x[i];
            const detail::Candidates& c = candOf_[i];
            // a still partner in i's row (its place and cut kept with it)
            for (const detail::StillCandidate& s : c.still)
            {
                if ((Vec3(s.x, s.y, s.z) - xi).squaredNorm() < s.cut2)
                {
                    pairs.emplace_back(int(p), s.j);
                }
            }
            // a pair of moving particles tested from the candidates found last
            // (both found at this build, or at the same one: each holds the other)
            const std::uint64_t stampI = candStamp_[i];
            for (const detail::MovingCandidate& m : c.moving)
            {
                const int j = m.j;
                const std::uint64_t stampJ = candStamp_[std::size_t(j)];
                if ((stampI > stampJ || (stampI == stampJ && int(i) < j))
                    && (x[std::size_t(j)] - xi).squaredNorm() < m.cut2)
                {
                    const bool own = j > int(i);
                    const int row = own ? int(p) : candPos_[std::size_t(j)];
                    assert(row >= 0 && "a moving candidate is among the moving particles");
                    pairs.emplace_back(row, own ? j : int(i));
                }
            }
        }
    }
    // the rows (counting sort), each then sorted by partner
    candRowStart_.assign(nm + 1, 0);
    std::size_t total = 0;
    for (const auto& pairs : candPairs_)
    {
        for (const auto& pr : pairs)
        {
            ++candRowStart_[std::size_t(pr.first) + 1];
        }
        total += pairs.size();
    }
    for (std::size_t p = 0; p < nm; ++p)
    {
        candRowStart_[p + 1] += candRowStart_[p];
    }
    candRowFill_.assign(candRowStart_.begin(), candRowStart_.end() - 1);
    candRowNbr_.resize(total);
    for (const auto& pairs : candPairs_)
    {
        for (const auto& pr : pairs)
        {
            candRowNbr_[candRowFill_[std::size_t(pr.first)]++] = pr.second;
        }
    }
    for (std::size_t p = 0; p < nm; ++p)
    {
        const auto b = candRowNbr_.begin() + std::ptrdiff_t(candRowStart_[p]);
        const auto e = candRowNbr_.begin() + std::ptrdiff_t(candRowStart_[p + 1]);
        // a row holds a few entries
        for (auto it = b + (b != e ? 1 : 0); it < e; ++it)
        {
            const int v = *it;
            auto k = it;
            while (k != b && *(k - 1) > v)
            {
                *k = *(k - 1);
                --k;
            }
            *k = v;
        }
        const int i = int(moving[p]);
        for (auto it = b; it != e; ++it)
        {
            out.emplace_back(i, *it);
        }
    }
    for (const std::size_t i : moving)
    {
        candPos_[i] = -1;
    }
}

void NeighbourList::remapCandidates(const std::vector<long>& newIndex, std::size_t first, std::size_t newSize)
{
    // the candidates follow a permutation or a removal of the particles
    // (a pair with a removed particle is dropped): their guarantee does
    // not depend on the indices
    if (!candValid_ || candOf_.size() != newIndex.size())
    {
        candValid_ = false;
        return;
    }
    const std::size_t n = candOf_.size();
    const auto to = [&](std::size_t i) { return i < first ? long(i) : newIndex[i]; };
    candOfScratch_.resize(newSize);
    candXScratch_.resize(newSize);
    candOkScratch_.assign(newSize, 0);
    candStampScratch_.assign(newSize, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const long ni = to(i);
        if (!candOk_[i] || ni < 0)
        {
            continue;
        }
        detail::Candidates& c = candOfScratch_[std::size_t(ni)];
        c.still.clear();
        c.moving.clear();
        for (detail::StillCandidate s : candOf_[i].still)
        {
            const long nj = to(std::size_t(s.j));
            if (nj >= 0)
            {
                s.j = int(nj);
                c.still.push_back(s);
            }
        }
        for (detail::MovingCandidate m : candOf_[i].moving)
        {
            const long nj = to(std::size_t(m.j));
            if (nj >= 0)
            {
                m.j = int(nj);
                c.moving.push_back(m);
            }
        }
        candXScratch_[std::size_t(ni)] = candX_[i];
        candOkScratch_[std::size_t(ni)] = 1;
        candStampScratch_[std::size_t(ni)] = candStamp_[i];
    }
    candOf_.swap(candOfScratch_);
    candX_.swap(candXScratch_);
    candOk_.swap(candOkScratch_);
    candStamp_.swap(candStampScratch_);
    candPos_.assign(newSize, -1);
}

void NeighbourList::findRows()
{
    rows.clear();
    for (std::size_t i = 0; i + 1 < start.size(); ++i)
    {
        if (start[i] != start[i + 1])
        {
            rows.push_back(i);
        }
    }
}

void NeighbourList::reserveSpare()
{
    // the next build writes its list into the buffers of the previous one
    detail::reserveFor(prevStart_, start.size());
    detail::reserveFor(prevNbr_, nbr.size());
    detail::reserveFor(prevHist_, hist.size());
}

void NeighbourList::buildTransposed()
{
    const std::size_t n = particles();
    tStart.assign(n + 1, 0);
    for (int j : nbr)
    {
        ++tStart[std::size_t(j) + 1];
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        tStart[i + 1] += tStart[i];
    }
    detail::reserveFor(tPos, nbr.size());
    tPos.resize(nbr.size());
    count_.assign(n, 0);
    tSplit.assign(n, 0);
    detail::reserveFor(tEntry, nbr.size());
    tEntry.resize(nbr.size());
    for (std::size_t i = 0; i < n; ++i)
    {
        for (std::size_t k = start[i]; k < start[i + 1]; ++k)
        {
            const std::size_t j = std::size_t(nbr[k]);
            const std::size_t q = tStart[j] + count_[j]++;
            tPos[k] = q;
            tEntry[q] = k;
            tSplit[j] += i < j ? 1 : 0;
        }
    }
    for (std::size_t j = 0; j < n; ++j)
    {
        tSplit[j] += tStart[j];
    }
    transposedValid_ = true;
}

void NeighbourList::renumber(const std::vector<long>& newIndex, std::size_t newSize)
{
    remapCandidates(newIndex, 0, newSize);
    for (auto& g : grids_)
    {
        for (int& m : g.members)
        {
            const long ni = newIndex[std::size_t(m)];
            if (ni < 0)
            {
                g.staticValid = false;
            }
            m = int(ni);
        }
        if (!g.staticValid)
        {
            g.members.clear();
        }
    }
    stillValid_ = false;
    // the size classes of the particles that stay
    if (level_.size() == newIndex.size())
    {
        std::size_t o = 0;
        for (std::size_t i = 0; i < level_.size(); ++i)
        {
            if (newIndex[i] >= 0)
            {
                level_[o++] = level_[i];
            }
        }
        level_.resize(o);
    }
    else
    {
        levelGeneration_ = ~std::uint64_t(0);
    }
    const std::size_t n = particles();
    // the new list is written into the buffers of the previous one
    std::vector<std::size_t>& s = prevStart_;
    std::vector<int>& nb = prevNbr_;
    std::vector<ContactHistory>& h = prevHist_;
    s.assign(newSize + 1, 0);
    nb.clear();
    h.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
        const long ni = newIndex[i];
        if (ni < 0)
        {
            continue;
        }
        for (std::size_t k = start[i]; k < start[i + 1]; ++k)
        {
            const long nj = newIndex[std::size_t(nbr[k])];
            if (nj < 0)
            {
                continue;
            }
            nb.push_back(int(nj));
            h.push_back(hist[k]);
            ++s[std::size_t(ni) + 1];
        }
    }
    for (std::size_t i = 0; i < newSize; ++i)
    {
        s[i + 1] += s[i];
    }
    start.swap(s);
    nbr.swap(nb);
    hist.swap(h);
    forceI.assign(nbr.size(), Vec3::Zero());
    torqueI.assign(nbr.size(), Vec3::Zero());
    torqueJ.assign(nbr.size(), Vec3::Zero());
    touching.assign(nbr.size(), 1);
    findRows();
    transposedValid_ = false;
}

void NeighbourList::permute(const std::vector<long>& newIndex, std::size_t first)
{
    remapCandidates(newIndex, first, newIndex.size());
    if (first > 0)
    {
        permuteFrom(newIndex, first);
        return;
    }
    // the cells keep their members (a frozen level stays valid), the
    // particles their size classes (the frozen ones of each class are
    // listed again at the next build, in the new order)
    stillValid_ = false;
    for (auto& g : grids_)
    {
        for (int& m : g.members)
        {
            m = int(newIndex[std::size_t(m)]);
        }
    }
    if (level_.size() == newIndex.size())
    {
        levelScratch_.resize(level_.size());
        for (std::size_t i = 0; i < level_.size(); ++i)
        {
            levelScratch_[std::size_t(newIndex[i])] = level_[i];
        }
        level_.swap(levelScratch_);
    }
    else
    {
        levelGeneration_ = ~std::uint64_t(0);
    }
    // The list can be older than the particle set (particles added since
    // the last build are at the end, without rows).
    const std::size_t n = particles();
    const std::size_t total = newIndex.size();
    if (n > total)
    {
        throw std::logic_error("NeighbourList::permute: the list has more rows than particles");
    }
    if (n == 0)
    {
        clear();
        return;
    }
    // rows in the new order (counting sort), each row sorted by partner
    std::vector<std::size_t>& s = prevStart_;
    std::vector<int>& nb = prevNbr_;
    std::vector<ContactHistory>& h = prevHist_;
    s.assign(total + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        s[std::size_t(newIndex[i]) + 1] += start[i + 1] - start[i];
    }
    for (std::size_t i = 0; i < total; ++i)
    {
        s[i + 1] += s[i];
    }
    nb.resize(nbr.size());
    h.resize(hist.size());
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t r = std::size_t(newIndex[i]);
        std::size_t o = s[r];
        for (std::size_t k = start[i]; k < start[i + 1]; ++k, ++o)
        {
            nb[o] = int(newIndex[std::size_t(nbr[k])]);
            h[o] = hist[k];
        }
        sortRow(nb, h, s[r], o);
    }
    start.swap(s);
    nbr.swap(nb);
    hist.swap(h);
    findRows();
    transposedValid_ = false;
}

void NeighbourList::permuteFrom(const std::vector<long>& newIndex, std::size_t first)
{
    // the cells keep their members, the particles before first their
    // places (and the frozen ones of each class their lists)
    for (auto& g : grids_)
    {
        for (int& m : g.members)
        {
            if (std::size_t(m) >= first)
            {
                m = int(newIndex[std::size_t(m)]);
            }
        }
    }
    const std::size_t total = newIndex.size();
    if (level_.size() == total)
    {
        levelScratch_.assign(level_.begin() + std::ptrdiff_t(first), level_.end());
        for (std::size_t i = first; i < total; ++i)
        {
            level_[std::size_t(newIndex[i])] = levelScratch_[i - first];
        }
    }
    else
    {
        levelGeneration_ = ~std::uint64_t(0);
    }
    const std::size_t n = particles();
    if (n > total)
    {
        throw std::logic_error("NeighbourList::permute: the list has more rows than particles");
    }
    if (n == 0)
    {
        clear();
        return;
    }
    // the rows before first stay; their partners from first on renumbered
    const std::size_t keep = std::min(first, n);
    for (std::size_t i : rows)
    {
        if (i >= keep)
        {
            break;
        }
        bool changed = false;
        for (std::size_t k = start[i]; k < start[i + 1]; ++k)
        {
            if (std::size_t(nbr[k]) >= first)
            {
                nbr[k] = int(newIndex[std::size_t(nbr[k])]);
                changed = true;
            }
        }
        if (changed)
        {
            sortRow(nbr, hist, start[i], start[i + 1]);
        }
    }
    // the rows from first on in the new order (counting sort), after them
    // (a list older than the particle set has no rows for the last ones)
    const std::size_t base = start[keep];
    std::vector<std::size_t>& s = prevStart_;
    std::vector<int>& nb = prevNbr_;
    std::vector<ContactHistory>& h = prevHist_;
    s.assign(total - keep + 1, 0);
    for (std::size_t i = keep; i < n; ++i)
    {
        s[std::size_t(newIndex[i]) - keep + 1] += start[i + 1] - start[i];
    }
    s[0] = base;
    for (std::size_t q = 0; q + keep < total; ++q)
    {
        s[q + 1] += s[q];
    }
    const std::size_t end = start[n];
    nb.resize(end - base);
    h.resize(end - base);
    for (std::size_t i = keep; i < n; ++i)
    {
        const std::size_t r = std::size_t(newIndex[i]) - keep;
        std::size_t o = s[r] - base;
        for (std::size_t k = start[i]; k < start[i + 1]; ++k, ++o)
        {
            nb[o] = int(newIndex[std::size_t(nbr[k])]);
            h[o] = hist[k];
        }
    }
    std::copy(nb.begin(), nb.end(), nbr.begin() + std::ptrdiff_t(base));
    std::copy(h.begin(), h.end(), hist.begin() + std::ptrdiff_t(base));
    start.resize(total + 1);
    std::copy(s.begin(), s.end(), start.begin() + std::ptrdiff_t(keep));
    for (std::size_t r = keep; r < total; ++r)
    {
        sortRow(nbr, hist, start[r], start[r + 1]);
    }
    // the rows with entries: those before first, then the moved ones
    rows.erase(std::lower_bound(rows.begin(), rows.end(), keep), rows.end());
    for (std::size_t r = keep; r < total; ++r)
    {
        if (start[r] != start[r + 1])
        {
            rows.push_back(r);
        }
    }
    transposedValid_ = false;
}

std::size_t NeighbourList::memoryBytes() const
{
    std::size_t bytes =
        start.capacity() * sizeof(std::size_t) + nbr.capacity() * sizeof(int) + hist.capacity() * sizeof(ContactHistory)
        + tStart.capacity() * sizeof(std::size_t) + (tPos.capacity() + tSplit.capacity()) * sizeof(std::size_t)
        + (forceI.capacity() + torqueI.capacity() + torqueJ.capacity()) * sizeof(Vec3)
        + tEntry.capacity() * sizeof(std::size_t) + touching.capacity() + count_.capacity() * sizeof(std::size_t)
        + prevStart_.capacity() * sizeof(std::size_t) + prevNbr_.capacity() * sizeof(int)
        + prevHist_.capacity() * sizeof(ContactHistory) + kv_.capacity() * sizeof(kv_[0])
        + (level_.capacity() + levelScratch_.capacity()) * sizeof(int) + workPrefix_.capacity() * sizeof(std::size_t)
        + batches.capacity() * sizeof(detail::ContactBatch) + rows.capacity() * sizeof(std::size_t);
    for (const auto& s : still_)
    {
        bytes += s.capacity() * sizeof(int);
    }
    for (const auto& f : found_)
    {
        bytes += f.capacity() * sizeof(f[0]);
    }
    for (const auto& m : mine_)
    {
        bytes += m.capacity() * sizeof(int);
    }
    for (const auto& g : grids_)
    {
        bytes += g.members.capacity() * sizeof(int) + g.memberKeys.capacity() * sizeof(std::uint64_t)
                 + g.tableKey.capacity() * sizeof(std::uint64_t)
                 + (g.tableBegin.capacity() + g.tableEnd.capacity()) * sizeof(std::uint32_t);
    }
    // the fines' candidates, and their copy of the last renumbering
    for (const auto* of : {&candOf_, &candOfScratch_})
    {
        bytes += of->capacity() * sizeof(detail::Candidates);
        for (const detail::Candidates& c : *of)
        {
            bytes += c.still.capacity() * sizeof(detail::StillCandidate)
                     + c.moving.capacity() * sizeof(detail::MovingCandidate);
        }
    }
    bytes +=
        (candX_.capacity() + candXScratch_.capacity()) * sizeof(Vec3) + candOk_.capacity() + candOkScratch_.capacity()
        + (candStamp_.capacity() + candStampScratch_.capacity()) * sizeof(std::uint64_t)
        + candPos_.capacity() * sizeof(int) + (candRowStart_.capacity() + candRowFill_.capacity()) * sizeof(std::size_t)
        + candRowNbr_.capacity() * sizeof(int);
    for (const auto& pairs : candPairs_)
    {
        bytes += pairs.capacity() * sizeof(pairs[0]);
    }
    return bytes;
}

} // namespace dem

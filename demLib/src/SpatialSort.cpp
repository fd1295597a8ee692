// dem::System: particles reordered along a Morton (Z-order) curve of their
// cells, so that neighbours in space are neighbours in memory.
#include "demLib/System.hpp"

#include "NeighbourList.hpp"

#include <algorithm>
#include <type_traits>
#include <cstdint>
#include <vector>

namespace dem
{

namespace
{

/// The bits of v (21 used) spread to every third bit.
std::uint64_t spreadBits3(std::uint64_t v)
{
    v &= 0x1fffffULL;
    v = (v | (v << 32)) & 0x1f00000000ffffULL;
    v = (v | (v << 16)) & 0x1f0000ff0000ffULL;
    v = (v | (v << 8)) & 0x100f00f00f00f00fULL;
    v = (v | (v << 4)) & 0x10c30c30c30c30c3ULL;
    v = (v | (v << 2)) & 0x1249249249249249ULL;
    return v;
}

} // namespace

void System::sortParticles()
{
    const std::size_t n = p_.size();
    // cells of the largest diameter plus the skin (those of the largest
    // size class of the neighbour search), fixed in space from domainMin;
    // the radii change only with the particle set
    const bool sameSet = sortKeyLayout_ == layout_ && sortKeyGeneration_ == generation_ && frozenSortKey_.size() == n;
    double rMax = sortRMax_;
    if (!sameSet)
    {
        rMax = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            rMax = std::max(rMax, p_.radius[i]);
        }
        sortRMax_ = rMax;
    }
    const Vec3 lo = sim_.domainMin;
    const double inv = 1.0 / (2 * rMax + skin_);
    // the keys of frozen particles (which do not move) are those of the
    // last build while the particles keep their places, and so are the
    // descents between two of them: the test then passes over the moving
    // particles only
    auto& cached = frozenSortKey_;
    const bool keep = sameSet && sortKeyInv_ == inv;
    cached.resize(n);
    const char* const frozen = frozen_.data(); // 1 frozen, 3 the ghost of a frozen particle
    const Vec3* const x = p_.x.data();
    const auto keyOf = [&](std::size_t i)
    {
        const Vec3 c = (x[i] - lo) * inv;
        const auto cell = [](double u) { return std::uint64_t(std::clamp(u, 0.0, double(0x1fffff))); };
        // the moving particles after the frozen ones (bit 63; the curve
        // uses 63): a frozen packing stays where it is when its fines are
        // sorted, and the fines lie together, in the order of the curve
        const std::uint64_t movingLast = (frozen[i] & 1) == 0 ? std::uint64_t(1) << 63 : 0;
        return spreadBits3(cell(c.x())) | (spreadBits3(cell(c.y())) << 1) | (spreadBits3(cell(c.z())) << 2) | movingLast;
    };
    std::size_t descents = 0;
    if (keep)
    {
        const std::vector<std::size_t>& moving = movingIndex();
        const std::size_t nm = moving.size();
        for (std::size_t q = 0; q < nm; ++q)
        {
            cached[moving[q]] = keyOf(moving[q]);
        }
        // each pair of neighbours in the arrays with a moving particle once
        descents = frozenDescents_;
        for (std::size_t q = 0; q < nm; ++q)
        {
            const std::size_t i = moving[q];
            descents += (i > 0 && cached[i] < cached[i - 1]) ? 1 : 0;
            const bool nextMoving = q + 1 < nm && moving[q + 1] == i + 1;
            descents += (i + 1 < n && !nextMoving && cached[i + 1] < cached[i]) ? 1 : 0;
        }
    }
    else
    {
        frozenDescents_ = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            cached[i] = keyOf(i);
            const std::size_t d = (i > 0 && cached[i] < cached[i - 1]) ? 1 : 0;
            descents += d;
            frozenDescents_ += (i > 0 && (frozen[i] & 1) != 0 && (frozen[i - 1] & 1) != 0) ? d : 0;
        }
    }
    sortKeyLayout_ = layout_;
    sortKeyGeneration_ = generation_;
    sortKeyInv_ = inv;
    // Reorder only when an eighth of the moving particles are out of order
    // (a state function, so a restarted run sorts when the uninterrupted
    // one does): the few fines that change cell between two rebuilds are
    // not worth a permutation. (Counted against the moving particles, not
    // all: the fines of a frozen bed are then kept in the order of the
    // curve, so that each thread's share of them is a region of space, and
    // the threads exchange the state of few particles at every step.)
    const std::vector<std::size_t>& moving = movingIndex();
    const std::size_t nm = moving.size();
    if (nm == 0 || 8 * descents <= nm)
    {
        return;
    }
    // With the frozen particles in order before every moving one (as a
    // sort leaves them while the particle set stands), only the moving
    // ones are sorted and moved: the frozen keep their places.
    const std::size_t first = (frozenDescents_ == 0 && moving.front() == n - nm) ? n - nm : 0;
    auto& keys = sortKeys_;
    keys.resize(n - first);
    for (std::size_t i = first; i < n; ++i)
    {
        keys[i - first] = {cached[i], std::uint32_t(i)};
    }
    std::sort(keys.begin(), keys.end());
    std::vector<long>& newIndex = newIndexScratch_;
    newIndex.resize(n);
    for (std::size_t i = 0; i < first; ++i)
    {
        newIndex[i] = long(i);
    }
    for (std::size_t k = 0; k < keys.size(); ++k)
    {
        newIndex[keys[k].second] = long(first + k);
    }
    // gather each array's moved part through the order into a buffer and
    // swap (the whole array) or copy it back (the moved part only): the
    // buffer then holds the old array, the next one of its type is written
    // into it (no allocation once the sizes have settled)
    const auto permute = [&](auto& v, auto& buffer)
    {
        if (first == 0)
        {
            buffer.resize(n);
            for (std::size_t k = 0; k < n; ++k)
            {
                buffer[k] = v[keys[k].second];
            }
            v.swap(buffer);
            return;
        }
        buffer.assign(v.begin() + std::ptrdiff_t(first), v.end());
        for (std::size_t k = 0; k < keys.size(); ++k)
        {
            v[first + k] = buffer[keys[k].second - first];
        }
    };
    forEachStateArray(
        [&](auto& v)
        {
            using T = typename std::decay_t<decltype(v)>::value_type;
            if constexpr (std::is_same_v<T, std::int64_t>)
                permute(v, sortId_);
            else if constexpr (std::is_same_v<T, int>)
                permute(v, sortInt_);
            else if constexpr (std::is_same_v<T, double>)
                permute(v, sortDouble_);
            else if constexpr (std::is_same_v<T, Vec3>)
                permute(v, sortVec_);
            else if constexpr (std::is_same_v<T, char>)
                permute(v, sortChar_);
            else if constexpr (std::is_same_v<T, ContactHistory>)
                permute(v, sortHist_);
            else
                static_assert(std::is_same_v<T, void>, "a per-particle array of a type without a sort buffer");
        });
    list_->permute(newIndex, first);
    ++layout_;
    if (first == 0)
    {
        nearGeneration_ = ~std::uint64_t(0); // the walls and guards of every particle made again
        return;
    }
    // the frozen kept their places: their keys and walls stand (those of
    // the moving ones are made again at every build)
    for (std::size_t k = 0; k < keys.size(); ++k)
    {
        cached[first + k] = keys[k].first;
    }
    sortKeyLayout_ = layout_;
}

} // namespace dem

// dem::System: particles added, frozen, released and removed (exits and
// removals compact every per-particle array).
#include "demLib/System.hpp"

#include "NeighbourList.hpp"
#include "Text.hpp"
#include "demLib/Error.hpp"

#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <cmath>
#include <limits>
#include <omp.h>

namespace dem
{

using detail::fmt;
using detail::joinNames;

double System::groupDiameter(int group, double u) const
{
    const GroupParams& g = groups_.at(std::size_t(group));
    if (g.diameterMin != 0 || g.diameterMax != 0)
    {
        return g.diameterMin + u * (g.diameterMax - g.diameterMin);
    }
    return g.diameter;
}

std::int64_t System::addParticle(
    int group, double diameter, const Vec3& x, const Vec3& v, const Vec3& omega, std::int64_t id)
{
    if (group < 0 || std::size_t(group) >= groups_.size())
    {
        throw ParameterError("group", "index " + std::to_string(group) + " out of range");
    }
    if (!(diameter > 0) || !std::isfinite(diameter))
    {
        throw ParameterError("diameter", "must be > 0, got " + fmt(diameter));
    }
    if (!x.allFinite() || !v.allFinite() || !omega.allFinite())
    {
        throw ParameterError("position", "position and velocities must be finite");
    }
    const GroupParams& g = groups_[std::size_t(group)];
    const MaterialParams& m = materials_[std::size_t(groupMaterial_[std::size_t(group)])];
    const double r = 0.5 * diameter;
    const double mass = m.density * M_PI * diameter * diameter * diameter / 6.0;
    if (id < 0)
    {
        id = nextId_;
    }
    nextId_ = std::max(nextId_, id + 1);
    // every per-particle array one longer, then the new particle's values
    const auto append = [](auto& v)
    {
        using T = typename std::decay_t<decltype(v)>::value_type;
        if constexpr (std::is_arithmetic_v<T>)
            v.push_back(T(0));
        else if constexpr (std::is_same_v<T, Vec3>)
            v.push_back(Vec3::Zero());
        else
            v.emplace_back();
    };
    forEachStateArray(append);
    forEachDerivedArray(append);
    const std::size_t i = p_.size() - 1;
    p_.id[i] = id;
    p_.group[i] = group;
    p_.radius[i] = r;
    p_.mass[i] = mass;
    p_.invMass[i] = g.frozen ? 0.0 : 1.0 / mass;
    p_.invInertia[i] = g.frozen ? 0.0 : 1.0 / (0.4 * mass * r * r);
    p_.x[i] = x;
    p_.v[i] = g.frozen ? Vec3::Zero() : v;
    p_.omega[i] = g.frozen ? Vec3::Zero() : omega;
    xAtBuild_[i] = x;
    frozen_[i] = g.frozen ? 1 : 0;
    wallNear_[i] = ~std::uint64_t(0);
    guardNear_[i] = 1;
    particlesChanged_ = true;
    ++generation_;
    return id;
}

void System::setGroupFrozen(int group, bool frozen)
{
    if (group < 0 || std::size_t(group) >= groups_.size())
    {
        throw ParameterError("group", "index " + std::to_string(group) + " out of range");
    }
    groups_[std::size_t(group)].frozen = frozen;
    for (std::size_t i = 0; i < p_.size(); ++i)
    {
        if (p_.group[i] != group)
        {
            continue;
        }
        frozen_[i] = frozen ? 1 : 0;
        if (frozen)
        {
            p_.invMass[i] = 0;
            p_.invInertia[i] = 0;
            p_.v[i].setZero();
            p_.omega[i].setZero();
        }
        else
        {
            const double r = p_.radius[i];
            p_.invMass[i] = 1.0 / p_.mass[i];
            p_.invInertia[i] = 1.0 / (0.4 * p_.mass[i] * r * r);
        }
    }
    accClean_ = false; // a particle frozen now may hold a sum
    particlesChanged_ = true;
    ++generation_;
}

void System::applyExits()
{
    if (!exit_.enabled)
    {
        return;
    }
    const std::size_t n = p_.size();
    // A sub-domain's ghosts (frozen flag 2 and 3) leave with their owner:
    // the owner records the exit, and the ghosts go after it
    // (DecomposedSystem::afterExits). Tested here, a ghost below the plane
    // in a step with an own exit would be recorded twice.
    const auto leaves = [&](std::size_t i)
    {
        return frozen_[i] < 2 && exitGroup_[std::size_t(p_.group[i])] && (p_.x[i] - exit_.point).dot(exit_.normal) < 0;
    };
    bool any = false;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (leaves(i))
        {
            any = true;
            break;
        }
    }
    if (!any)
    {
        return;
    }
    removed_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (leaves(i))
        {
            removed_[i] = 1;
            exits_.push_back({p_.id[i], p_.group[i], time_, p_.x[i], p_.v[i]});
        }
    }
    compactRemoved();
}

long System::indexOfId(std::int64_t id) const
{
    const std::size_t n = p_.size();
    if (idIndexGeneration_ != generation_ || idIndexLayout_ != layout_ || idIndexSize_ != n)
    {
        std::int64_t maxId = -1;
        for (std::size_t i = 0; i < n; ++i)
        {
            maxId = std::max(maxId, p_.id[i]);
        }
        idIndex_.clear();
        idSorted_.clear();
        if (maxId < std::int64_t(4 * n + 1024))
        {
            // identifiers from 0 up, a few gaps (the ones that left)
            idIndex_.assign(std::size_t(maxId + 1), -1);
            for (std::size_t i = 0; i < n; ++i)
            {
                if (p_.id[i] >= 0)
                {
                    idIndex_[std::size_t(p_.id[i])] = long(i);
                }
            }
        }
        else
        {
            idSorted_.reserve(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                idSorted_.emplace_back(p_.id[i], long(i));
            }
            std::sort(idSorted_.begin(), idSorted_.end());
        }
        idIndexGeneration_ = generation_;
        idIndexLayout_ = layout_;
        idIndexSize_ = n;
    }
    long i = -1;
    if (!idSorted_.empty())
    {
        const auto it =
            std::lower_bound(idSorted_.begin(), idSorted_.end(), std::make_pair(id, std::numeric_limits<long>::min()));
        i = (it != idSorted_.end() && it->first == id) ? it->second : -1;
    }
    else if (id >= 0 && std::size_t(id) < idIndex_.size())
    {
        i = idIndex_[std::size_t(id)];
    }
    return (i >= 0 && p_.id[std::size_t(i)] == id) ? i : -1;
}

void System::removeParticles(const std::vector<char>& remove)
{
    if (remove.size() != p_.size())
    {
        throw ParameterError("remove", "mask size does not match the particle count");
    }
    removed_ = remove;
    compactRemoved();
}

void System::compactRemoved()
{
    const std::size_t n = p_.size();
    std::vector<long>& newIndex = newIndexScratch_;
    newIndex.assign(n, -1);
    std::size_t m = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!removed_[i])
        {
            newIndex[i] = long(m++);
        }
    }
    // The forces of the others lose the contributions of the removed
    // particles (the rest of the stored forces stays valid).
    if (forcesValid_)
    {
        const NeighbourList& L = *list_;
        for (std::size_t i = 0; i < n && i + 1 < L.start.size(); ++i)
        {
            for (std::size_t k = L.start[i]; k < L.start[i + 1]; ++k)
            {
                const std::size_t j = std::size_t(L.nbr[k]);
                if (removed_[i] == removed_[j] || !L.touching[k])
                {
                    continue;
                }
                if (!removed_[i])
                {
                    p_.force[i] -= L.forceI[k];
                    p_.contactForce[i] -= L.forceI[k];
                    p_.torque[i] -= L.torqueI[k];
                }
                else
                {
                    p_.force[j] += L.forceI[k];
                    p_.contactForce[j] += L.forceI[k];
                    p_.torque[j] -= L.torqueJ[k];
                }
            }
        }
    }
    auto compact = [&](auto& v)
    {
        std::size_t o = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!removed_[i])
            {
                v[o++] = v[i];
            }
        }
        v.resize(m);
    };
    forEachStateArray(compact);
    forEachDerivedArray(compact);
    ++layout_;
    list_->renumber(newIndex, m);
    stats_.neighbourPairs = list_->size();
    refreshMobileIndex();
}

} // namespace dem

// dem::System: the checkpoint, the full state in binary (a run restarted
// from it continues bit for bit), written crash-safe with its length and
// checksum in the header so that a damaged file is recognised.
#include "demLib/System.hpp"

#include "NeighbourList.hpp"
#include "demLib/Error.hpp"

#include "demLib/AtomicFile.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace dem
{

namespace
{

template<class T>
void writeVector(std::ostream& os, const std::vector<T>& v)
{
    const std::uint64_t n = v.size();
    os.write(reinterpret_cast<const char*>(&n), sizeof(n));
    if (n)
    {
        os.write(reinterpret_cast<const char*>(v.data()), std::streamsize(n * sizeof(T)));
    }
}

template<class T>
void readVector(std::istream& is, std::vector<T>& v, const std::string& path)
{
    std::uint64_t n = 0;
    is.read(reinterpret_cast<char*>(&n), sizeof(n));
    if (!is || n > (std::uint64_t(1) << 40))
    {
        throw CheckpointDamaged(path + ": truncated or corrupt checkpoint");
    }
    v.resize(n);
    if (n)
    {
        is.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
    }
    if (!is)
    {
        throw CheckpointDamaged(path + ": truncated checkpoint");
    }
}

template<class T>
void writePod(std::ostream& os, const T& v)
{
    os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template<class T>
void readPod(std::istream& is, T& v, const std::string& path)
{
    is.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!is)
    {
        throw CheckpointDamaged(path + ": truncated checkpoint");
    }
}

// Format 5: magic, payload length (uint64), FNV-1a 64 of the payload
// (uint64), payload. Format 4 (read still): magic, payload, no check.
constexpr char checkpointMagic[8] = {'D', 'E', 'M', 'L', 'I', 'B', 'C', '5'};
constexpr char checkpointMagic4[8] = {'D', 'E', 'M', 'L', 'I', 'B', 'C', '4'};
constexpr std::size_t headerBytes = sizeof(checkpointMagic) + 2 * sizeof(std::uint64_t);

std::uint64_t fnv1a64(const char* data, std::size_t n)
{
    std::uint64_t h = 14695981039346656037ull;
    for (std::size_t i = 0; i < n; ++i)
    {
        h ^= std::uint8_t(data[i]);
        h *= 1099511628211ull;
    }
    return h;
}

std::string hex(std::uint64_t v)
{
    char buf[24];
    std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

// The payload of the checkpoint at path, checked: throws CheckpointDamaged or
// IoError naming the file and what is wrong
std::string checkedPayload(const std::string& path)
{
    std::ifstream is(path, std::ios::binary);
    if (!is)
    {
        throw IoError(path + ": cannot open checkpoint");
    }
    std::string bytes((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
    if (is.bad())
    {
        throw IoError(path + ": read error");
    }
    if (bytes.empty())
    {
        throw CheckpointDamaged(path + ": empty checkpoint (0 bytes): the write was cut short");
    }
    if (bytes.size() >= sizeof(checkpointMagic4)
        && std::memcmp(bytes.data(), checkpointMagic4, sizeof(checkpointMagic4)) == 0)
    {
        // the previous format: no length or checksum, checked while parsed
        return bytes.substr(sizeof(checkpointMagic4));
    }
    if (bytes.size() < sizeof(checkpointMagic) || std::memcmp(bytes.data(), checkpointMagic, sizeof(checkpointMagic)) != 0)
    {
        if (bytes.size() < sizeof(checkpointMagic)
            && std::memcmp(bytes.data(), checkpointMagic, bytes.size()) == 0)
        {
            throw CheckpointDamaged(path + ": truncated checkpoint (" + std::to_string(bytes.size())
                                    + " bytes, not even the header)");
        }
        throw IoError(path + ": not a demLib checkpoint (bad magic)");
    }
    if (bytes.size() < headerBytes)
    {
        throw CheckpointDamaged(path + ": truncated checkpoint (" + std::to_string(bytes.size()) + " bytes, the header alone is "
                                + std::to_string(headerBytes) + ")");
    }
    std::uint64_t length = 0;
    std::uint64_t sum = 0;
    std::memcpy(&length, bytes.data() + sizeof(checkpointMagic), sizeof(length));
    std::memcpy(&sum, bytes.data() + sizeof(checkpointMagic) + sizeof(length), sizeof(sum));
    const std::uint64_t have = bytes.size() - headerBytes;
    if (have < length)
    {
        throw CheckpointDamaged(path + ": truncated checkpoint (" + std::to_string(bytes.size()) + " bytes of the "
                                + std::to_string(length + headerBytes) + " written)");
    }
    if (have > length)
    {
        throw CheckpointDamaged(path + ": damaged checkpoint (" + std::to_string(bytes.size()) + " bytes where its header says "
                                + std::to_string(length + headerBytes) + ")");
    }
    const std::uint64_t actual = fnv1a64(bytes.data() + headerBytes, bytes.size() - headerBytes);
    if (actual != sum)
    {
        throw CheckpointDamaged(path + ": damaged checkpoint (checksum " + hex(actual) + " where " + hex(sum)
                                + " was written: the content changed after the write)");
    }
    return bytes.substr(headerBytes);
}

} // namespace

void System::verifyCheckpoint(const std::string& path)
{
    checkedPayload(path);
}

void System::writeCheckpoint(const std::string& path) const
{
    std::ostringstream os(std::ios::binary);
    // the header: magic, then the length and the checksum, set at the end
    os.write(checkpointMagic, sizeof(checkpointMagic));
    writePod(os, std::uint64_t(0));
    writePod(os, std::uint64_t(0));
    writePod(os, std::uint64_t(materials_.size()));
    writePod(os, std::uint64_t(groups_.size()));
    writePod(os, std::uint64_t(walls_.size()));
    auto writeName = [&](const std::string& name)
    {
        writePod(os, std::uint64_t(name.size()));
        os.write(name.data(), std::streamsize(name.size()));
    };
    for (const auto& m : materials_)
    {
        writeName(m.name);
    }
    for (const auto& g : groups_)
    {
        writeName(g.name);
        writePod(os, char(g.frozen ? 1 : 0));
    }
    for (const auto& w : walls_)
    {
        writeName(w.name);
    }
    writePod(os, time_);
    writePod(os, step_);
    writePod(os, dt_);
    writePod(os, skin_);
    writePod(os, nextId_);
    writePod(os, char(particlesChanged_ ? 1 : 0));
    writePod(os, char(forcesValid_ ? 1 : 0));
    // the per-particle arrays with the neighbour list between them
    forEachStateArray([&](const auto& v) { writeVector(os, v); },
        [&]
        {
            writeVector(os, list_->start);
            writeVector(os, list_->nbr);
            writeVector(os, list_->hist);
        });
    // exit events field by field (the struct has padding bytes)
    writePod(os, std::uint64_t(exits_.size()));
    for (const ExitEvent& e : exits_)
    {
        writePod(os, e.id);
        writePod(os, std::int64_t(e.group));
        writePod(os, e.time);
        writePod(os, e.position);
        writePod(os, e.velocity);
    }
    if (!os)
    {
        throw IoError(path + ": cannot assemble the checkpoint in memory");
    }
    std::string file = os.str();
    const std::uint64_t length = file.size() - headerBytes;
    const std::uint64_t sum = fnv1a64(file.data() + headerBytes, length);
    std::memcpy(&file[sizeof(checkpointMagic)], &length, sizeof(length));
    std::memcpy(&file[sizeof(checkpointMagic) + sizeof(length)], &sum, sizeof(sum));
    writeFileAtomically(path, file);
}

void System::readCheckpoint(const std::string& path)
{
    std::istringstream is(checkedPayload(path), std::ios::binary);
    std::uint64_t nm, ng, nw;
    readPod(is, nm, path);
    readPod(is, ng, path);
    readPod(is, nw, path);
    if (nm != materials_.size() || ng != groups_.size() || nw != walls_.size())
    {
        throw IoError(path + ": written with " + std::to_string(nm) + " materials, " + std::to_string(ng) + " groups, "
                      + std::to_string(nw) + " walls; the case has " + std::to_string(materials_.size()) + ", "
                      + std::to_string(groups_.size()) + ", " + std::to_string(walls_.size()));
    }
    auto readName = [&](const std::string& expected, const std::string& what)
    {
        std::uint64_t len = 0;
        readPod(is, len, path);
        if (len > 4096)
        {
            throw CheckpointDamaged(path + ": corrupt checkpoint (name length)");
        }
        std::string name(len, '\0');
        is.read(name.data(), std::streamsize(len));
        if (!is)
        {
            throw CheckpointDamaged(path + ": truncated checkpoint");
        }
        if (name != expected)
        {
            throw IoError(path + ": written with " + what + " '" + name + "' where the case has '" + expected
                          + "' (same names, same order needed)");
        }
    };
    for (const auto& m : materials_)
    {
        readName(m.name, "material");
    }
    for (auto& g : groups_)
    {
        readName(g.name, "group");
        char f = 0;
        readPod(is, f, path);
        g.frozen = f != 0;
    }
    for (const auto& w : walls_)
    {
        readName(w.name, "wall");
    }
    readPod(is, time_, path);
    readPod(is, step_, path);
    readPod(is, dt_, path);
    readPod(is, skin_, path);
    readPod(is, nextId_, path);
    char changed = 0;
    char valid = 0;
    readPod(is, changed, path);
    readPod(is, valid, path);
    forEachStateArray([&](auto& v) { readVector(is, v, path); },
        [&]
        {
            readVector(is, list_->start, path);
            readVector(is, list_->nbr, path);
            readVector(is, list_->hist, path);
        });
    std::uint64_t nExits = 0;
    readPod(is, nExits, path);
    if (nExits > (std::uint64_t(1) << 40))
    {
        throw CheckpointDamaged(path + ": corrupt checkpoint (exit count)");
    }
    exits_.resize(nExits);
    for (ExitEvent& e : exits_)
    {
        std::int64_t g = 0;
        readPod(is, e.id, path);
        readPod(is, g, path);
        e.group = int(g);
        readPod(is, e.time, path);
        readPod(is, e.position, path);
        readPod(is, e.velocity, path);
    }
    for (int gi : p_.group)
    {
        if (gi < 0 || std::size_t(gi) >= groups_.size())
        {
            throw CheckpointDamaged(path + ": corrupt checkpoint (particle group index out of range)");
        }
    }
    // the arrays must fit together before anything indexes them
    const std::size_t n = p_.id.size();
    bool ok = true;
    forEachStateArray([&](const auto& v) { ok = ok && v.size() == n; });
    ok = ok && list_->nbr.size() == list_->hist.size() && !list_->start.empty() && list_->start.front() == 0
         && list_->start.back() == list_->nbr.size()
         // the list of the last step, or (written after particles were added,
         // before the next step, which rebuilds it) one of fewer particles
         && (list_->start.size() == n + 1 || (changed != 0 && list_->start.size() <= n + 1));
    for (std::size_t i = 0; ok && i + 1 < list_->start.size(); ++i)
    {
        ok = list_->start[i] <= list_->start[i + 1];
    }
    for (std::size_t k = 0; ok && k < list_->nbr.size(); ++k)
    {
        ok = list_->nbr[k] >= 0 && std::size_t(list_->nbr[k]) < n;
    }
    if (!ok)
    {
        throw CheckpointDamaged(path + ": corrupt checkpoint (array sizes or neighbour indices do not fit together)");
    }
    list_->finishRestore();
    // another particle set: the mobile index and the rows with entries
    // made from it before the walls within reach and the threads' shares
    ++generation_;
    refreshMobileIndex();
    nearGeneration_ = ~std::uint64_t(0); // every particle's walls and guards from the restored state
    updateWallNear(false);
    stats_.neighbourPairs = list_->size();
    if (sim_.timeStep > 0)
    {
        dt_ = sim_.timeStep;
    }
    // as it was when written: a checkpoint taken after particles were added
    // or a group frozen, before the next step, rebuilds on the next step
    particlesChanged_ = changed != 0 || !(dt_ > 0);
    forcesValid_ = valid != 0;
}

} // namespace dem

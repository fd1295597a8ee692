// Particle output for ParaView: VTK XML PolyData (.vtp) per write time and a
// .pvd series that lists them with their times.
#pragma once

#include "demLib/Vec.hpp"

#include <string>
#include <utility>
#include <vector>

namespace dem
{

class System;

/// An extra vector point-data array of the .vtp (e.g. the gas drag of each
/// particle in the coupled mode): one value per particle, in the order of
/// System::particles().
struct VtpVectorArray
{
    std::string name;
    const std::vector<Vec3>* values = nullptr;
};

/// Write the particles of s as VTK XML PolyData (ASCII): points at the
/// centres, vertex cells, point data id, group, diameter, velocity,
/// angularVelocity, contactForce, externalForce, then the extra arrays.
/// Throws IoError when an extra array's size is not the particle count.
/// Crash-safe: written to path.tmp, flushed and renamed over path.
void writeVtp(const std::string& path, const System& s, const std::vector<VtpVectorArray>& extra = {});

/// A .pvd collection file rewritten in full each time an entry is added
/// (crash-safe, as writeVtp).
class PvdSeries
{
public:
    explicit PvdSeries(std::string path) : path_(std::move(path)) {}
    /// Add (time, file relative to the .pvd's folder) and rewrite the .pvd.
    void add(double time, const std::string& file);
    /// Drop entries later than time (on restart), without rewriting.
    void truncateAfter(double time);
    const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }
    void write() const;

private:
    std::string path_;
    std::vector<std::pair<double, std::string>> entries_;
};

} // namespace dem

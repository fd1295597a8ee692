#include "demLib/VtkWriter.hpp"

#include "demLib/AtomicFile.hpp"
#include "demLib/Error.hpp"
#include "demLib/System.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>

namespace dem
{

namespace
{

void writeVectors(std::ostream& os, const char* name, const std::vector<Vec3>& v)
{
    os << "        <DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    char buf[96];
    for (const Vec3& a : v)
    {
        std::snprintf(buf, sizeof(buf), "%.9g %.9g %.9g\n", a.x(), a.y(), a.z());
        os << buf;
    }
    os << "        </DataArray>\n";
}

} // namespace

void writeVtp(const std::string& path, const System& s, const std::vector<VtpVectorArray>& extra)
{
    const Particles& p = s.particles();
    const std::size_t n = p.size();
    for (const VtpVectorArray& a : extra)
    {
        if (!a.values || a.values->size() != n)
        {
            throw IoError(path + ": point-data array '" + a.name + "' has "
                          + std::to_string(a.values ? a.values->size() : 0) + " values for " + std::to_string(n)
                          + " particles");
        }
    }
    // assembled in memory, then written crash-safe (a temporary file renamed
    // over path)
    std::ostringstream os;
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
       << "  <PolyData>\n"
       << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
       << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
       << "      <Points>\n";
    writeVectors(os, "Points", p.x);
    os << "      </Points>\n"
       << "      <Verts>\n"
       << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        os << i << '\n';
    }
    os << "        </DataArray>\n"
       << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        os << i + 1 << '\n';
    }
    os << "        </DataArray>\n"
       << "      </Verts>\n"
       << "      <PointData Scalars=\"diameter\" Vectors=\"velocity\">\n"
       << "        <DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        os << p.id[i] << '\n';
    }
    os << "        </DataArray>\n"
       << "        <DataArray type=\"Int32\" Name=\"group\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        os << p.group[i] << '\n';
    }
    os << "        </DataArray>\n"
       << "        <DataArray type=\"Float64\" Name=\"diameter\" format=\"ascii\">\n";
    char buf[64];
    for (std::size_t i = 0; i < n; ++i)
    {
        std::snprintf(buf, sizeof(buf), "%.9g\n", 2 * p.radius[i]);
        os << buf;
    }
    os << "        </DataArray>\n";
    writeVectors(os, "velocity", p.v);
    writeVectors(os, "angularVelocity", p.omega);
    writeVectors(os, "contactForce", p.contactForce);
    writeVectors(os, "externalForce", p.externalForce);
    for (const VtpVectorArray& a : extra)
    {
        writeVectors(os, a.name.c_str(), *a.values);
    }
    os << "      </PointData>\n"
       << "    </Piece>\n"
       << "  </PolyData>\n"
       << "</VTKFile>\n";
    if (!os)
    {
        throw IoError(path + ": cannot assemble the file in memory");
    }
    writeFileAtomically(path, os.str());
}

void PvdSeries::add(double time, const std::string& file)
{
    truncateAfter(time);
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [&](const auto& e) { return e.first == time; }),
        entries_.end());
    entries_.emplace_back(time, file);
    write();
}

void PvdSeries::truncateAfter(double time)
{
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [&](const auto& e) { return e.first > time; }),
        entries_.end());
}

void PvdSeries::write() const
{
    std::ostringstream os;
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
       << "  <Collection>\n";
    char buf[64];
    for (const auto& e : entries_)
    {
        std::snprintf(buf, sizeof(buf), "%.12g", e.first);
        os << "    <DataSet timestep=\"" << buf << "\" group=\"\" part=\"0\" file=\"" << e.second << "\"/>\n";
    }
    os << "  </Collection>\n"
       << "</VTKFile>\n";
    writeFileAtomically(path_, os.str());
}

} // namespace dem

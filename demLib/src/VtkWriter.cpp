#include "demLib/VtkWriter.hpp"

#include "demLib/AtomicFile.hpp"
#include "demLib/Error.hpp"
#include "demLib/System.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <sstream>
#include <string>

namespace dem
{

namespace
{

/// The text of a .vtp assembled in one string: numbers by std::to_chars,
/// which gives the text of printf's %.9g (and of the integers' %d) without
/// its cost (a file of 10^5 particles is some 30 MB).
class VtpText
{
public:
    void text(const char* t) { s_ += t; }
    void text(const std::string& t) { s_ += t; }
    template<class Int>
    void integer(Int v)
    {
        char buf[24];
        const auto r = std::to_chars(buf, buf + sizeof(buf), v);
        s_.append(buf, r.ptr);
    }
    /// v as %.9g
    void real(double v)
    {
        char buf[40];
        const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 9);
        s_.append(buf, r.ptr);
    }
    std::string& str() { return s_; }

private:
    std::string s_;
};

void writeVectors(VtpText& os, const char* name, const std::vector<Vec3>& v)
{
    os.text("        <DataArray type=\"Float64\" Name=\"");
    os.text(name);
    os.text("\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for (const Vec3& a : v)
    {
        os.real(a.x());
        os.text(" ");
        os.real(a.y());
        os.text(" ");
        os.real(a.z());
        os.text("\n");
    }
    os.text("        </DataArray>\n");
}

template<class Int>
void writeIntegers(VtpText& os, const char* type, const char* name, std::size_t n, const Int& valueOf)
{
    os.text("        <DataArray type=\"");
    os.text(type);
    os.text("\" Name=\"");
    os.text(name);
    os.text("\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < n; ++i)
    {
        os.integer(valueOf(i));
        os.text("\n");
    }
    os.text("        </DataArray>\n");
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
    VtpText os;
    os.str().reserve(n * 256 + 4096);
    os.text("<?xml version=\"1.0\"?>\n"
            "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
            "  <PolyData>\n"
            "    <Piece NumberOfPoints=\"");
    os.integer(n);
    os.text("\" NumberOfVerts=\"");
    os.integer(n);
    os.text("\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
            "      <Points>\n");
    writeVectors(os, "Points", p.x);
    os.text("      </Points>\n"
            "      <Verts>\n");
    writeIntegers(os, "Int64", "connectivity", n, [](std::size_t i) { return i; });
    writeIntegers(os, "Int64", "offsets", n, [](std::size_t i) { return i + 1; });
    os.text("      </Verts>\n"
            "      <PointData Scalars=\"diameter\" Vectors=\"velocity\">\n");
    writeIntegers(os, "Int64", "id", n, [&](std::size_t i) { return p.id[i]; });
    writeIntegers(os, "Int32", "group", n, [&](std::size_t i) { return p.group[i]; });
    os.text("        <DataArray type=\"Float64\" Name=\"diameter\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < n; ++i)
    {
        os.real(2 * p.radius[i]);
        os.text("\n");
    }
    os.text("        </DataArray>\n");
    writeVectors(os, "velocity", p.v);
    writeVectors(os, "angularVelocity", p.omega);
    writeVectors(os, "contactForce", p.contactForce);
    writeVectors(os, "externalForce", p.externalForce);
    for (const VtpVectorArray& a : extra)
    {
        writeVectors(os, a.name.c_str(), *a.values);
    }
    os.text("      </PointData>\n"
            "    </Piece>\n"
            "  </PolyData>\n"
            "</VTKFile>\n");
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

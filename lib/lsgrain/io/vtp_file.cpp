#include "lsgrain/io/vtp_file.h"

#include "lsgrain/error.h"
#include "lsgrain/io/atomic_file.h"

#include <cstdio>
#include <cstring>
#include <fstream>

namespace lsgrain {
namespace {

template <class T>
std::vector<char> bytesOf(const std::vector<T>& v)
{
    std::vector<char> b(v.size() * sizeof(T));
    if (!v.empty()) std::memcpy(b.data(), v.data(), b.size());
    return b;
}

}  // namespace

void VtpFile::polys(std::vector<std::int64_t> c, std::vector<std::int64_t> o)
{
    conn_ = std::move(c), offs_ = std::move(o), lines_ = false;
}

void VtpFile::lines(std::vector<std::int64_t> c, std::vector<std::int64_t> o)
{
    conn_ = std::move(c), offs_ = std::move(o), lines_ = true;
}

void VtpFile::pointData(const std::string& name, std::vector<double> v, int comps)
{
    arrays_.push_back({"PointData", name, "Float64", comps, bytesOf(v)});
}

void VtpFile::cellData(const std::string& name, std::vector<double> v, int comps)
{
    arrays_.push_back({"CellData", name, "Float64", comps, bytesOf(v)});
}

void VtpFile::cellData(const std::string& name, std::vector<std::int32_t> v)
{
    arrays_.push_back({"CellData", name, "Int32", 1, bytesOf(v)});
}

void VtpFile::write(const std::string& path) const
{
    auto narrow = [](const std::vector<char>& doubles) {  // Float64 bytes -> Float32 bytes
        std::vector<double> d(doubles.size() / sizeof(double));
        if (!d.empty()) std::memcpy(d.data(), doubles.data(), doubles.size());
        return bytesOf(std::vector<float>(d.begin(), d.end()));
    };
    std::vector<Array> all;
    all.push_back({"Points", "points", "Float64", 3, bytesOf(points_)});
    all.push_back({"Cells", "connectivity", "Int64", 1, bytesOf(conn_)});
    all.push_back({"Cells", "offsets", "Int64", 1, bytesOf(offs_)});
    for (const auto& a : arrays_) all.push_back(a);
    if (single_)
        for (auto& a : all)
            if (a.type == "Float64") a.type = "Float32", a.bytes = narrow(a.bytes);
    std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
                      "header_type=\"UInt64\">\n <PolyData>\n";
    const std::string cellKind = lines_ ? "Lines" : "Polys";
    xml += "  <Piece NumberOfPoints=\"" + std::to_string(points_.size() / 3) + "\" NumberOfVerts=\"0\" NumberOfLines=\"" +
           std::to_string(lines_ ? offs_.size() : 0) + "\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
           std::to_string(lines_ ? 0 : offs_.size()) + "\">\n";
    std::uint64_t offset = 0;
    auto tag = [&](const Array& a) {
        std::string t = "    <DataArray type=\"" + a.type + "\" Name=\"" + a.name + "\" NumberOfComponents=\"" + std::to_string(a.components) +
                        "\" format=\"appended\" offset=\"" + std::to_string(offset) + "\"/>\n";
        offset += sizeof(std::uint64_t) + a.bytes.size();
        return t;
    };
    for (const char* section : {"PointData", "CellData", "Points", "Cells"}) {
        const std::string open = std::string(section) == "Cells" ? cellKind : section;
        xml += "   <" + open + ">\n";
        for (const auto& a : all)
            if (a.section == section) xml += tag(a);
        xml += "   </" + open + ">\n";
    }
    xml += "  </Piece>\n </PolyData>\n <AppendedData encoding=\"raw\">\n_";
    AtomicFile out(path);
    {
        std::ofstream f(out.tempPath(), std::ios::binary);
        f << xml;
        for (const char* section : {"PointData", "CellData", "Points", "Cells"})
            for (const auto& a : all)
                if (a.section == section) {
                    const std::uint64_t n = a.bytes.size();
                    f.write(reinterpret_cast<const char*>(&n), sizeof n);
                    f.write(a.bytes.data(), std::streamsize(a.bytes.size()));
                }
        f << "\n </AppendedData>\n</VTKFile>\n";
        if (!f) throw Error(path + ": cannot write");
    }
    out.commit();
}

void writePvd(const std::string& path, const std::vector<std::pair<double, std::string>>& entries)
{
    AtomicFile out(path);
    {
        std::ofstream f(out.tempPath());
        f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n <Collection>\n";
        char buf[64];
        for (const auto& [t, file] : entries) {
            std::snprintf(buf, sizeof buf, "%.9g", t);
            f << "  <DataSet timestep=\"" << buf << "\" part=\"0\" file=\"" << file << "\"/>\n";
        }
        f << " </Collection>\n</VTKFile>\n";
        if (!f) throw Error(path + ": cannot write");
    }
    out.commit();
}

}  // namespace lsgrain

#include "lsgrain/io/vtp_file.h"

#include "lsgrain/error.h"
#include "lsgrain/io/atomic_file.h"

#include <algorithm>
#include <cstdio>
#include <type_traits>
#include <cstring>
#include <fstream>
#include <limits>
#include <zlib.h>

namespace lsgrain {
namespace {

template <class T>
std::vector<char> bytesOf(const std::vector<T>& v)
{
    std::vector<char> b(v.size() * sizeof(T));
    if (!v.empty()) std::memcpy(b.data(), v.data(), b.size());
    return b;
}

// VTK's compressed appended block: UInt64 header [blocks, block size, last block size, compressed
// size of each block], then the zlib streams (vtkZLibDataCompressor, as ParaView writes them).
std::vector<char> zlibBlocks(const std::vector<char>& raw, const std::string& path)
{
    const std::size_t block = 65536, n = raw.empty() ? 0 : (raw.size() + block - 1) / block;
    std::vector<std::uint64_t> header{n, block, n == 0 ? 0 : raw.size() - (n - 1) * block};
    std::vector<char> data;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t len = std::min(block, raw.size() - k * block);
        uLongf size = compressBound(uLong(len));
        const std::size_t at = data.size();
        data.resize(at + size);
        if (compress2(reinterpret_cast<Bytef*>(data.data() + at), &size, reinterpret_cast<const Bytef*>(raw.data() + k * block), uLong(len),
                      Z_DEFAULT_COMPRESSION) != Z_OK)
            throw Error(path + ": zlib compression failed");
        data.resize(at + size);
        header.push_back(size);
    }
    std::vector<char> out = bytesOf(header);
    out.insert(out.end(), data.begin(), data.end());
    return out;
}

template <class T>
std::vector<char> narrowed(const std::vector<char>& bytes)  // Int64/Float64 bytes -> T bytes
{
    using Wide = std::conditional_t<std::is_integral_v<T>, std::int64_t, double>;
    std::vector<Wide> w(bytes.size() / sizeof(Wide));
    if (!w.empty()) std::memcpy(w.data(), bytes.data(), bytes.size());
    return bytesOf(std::vector<T>(w.begin(), w.end()));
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
    std::vector<Array> all;
    all.push_back({"Points", "points", "Float64", 3, bytesOf(points_)});
    all.push_back({"Cells", "connectivity", "Int64", 1, bytesOf(conn_)});
    all.push_back({"Cells", "offsets", "Int64", 1, bytesOf(offs_)});
    for (const auto& a : arrays_) all.push_back(a);
    const bool int32 = compact_ && conn_.size() < std::size_t(std::numeric_limits<std::int32_t>::max());
    for (auto& a : all) {
        if (single_ && a.type == "Float64") a.type = "Float32", a.bytes = narrowed<float>(a.bytes);
        if (int32 && a.type == "Int64") a.type = "Int32", a.bytes = narrowed<std::int32_t>(a.bytes);
        if (compact_) a.bytes = zlibBlocks(a.bytes, path);
    }
    std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
                      "header_type=\"UInt64\"" + std::string(compact_ ? " compressor=\"vtkZLibDataCompressor\"" : "") + ">\n <PolyData>\n";
    const std::string cellKind = lines_ ? "Lines" : "Polys";
    xml += "  <Piece NumberOfPoints=\"" + std::to_string(points_.size() / 3) + "\" NumberOfVerts=\"0\" NumberOfLines=\"" +
           std::to_string(lines_ ? offs_.size() : 0) + "\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
           std::to_string(lines_ ? 0 : offs_.size()) + "\">\n";
    std::uint64_t offset = 0;
    auto tag = [&](const Array& a) {
        std::string t = "    <DataArray type=\"" + a.type + "\" Name=\"" + a.name + "\" NumberOfComponents=\"" + std::to_string(a.components) +
                        "\" format=\"appended\" offset=\"" + std::to_string(offset) + "\"/>\n";
        offset += (compact_ ? 0 : sizeof(std::uint64_t)) + a.bytes.size();  // compressed: the block header is the size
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
                    if (!compact_) f.write(reinterpret_cast<const char*>(&n), sizeof n);
                    f.write(a.bytes.data(), std::streamsize(a.bytes.size()));
                }
        f << "\n </AppendedData>\n</VTKFile>\n";
        out.close(f);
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
        out.close(f);
    }
    out.commit();
}

}  // namespace lsgrain

// VtpFile: a VTK XML PolyData file (.vtp, ParaView) with raw appended binary arrays, optionally
// compact (Float32 reals, Int32 cells, each array zlib-compressed as VTK's vtkZLibDataCompressor
// in 64 kB blocks), and the .pvd collection that lists a time series of them. Written atomically
// (io/atomic_file.h).
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace lsgrain {

class VtpFile {
public:
    /// Points (x, y, z), m.
    void points(std::vector<double> xyz) { points_ = std::move(xyz); }
    /// Polygons or lines given by VTK connectivity and offsets (end index of each cell).
    void polys(std::vector<std::int64_t> connectivity, std::vector<std::int64_t> offsets);
    void lines(std::vector<std::int64_t> connectivity, std::vector<std::int64_t> offsets);
    /// A named per-point or per-cell array (Float64 or Int32), `components` values per entry.
    void pointData(const std::string& name, std::vector<double> values, int components = 1);
    void cellData(const std::string& name, std::vector<double> values, int components = 1);
    void cellData(const std::string& name, std::vector<std::int32_t> values);
    /// Store points and real arrays as Float32 (half the size; ~7 digits, enough to look at).
    void singlePrecision(bool on) { single_ = on; }
    /// Float32 reals, Int32 connectivity and offsets (below 2^31 entries), zlib-compressed arrays.
    void compact(bool on) { single_ = compact_ = on; }
    /// Throws lsgrain::Error when the file cannot be written.
    void write(const std::string& path) const;

private:
    struct Array {
        std::string section, name, type;
        int components = 1;
        std::vector<char> bytes;
    };
    std::vector<double> points_;
    std::vector<std::int64_t> conn_, offs_;
    bool lines_ = false, single_ = false, compact_ = false;
    std::vector<Array> arrays_;
};

/// Writes the .pvd collection (timestep s, file relative to the .pvd) atomically.
void writePvd(const std::string& path, const std::vector<std::pair<double, std::string>>& entries);

}  // namespace lsgrain

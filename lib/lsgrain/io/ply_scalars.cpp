#include "lsgrain/io/ply_scalars.h"

#include "lsgrain/error.h"
#include "lsgrain/io/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>

namespace lsgrain {

std::array<unsigned char, 3> divergingColour(double value, double limit)
{
    if (!std::isfinite(value)) return {160, 160, 160};
    const double t = std::clamp(value / limit, -1.0, 1.0);  // -1 blue, 0 white, +1 red
    const auto c = [](double x) { return static_cast<unsigned char>(std::lround(255.0 * x)); };
    return t >= 0 ? std::array<unsigned char, 3>{255, c(1 - t), c(1 - t)} : std::array<unsigned char, 3>{c(1 + t), c(1 + t), 255};
}

void writePlyWithScalars(const std::string& path, const Mesh& mesh,
                         const std::vector<std::pair<std::string, std::vector<double>>>& scalars, const std::string& quality)
{
    for (const auto& s : scalars)
        if (s.second.size() != mesh.vertices.size())
            throw Error(path + ": property '" + s.first + "' has " + std::to_string(s.second.size()) + " values for " +
                        std::to_string(mesh.vertices.size()) + " vertices");
    const std::vector<double>* q = nullptr;
    for (const auto& s : scalars)
        if (s.first == quality) q = &s.second;
    if (!quality.empty() && !q) throw Error(path + ": no property '" + quality + "' to write as the quality");
    double limit = 0;  // the colour scale: 95th percentile of |q| over the finite values
    if (q) {
        std::vector<double> a;
        for (double v : *q)
            if (std::isfinite(v)) a.push_back(std::abs(v));
        if (!a.empty()) {
            const std::size_t k = std::min(a.size() - 1, std::size_t(0.95 * double(a.size())));
            std::nth_element(a.begin(), a.begin() + std::ptrdiff_t(k), a.end());
            limit = a[k];
        }
        if (!(limit > 0)) limit = 1;
    }
    AtomicFile file(path);
    {
        std::ofstream out(file.tempPath(), std::ios::binary);
        if (!out) throw Error(path + ": cannot write");
        out << "ply\nformat binary_little_endian 1.0\ncomment lsgrain; coordinates in m\n";
        if (q) out << "comment quality = " << quality << "; colours: blue < 0 < red, clipped at |" << quality << "| = " << limit << "\n";
        out << "element vertex " << mesh.vertices.size() << "\nproperty float x\nproperty float y\nproperty float z\n";
        for (const auto& s : scalars) out << "property float " << s.first << "\n";
        if (q) {
            out << "property float quality\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n";
        }
        out << "element face " << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
        auto put = [&](auto v) { out.write(reinterpret_cast<const char*>(&v), sizeof(v)); };  // x86/ARM: little endian
        for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
            for (int a = 0; a < 3; ++a) put(float(mesh.vertices[v][a]));
            for (const auto& s : scalars) put(float(s.second[v]));
            if (q) {
                const double x = (*q)[v];
                put(float(std::isfinite(x) ? x : 0.0));
                for (unsigned char c : divergingColour(x, limit)) put(std::uint8_t(c));
            }
        }
        for (const auto& t : mesh.triangles) {
            put(std::uint8_t(3));
            for (int k = 0; k < 3; ++k) put(std::int32_t(t[k]));
        }
        file.close(out);
    }
    file.commit();
}

}  // namespace lsgrain

#include "lsgrain/io/ply_scalars.h"

#include "lsgrain/error.h"
#include "lsgrain/io/atomic_file.h"

#include <cstdint>
#include <fstream>

namespace lsgrain {

void writePlyWithScalars(const std::string& path, const Mesh& mesh,
                         const std::vector<std::pair<std::string, std::vector<double>>>& scalars)
{
    for (const auto& s : scalars)
        if (s.second.size() != mesh.vertices.size())
            throw Error(path + ": property '" + s.first + "' has " + std::to_string(s.second.size()) + " values for " +
                        std::to_string(mesh.vertices.size()) + " vertices");
    AtomicFile file(path);
    {
        std::ofstream out(file.tempPath(), std::ios::binary);
        if (!out) throw Error(path + ": cannot write");
        out << "ply\nformat binary_little_endian 1.0\ncomment lsgrain; coordinates in m\n"
            << "element vertex " << mesh.vertices.size() << "\nproperty float x\nproperty float y\nproperty float z\n";
        for (const auto& s : scalars) out << "property float " << s.first << "\n";
        out << "element face " << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
        auto put = [&](auto v) { out.write(reinterpret_cast<const char*>(&v), sizeof(v)); };  // x86/ARM: little endian
        for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
            for (int a = 0; a < 3; ++a) put(float(mesh.vertices[v][a]));
            for (const auto& s : scalars) put(float(s.second[v]));
        }
        for (const auto& t : mesh.triangles) {
            put(std::uint8_t(3));
            for (int k = 0; k < 3; ++k) put(std::int32_t(t[k]));
        }
        if (!out) throw Error(path + ": write failed");
    }
    file.commit();
}

}  // namespace lsgrain

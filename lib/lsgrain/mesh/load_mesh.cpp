#include "lsgrain/mesh/load_mesh.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cmath>
#include <fstream>
#include <sstream>

namespace lsgrain {
namespace {

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, double scale, Mesh& out)
{
    const aiMatrix4x4 xf = parent * node->mTransformation;
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
        const aiMesh* am = scene->mMeshes[node->mMeshes[i]];
        const int base = static_cast<int>(out.vertices.size());
        for (unsigned v = 0; v < am->mNumVertices; ++v) {
            const aiVector3D p = xf * am->mVertices[v];
            out.vertices.emplace_back(scale * p.x, scale * p.y, scale * p.z);
        }
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace& face = am->mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines carry no surface
            out.triangles.push_back({base + int(face.mIndices[0]), base + int(face.mIndices[1]),
                                     base + int(face.mIndices[2])});
        }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], xf, scale, out);
}

std::string firstLine(std::string s)
{
    const auto p = s.find_first_of("\r\n");
    if (p != std::string::npos) s.resize(p);
    return s;
}

}  // namespace

double equivalentDiameter(double volume) { return std::cbrt(6.0 * volume / M_PI); }

Mesh readMeshFile(const std::string& path, double scale)
{
    {
        std::ifstream probe(path, std::ios::binary | std::ios::ate);
        if (!probe) throw Error(path + ": cannot open file");
        if (probe.tellg() == 0) throw Error(path + ": file is empty");
    }
    Assimp::Importer importer;
    // Triangulate polygons only; welding and repair are ours (assimp's JoinIdenticalVertices
    // keeps STL corners apart because their per-face normals differ).
    const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
    if (!scene || !scene->mRootNode)
        throw Error(path + ": cannot read mesh: " + firstLine(importer.GetErrorString()));
    Mesh out;
    collect(scene, scene->mRootNode, aiMatrix4x4(), scale, out);
    if (out.triangles.empty()) throw Error(path + ": file holds no triangles");
    return out;
}

LoadedMesh loadMesh(const std::string& path, const MeshLoadOptions& options, const WarningSink& warnings)
{
    LoadedMesh lm;
    lm.source = path;
    lm.units = options.units;
    lm.mesh = cleanMesh(readMeshFile(path, metresPer(options.units)), path, options.clean, lm.report, warnings);
    const double d = equivalentDiameter(lm.report.volume);
    std::ostringstream size;
    size << d << " m";
    if (!(d >= 1e-6 && d <= 1e3))
        throw Error(path + ": equivalent diameter " + size.str() + " is not a particle size; check --units");
    if (d > 2.0 && options.units != LengthUnit::mm)
        warn(warnings, path + ": particle is " + size.str() + " across: are the coordinates in mm (--units mm)?");
    if (d < 1e-3 && options.units != LengthUnit::m)
        warn(warnings, path + ": particle is " + size.str() + " across: are the coordinates in m (--units m)?");
    else if (d < 1e-3)
        warn(warnings, path + ": particle is only " + size.str() + " across: check --units");
    return lm;
}

}  // namespace lsgrain

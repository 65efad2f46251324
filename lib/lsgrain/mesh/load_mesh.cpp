#include "lsgrain/mesh/load_mesh.h"

#include "lsgrain/io/input_file.h"
#include "lsgrain/mesh/read_off.h"
#include "lsgrain/mesh/read_ply.h"

#include <algorithm>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lsgrain {
namespace {

void collect(const std::string& path, const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
             double scale, Mesh& out)
{
    const aiMatrix4x4 xf = parent * node->mTransformation;
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
        if (node->mMeshes[i] >= scene->mNumMeshes) throw Error(path + ": node refers to a missing mesh");
        const aiMesh* am = scene->mMeshes[node->mMeshes[i]];
        const int base = static_cast<int>(out.vertices.size());
        for (unsigned v = 0; v < am->mNumVertices; ++v) {
            const aiVector3D p = xf * am->mVertices[v];
            out.vertices.emplace_back(scale * p.x, scale * p.y, scale * p.z);
        }
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace& face = am->mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines carry no surface
            for (unsigned k = 0; k < 3; ++k)
                if (face.mIndices[k] >= am->mNumVertices)
                    throw Error(path + ": face " + std::to_string(f) + " refers to vertex " +
                                std::to_string(face.mIndices[k]) + ", mesh has " + std::to_string(am->mNumVertices));
            out.triangles.push_back({base + int(face.mIndices[0]), base + int(face.mIndices[1]),
                                     base + int(face.mIndices[2])});
        }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) collect(path, scene, node->mChildren[c], xf, scale, out);
}

std::string firstLine(std::string s)
{
    const auto p = s.find_first_of("\r\n");
    if (p != std::string::npos) s.resize(p);
    return s;
}

/// PLY by extension (any case) or by its first line, whatever the extension.
bool isPly(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".ply") return true;
    char head[5] = {};
    std::ifstream(path, std::ios::binary).read(head, 5);
    return std::string(head, 4) == "ply\n" || std::string(head, 5) == "ply\r\n";
}

}  // namespace

double equivalentDiameter(double volume) { return std::cbrt(6.0 * volume / M_PI); }

Mesh readMeshFile(const std::string& path, double scale)
{
    checkInputFile(path);
    {
        std::ifstream probe(path, std::ios::binary | std::ios::ate);
        if (!probe) throw Error(path + ": cannot open file");
        if (probe.tellg() == 0) throw Error(path + ": file is empty");
    }
    Mesh out;
    if (looksLikeOff(path)) {  // our reader: assimp 5.2 trusts OFF counts and indices (fuzzing)
        out = readOff(path, scale);
        if (out.triangles.empty()) throw Error(path + ": file holds no triangles");
        return out;
    }
    if (isPly(path)) {  // our reader: assimp 5.2 misreads binary PLY starting with a whitespace byte
        out = readPly(path, scale);
        if (out.triangles.empty()) throw Error(path + ": file holds no triangles");
        return out;
    }
    Assimp::Importer importer;
    // Validate (a malformed scene is an error, not a crash), triangulate polygons; welding and
    // repair are ours (assimp's JoinIdenticalVertices keeps STL corners apart because their
    // per-face normals differ).
    const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate);
    if (!scene || !scene->mRootNode) {
        const std::string why = firstLine(importer.GetErrorString());
        // The validator's words for a file that parsed to no mesh at all (an OBJ of comments).
        if (why.find("mNumMeshes is 0") != std::string::npos) throw Error(path + ": file holds no faces");
        throw Error(path + ": cannot read mesh: " + why);
    }
    collect(path, scene, scene->mRootNode, aiMatrix4x4(), scale, out);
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
    if (!(d >= kMinParticleDiameter && d <= kMaxParticleDiameter))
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

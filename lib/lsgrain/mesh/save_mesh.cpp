#include "lsgrain/mesh/save_mesh.h"

#include "lsgrain/error.h"
#include "lsgrain/io/atomic_file.h"

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <assimp/scene.h>
#include <cctype>
#include <filesystem>
#include <string>

namespace lsgrain {

void saveMesh(const Mesh& mesh, const std::string& path, const std::string& description)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    const char* format = ext == ".stl" ? "stlb" : ext == ".obj" ? "objnomtl" : ext == ".ply" ? "plyb" : nullptr;
    if (!format) throw Error(path + ": unknown mesh format '" + ext + "' (use .stl, .obj or .ply)");
    if (mesh.triangles.empty()) throw Error(path + ": refusing to write an empty mesh");

    aiScene scene;  // owns everything below; its destructor frees it
    scene.mRootNode = new aiNode();
    // The description: the root node's name (OBJ, PLY) and the binary STL header (below).
    scene.mRootNode->mName = (description.empty() ? std::string("lsgrain mesh, metres") : description).substr(0, 79);
    scene.mMaterials = new aiMaterial*[1]{new aiMaterial()};
    scene.mNumMaterials = 1;
    auto* am = new aiMesh();
    scene.mMeshes = new aiMesh*[1]{am};
    scene.mNumMeshes = 1;
    scene.mRootNode->mMeshes = new unsigned[1]{0};
    scene.mRootNode->mNumMeshes = 1;
    am->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    am->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
    am->mVertices = new aiVector3D[am->mNumVertices];
    for (unsigned i = 0; i < am->mNumVertices; ++i) {
        const auto& v = mesh.vertices[i];
        am->mVertices[i] = aiVector3D(ai_real(v.x()), ai_real(v.y()), ai_real(v.z()));
    }
    am->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
    am->mFaces = new aiFace[am->mNumFaces];
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
        aiFace& face = am->mFaces[f];
        face.mNumIndices = 3;
        face.mIndices = new unsigned[3];
        for (int c = 0; c < 3; ++c) face.mIndices[c] = static_cast<unsigned>(mesh.triangles[f][c]);
    }

    // In memory, then written with checked I/O: assimp's own file writer ignores write errors.
    Assimp::Exporter exporter;
    const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, format);
    if (!blob || !blob->data) throw Error(path + ": cannot write mesh: " + exporter.GetErrorString());
    std::string bytes(static_cast<const char*>(blob->data), blob->size);
    if (ext == ".stl") {  // assimp's binary STL header says "AssimpScene" whatever the node name
        std::string header = scene.mRootNode->mName.C_Str();
        header.resize(80, ' ');
        if (bytes.size() < 84) throw Error(path + ": cannot write mesh: assimp made no binary STL");
        bytes.replace(0, 80, header);
    }
    AtomicFile out(path);
    out.write(bytes);
    out.commit();
}

}  // namespace lsgrain

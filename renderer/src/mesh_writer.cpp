#include "mapsim/renderer/mesh_writer.hpp"

#include <assimp/BlobIOSystem.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <assimp/Exporter.hpp>
#include <map>

#include "glb_writer.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"

namespace mapsim {

namespace {

const char* assimp_format(const std::string& ext) {
  if (ext == ".obj") return "obj";
  return nullptr;  // PLY and STL hold one unnamed mesh: they cannot carry the labels
}

}  // namespace

std::string labelled_node_name(uint16_t instance) { return fmt::format("mapsim_i{:05d}", instance); }
std::string labelled_mesh_name(uint16_t instance, uint8_t class_id) {
  return fmt::format("mapsim_i{:05d}_c{:02d}", instance, class_id);
}

namespace {

// The triangles grouped: object -> (mesh, class) -> triangles of that part.
struct PartKey {
  uint32_t mesh, material;
  uint8_t cls;
  bool operator<(const PartKey& o) const { return std::tie(mesh, cls) < std::tie(o.mesh, o.cls); }
};
using Parts = std::map<PartKey, std::vector<uint32_t>>;

std::map<uint16_t, Parts> group_parts(const Scene& scene) {
  std::map<uint16_t, Parts> objects;
  for (uint32_t m = 0; m < scene.meshes.size(); ++m) {
    const TriangleMesh& mesh = scene.meshes[m];
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t)
      objects[mesh.instance_id][PartKey{m, mesh.material, mesh.triangle_classes[t]}].push_back(t);
  }
  return objects;
}

void add_materials(aiScene& out, const std::vector<Material>& materials) {
  out.mNumMaterials = static_cast<unsigned>(materials.size());
  out.mMaterials = new aiMaterial*[out.mNumMaterials];
  for (unsigned i = 0; i < out.mNumMaterials; ++i) {
    const Material& material = materials[i];
    auto* m = new aiMaterial;
    const aiString name(material.name.empty() ? fmt::format("material_{}", i) : material.name);
    const aiColor4D colour(material.albedo.x(), material.albedo.y(), material.albedo.z(), 1.0f);
    m->AddProperty(&name, AI_MATKEY_NAME);
    m->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
    m->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
    out.mMaterials[i] = m;
  }
}

// One part as an assimp mesh, with unshared vertices: simple, and every exporter keeps them as they are.
aiMesh* part_mesh(const TriangleMesh& source, uint16_t instance, const PartKey& key,
                  const std::vector<uint32_t>& triangles) {
  auto* mesh = new aiMesh;
  mesh->mName = labelled_mesh_name(instance, key.cls);
  mesh->mMaterialIndex = key.material;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = static_cast<unsigned>(3 * triangles.size());
  mesh->mVertices = new aiVector3D[mesh->mNumVertices];
  mesh->mNumFaces = static_cast<unsigned>(triangles.size());
  mesh->mFaces = new aiFace[mesh->mNumFaces];
  for (size_t f = 0; f < triangles.size(); ++f) {
    aiFace& face = mesh->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (int c = 0; c < 3; ++c) {
      const Vec3f& p = source.positions[source.triangles[triangles[f]][c]];
      const unsigned v = static_cast<unsigned>(3 * f + c);
      mesh->mVertices[v] = aiVector3D(p.x(), p.y(), p.z());
      face.mIndices[c] = v;
    }
  }
  return mesh;
}

// One node per object under the root, holding its parts' meshes.
void add_objects(aiScene& out, const Scene& scene, const std::map<uint16_t, Parts>& objects) {
  size_t part_count = 0;
  for (const auto& [instance, parts] : objects) part_count += parts.size();
  out.mNumMeshes = static_cast<unsigned>(part_count);
  out.mMeshes = new aiMesh*[part_count];
  out.mRootNode->mNumChildren = static_cast<unsigned>(objects.size());
  out.mRootNode->mChildren = new aiNode*[objects.size()];
  unsigned mesh_index = 0, node_index = 0;
  for (const auto& [instance, parts] : objects) {
    auto* node = new aiNode(labelled_node_name(instance));
    node->mParent = out.mRootNode;
    out.mRootNode->mChildren[node_index++] = node;
    node->mNumMeshes = static_cast<unsigned>(parts.size());
    node->mMeshes = new unsigned[parts.size()];
    unsigned k = 0;
    for (const auto& [key, triangles] : parts) {
      out.mMeshes[mesh_index] = part_mesh(scene.meshes[key.mesh], instance, key, triangles);
      node->mMeshes[k++] = mesh_index++;
    }
  }
}

// Exports to memory, then writes every file atomically (OBJ comes with its .mtl beside it).
void export_files(const aiScene& out, const char* format, const std::filesystem::path& path) {
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(&out, format);
  if (!blob) throw_error("{}: export failed: {}", path.string(), exporter.GetErrorString());
  for (; blob; blob = blob->next) {
    const bool primary = blob->name.length == 0;
    const std::filesystem::path target =
        primary ? path : path.parent_path() / (path.stem().string() + "." + blob->name.C_Str());
    std::string bytes(static_cast<const char*>(blob->data), blob->size);
    // Side files are referenced through a placeholder base name; give them the real one.
    for (size_t at; primary && (at = bytes.find(AI_BLOBIO_MAGIC)) != std::string::npos;)
      bytes.replace(at, std::string_view(AI_BLOBIO_MAGIC).size(), path.stem().string());
    write_text_atomic(target, bytes);
  }
}

}  // namespace

void write_scene_mesh(const std::filesystem::path& path, const Scene& scene) {
  if (path.extension() == ".glb") return write_glb(path, scene);
  const char* format = assimp_format(path.extension().string());
  if (!format)
    throw_error("{}: unknown mesh format (use .glb or .obj; PLY and STL cannot carry labels)", path.string());
  aiScene out;  // owns everything below and frees it
  out.mRootNode = new aiNode("mapsim_scene");
  add_materials(out, scene.materials);
  add_objects(out, scene, group_parts(scene));
  export_files(out, format, path);
}

}  // namespace mapsim

#include "glb_writer.hpp"

#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/renderer/mesh_writer.hpp"

namespace mapsim {

namespace {

constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

class BinaryBuffer {
 public:
  // Appends bytes as a new buffer view (4-byte aligned) and returns its index.
  int add_view(const void* data, size_t size, int target, nlohmann::json& views) {
    while (bytes_.size() % 4) bytes_.push_back(0);
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", bytes_.size()}, {"byteLength", size}};
    if (target) view["target"] = target;
    const auto* p = static_cast<const uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + size);
    views.push_back(view);
    return static_cast<int>(views.size() - 1);
  }
  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

void append_u32(std::vector<uint8_t>& out, uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<uint8_t>(v >> (8 * k)));
}

// The glTF document's arrays as they fill, and the binary buffer their views point into.
struct Gltf {
  nlohmann::json views = nlohmann::json::array(), accessors = nlohmann::json::array(),
                 meshes = nlohmann::json::array(), nodes = nlohmann::json::array(),
                 materials = nlohmann::json::array(), textures = nlohmann::json::array(),
                 images = nlohmann::json::array();
  BinaryBuffer bin;
  std::map<uint16_t, std::vector<int>> children_of;  // the mesh nodes of each instance

  // A PBR material per scene material; each texture is embedded once as PNG.
  void add_materials(const std::vector<Material>& scene_materials) {
    std::map<const Image<Rgb8>*, int> texture_index;
    for (const Material& material : scene_materials) {
      nlohmann::json pbr = {
          {"baseColorFactor", {material.albedo.x(), material.albedo.y(), material.albedo.z(), 1.0}},
          {"metallicFactor", 0.0},
          {"roughnessFactor", 1.0}};
      if (material.texture) {
        auto [it, added] =
            texture_index.try_emplace(material.texture.get(), static_cast<int>(textures.size()));
        if (added) {
          const auto png = encode_png(*material.texture);
          images.push_back(
              {{"bufferView", bin.add_view(png.data(), png.size(), 0, views)}, {"mimeType", "image/png"}});
          textures.push_back({{"source", images.size() - 1}, {"sampler", 0}});
        }
        pbr["baseColorTexture"] = {{"index", it->second}};
      }
      materials.push_back({{"name", material.name}, {"pbrMetallicRoughness", pbr}});
    }
  }

  // The part's vertex attributes once; returns their accessors.
  nlohmann::json add_attributes(const TriangleMesh& part) {
    std::vector<float> positions;
    positions.reserve(3 * part.positions.size());
    Vec3f lo = Vec3f::Constant(INFINITY), hi = Vec3f::Constant(-INFINITY);
    for (const Vec3f& p : part.positions) {
      const Vec3f q(p.x(), p.z(), -p.y());  // glTF is +y up
      positions.insert(positions.end(), {q.x(), q.y(), q.z()});
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    accessors.push_back(
        {{"bufferView", bin.add_view(positions.data(), 4 * positions.size(), kArrayBuffer, views)},
         {"componentType", kFloat},
         {"count", part.positions.size()},
         {"type", "VEC3"},
         {"min", {lo.x(), lo.y(), lo.z()}},
         {"max", {hi.x(), hi.y(), hi.z()}}});
    nlohmann::json attributes = {{"POSITION", accessors.size() - 1}};
    if (!part.uvs.empty()) {
      std::vector<float> uvs;
      for (const Vec2f& uv : part.uvs) uvs.insert(uvs.end(), {uv.x(), 1.0f - uv.y()});  // glTF's v runs down
      accessors.push_back({{"bufferView", bin.add_view(uvs.data(), 4 * uvs.size(), kArrayBuffer, views)},
                           {"componentType", kFloat},
                           {"count", part.uvs.size()},
                           {"type", "VEC2"}});
      attributes["TEXCOORD_0"] = accessors.size() - 1;
    }
    return attributes;
  }

  // One mesh and node per class of the part, sharing its vertices.
  void add_part(const TriangleMesh& part) {
    if (part.positions.empty()) return;
    const nlohmann::json attributes = add_attributes(part);
    std::map<uint8_t, std::vector<uint32_t>> by_class;
    for (size_t t = 0; t < part.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) by_class[part.triangle_classes[t]].push_back(part.triangles[t][k]);
    for (const auto& [cls, indices] : by_class) {
      accessors.push_back(
          {{"bufferView", bin.add_view(indices.data(), 4 * indices.size(), kElementArrayBuffer, views)},
           {"componentType", kUnsignedInt},
           {"count", indices.size()},
           {"type", "SCALAR"}});
      const std::string name = labelled_mesh_name(part.instance_id, cls);
      meshes.push_back({{"name", name},
                        {"primitives",
                         {{{"attributes", attributes},
                           {"indices", accessors.size() - 1},
                           {"material", part.material},
                           {"mode", 4}}}}});
      nodes.push_back({{"name", name}, {"mesh", meshes.size() - 1}});
      children_of[part.instance_id].push_back(static_cast<int>(nodes.size() - 1));
    }
  }

  // The document, with one root node per instance; pads the buffer to 4 bytes.
  nlohmann::json document() {
    nlohmann::json roots = nlohmann::json::array();
    for (const auto& [instance, children] : children_of) {
      nodes.push_back({{"name", labelled_node_name(instance)}, {"children", children}});
      roots.push_back(nodes.size() - 1);
    }
    nlohmann::json gltf = {{"asset", {{"version", "2.0"}, {"generator", "MAPSim"}}}, {"scene", 0}};
    gltf["scenes"] = {{{"name", "mapsim"}, {"nodes", roots}}};
    gltf["nodes"] = nodes;
    gltf["meshes"] = meshes;
    gltf["materials"] = materials;
    gltf["accessors"] = accessors;
    gltf["bufferViews"] = views;
    if (!textures.empty()) {
      gltf["textures"] = textures;
      gltf["images"] = images;
      gltf["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9729}, {"wrapS", 10497}, {"wrapT", 10497}}};
    }
    auto& data = bin.bytes();
    while (data.size() % 4) data.push_back(0);
    gltf["buffers"] = {{{"byteLength", data.size()}}};
    return gltf;
  }
};

// GLB: header, JSON chunk (space-padded), BIN chunk.
std::vector<uint8_t> glb_container(const nlohmann::json& gltf, const std::vector<uint8_t>& data) {
  std::string json = gltf.dump();
  while (json.size() % 4) json.push_back(' ');
  std::vector<uint8_t> out;
  out.reserve(12 + 8 + json.size() + 8 + data.size());
  append_u32(out, 0x46546C67);  // "glTF"
  append_u32(out, 2);
  append_u32(out, static_cast<uint32_t>(12 + 8 + json.size() + 8 + data.size()));
  append_u32(out, static_cast<uint32_t>(json.size()));
  append_u32(out, 0x4E4F534A);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  append_u32(out, static_cast<uint32_t>(data.size()));
  append_u32(out, 0x004E4942);  // "BIN\0"
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

}  // namespace

void write_glb(const std::filesystem::path& path, const Scene& scene) {
  Gltf gltf;
  gltf.add_materials(scene.materials);
  // Objects in instance order; each part's vertices once, one index list per class.
  for (const TriangleMesh& part : scene.meshes) gltf.add_part(part);
  const nlohmann::json document = gltf.document();
  write_file_atomic(path, glb_container(document, gltf.bin.bytes()));
}

}  // namespace mapsim

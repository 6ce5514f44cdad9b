// Mesh files through assimp: read and validate, reject NaN/inf vertices, then triangulate and weld; walk
// the node hierarchy into one TriangleMesh per (node, mesh) pair in the world frame.
#include "mapsim/renderer/mesh_loader.hpp"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <stb_image.h>

#include <algorithm>
#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string_view>
#include <utility>

#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/common/jpeg.hpp"

namespace mapsim {

LabelRule LabelRule::make(const std::string& pattern, uint8_t class_id) {
  try {
    return LabelRule{pattern, std::regex(pattern, std::regex::ECMAScript), class_id};
  } catch (const std::regex_error& error) {
    throw_error("label rule '{}': not a valid regular expression: {}", pattern, error.what());
  }
}

namespace {

namespace fs = std::filesystem;

// FindInvalidData is left out: it drops a mesh with NaN/inf positions (and then reports only "No meshes
// remaining"), where we want the file rejected with the offending mesh named.
constexpr unsigned kPostProcessing =
    aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType;

Mat4d to_eigen(const aiMatrix4x4& m) {
  Mat4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return out;
}

// world_from_file * up-axis rotation * unit scale, as one affine matrix.
Mat4d world_from_file_units(const MeshLoadOptions& options) {
  Mat4d up = Mat4d::Identity();
  if (options.up == UpAxis::kY) {
    // File (x, y, z) -> world (x, -z, y): file +y becomes world +z.
    up.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  }
  Mat4d scale = Mat4d::Identity();
  scale.topLeftCorner<3, 3>() *= options.unit_scale;
  return options.world_from_file.matrix() * up * scale;
}

std::string mesh_name(const aiScene& ai_scene, unsigned index) {
  const aiMesh& mesh = *ai_scene.mMeshes[index];
  return mesh.mName.length > 0 ? std::string(mesh.mName.C_Str()) : fmt::format("mesh{}", index);
}

// Must run before post-processing: JoinIdenticalVertices can merge a NaN vertex into a finite one and so
// hide it, and Triangulate aborts (an assert left on in Debian's assimp) on faces with no indices, which
// assimp's PLY reader makes of a truncated file and its validation lets through.
void reject_bad_geometry(const aiScene& ai_scene, const std::string& file) {
  for (unsigned m = 0; m < ai_scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *ai_scene.mMeshes[m];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw_error("{}: mesh '{}': vertex {} is not finite ({}, {}, {})", file, mesh_name(ai_scene, m), v,
                    p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f)
      if (mesh.mFaces[f].mNumIndices == 0)
        throw_error("{}: mesh '{}': face {} has no vertices (is the file truncated?)", file,
                    mesh_name(ai_scene, m), f);
  }
}

// assimp 5.2's PLY reader spins forever on a header that stops before its end_header line, as in a
// truncated file, so such a file is turned away before assimp sees it.
void reject_unterminated_ply_header(const fs::path& path, const std::string& file) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || !(line.starts_with("ply") || line.starts_with("PLY"))) return;
  // The keyword must end its line, as for assimp: "end_headerX" does not end the header.
  constexpr std::string_view kEnd = "end_header";
  while (std::getline(in, line))
    if (line.starts_with(kEnd) && line.find_first_not_of(" \t\r", kEnd.size()) == std::string::npos) return;
  throw_error("{}: PLY header has no end_header line (is the file truncated?)", file);
}

bool has_surfaces(const aiScene& ai_scene) {
  for (unsigned m = 0; m < ai_scene.mNumMeshes; ++m)
    if (ai_scene.mMeshes[m]->mPrimitiveTypes & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON))
      return true;
  return false;
}

float srgb_to_linear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

// fmax/fmin map NaN to the other argument, so a NaN colour channel becomes 0.
float unit_clamp(float c) { return std::fmin(std::fmax(c, 0.0f), 1.0f); }

// A texture's colour: grey is spread to RGB, alpha dropped, 16-bit samples cut to their high byte.
Image<Rgb8> to_rgb8(const DecodedPng& png) {
  const size_t sample_bytes = png.bit_depth / 8, pixel_bytes = sample_bytes * png.channels;
  Image<Rgb8> image(png.width, png.height);
  for (size_t i = 0; i < image.size(); ++i) {
    const uint8_t* pixel = png.pixels.data() + i * pixel_bytes + (sample_bytes - 1);  // host order: high last
    const auto sample = [&](int c) { return pixel[c * sample_bytes]; };
    image.data()[i] =
        png.channels < 3 ? Rgb8{sample(0), sample(0), sample(0)} : Rgb8{sample(0), sample(1), sample(2)};
  }
  return image;
}

// An image file's bytes: PNG by libspng, JPEG by libjpeg-turbo, anything else stb_image reads (TGA, BMP,
// PSD, GIF, HDR, PIC, PNM: TGA is what Collada and OBJ models often name). Throws mapsim::Error naming
// `what` and the problem when none of them reads it.
Image<Rgb8> decode_image(const uint8_t* bytes, size_t size, const std::string& what) {
  if (size == 0 || size > static_cast<size_t>(std::numeric_limits<int>::max()))
    throw_error("{}: {} bytes, not an image", what, size);
  const std::span<const uint8_t> file(bytes, size);
  constexpr uint8_t kPngMagic[] = {0x89, 'P', 'N', 'G'}, kJpegMagic[] = {0xFF, 0xD8, 0xFF};
  const auto starts_with = [&](std::span<const uint8_t> magic) {
    return size >= magic.size() && std::equal(magic.begin(), magic.end(), bytes);
  };
  if (starts_with(kPngMagic)) return to_rgb8(decode_png(file, what));
  if (starts_with(kJpegMagic)) return decode_jpeg(file, what);
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, static_cast<int>(size), &width, &height, &channels))
    throw_error("{}: not an image MAPSim reads (PNG, JPEG, TGA, BMP, PSD, GIF, HDR, PIC, PNM)", what);
  check_image_sides(width, height, "texture", what);
  std::unique_ptr<stbi_uc, void (*)(void*)> rgb(
      stbi_load_from_memory(bytes, static_cast<int>(size), &width, &height, &channels, 3), stbi_image_free);
  if (!rgb) throw_error("{}: not a readable image ({})", what, stbi_failure_reason());
  static_assert(sizeof(Rgb8) == 3, "stb_image's rows are tightly packed RGB");
  Image<Rgb8> image(width, height);
  std::memcpy(image.data(), rgb.get(), image.size() * sizeof(Rgb8));
  return image;
}

Image<Rgb8> decode_embedded(const aiTexture& texture, const std::string& what) {
  // Compressed (PNG, JPEG, ...): mWidth is the byte count.
  if (texture.mHeight == 0)
    return decode_image(reinterpret_cast<const uint8_t*>(texture.pcData), texture.mWidth, what);
  check_image_sides(texture.mWidth, texture.mHeight, "embedded texture", what);
  Image<Rgb8> image(static_cast<int>(texture.mWidth), static_cast<int>(texture.mHeight));
  for (size_t i = 0; i < image.size(); ++i) {
    const aiTexel& t = texture.pcData[i];
    image.data()[i] = Rgb8{t.r, t.g, t.b};
  }
  return image;
}

// `file`, or else a file in its folder whose name differs only in case: files made on Windows (3DS above
// all) name "TEST.PNG" what lies on disk as test.png. Empty when there is neither.
fs::path find_ignoring_case(const fs::path& file) {
  std::error_code error;
  if (fs::is_regular_file(file, error)) return file;
  const auto lower = [](std::string name) {
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return name;
  };
  const std::string wanted = lower(file.filename().string());
  for (fs::directory_iterator it(file.parent_path(), error); !error && it != fs::directory_iterator();
       it.increment(error))
    if (lower(it->path().filename().string()) == wanted && it->is_regular_file(error)) return it->path();
  return {};
}

// The scene materials made for the assimp materials that the loaded objects use, created on first use;
// objects whose materials name the same texture share one image.
class MaterialTable {
 public:
  MaterialTable(const aiScene& ai_scene, const fs::path& mesh_path, uint32_t first_index)
      : ai_scene_(ai_scene), mesh_path_(mesh_path), first_index_(first_index) {}

  // The scene index of assimp material `ai_index`.
  uint32_t index(unsigned ai_index) {
    const auto [it, inserted] = scene_index_.try_emplace(ai_index, 0);
    if (inserted) {
      it->second = first_index_ + static_cast<uint32_t>(materials_.size());
      materials_.push_back(make(*ai_scene_.mMaterials[ai_index]));
    }
    return it->second;
  }

  const Material& operator[](uint32_t scene_index) const { return materials_[scene_index - first_index_]; }
  std::vector<Material>& materials() { return materials_; }

 private:
  Material make(const aiMaterial& ai_material) {
    Material material;
    material.name = ai_material.GetName().C_Str();
    aiColor4D color;
    // glTF's base colour factor is linear already; other formats' diffuse colours are sRGB-encoded.
    if (ai_material.Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS) {
      material.albedo = Vec3f(unit_clamp(color.r), unit_clamp(color.g), unit_clamp(color.b));
    } else if (ai_material.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
      material.albedo = Vec3f(srgb_to_linear(unit_clamp(color.r)), srgb_to_linear(unit_clamp(color.g)),
                              srgb_to_linear(unit_clamp(color.b)));
    }
    aiString path;
    if (ai_material.GetTexture(aiTextureType_BASE_COLOR, 0, &path) == AI_SUCCESS ||
        ai_material.GetTexture(aiTextureType_DIFFUSE, 0, &path) == AI_SUCCESS)
      material.texture = texture(path.C_Str());
    return material;
  }

  // Null, with one warning per path saying what is wrong, when the texture cannot be found or decoded:
  // models often name textures they do not ship, so the mesh still renders.
  std::shared_ptr<const Image<Rgb8>> texture(const std::string& path) {
    const auto [it, inserted] = textures_.try_emplace(path);
    if (!inserted) return it->second;
    try {
      it->second = std::make_shared<const Image<Rgb8>>(load_texture(path));
    } catch (const Error& e) {
      fmt::print(stderr, "warning: {}: texture '{}' not used ({}); using the material colour only\n",
                 mesh_path_.string(), path, e.what());
    }
    return it->second;
  }

  Image<Rgb8> load_texture(const std::string& path) const {
    if (const aiTexture* embedded = ai_scene_.GetEmbeddedTexture(path.c_str()))
      return decode_embedded(*embedded, "embedded texture " + path);
    if (path.starts_with('*')) throw_error("no embedded texture {} in the file", path);
    std::string portable = path;
    std::replace(portable.begin(), portable.end(), '\\', '/');  // files written on Windows
    // Absolute paths stay absolute.
    const fs::path wanted = mesh_path_.parent_path() / fs::path(portable);
    const fs::path file = find_ignoring_case(wanted);
    if (file.empty()) throw_error("{}: no such file", wanted.string());
    const std::vector<uint8_t> bytes = read_file(file);
    return decode_image(bytes.data(), bytes.size(), file.string());
  }

  const aiScene& ai_scene_;
  fs::path mesh_path_;
  uint32_t first_index_;
  std::map<unsigned, uint32_t> scene_index_;
  std::vector<Material> materials_;
  std::map<std::string, std::shared_ptr<const Image<Rgb8>>> textures_;
};

// MAPSim's labelled names (mesh_writer.hpp): "mapsim_i<instance>" on an object's node, and
// "mapsim_i<instance>_c<class>" on its meshes (and, in GLB, on the child nodes holding them).
struct Labelled {
  uint32_t instance = 0;  // 0: not a labelled name
  int class_id = -1;      // -1: no class in the name
};
Labelled parse_labelled_name(const char* name) {
  unsigned instance = 0, cls = 0;
  int consumed = 0;
  if (std::sscanf(name, "mapsim_i%5u%n", &instance, &consumed) != 1 || instance == 0) return {};
  if (name[consumed] == '\0') return {instance, -1};
  if (std::sscanf(name + consumed, "_c%3u", &cls) == 1 && cls < 256) return {instance, static_cast<int>(cls)};
  return {};
}

uint8_t class_of(const MeshLoadOptions& options, const std::string& node, const std::string& mesh,
                 const std::string& material, int labelled_class) {
  for (const LabelRule& rule : options.label_rules)
    if (std::regex_search(node, rule.regex) || std::regex_search(mesh, rule.regex) ||
        std::regex_search(material, rule.regex))
      return rule.class_id;
  return labelled_class >= 0 ? static_cast<uint8_t>(labelled_class) : options.default_class;
}

// The first index or size error assimp logs. Some of its readers log malformed input and go on (the OFF
// reader clamps a face's out-of-range vertex index to the last vertex), so such an import fails; its
// other logged errors are recoveries that misplace no geometry (a missing OBJ material, an FBX layer).
class FirstAssimpIndexError : public Assimp::LogStream {
 public:
  void write(const char* message) override {
    std::string_view text(message);
    if (!first_.empty() || (text.find("out of range") == std::string_view::npos &&
                            text.find("out of bounds") == std::string_view::npos))
      return;
    // "Error, T0: <message>\n": the message alone.
    if (const size_t colon = text.find(": "); text.starts_with("Error") && colon != std::string_view::npos)
      text.remove_prefix(colon + 2);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
    first_ = text;
  }
  std::string first_;
};

// `importer.ReadFile` with assimp's logged index errors caught; assimp's logger is one global, hence the
// lock.
const aiScene* read_logging_errors(Assimp::Importer& importer, const std::string& file, std::string& error) {
  static std::mutex logger;
  const std::lock_guard lock(logger);
  Assimp::DefaultLogger::create(nullptr, Assimp::Logger::NORMAL, 0);
  auto* errors = new FirstAssimpIndexError;  // owned by the logger, deleted by kill()
  Assimp::DefaultLogger::get()->attachStream(errors, Assimp::Logger::Err);
  const aiScene* ai_scene = importer.ReadFile(file, aiProcess_ValidateDataStructure);
  error = errors->first_;
  Assimp::DefaultLogger::kill();
  return ai_scene;
}

// Reads `path` with assimp after MAPSim's own checks, and post-processes it once those of the raw data
// passed; throws naming the file.
const aiScene* import_checked(Assimp::Importer& importer, const fs::path& path, const std::string& file) {
  std::error_code error;
  if (!fs::exists(path, error)) throw_error("{}: mesh file does not exist", file);
  if (!fs::is_regular_file(path, error)) throw_error("{}: not a regular file", file);
  if (fs::file_size(path, error) == 0) throw_error("{}: mesh file is empty", file);
  reject_unterminated_ply_header(path, file);

  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Read and validate (face indices in range, no empty meshes, ...); post-processing waits for our checks.
  std::string logged;
  const aiScene* ai_scene = read_logging_errors(importer, file, logged);
  if (!ai_scene) throw_error("{}: assimp cannot read it: {}", file, importer.GetErrorString());
  if (!logged.empty()) throw_error("{}: malformed: {}", file, logged);
  reject_bad_geometry(*ai_scene, file);
  if (!has_surfaces(*ai_scene))
    throw_error("{}: no triangle meshes (only points, lines, cameras or lights)", file);
  ai_scene = importer.ApplyPostProcessing(kPostProcessing);
  if (!ai_scene) throw_error("{}: assimp post-processing failed: {}", file, importer.GetErrorString());
  return ai_scene;
}

// Instance ids of a file's meshes: labelled ones keep theirs, shifted past the objects already in the
// scene; the others are numbered after every labelled id.
class InstanceIds {
 public:
  InstanceIds(const Scene& scene, const std::string& file)
      : first_free_(scene.next_instance_id()), offset_(first_free_ - 1), file_(file) {}

  // Mesh `index` of the file, with the labelled instance of its name or nearest labelled ancestor (0:
  // none).
  void assign(TriangleMesh& mesh, uint32_t labelled, size_t index) {
    if (!labelled) {
      unlabelled_.push_back(index);
      return;
    }
    if (labelled + offset_ > UINT16_MAX)
      throw_error("{}: instance {} does not fit in 16 bits after the scene's {} objects", file_, labelled,
                  offset_);
    mesh.instance_id = static_cast<uint16_t>(labelled + offset_);
    largest_labelled_ = std::max(largest_labelled_, labelled + offset_);
  }

  void number_unlabelled(std::vector<TriangleMesh>& meshes) const {
    uint32_t next_id = std::max<uint32_t>(first_free_, largest_labelled_ + 1);
    if (next_id + unlabelled_.size() - 1 > UINT16_MAX)
      throw_error("{}: more than {} objects (instance ids are 16-bit)", file_, UINT16_MAX);
    for (const size_t index : unlabelled_) meshes[index].instance_id = static_cast<uint16_t>(next_id++);
  }

 private:
  uint32_t first_free_, offset_;
  const std::string& file_;
  uint32_t largest_labelled_ = 0;
  std::vector<size_t> unlabelled_;
};

// A node of the hierarchy as its meshes need it.
struct NodeView {
  std::string name;
  Labelled label;
  uint32_t labelled_instance;  // its own, or its nearest labelled ancestor's (0: none)
  Mat4d world_from_node;
  bool mirrored;  // a mirroring transform turns counter-clockwise triangles clockwise
};

// The node's mesh `ai_index` in world coordinates, the file's mesh number `index` once kept, its class
// by the label rules; no triangles: empty.
TriangleMesh convert_mesh(const aiScene& ai_scene, unsigned ai_index, const NodeView& node,
                          const MeshLoadOptions& options, MaterialTable& materials, InstanceIds& ids,
                          size_t index) {
  const aiMesh& ai_mesh = *ai_scene.mMeshes[ai_index];
  TriangleMesh mesh;
  for (unsigned f = 0; f < ai_mesh.mNumFaces; ++f) {
    const aiFace& face = ai_mesh.mFaces[f];
    // Triangulate and SortByPType leave only triangles here; anything else is skipped, not trusted.
    if (face.mNumIndices != 3) continue;
    // Swapping two corners undoes a mirroring transform.
    mesh.triangles.emplace_back(face.mIndices[0], face.mIndices[node.mirrored ? 2 : 1],
                                face.mIndices[node.mirrored ? 1 : 2]);
  }
  if (mesh.triangles.empty()) return mesh;

  const std::string name = mesh_name(ai_scene, ai_index);
  mesh.name = node.name + "/" + name;
  const Labelled mesh_label = parse_labelled_name(name.c_str());
  ids.assign(mesh, mesh_label.instance ? mesh_label.instance : node.labelled_instance, index);
  mesh.material = materials.index(ai_mesh.mMaterialIndex);
  const Material& material = materials[mesh.material];
  mesh.triangle_classes.assign(
      mesh.triangles.size(), class_of(options, node.name, name, material.name,
                                      mesh_label.class_id >= 0 ? mesh_label.class_id : node.label.class_id));
  mesh.positions.reserve(ai_mesh.mNumVertices);
  for (unsigned v = 0; v < ai_mesh.mNumVertices; ++v) {
    const aiVector3D& p = ai_mesh.mVertices[v];
    mesh.positions.push_back(
        (node.world_from_node * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>().cast<float>());
  }
  if (material.texture && ai_mesh.HasTextureCoords(0)) {
    mesh.uvs.reserve(ai_mesh.mNumVertices);
    for (unsigned v = 0; v < ai_mesh.mNumVertices; ++v)
      mesh.uvs.emplace_back(ai_mesh.mTextureCoords[0][v].x, ai_mesh.mTextureCoords[0][v].y);
  }
  return mesh;
}

}  // namespace

void load_mesh_file(const fs::path& path, const MeshLoadOptions& options, Scene& scene) {
  const std::string file = path.string();
  Assimp::Importer importer;
  const aiScene* ai_scene = import_checked(importer, path, file);

  // Built aside and appended at the end, so that a failure leaves `scene` as it was.
  MaterialTable materials(*ai_scene, path, static_cast<uint32_t>(scene.materials.size()));
  std::vector<TriangleMesh> meshes;
  InstanceIds ids(scene, file);
  const Mat4d world_from_units = world_from_file_units(options);

  // Depth first, children in file order; an explicit stack so that a deep hierarchy cannot overflow ours.
  // Each entry carries the labelled instance of its nearest labelled ancestor (0: none).
  struct Pending {
    const aiNode* node;
    Mat4d file_from_node;
    uint32_t labelled_instance;
  };
  std::vector<Pending> stack{{ai_scene->mRootNode, to_eigen(ai_scene->mRootNode->mTransformation), 0}};
  while (!stack.empty()) {
    const auto [node, file_from_node, inherited_instance] = stack.back();
    stack.pop_back();
    NodeView view{node->mName.C_Str(), parse_labelled_name(node->mName.C_Str()), 0,
                  world_from_units * file_from_node, false};
    view.labelled_instance = view.label.instance ? view.label.instance : inherited_instance;
    view.mirrored = view.world_from_node.topLeftCorner<3, 3>().determinant() < 0;
    for (unsigned c = node->mNumChildren; c-- > 0;)
      stack.push_back({node->mChildren[c], file_from_node * to_eigen(node->mChildren[c]->mTransformation),
                       view.labelled_instance});
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      TriangleMesh mesh =
          convert_mesh(*ai_scene, node->mMeshes[k], view, options, materials, ids, meshes.size());
      if (!mesh.triangles.empty()) meshes.push_back(std::move(mesh));
    }
  }
  if (meshes.empty()) throw_error("{}: no triangle meshes in the node hierarchy", file);
  ids.number_unlabelled(meshes);

  scene.materials.insert(scene.materials.end(), std::make_move_iterator(materials.materials().begin()),
                         std::make_move_iterator(materials.materials().end()));
  scene.meshes.insert(scene.meshes.end(), std::make_move_iterator(meshes.begin()),
                      std::make_move_iterator(meshes.end()));
}

}  // namespace mapsim

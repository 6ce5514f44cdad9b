// The Embree 3 ray caster: coherent 4 x 4 ray packets, 16 x 16 pixel tiles spread over TBB threads.
// Every pixel depends only on its own rays, so the image is the same for any thread count.
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "arena.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/common/labels.hpp"
#include "registry.hpp"
#include "shading.hpp"

namespace mapsim {

namespace {

constexpr int kPacket = 16;  // rays per packet: a 4 x 4 block of pixels
constexpr int kPacketSide = 4;
constexpr int kTileSide = 16;
constexpr float kInf = std::numeric_limits<float>::infinity();

// What the shading needs to know of one mesh, indexed by Embree geometry id.
struct ObjectData {
  const uint8_t* triangle_classes = nullptr;
  const Vec3u* triangles = nullptr;
  const Vec2f* uvs = nullptr;  // null without a texture
  uint16_t instance_id = 0;
  Vec3f albedo;
  const Image<Vec3f>* texture = nullptr;  // decoded to linear once, at build time
};

// The nearest hits of one packet, in pixel order of its 4 x 4 block.
struct PacketHits {
  alignas(64) int valid[kPacket];
  float t[kPacket];
  unsigned geom[kPacket];
  unsigned prim[kPacket];
  float u[kPacket], v[kPacket];
  Vec3f normal[kPacket];     // world frame, unit, facing the ray origin
  Vec3f direction[kPacket];  // world frame, camera z component 1 (so t is the planar depth)
};

class EmbreeRenderer final : public Renderer {
 public:
  explicit EmbreeRenderer(const Scene& scene) : scene_(scene) {
    device_ = rtcNewDevice(nullptr);
    if (!device_)
      throw_error("embree: cannot create a device (error {})", static_cast<int>(rtcGetDeviceError(nullptr)));
    rtc_scene_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(rtc_scene_, RTC_BUILD_QUALITY_HIGH);
    objects_.reserve(scene.meshes.size());
    for (unsigned id = 0; id < scene.meshes.size(); ++id) add_mesh(scene.meshes[id], id);
    rtcCommitScene(rtc_scene_);
    if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) throw_error("embree: building the scene failed");
  }

  ~EmbreeRenderer() override {
    rtcReleaseScene(rtc_scene_);
    rtcReleaseDevice(device_);
  }

  EmbreeRenderer(const EmbreeRenderer&) = delete;
  EmbreeRenderer& operator=(const EmbreeRenderer&) = delete;

  RenderOutput render_checked(const Camera& camera, const RenderOptions& options) const override {
    const int width = camera.intrinsics.width, height = camera.intrinsics.height;
    RenderOutput out = RenderOutput::blank(camera.intrinsics, options);

    const int tiles_x = (width + kTileSide - 1) / kTileSide, tiles_y = (height + kTileSide - 1) / kTileSide;
    const auto tiles = [&] {
      tbb::parallel_for(
          tbb::blocked_range<int>(0, tiles_x * tiles_y), [&](const tbb::blocked_range<int>& range) {
            for (int tile = range.begin(); tile != range.end(); ++tile)
              render_tile(camera, options, (tile % tiles_x) * kTileSide, (tile / tiles_x) * kTileSide, out);
          });
    };
    run_on_threads(options.threads, tiles);
    return out;
  }

 private:
  void add_mesh(const TriangleMesh& mesh, unsigned id) {
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
    for (size_t i = 0; i < mesh.positions.size(); ++i)
      for (int k = 0; k < 3; ++k) vertices[3 * i + k] = mesh.positions[i][k];
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangles.size()));
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) indices[3 * t + k] = mesh.triangles[t][k];
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(rtc_scene_, geometry, id);
    rtcReleaseGeometry(geometry);

    const Material& material = scene_.materials[mesh.material];
    const bool textured = material.texture && !mesh.uvs.empty() && !material.texture->empty();
    objects_.push_back(ObjectData{mesh.triangle_classes.data(), mesh.triangles.data(),
                                  textured ? mesh.uvs.data() : nullptr, mesh.instance_id, material.albedo,
                                  textured ? &linear_texture(*material.texture) : nullptr});
  }

  // Casts the primary rays of the 4 x 4 block at (x0, y0), each through (x + du, y + dv).
  void trace_block(const Camera& camera, int x0, int y0, float du, float dv, PacketHits& hits) const {
    const Mat3d& world_from_camera_rotation = camera.world_from_camera.linear();
    const Vec3d origin = camera.world_from_camera.translation();
    alignas(64) RTCRayHit16 rayhit;
    for (int i = 0; i < kPacket; ++i) {
      const int x = x0 + i % kPacketSide, y = y0 + i / kPacketSide;
      hits.valid[i] = (x < camera.intrinsics.width && y < camera.intrinsics.height) ? -1 : 0;
      const Vec3f d = (world_from_camera_rotation * camera.ray_camera(x + du, y + dv)).cast<float>();
      hits.direction[i] = d;
      rayhit.ray.org_x[i] = static_cast<float>(origin.x());
      rayhit.ray.org_y[i] = static_cast<float>(origin.y());
      rayhit.ray.org_z[i] = static_cast<float>(origin.z());
      rayhit.ray.dir_x[i] = d.x();
      rayhit.ray.dir_y[i] = d.y();
      rayhit.ray.dir_z[i] = d.z();
      rayhit.ray.tnear[i] = 0.0f;
      rayhit.ray.tfar[i] = kInf;
      rayhit.ray.time[i] = 0.0f;
      rayhit.ray.mask[i] = 0xffffffffu;
      rayhit.ray.id[i] = static_cast<unsigned>(i);
      rayhit.ray.flags[i] = 0;
      rayhit.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      rayhit.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(hits.valid, rtc_scene_, &context, &rayhit);
    for (int i = 0; i < kPacket; ++i) {
      hits.geom[i] = hits.valid[i] ? rayhit.hit.geomID[i] : RTC_INVALID_GEOMETRY_ID;
      hits.t[i] = rayhit.ray.tfar[i];
      hits.prim[i] = rayhit.hit.primID[i];
      hits.u[i] = rayhit.hit.u[i];
      hits.v[i] = rayhit.hit.v[i];
      if (hits.geom[i] == RTC_INVALID_GEOMETRY_ID) continue;
      Vec3f n(rayhit.hit.Ng_x[i], rayhit.hit.Ng_y[i], rayhit.hit.Ng_z[i]);
      n.normalize();
      hits.normal[i] = n.dot(hits.direction[i]) > 0.0f ? Vec3f(-n) : n;
    }
  }

  Vec3f albedo_at(const PacketHits& hits, int i) const {
    const ObjectData& object = objects_[hits.geom[i]];
    if (!object.texture) return object.albedo;
    const Vec3u& tri = object.triangles[hits.prim[i]];
    const Vec2f uv = (1.0f - hits.u[i] - hits.v[i]) * object.uvs[tri[0]] + hits.u[i] * object.uvs[tri[1]] +
                     hits.v[i] * object.uvs[tri[2]];
    return object.albedo.cwiseProduct(sample_texture(*object.texture, uv));
  }

  const Image<Vec3f>& linear_texture(const Image<Rgb8>& srgb) {
    auto [it, added] = linear_textures_.try_emplace(&srgb);
    if (added) {
      it->second = Image<Vec3f>(srgb.width(), srgb.height(), Vec3f::Zero());
      for (size_t i = 0; i < srgb.size(); ++i) {
        const Rgb8& c = srgb.data()[i];
        it->second.data()[i] = Vec3f(shading::srgb_to_linear(c[0]), shading::srgb_to_linear(c[1]),
                                     shading::srgb_to_linear(c[2]));
      }
    }
    return it->second;
  }

  // Bilinear, wrapping; v runs upward from the bottom row (the assimp / OpenGL convention).
  static Vec3f sample_texture(const Image<Vec3f>& texture, const Vec2f& uv) {
    const int w = texture.width(), h = texture.height();
    const float fx = (uv.x() - std::floor(uv.x())) * float(w) - 0.5f;
    const float fy = (1.0f - (uv.y() - std::floor(uv.y()))) * float(h) - 0.5f;
    const float floor_x = std::floor(fx), floor_y = std::floor(fy);
    const float ax = fx - floor_x, ay = fy - floor_y;
    // fx, fy lie in [-0.5, size - 0.5): one wrap per axis is enough.
    const int x0 = floor_x < 0 ? w - 1 : int(floor_x), y0 = floor_y < 0 ? h - 1 : int(floor_y);
    const int x1 = x0 + 1 == w ? 0 : x0 + 1, y1 = y0 + 1 == h ? 0 : y0 + 1;
    return (1 - ay) * ((1 - ax) * texture(x0, y0) + ax * texture(x1, y0)) +
           ay * ((1 - ax) * texture(x0, y1) + ax * texture(x1, y1));
  }

  // Linear radiance of every ray of the packet: Lambert under the sun with hard shadows, plus sky light.
  void shade_block(const Vec3f& origin, const PacketHits& hits, const RenderOptions& options,
                   Vec3f* radiance) const {
    const Vec3f& to_sun = scene_.sun.direction_to_sun;
    alignas(64) int shadow_valid[kPacket];
    alignas(64) RTCRay16 shadow;
    float cos_sun[kPacket];
    bool any_shadow_ray = false;
    for (int i = 0; i < kPacket; ++i) {
      shadow_valid[i] = 0;
      cos_sun[i] = 0.0f;
      // Inactive lanes too hold a finite, empty ray (tfar < tnear): Debian's Embree asserted on
      // uninitialised inactive lanes in the ASan build, even in a packet with no active lane.
      Vec3f p = Vec3f::Zero();
      shadow.tfar[i] = -kInf;
      if (hits.geom[i] != RTC_INVALID_GEOMETRY_ID) cos_sun[i] = std::max(0.0f, hits.normal[i].dot(to_sun));
      if (cos_sun[i] > 0.0f && options.shadows) {
        // Offset along the normal by an amount that grows with distance, above float rounding of the hit.
        p = origin + hits.t[i] * hits.direction[i] +
            (1e-4f + 2e-5f * hits.t[i] * hits.direction[i].norm()) * hits.normal[i];
        shadow_valid[i] = -1;
        shadow.tfar[i] = kInf;
        any_shadow_ray = true;
      }
      shadow.org_x[i] = p.x();
      shadow.org_y[i] = p.y();
      shadow.org_z[i] = p.z();
      shadow.dir_x[i] = to_sun.x();
      shadow.dir_y[i] = to_sun.y();
      shadow.dir_z[i] = to_sun.z();
      shadow.tnear[i] = 0.0f;
      shadow.time[i] = 0.0f;
      shadow.mask[i] = 0xffffffffu;
      shadow.id[i] = static_cast<unsigned>(i);
      shadow.flags[i] = 0;
    }
    if (any_shadow_ray) {
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // one direction, origins of a 4 x 4 block
      rtcOccluded16(shadow_valid, rtc_scene_, &context, &shadow);
    }
    const Vec3f sun = scene_.sun.intensity * scene_.sun.color;
    for (int i = 0; i < kPacket; ++i) {
      if (!hits.valid[i]) continue;
      if (hits.geom[i] == RTC_INVALID_GEOMETRY_ID) {
        radiance[i] = shading::sky_radiance(scene_.sky, hits.direction[i].normalized());
        continue;
      }
      // rtcOccluded16 sets tfar to -inf for rays that hit something.
      const bool lit = options.shadows ? (shadow_valid[i] && shadow.tfar[i] >= 0.0f) : cos_sun[i] > 0.0f;
      const Vec3f irradiance =
          (lit ? cos_sun[i] : 0.0f) * sun + shading::sky_irradiance(scene_.sky, hits.normal[i]);
      radiance[i] = albedo_at(hits, i).cwiseProduct(irradiance);
    }
  }

  void render_tile(const Camera& camera, const RenderOptions& options, int tile_x, int tile_y,
                   RenderOutput& out) const {
    const Vec3f origin = camera.world_from_camera.translation().cast<float>();
    const int width = camera.intrinsics.width, height = camera.intrinsics.height;
    const int n = options.supersampling;
    PacketHits hits;
    Vec3f radiance[kPacket], sum[kPacket];
    for (int y0 = tile_y; y0 < std::min(tile_y + kTileSide, height); y0 += kPacketSide)
      for (int x0 = tile_x; x0 < std::min(tile_x + kTileSide, width); x0 += kPacketSide) {
        // Geometry from the pixel centre; it also gives the colour when there is no supersampling.
        trace_block(camera, x0, y0, 0.5f, 0.5f, hits);
        for (int i = 0; i < kPacket; ++i) {
          if (!hits.valid[i] || hits.geom[i] == RTC_INVALID_GEOMETRY_ID) continue;
          const int x = x0 + i % kPacketSide, y = y0 + i / kPacketSide;
          const ObjectData& object = objects_[hits.geom[i]];
          out.depth_planar(x, y) = hits.t[i];
          out.depth_range(x, y) = hits.t[i] * hits.direction[i].norm();
          out.labels(x, y) = object.triangle_classes[hits.prim[i]];
          out.instances(x, y) = object.instance_id;
          if (options.normals) out.normals(x, y) = hits.normal[i];
        }
        if (!options.shading) continue;
        if (n == 1) {
          shade_block(origin, hits, options, sum);
        } else {
          std::fill(std::begin(sum), std::end(sum), Vec3f::Zero());
          for (int sy = 0; sy < n; ++sy)
            for (int sx = 0; sx < n; ++sx) {
              trace_block(camera, x0, y0, (sx + 0.5f) / n, (sy + 0.5f) / n, hits);
              shade_block(origin, hits, options, radiance);
              for (int i = 0; i < kPacket; ++i) sum[i] += radiance[i];
            }
          for (auto& s : sum) s /= static_cast<float>(n * n);
        }
        for (int i = 0; i < kPacket; ++i) {
          const int x = x0 + i % kPacketSide, y = y0 + i / kPacketSide;
          if (x < width && y < height) out.rgb(x, y) = shading::to_rgb8(sum[i]);
        }
      }
  }

  const Scene& scene_;
  RTCDevice device_ = nullptr;
  RTCScene rtc_scene_ = nullptr;
  std::vector<ObjectData> objects_;
  std::map<const Image<Rgb8>*, Image<Vec3f>> linear_textures_;  // node-based: pointers stay valid
};

}  // namespace

std::unique_ptr<Renderer> make_embree_renderer(const Scene& scene) {
  return std::make_unique<EmbreeRenderer>(scene);
}

}  // namespace mapsim

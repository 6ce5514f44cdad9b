// The OSMesa rasterizer: the independent reference that the Embree ray caster is checked against.
// OpenGL (llvmpipe) only decides visibility: it writes the id of the nearest triangle at each pixel
// centre. Depth, normals and colours are then computed on the CPU in double from that triangle's plane
// and the pixel's ray, built from K and world_from_camera here, so no code is shared with Embree.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <vector>

#include "mapsim/common/error.hpp"
#include "mapsim/common/labels.hpp"
#include "osmesa_api.hpp"
#include "registry.hpp"
#include "shading.hpp"

namespace mapsim {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// Geometry nearer to the camera centre than this (metres, planar) is clipped away.
constexpr double kNearPlane = 1e-3;

constexpr const char* kVertexShader = R"(#version 450 core
uniform mat4 clip_from_world;
layout(location = 0) in vec3 position_world;
void main() { gl_Position = clip_from_world * vec4(position_world, 1.0); }
)";

// 0 is left for "nothing hit", so the id written is the triangle's index in the draw call plus one.
constexpr const char* kFragmentShader = R"(#version 450 core
layout(location = 0) out uint triangle_id;
void main() { triangle_id = uint(gl_PrimitiveID) + 1u; }
)";

// Clip coordinates of a camera-frame point (OpenCV: x right, y down, z forward) such that GL's window
// coordinates are (u, height - v), and, with glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE), the window
// depth is kNearPlane / z: a reversed z with no far plane, whose float32 precision is the same relative
// precision at every distance.
Mat4d clip_from_camera(const Intrinsics& k) {
  const double w = k.width, h = k.height;
  Mat4d m = Mat4d::Zero();
  m(0, 0) = 2.0 * k.fx / w;
  m(0, 2) = 2.0 * k.cx / w - 1.0;
  m(1, 1) = -2.0 * k.fy / h;
  m(1, 2) = 1.0 - 2.0 * k.cy / h;
  m(2, 3) = kNearPlane;
  m(3, 2) = 1.0;
  return m;
}

GLuint compile_shader(const osmesa::Api& gl, GLenum type, const char* source) {
  const GLuint shader = gl.glCreateShader(type);
  gl.glShaderSource(shader, 1, &source, nullptr);
  gl.glCompileShader(shader);
  GLint ok = GL_FALSE;
  gl.glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::array<char, 2048> log{};
    gl.glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    throw_error("osmesa: compiling a shader failed: {}", log.data());
  }
  return shader;
}

void throw_on_gl_error(const osmesa::Api& gl, const char* what) {
  if (const GLenum error = gl.glGetError(); error != GL_NO_ERROR)
    throw_error("osmesa: {} failed (OpenGL error 0x{:x})", what, static_cast<unsigned>(error));
}

// What a hit pixel reports besides depth, per object (indexed like Scene::meshes).
struct ObjectData {
  uint16_t instance_id = 0;
  Rgb8 rgb{};  // flat albedo, sRGB
};

class OsmesaRenderer final : public Renderer {
 public:
  explicit OsmesaRenderer(const Scene& scene) : sky_(scene.sky) {
    copy_scene(scene);
    // The context draws into framebuffer objects; OSMesa still wants a window buffer to bind.
    const int attributes[][2] = {
        {OSMESA_FORMAT, OSMESA_RGBA},          {OSMESA_DEPTH_BITS, 0},
        {OSMESA_PROFILE, OSMESA_CORE_PROFILE}, {OSMESA_CONTEXT_MAJOR_VERSION, 4},
        {OSMESA_CONTEXT_MINOR_VERSION, 5},     {0, 0}};  // OSMesa reads key, value pairs up to a 0 key
    context_ = gl_.OSMesaCreateContextAttribs(&attributes[0][0], nullptr);
    if (!context_)
      throw_error("osmesa: cannot create an OpenGL 4.5 core context (Mesa's llvmpipe is needed)");
    try {
      const CurrentContext current(*this);
      upload();
    } catch (...) {
      gl_.OSMesaDestroyContext(context_);
      throw;
    }
  }

  // Destroying the context frees every GL object made in it.
  ~OsmesaRenderer() override { gl_.OSMesaDestroyContext(context_); }

  OsmesaRenderer(const OsmesaRenderer&) = delete;
  OsmesaRenderer& operator=(const OsmesaRenderer&) = delete;

  RenderOutput render_checked(const Camera& camera, const RenderOptions& options) const override {
    const std::vector<uint32_t> ids = draw_triangle_ids(camera);
    return shade(camera, options, ids);
  }

 private:
  // Makes the context current on the calling thread for one scope; one thread at a time.
  class CurrentContext {
   public:
    explicit CurrentContext(const OsmesaRenderer& renderer) : gl_(renderer.gl_), lock_(renderer.mutex_) {
      if (!gl_.OSMesaMakeCurrent(renderer.context_, renderer.window_.data(), GL_UNSIGNED_BYTE, 1, 1))
        throw_error("osmesa: cannot make the context current");
    }
    ~CurrentContext() { gl_.OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }
    CurrentContext(const CurrentContext&) = delete;
    CurrentContext& operator=(const CurrentContext&) = delete;

   private:
    const osmesa::Api& gl_;
    std::lock_guard<std::mutex> lock_;
  };

  // All meshes as one vertex and one index list, so that gl_PrimitiveID is a global triangle index.
  void copy_scene(const Scene& scene) {
    const size_t triangle_count = scene.triangle_count();
    if (3 * triangle_count > static_cast<size_t>(std::numeric_limits<GLsizei>::max()))
      throw_error("osmesa: {} triangles are more than one draw call takes", triangle_count);
    triangles_.reserve(triangle_count);
    triangle_object_.reserve(triangle_count);
    triangle_classes_.reserve(triangle_count);
    for (uint32_t object = 0; object < scene.meshes.size(); ++object) {
      const TriangleMesh& mesh = scene.meshes[object];
      const auto base = static_cast<uint32_t>(positions_.size());
      positions_.insert(positions_.end(), mesh.positions.begin(), mesh.positions.end());
      for (const Vec3u& triangle : mesh.triangles) triangles_.push_back(triangle + Vec3u::Constant(base));
      triangle_object_.insert(triangle_object_.end(), mesh.triangles.size(), object);
      triangle_classes_.insert(triangle_classes_.end(), mesh.triangle_classes.begin(),
                               mesh.triangle_classes.end());
      objects_.push_back({mesh.instance_id, shading::to_rgb8(scene.materials[mesh.material].albedo)});
    }
  }

  void upload() {
    const GLuint vertex_shader = compile_shader(gl_, GL_VERTEX_SHADER, kVertexShader);
    const GLuint fragment_shader = compile_shader(gl_, GL_FRAGMENT_SHADER, kFragmentShader);
    program_ = gl_.glCreateProgram();
    gl_.glAttachShader(program_, vertex_shader);
    gl_.glAttachShader(program_, fragment_shader);
    gl_.glLinkProgram(program_);
    GLint ok = GL_FALSE;
    gl_.glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
      std::array<char, 2048> log{};
      gl_.glGetProgramInfoLog(program_, static_cast<GLsizei>(log.size()), nullptr, log.data());
      throw_error("osmesa: linking the shader program failed: {}", log.data());
    }
    clip_from_world_location_ = gl_.glGetUniformLocation(program_, "clip_from_world");

    gl_.glGenVertexArrays(1, &vertex_array_);
    gl_.glBindVertexArray(vertex_array_);
    GLuint buffers[2];
    gl_.glGenBuffers(2, buffers);
    gl_.glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    gl_.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions_.size() * sizeof(Vec3f)),
                     positions_.data(), GL_STATIC_DRAW);
    gl_.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3f), nullptr);
    gl_.glEnableVertexAttribArray(0);
    gl_.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    gl_.glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles_.size() * sizeof(Vec3u)),
                     triangles_.data(), GL_STATIC_DRAW);

    gl_.glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    gl_.glEnable(GL_DEPTH_TEST);
    gl_.glDepthFunc(GL_GREATER);  // reversed z: nearer is larger
    gl_.glDisable(GL_CULL_FACE);
    gl_.glDisable(GL_DITHER);
    throw_on_gl_error(gl_, "uploading the scene");
  }

  // (Re)makes the id and depth attachments at the camera's size.
  void resize_framebuffer(int width, int height) const {
    if (framebuffer_ && width == framebuffer_width_ && height == framebuffer_height_) return;
    if (framebuffer_) {
      gl_.glDeleteFramebuffers(1, &framebuffer_);
      gl_.glDeleteRenderbuffers(2, renderbuffers_.data());
    }
    gl_.glGenFramebuffers(1, &framebuffer_);
    gl_.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    gl_.glGenRenderbuffers(2, renderbuffers_.data());
    gl_.glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
    gl_.glRenderbufferStorage(GL_RENDERBUFFER, GL_R32UI, width, height);
    gl_.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
    gl_.glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
    gl_.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    gl_.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
    if (gl_.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw_error("osmesa: a {}x{} framebuffer is not supported", width, height);
    framebuffer_width_ = width;
    framebuffer_height_ = height;
  }

  // Triangle id + 1 of the nearest surface at each pixel centre (0: nothing), row 0 at the top.
  std::vector<uint32_t> draw_triangle_ids(const Camera& camera) const {
    const int width = camera.intrinsics.width, height = camera.intrinsics.height;
    const CurrentContext current(*this);
    resize_framebuffer(width, height);
    gl_.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    gl_.glViewport(0, 0, width, height);
    const GLuint no_triangle[4] = {0, 0, 0, 0};
    gl_.glClearBufferuiv(GL_COLOR, 0, no_triangle);
    const GLfloat farthest = 0.0f;
    gl_.glClearBufferfv(GL_DEPTH, 0, &farthest);

    const Mat4d camera_from_world = camera.world_from_camera.inverse().matrix();
    const Eigen::Matrix4f clip_from_world =
        (clip_from_camera(camera.intrinsics) * camera_from_world).cast<float>();
    gl_.glUseProgram(program_);
    gl_.glUniformMatrix4fv(clip_from_world_location_, 1, GL_FALSE, clip_from_world.data());  // column-major
    gl_.glBindVertexArray(vertex_array_);
    gl_.glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(3 * triangles_.size()), GL_UNSIGNED_INT, nullptr);

    std::vector<uint32_t> gl_rows(static_cast<size_t>(width) * height);
    gl_.glPixelStorei(GL_PACK_ALIGNMENT, 4);
    gl_.glReadPixels(0, 0, width, height, GL_RED_INTEGER, GL_UNSIGNED_INT, gl_rows.data());
    throw_on_gl_error(gl_, "drawing");
    // GL's row 0 is the bottom of the picture.
    std::vector<uint32_t> ids(gl_rows.size());
    for (int y = 0; y < height; ++y)
      std::copy_n(gl_rows.begin() + static_cast<ptrdiff_t>(height - 1 - y) * width, width,
                  ids.begin() + static_cast<ptrdiff_t>(y) * width);
    return ids;
  }

  // Every output of every pixel from the id of the triangle seen there.
  RenderOutput shade(const Camera& camera, const RenderOptions& options,
                     const std::vector<uint32_t>& ids) const {
    const Intrinsics& k = camera.intrinsics;
    const int width = k.width, height = k.height;
    RenderOutput out = RenderOutput::blank(camera.intrinsics, options);

    const Mat3d world_from_camera_rotation = camera.world_from_camera.linear();
    const Vec3d eye = camera.world_from_camera.translation();
    const Vec3d forward = world_from_camera_rotation.col(2);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        // Ray through the pixel centre, camera z component 1, so its parameter is the planar depth.
        const Vec3d ray_camera((x + 0.5 - k.cx) / k.fx, (y + 0.5 - k.cy) / k.fy, 1.0);
        const Vec3d ray_world = world_from_camera_rotation * ray_camera;
        const uint32_t id = ids[static_cast<size_t>(y) * width + x];
        if (id == 0) {
          if (options.shading)
            out.rgb(x, y) =
                shading::to_rgb8(shading::sky_radiance(sky_, ray_world.normalized().cast<float>()));
          continue;
        }
        const uint32_t triangle = id - 1;
        MAPSIM_CHECK_LT(triangle, triangles_.size());
        const Vec3u& corners = triangles_[triangle];
        const Vec3d a = positions_[corners[0]].cast<double>() - eye;
        const Vec3d b = positions_[corners[1]].cast<double>() - eye;
        const Vec3d c = positions_[corners[2]].cast<double>() - eye;
        const Vec3d normal = (b - a).cross(c - a);
        // Ray-plane intersection, kept within the triangle's depth span where the ray grazes the plane.
        const double lowest =
            std::max(kNearPlane, std::min({a.dot(forward), b.dot(forward), c.dot(forward)}));
        const double highest = std::max({a.dot(forward), b.dot(forward), c.dot(forward)});
        double depth = normal.dot(a) / normal.dot(ray_world);
        if (!(depth >= lowest)) depth = lowest;  // also catches NaN from a degenerate triangle
        depth = std::min(depth, highest);

        const ObjectData& object = objects_[triangle_object_[triangle]];
        out.depth_planar(x, y) = static_cast<float>(depth);
        out.depth_range(x, y) = static_cast<float>(depth * ray_camera.norm());
        out.labels(x, y) = triangle_classes_[triangle];
        out.instances(x, y) = object.instance_id;
        if (options.shading) out.rgb(x, y) = object.rgb;
        if (options.normals) {
          const Vec3d n = normal.normalized();
          out.normals(x, y) = (n.dot(ray_world) > 0.0 ? -n : n).cast<float>();
        }
      }
    return out;
  }

  std::vector<Vec3f> positions_;  // world frame, all meshes
  std::vector<Vec3u> triangles_;  // indices into positions_
  std::vector<uint32_t> triangle_object_;
  std::vector<uint8_t> triangle_classes_;
  std::vector<ObjectData> objects_;
  Sky sky_;

  const osmesa::Api& gl_ = osmesa::api();
  OSMesaContext context_ = nullptr;
  mutable std::array<uint8_t, 4> window_{};  // the 1 x 1 RGBA window buffer, never read
  mutable std::mutex mutex_;
  GLuint program_ = 0;
  GLint clip_from_world_location_ = -1;
  GLuint vertex_array_ = 0;
  mutable GLuint framebuffer_ = 0;
  mutable std::array<GLuint, 2> renderbuffers_{};  // triangle ids, depth
  mutable int framebuffer_width_ = 0;
  mutable int framebuffer_height_ = 0;
};

}  // namespace

std::unique_ptr<Renderer> make_osmesa_renderer(const Scene& scene) {
  return std::make_unique<OsmesaRenderer>(scene);
}

}  // namespace mapsim

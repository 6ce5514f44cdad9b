// mapsim._mapsim, the native part of `import mapsim` (python/mapsim/__init__.py is its interface): scenes
// and their renderers, and the dataset index the benchmark reads. The GIL is released while C++ works.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <array>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "mapsim/common/error.hpp"
#include "mapsim/generator/dataset_index.hpp"
#include "mapsim/renderer/render.hpp"
#include "mapsim/scenes/scene_file.hpp"
#include "mapsim/version.hpp"

namespace py = pybind11;

namespace mapsim {
namespace {

// A scene and the backends built on it, so that many cameras share one build (Embree's BVH). Renders of
// one backend are serialised: each already uses every core, and OSMesa's context is not reentrant.
class SceneHandle {
 public:
  explicit SceneHandle(Scene scene) : scene_(std::move(scene)) {}
  SceneHandle(const SceneHandle&) = delete;
  SceneHandle& operator=(const SceneHandle&) = delete;

  const Scene& scene() const { return scene_; }

  RenderOutput render(const std::string& backend, const Camera& camera, const RenderOptions& options) {
    std::lock_guard lock(mutex_);
    std::unique_ptr<Renderer>& renderer = renderers_[backend];
    if (!renderer) renderer = make_renderer(backend, scene_);
    return renderer->render(camera, options);
  }

 private:
  const Scene scene_;  // the renderers hold references to it: never moved after construction
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<Renderer>> renderers_;
};

template <typename T>
py::array_t<T> to_numpy(const Image<T>& image) {
  py::array_t<T> out({image.height(), image.width()});
  std::memcpy(out.mutable_data(), image.data(), sizeof(T) * image.size());
  return out;
}

// (H, W, C) for pixels of C scalars (Rgb8, Vec3f).
template <typename Scalar, int C, typename Pixel>
py::array_t<Scalar> to_numpy_channels(const Image<Pixel>& image) {
  static_assert(sizeof(Pixel) == C * sizeof(Scalar));
  py::array_t<Scalar> out({image.height(), image.width(), C});
  std::memcpy(out.mutable_data(), image.data(), sizeof(Pixel) * image.size());
  return out;
}

template <typename Matrix>
py::array_t<double> matrix_to_numpy(const Matrix& m) {
  py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto view = out.template mutable_unchecked<2>();
  for (py::ssize_t r = 0; r < m.rows(); ++r)
    for (py::ssize_t c = 0; c < m.cols(); ++c) view(r, c) = m(r, c);
  return out;
}

Vec3d to_vec3(const std::array<double, 3>& v, const char* name) {
  const Vec3d p(v[0], v[1], v[2]);
  if (!p.allFinite()) throw_error("{}: values must be finite", name);
  return p;
}

std::shared_ptr<SceneHandle> load(const std::filesystem::path& path,
                                  const std::optional<std::string>& mesh_up) {
  if (mesh_up && *mesh_up != "y" && *mesh_up != "z") throw_error("mesh_up: '{}' is not 'y' or 'z'", *mesh_up);
  const std::optional<UpAxis> up =
      mesh_up ? std::optional(*mesh_up == "y" ? UpAxis::kY : UpAxis::kZ) : std::nullopt;
  py::gil_scoped_release release;
  return std::make_shared<SceneHandle>(load_scene(path, up));
}

py::dict render(SceneHandle& scene, int width, int height, std::optional<double> fov,
                std::optional<std::array<double, 4>> K, std::optional<std::array<double, 3>> eye,
                std::optional<std::array<double, 3>> look_at_point,
                std::optional<std::array<double, 3>> frame_from, const std::array<double, 3>& up_array,
                const std::string& backend, int supersampling, bool shadows, bool normals, int threads) {
  // Checked as `mapsim render` checks its flags, before any work.
  if (width < 1 || height < 1)
    throw_error("width, height: {} x {} is not a positive image size", width, height);
  if (fov && K) throw_error("fov and K: give one of the two");
  Camera camera;
  if (K) {
    Mat3d k;
    k << (*K)[0], 0, (*K)[2], 0, (*K)[1], (*K)[3], 0, 0, 1;
    camera.intrinsics = Intrinsics::from_K(width, height, k);
  } else {
    camera.intrinsics = Intrinsics::from_hfov(width, height, fov.value_or(90.0));
  }
  const Vec3d up = to_vec3(up_array, "up");
  if (frame_from) {
    if (eye || look_at_point) throw_error("frame_from: give it instead of eye and look_at, not with them");
    camera.world_from_camera =
        frame_box(scene.scene().bounds(), to_vec3(*frame_from, "frame_from"), camera.intrinsics, up);
  } else {
    if (!eye || !look_at_point)
      throw_error("render: give the camera as eye and look_at, or as frame_from (the whole scene in view)");
    camera.world_from_camera = look_at(to_vec3(*eye, "eye"), to_vec3(*look_at_point, "look_at"), up);
  }
  RenderOptions options;
  options.supersampling = supersampling;
  options.shadows = shadows;
  options.normals = normals;
  options.threads = threads;
  RenderOutput output;
  {
    py::gil_scoped_release release;
    output = scene.render(backend, camera, options);
  }
  py::dict result;
  result["rgb"] = to_numpy_channels<uint8_t, 3>(output.rgb);  // (H, W, 3) sRGB
  result["depth"] = to_numpy(output.depth_planar);            // (H, W) z in the camera frame, +inf = sky
  result["depth_range"] = to_numpy(output.depth_range);       // (H, W) distance along the ray
  result["labels"] = to_numpy(output.labels);                 // (H, W) class ids
  result["instances"] = to_numpy(output.instances);           // (H, W) instance ids, 0 = nothing hit
  if (normals) result["normals"] = to_numpy_channels<float, 3>(output.normals);  // (H, W, 3) world frame
  result["K"] = matrix_to_numpy(camera.intrinsics.K());
  result["world_from_camera"] = matrix_to_numpy(camera.world_from_camera.matrix());
  return result;
}

py::dict dataset_index(const std::filesystem::path& root) {
  DatasetIndex index;
  {
    py::gil_scoped_release release;
    index = read_dataset(root);
  }
  py::list frames;
  for (const FrameFiles& frame : index.frames) {
    py::list agents;
    for (const AgentFiles& a : frame.agents) {
      py::dict agent;
      agent["clean_rgb"] = a.clean_rgb.string();
      agent["clean_labels"] = a.clean_labels.string();
      agent["noisy_rgb"] = a.noisy_rgb.string();
      agent["noisy_labels"] = a.noisy_labels.string();
      agent["degraded"] = a.degraded;
      agent["degradation"] = a.degradation;
      agent["link"] = a.link;
      agent["supporters"] = a.supporters;
      agent["class_id"] = a.class_id;
      agents.append(std::move(agent));
    }
    py::dict f;
    f["index"] = frame.index;
    f["split"] = frame.split;
    f["agents"] = std::move(agents);
    frames.append(std::move(f));
  }
  py::dict out;
  out["root"] = index.root.string();
  out["case"] = index.case_name;
  out["task"] = index.task == Task::kSegmentation ? "segmentation" : "classification";
  out["num_classes"] = index.num_classes;
  out["agents"] = index.agent_names;
  out["scored"] = index.scored_agents();
  out["width"] = index.width;
  out["height"] = index.height;
  out["frames"] = std::move(frames);
  return out;
}

}  // namespace
}  // namespace mapsim

PYBIND11_MODULE(_mapsim, m) {
  using namespace mapsim;
  m.doc() = "MAPSim's native core; use it through the mapsim package";
  m.attr("__version__") = MAPSIM_VERSION;
  // One exception for what the CLI reports as "mapsim: error: MESSAGE", with the same MESSAGE.
  py::register_exception<Error>(m, "Error", PyExc_RuntimeError);

  py::class_<SceneHandle, std::shared_ptr<SceneHandle>>(m, "Scene")
      .def_property_readonly("triangle_count",
                             [](const SceneHandle& s) { return s.scene().triangle_count(); })
      .def_property_readonly("object_count", [](const SceneHandle& s) { return s.scene().meshes.size(); })
      .def_property_readonly("bounds", [](const SceneHandle& s) {
        const AlignedBox3d b = s.scene().bounds();
        return py::make_tuple(std::array{b.min().x(), b.min().y(), b.min().z()},
                              std::array{b.max().x(), b.max().y(), b.max().z()});
      });
  m.def("load_scene", &load, py::arg("path"), py::arg("mesh_up") = py::none());
  m.def("default_scene", [] {
    py::gil_scoped_release release;
    return std::make_shared<SceneHandle>(default_scene());
  });
  m.def("render", &render, py::arg("scene"), py::kw_only(), py::arg("width"), py::arg("height"),
        py::arg("fov"), py::arg("K"), py::arg("eye"), py::arg("look_at"), py::arg("frame_from"),
        py::arg("up"), py::arg("backend"), py::arg("supersampling"), py::arg("shadows"), py::arg("normals"),
        py::arg("threads"));
  m.def("backends", &renderer_names);
  m.def("read_dataset", &dataset_index, py::arg("root"));
}

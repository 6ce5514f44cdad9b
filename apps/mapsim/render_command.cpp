// mapsim render: one scene, one camera or a list of them, the files of SPEC section 12 for each.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "mapsim/common/clock.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/renderer/render_folder.hpp"
#include "mapsim/scenes/scene_file.hpp"
#include "run_cli.hpp"

namespace mapsim::cli {

namespace {

struct RenderFlags {
  std::string scene;
  std::string backend = "embree";
  int width = 512;
  int height = 512;
  double fov_deg = 90.0;
  std::vector<double> K;  // fx, fy, cx, cy
  std::vector<double> eye, look_at, up = {0, 0, 1}, frame_from;
  std::string cameras;  // a file of cameras (read_look_at_list), each rendered into its own folder
  std::string mesh_up;
  std::string out;
  int threads = 0;
  int supersampling = 1;
  bool no_shadows = false;
  bool normals = false;
  bool stats = false;
  bool force = false;
};

Vec3d to_vec3(const std::vector<double>& v, const char* flag) {
  if (v.size() != 3) throw_error("{}: expected X,Y,Z (three numbers), got {} value(s)", flag, v.size());
  const Vec3d p(v[0], v[1], v[2]);
  if (!p.allFinite()) throw_error("{}: values must be finite", flag);
  return p;
}

void run_render(const RenderFlags& f) {
  // Check everything the user gave before the (possibly long) scene build, and write nothing on error.
  Camera camera;
  if (f.K.empty()) {
    if (!(f.fov_deg > 0 && f.fov_deg < 180))
      throw_error("--fov {}: the horizontal field of view must be in (0, 180) degrees", f.fov_deg);
    camera.intrinsics = Intrinsics::from_hfov(f.width, f.height, f.fov_deg);
  } else {
    if (f.K.size() != 4) throw_error("--K: expected fx,fy,cx,cy, got {} value(s)", f.K.size());
    Mat3d K;
    K << f.K[0], 0, f.K[2], 0, f.K[1], f.K[3], 0, 0, 1;
    camera.intrinsics = Intrinsics::from_K(f.width, f.height, K);
  }
  const Vec3d up = to_vec3(f.up, "--up");
  std::vector<Pose> poses;  // world_from_camera of each camera; --frame-from's once the scene is loaded
  if (!f.cameras.empty()) {
    poses = read_look_at_list(f.cameras, up);
  } else if (f.frame_from.empty()) {
    if (f.eye.empty() || f.look_at.empty())
      throw_error(
          "render: give the camera as --eye and --look-at, as --frame-from (the whole scene in view), or "
          "a list of them as --cameras FILE");
    poses = {look_at(to_vec3(f.eye, "--eye"), to_vec3(f.look_at, "--look-at"), up)};
  }
  if (!f.mesh_up.empty() && f.scene.empty()) throw_error("--mesh-up: needs --scene MESH");
  // One camera writes into --out itself, a list into one numbered folder each.
  const auto folder = [&](size_t k) {
    return f.cameras.empty() ? fs::path(f.out) : fs::path(f.out) / fmt::format("{:04d}", k);
  };
  check_render_folder(f.out, f.force);
  if (!f.cameras.empty())
    for (size_t k = 0; k < poses.size(); ++k) check_render_folder(folder(k), f.force);

  const auto t0 = Clock::now();
  const std::optional<UpAxis> mesh_up =
      f.mesh_up.empty() ? std::nullopt : std::optional(f.mesh_up == "y" ? UpAxis::kY : UpAxis::kZ);
  const Scene scene = f.scene.empty() ? default_scene() : load_scene(f.scene, mesh_up);
  const double load_s = seconds_since(t0);
  if (!f.frame_from.empty())
    poses = {frame_box(scene.bounds(), to_vec3(f.frame_from, "--frame-from"), camera.intrinsics, up)};
  const auto t1 = Clock::now();
  const auto renderer = make_renderer(f.backend, scene);
  const double build_s = seconds_since(t1);
  RenderOptions options;
  options.threads = f.threads;
  options.supersampling = f.supersampling;
  options.shadows = !f.no_shadows;
  options.normals = f.normals;
  double render_s = 0, write_s = 0;
  for (size_t k = 0; k < poses.size(); ++k) {
    camera.world_from_camera = poses[k];
    const auto t2 = Clock::now();
    const RenderOutput output = renderer->render(camera, options);
    render_s += seconds_since(t2);
    const auto t3 = Clock::now();
    write_render_folder(folder(k), camera, output, f.backend, f.threads);
    write_s += seconds_since(t3);
    const Vec3d eye = camera.world_from_camera.translation();
    if (camera_inside_object(scene, camera, output))
      std::fprintf(stderr,
                   "mapsim: warning: the camera at (%g, %g, %g) is inside an object: every pixel sees it "
                   "from within its bounds (--stats prints the scene's bounds; --frame-from places the "
                   "camera outside)\n",
                   eye.x(), eye.y(), eye.z());
  }

  if (f.stats) {
    const double pixels = double(f.width) * f.height * static_cast<double>(poses.size());
    const AlignedBox3d bounds = scene.bounds();
    const Vec3d eye = poses.front().translation();
    std::printf("scene: %zu triangles, %zu objects, loaded in %.3f s\n", scene.triangle_count(),
                scene.meshes.size(), load_s);
    std::printf("bounds: min (%g, %g, %g), max (%g, %g, %g) m; camera at (%g, %g, %g)\n", bounds.min().x(),
                bounds.min().y(), bounds.min().z(), bounds.max().x(), bounds.max().y(), bounds.max().z(),
                eye.x(), eye.y(), eye.z());
    std::printf(
        "backend %s: built in %.3f s, rendered %zu x %dx%d (supersampling %d) in %.4f s = %.2f "
        "Mpixel/s\n",
        f.backend.c_str(), build_s, poses.size(), f.width, f.height, f.supersampling, render_s,
        pixels / render_s * 1e-6);
    std::printf("written in %.4f s; rendered and written: %.3f frames/s\n", write_s,
                static_cast<double>(poses.size()) / (render_s + write_s));
  }
  std::printf("wrote %s\n", f.out.c_str());
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto flags = std::make_shared<RenderFlags>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render RGB, depth, labels and instances of a pinhole camera, or of a list of them");
  cmd->add_option("--scene", flags->scene,
                  "Scene file (.yaml) or any mesh assimp reads; default: the built-in grid city");
  cmd->add_option("--backend", flags->backend, "embree (ray caster) or osmesa (rasterized reference)")
      ->capture_default_str();
  cmd->add_option("--width", flags->width, "Image width in pixels")
      ->capture_default_str()
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--height", flags->height, "Image height in pixels")
      ->capture_default_str()
      ->check(CLI::Range(1, 16384));
  CLI::Option* fov =
      cmd->add_option("--fov", flags->fov_deg, "Horizontal field of view in degrees")->capture_default_str();
  cmd->add_option("--K", flags->K, "Explicit intrinsics fx,fy,cx,cy in pixels (instead of --fov)")
      ->delimiter(',')
      ->excludes(fov);
  CLI::Option* eye =
      cmd->add_option("--eye", flags->eye, "Camera centre X,Y,Z (world, metres)")->delimiter(',');
  CLI::Option* look_at =
      cmd->add_option("--look-at", flags->look_at, "Point the camera looks at, X,Y,Z")->delimiter(',');
  CLI::Option* frame_from =
      cmd->add_option(
             "--frame-from", flags->frame_from,
             "Instead of --eye/--look-at: look at the scene's centre from this side X,Y,Z (e.g. 1,-1,1), "
             "far enough that all of it is in view")
          ->delimiter(',')
          ->excludes(eye)
          ->excludes(look_at);
  cmd->add_option("--cameras", flags->cameras,
                  "Instead of --eye/--look-at: a file of cameras, one per line \"EX EY EZ LX LY LZ\" ('#' "
                  "comments), each written into its own folder --out/0000, 0001, ... from one scene load")
      ->excludes(eye)
      ->excludes(look_at)
      ->excludes(frame_from);
  cmd->add_option("--up", flags->up, "Up direction X,Y,Z (default +z)")->delimiter(',');
  cmd->add_option("--mesh-up", flags->mesh_up,
                  "The up axis of a bare mesh given as --scene (default: y for glTF, z for other formats)")
      ->check(CLI::IsMember({"z", "y"}));
  cmd->add_option("--out", flags->out, "Output folder: new or empty, or any with --force")->required();
  cmd->add_option("--threads", flags->threads, "Worker threads (0 = all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--supersampling", flags->supersampling, "N: N x N RGB samples per pixel")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  cmd->add_flag("--no-shadows", flags->no_shadows, "Turn off sun shadows");
  cmd->add_flag("--normals", flags->normals, "Also write normals.npy (world frame, H x W x 3 float32)");
  cmd->add_flag("--stats", flags->stats, "Print scene size and timings");
  cmd->add_flag("--force", flags->force,
                "Write into a non-empty folder beside its files (never over a file of a render)");
  set_examples(
      cmd, {"mapsim render --frame-from 1,-1,1 --width 256 --height 256 --out view",
            "mapsim render --backend osmesa --frame-from 1,-1,1 --width 256 --height 256 --out view-osmesa"});
  cmd->callback([flags] { run_render(*flags); });
}

}  // namespace mapsim::cli

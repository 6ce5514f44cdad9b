#include "mapsim/renderer/render_folder.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <tuple>

#include "arena.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/common/json.hpp"
#include "mapsim/common/labels.hpp"

namespace mapsim {

namespace {

nlohmann::json camera_json(const Camera& camera, const std::string& backend) {
  const Mat3d K = camera.intrinsics.K();
  const Mat4d world_from_camera = camera.world_from_camera.matrix();
  nlohmann::json k = nlohmann::json::array(), pose = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) k.push_back({K(r, 0), K(r, 1), K(r, 2)});
  for (int r = 0; r < 4; ++r)
    pose.push_back(
        {world_from_camera(r, 0), world_from_camera(r, 1), world_from_camera(r, 2), world_from_camera(r, 3)});
  return {{"width", camera.intrinsics.width},
          {"height", camera.intrinsics.height},
          {"K", k},
          {"world_from_camera", pose},
          {"backend", backend}};
}

// The camera and the backend of a camera.json.
std::pair<Camera, std::string> camera_from_json(const fs::path& path) {
  try {
    const auto j = nlohmann::json::parse(read_text(path));
    Mat3d K;
    Mat4d pose;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) K(r, c) = j.at("K").at(r).at(c).get<double>();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) pose(r, c) = j.at("world_from_camera").at(r).at(c).get<double>();
    Camera camera;
    // The size's range is Intrinsics::validate's to check.
    const auto pixels = [&](const char* key) {
      if (!fits_int(j.at(key))) throw_error("'{}' is not a 32-bit integer", key);
      return j.at(key).get<int>();
    };
    camera.intrinsics = Intrinsics::from_K(pixels("width"), pixels("height"), K);
    camera.world_from_camera.matrix() = pose;
    return {camera, j.contains("backend") ? j.at("backend").get<std::string>() : std::string()};
  } catch (const nlohmann::json::exception& e) {
    throw_error("{}: not a camera file: {}", path.string(), e.what());
  } catch (const Error& e) {
    throw_error("{}: {}", path.string(), e.what());
  }
}

double percentile(std::vector<float>& values, double fraction) {
  if (values.empty()) return 0.0;
  const size_t k =
      std::min(values.size() - 1, static_cast<size_t>(fraction * static_cast<double>(values.size())));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

// Every name write_render_folder can write.
constexpr const char* kRenderFiles[] = {"rgb.png",          "depth.npy",   "labels.png", "instances.png",
                                        "labels_color.png", "normals.npy", "camera.json"};

}  // namespace

void check_render_folder(const fs::path& dir, bool force) {
  check_can_create_dir(dir);  // throws unless `dir` is a folder or could be made one
  std::error_code ec;
  if (!fs::exists(dir, ec) || fs::is_empty(dir, ec)) return;
  if (!force)
    throw_error("{}: not empty; give a new or empty folder, or --force to write beside what is there",
                dir.string());
  for (const char* name : kRenderFiles)
    if (fs::exists(dir / name, ec))
      throw_error("{} exists (--force writes beside other files, never over one)", (dir / name).string());
}

void write_render_folder(const fs::path& dir, const Camera& camera, const RenderOutput& output,
                         const std::string& backend, int threads) {
  ensure_writable_dir(dir);
  using Encode = std::function<std::vector<uint8_t>()>;
  std::vector<std::pair<std::string, Encode>> encoders;
  if (!output.rgb.empty()) encoders.emplace_back("rgb.png", [&] { return encode_png(output.rgb); });
  encoders.emplace_back("depth.npy", [&] { return encode_npy(output.depth_planar); });
  encoders.emplace_back("labels.png", [&] { return encode_png(output.labels); });
  encoders.emplace_back("instances.png", [&] { return encode_png(output.instances); });
  encoders.emplace_back("labels_color.png", [&] { return encode_png(colorize_labels(output.labels)); });
  if (!output.normals.empty())
    encoders.emplace_back("normals.npy", [&] {
      const size_t shape[] = {static_cast<size_t>(output.normals.height()),
                              static_cast<size_t>(output.normals.width()), 3};
      return encode_npy(output.normals.data()->data(), shape);
    });
  encoders.emplace_back("camera.json", [&] {
    const std::string text = camera_json(camera, backend).dump(2) + "\n";
    return std::vector<uint8_t>(text.begin(), text.end());
  });
  // Each file encoded and written on the threads; if one fails, the others written are removed.
  std::vector<char> written(encoders.size(), 0);
  try {
    run_on_threads(threads, [&] {
      tbb::parallel_for(size_t{0}, encoders.size(), [&](size_t i) {
        write_file_atomic(dir / encoders[i].first, encoders[i].second());
        written[i] = 1;
      });
    });
  } catch (const Error&) {
    std::error_code ec;
    for (size_t i = 0; i < encoders.size(); ++i)
      if (written[i]) fs::remove(dir / encoders[i].first, ec);
    throw;
  }
}

RenderFolder read_render_folder(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw_error("{}: not a folder", dir.string());
  RenderFolder folder;
  std::tie(folder.camera, folder.backend) = camera_from_json(dir / "camera.json");
  if (fs::exists(dir / "rgb.png")) folder.rgb = read_png_rgb(dir / "rgb.png");
  folder.depth_planar = read_npy_f32(dir / "depth.npy");
  folder.labels = read_png_u8(dir / "labels.png");
  folder.instances = read_png_u16(dir / "instances.png");
  const int w = folder.camera.intrinsics.width, h = folder.camera.intrinsics.height;
  const auto check_size = [&](const char* name, int iw, int ih) {
    if (iw != w || ih != h)
      throw_error("{}: {} is {}x{}, camera.json says {}x{}", dir.string(), name, iw, ih, w, h);
  };
  if (!folder.rgb.empty()) check_size("rgb.png", folder.rgb.width(), folder.rgb.height());
  check_size("depth.npy", folder.depth_planar.width(), folder.depth_planar.height());
  check_size("labels.png", folder.labels.width(), folder.labels.height());
  check_size("instances.png", folder.instances.width(), folder.instances.height());
  return folder;
}

CompareResult compare_render_folders(const fs::path& a_dir, const fs::path& b_dir,
                                     const CompareTolerances& tol) {
  const RenderFolder a = read_render_folder(a_dir), b = read_render_folder(b_dir);
  if (a.labels.width() != b.labels.width() || a.labels.height() != b.labels.height())
    throw_error("{} is {}x{} but {} is {}x{}", a_dir.string(), a.labels.width(), a.labels.height(),
                b_dir.string(), b.labels.width(), b.labels.height());
  CompareResult r;
  const size_t n = a.labels.size();
  size_t same_label = 0, same_instance = 0, same_hit = 0;
  std::vector<float> depth_errors;
  for (size_t i = 0; i < n; ++i) {
    same_label += a.labels.data()[i] == b.labels.data()[i];
    same_instance += a.instances.data()[i] == b.instances.data()[i];
    const float da = a.depth_planar.data()[i], db = b.depth_planar.data()[i];
    const bool hit_a = std::isfinite(da), hit_b = std::isfinite(db);
    same_hit += hit_a == hit_b;
    if (hit_a && hit_b) depth_errors.push_back(std::abs(da - db));
  }
  r.label_agreement = static_cast<double>(same_label) / static_cast<double>(n);
  r.instance_agreement = static_cast<double>(same_instance) / static_cast<double>(n);
  r.hit_agreement = static_cast<double>(same_hit) / static_cast<double>(n);
  r.depth_error_median_m = percentile(depth_errors, 0.5);
  r.depth_error_p99_m = percentile(depth_errors, 0.99);

  const bool have_rgb = !a.rgb.empty() && !b.rgb.empty();
  if (have_rgb) {
    double squared = 0.0;
    for (size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        const double d = double(a.rgb.data()[i][k]) - double(b.rgb.data()[i][k]);
        squared += d * d;
      }
    const double mse = squared / (3.0 * static_cast<double>(n));
    r.psnr_db = mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
  }
  const bool one_unlit = a.backend != b.backend && (a.backend == "osmesa" || b.backend == "osmesa");
  r.rgb_held = have_rgb && (!one_unlit || tol.hold_unlit_rgb);
  const bool rgb_ok = !r.rgb_held || r.psnr_db >= tol.min_psnr_db;
  const bool labels_ok = r.label_agreement >= tol.min_label_agreement;
  const bool depth_ok = r.depth_error_p99_m <= tol.max_depth_error_m;
  r.passed = rgb_ok && labels_ok && depth_ok;
  const auto verdict = [](bool ok) { return ok ? "ok" : "FAIL"; };
  r.summary = fmt::format(
      "rgb psnr: {} {}\n"
      "label agreement: {:.5f} (min {:.5f}) {}\n"
      "instance agreement: {:.5f}\n"
      "hit agreement: {:.5f}\n"
      "depth error p99: {:.6f} m (max {:.6f} m) {}, median {:.6f} m\n",
      have_rgb ? fmt::format("{:.2f} dB", r.psnr_db) : std::string("n/a (no rgb.png in one folder)"),
      r.rgb_held ? fmt::format("(min {:.2f} dB) {}", tol.min_psnr_db, verdict(rgb_ok))
      : have_rgb ? std::string("(not held: osmesa renders unlit albedo; --min-psnr holds it)")
                 : std::string(),
      r.label_agreement, tol.min_label_agreement, verdict(labels_ok), r.instance_agreement, r.hit_agreement,
      r.depth_error_p99_m, tol.max_depth_error_m, verdict(depth_ok), r.depth_error_median_m);
  return r;
}

}  // namespace mapsim

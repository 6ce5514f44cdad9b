// The `cad_model` scene generator: one model of the CAD library, placed in the world, as a single object.
#include "generators.hpp"
#include "mapsim/scenes/cad_library.hpp"

namespace mapsim {

void generate_cad_model(ConfigMap& section, Scene& scene) {
  const auto name = section.require<std::string>("class");
  int class_id = 0;
  try {
    class_id = modelnet40_class_id(name);
  } catch (const Error& e) {
    section.fail("class", e.what());
  }
  int instance = 0;
  uint64_t seed = 0;
  double radius = 1.0;  // metres: the model is scaled from the unit sphere
  std::array<double, 3> centre{0, 0, 0};
  section.get("instance", instance, 0, 1000000);
  section.get("seed", seed);
  section.get("radius_m", radius, 1e-3, 1e4);
  section.get("centre", centre);
  const CadModel model = make_cad_model(class_id, instance, seed);
  scene.materials.push_back(Material{model.class_name, Vec3f(0.6f, 0.6f, 0.62f), nullptr});
  TriangleMesh& mesh = scene.meshes.emplace_back();
  mesh.name = model.class_name + "_" + std::to_string(instance);
  mesh.instance_id = scene.next_instance_id();
  mesh.material = static_cast<uint32_t>(scene.materials.size() - 1);
  const Vec3f offset = Vec3d(centre[0], centre[1], centre[2]).cast<float>();
  for (const Vec3f& p : model.positions) mesh.positions.push_back(offset + static_cast<float>(radius) * p);
  mesh.triangles = model.triangles;
  // ModelNet classes are not street classes: the object is unlabeled (0); its instance id tells it apart.
  mesh.triangle_classes.assign(mesh.triangles.size(), 0);
}

}  // namespace mapsim

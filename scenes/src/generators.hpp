#pragma once
// Scene generators, chosen by name from a scene file's `generate:` list (private to scenes/).
#include "mapsim/common/config.hpp"
#include "mapsim/renderer/scene.hpp"

namespace mapsim {

using SceneGenerator = void (*)(ConfigMap& section, Scene& scene);

// Throws mapsim::Error naming the file and key for an unknown name.
SceneGenerator find_scene_generator(const ConfigMap& section, const std::string& name);

void generate_grid_city(ConfigMap& section, Scene& scene);
void generate_city(ConfigMap& section, Scene& scene);
void generate_cad_model(ConfigMap& section, Scene& scene);

}  // namespace mapsim

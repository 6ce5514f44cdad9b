// Scene and generator config files (YAML through ConfigMap): load_scene and apply_config_file read
// the same input and must return or throw mapsim::Error.
#include "fuzz_support.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/generator/config.hpp"
#include "mapsim/scenes/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = mapsim::fuzz::scratch_dir() / "input.yaml";
  mapsim::fuzz::write_file(path, data, size);
  try {
    (void)mapsim::load_scene(path);
  } catch (const mapsim::Error&) {
  }
  try {
    mapsim::GenerateConfig config = mapsim::preset_config("ci");
    mapsim::apply_config_file(config, path);
  } catch (const mapsim::Error&) {
  }
  return 0;
}

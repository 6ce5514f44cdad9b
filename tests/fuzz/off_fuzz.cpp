// OFF meshes: parse_off must return a mesh whose indices are in range, or throw mapsim::Error.
#include <cstdlib>
#include <string_view>

#include "mapsim/common/error.hpp"
#include "mapsim/scenes/off_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const mapsim::OffMesh mesh =
        mapsim::parse_off(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.off");
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k)
        if (t[k] >= mesh.positions.size()) std::abort();
  } catch (const mapsim::Error&) {
  }
  return 0;
}

mapsim_library(mapsim_renderer
  SOURCES
    src/scene.cpp src/camera.cpp src/renderer.cpp src/render_folder.cpp
    src/embree_renderer.cpp src/osmesa_renderer.cpp src/osmesa_api.cpp src/mesh_loader.cpp src/mesh_writer.cpp src/glb_writer.cpp
  PUBLIC_DEPS mapsim_common
  PRIVATE_DEPS embree TBB::tbb assimp::assimp nlohmann_json::nlohmann_json
               PkgConfig::STB)
# libOSMesa is loaded when an osmesa renderer is made (src/osmesa_api.hpp): only its headers here.
target_include_directories(mapsim_renderer PRIVATE ${OSMESA_INCLUDE_DIRS})

mapsim_library(mapsim_renderer
  SOURCES
    src/scene.cpp src/camera.cpp src/renderer.cpp src/render_folder.cpp
    src/embree_renderer.cpp src/osmesa_renderer.cpp src/mesh_loader.cpp src/mesh_writer.cpp src/glb_writer.cpp
  PUBLIC_DEPS mapsim_common
  PRIVATE_DEPS embree TBB::tbb assimp::assimp PkgConfig::OSMESA nlohmann_json::nlohmann_json
               opencv_core opencv_imgcodecs PkgConfig::STB)

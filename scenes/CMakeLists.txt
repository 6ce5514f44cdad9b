mapsim_library(mapsim_scenes
  SOURCES src/primitives.cpp src/grid_city.cpp src/scene_file.cpp
  PUBLIC_DEPS mapsim_renderer
  PRIVATE_DEPS yaml-cpp)

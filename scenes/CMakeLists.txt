set(road_graph_cpp ${CMAKE_CURRENT_BINARY_DIR}/reference_road_graph.cpp)
add_custom_command(OUTPUT ${road_graph_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/data/airsim-map-road-graph.json
          -DOUTPUT=${road_graph_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/src/embed_road_graph.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/airsim-map-road-graph.json ${CMAKE_CURRENT_SOURCE_DIR}/src/embed_road_graph.cmake)

mapsim_library(mapsim_scenes
  SOURCES src/primitives.cpp src/grid_city.cpp src/scene_file.cpp src/road_graph.cpp ${road_graph_cpp}
    src/city.cpp src/textures.cpp src/cad_model_generator.cpp src/off_io.cpp src/cad/cad_kit.cpp src/cad/cad_library.cpp
    src/cad/cad_dataset.cpp src/cad/furniture.cpp src/cad/containers.cpp src/cad/electronics.cpp
    src/cad/vehicles.cpp src/cad/misc.cpp
  PUBLIC_DEPS mapsim_renderer
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json)

mapsim_library(mapsim_generator
  SOURCES src/config.cpp src/cases.cpp src/flight.cpp src/layout.cpp src/airsim_images.cpp src/progress.cpp
    src/ranks.cpp src/generate.cpp src/inspect.cpp
  PUBLIC_DEPS mapsim_scenes mapsim_renderer mapsim_common nlohmann_json::nlohmann_json
  PRIVATE_DEPS MPI::MPI_CXX TBB::tbb opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_definitions(mapsim_generator PRIVATE MAPSIM_VERSION="${PROJECT_VERSION}")

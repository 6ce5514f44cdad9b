mapsim_library(mapsim_generator
  SOURCES src/config.cpp src/cases.cpp src/flight.cpp src/layout.cpp src/airsim_images.cpp src/progress.cpp
    src/ranks.cpp src/generate.cpp src/output_folder.cpp src/shapes.cpp src/inspect.cpp src/overlap.cpp
    src/dataset_index.cpp
    src/degradations/registry.cpp src/degradations/none.cpp src/degradations/gaussian_noise.cpp
    src/degradations/occlusion.cpp src/degradations/blur.cpp src/degradations/fog.cpp
    src/degradations/low_light.cpp src/degradations/salt_and_pepper.cpp src/degradations/jpeg.cpp
    src/degradations/dead_sensor.cpp
  PUBLIC_DEPS mapsim_scenes mapsim_renderer mapsim_common nlohmann_json::nlohmann_json
  PRIVATE_DEPS MPI::MPI_CXX TBB::tbb opencv_core opencv_imgproc)

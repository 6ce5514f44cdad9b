# The only folder that includes Torch. Every TU includes torch/torch.h, so it is precompiled once.
# A method is one file under src/methods/ (and its line in src/registry.cpp).
file(GLOB method_sources CONFIGURE_DEPENDS src/methods/*.cpp)
mapsim_library(mapsim_benchmark
  SOURCES src/loader.cpp src/network.cpp src/method.cpp src/registry.cpp src/metrics.cpp
    src/config.cpp src/train.cpp src/results.cpp ${method_sources}
  PUBLIC_DEPS mapsim_generator mapsim_common ${TORCH_LIBRARIES}
  PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs)
target_precompile_headers(mapsim_benchmark PRIVATE <torch/torch.h>)

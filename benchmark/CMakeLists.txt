# The only folder that includes Torch. Every TU includes torch/torch.h, so it is precompiled once.
mapsim_library(mapsim_benchmark
  SOURCES src/dataset.cpp src/loader.cpp src/network.cpp src/method.cpp src/registry.cpp src/metrics.cpp
    src/config.cpp src/train.cpp src/results.cpp
    src/methods/when2com.cpp src/methods/when2com_no_hcom.cpp src/methods/who2com.cpp src/methods/auxattend.cpp
    src/methods/catall.cpp src/methods/randcom.cpp src/methods/commnet.cpp src/methods/vain.cpp
    src/methods/tarmac.cpp src/methods/mvcnn.cpp src/methods/nocom.cpp src/methods/allnorm.cpp
  PUBLIC_DEPS mapsim_common ${TORCH_LIBRARIES}
  PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs)
target_precompile_headers(mapsim_benchmark PRIVATE <torch/torch.h>)

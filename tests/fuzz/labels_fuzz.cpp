// AirSim-MAP label files: the input's first byte picks the case (srms reads gt_when_to_communicate.txt,
// mrms and mrmps gt_mimo_communicate.txt), the rest is the file. read_dataset must return an index or
// throw mapsim::Error.
#include "fuzz_support.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/generator/dataset_index.hpp"

namespace {

struct Case {
  const char* name;
  std::vector<const char*> cameras;
};
const Case kCases[] = {
    {"srms", {"target", "normal1", "normal2", "normal3", "normal4"}},
    {"mrms", {"agent1", "agent2", "agent3", "agent4", "agent5", "agent6"}},
    {"mrmps", {"DroneNN_main", "DroneNP_main", "DronePN_main", "DronePP_main", "DroneZZ_main"}},
};

// Per case, the roots with frames 000000 and 000001 of edges e0 and e1 for every camera (1 x 1 PNGs).
std::filesystem::path case_dir(const Case& c) {
  const auto dir = mapsim::fuzz::scratch_dir() / c.name;
  if (std::filesystem::exists(dir)) return dir;
  const uint8_t pixel[3] = {1, 2, 3};
  const std::vector<uint8_t> png = mapsim::encode_png(pixel, 1, 1, mapsim::PngFormat::kRgb8);
  for (const char* suffix : {"-data", "-noise-data"})
    for (const char* modality : {"scene", "segmentation_decoded"})
      for (const char* edge : {"e0", "e1"})
        for (const char* camera : c.cameras)
          for (const char* frame : {"000000.png", "000001.png"})
            mapsim::fuzz::write_file(dir / (std::string("airsim-") + c.name + suffix) / modality /
                                         "async_rotate_fog_000_clear" / edge / camera / frame,
                                     png.data(), png.size());
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const Case& c = kCases[data[0] % 3];
  const auto dir = case_dir(c);
  const char* file = c.name == std::string("srms") ? "gt_when_to_communicate.txt" : "gt_mimo_communicate.txt";
  mapsim::fuzz::write_file(dir / (std::string("airsim-") + c.name + "-noise-data") / file, data + 1,
                           size - 1);
  try {
    (void)mapsim::read_dataset(dir);
  } catch (const mapsim::Error&) {
  }
  return 0;
}

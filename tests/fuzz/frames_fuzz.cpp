// A MAPSim dataset's meta.json and frames.jsonl: the input's first line is meta.json, the rest is
// frames.jsonl. read_dataset must return an index or throw mapsim::Error.
#include <algorithm>

#include "fuzz_support.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/generator/dataset_index.hpp"

namespace {

// The images frames.jsonl may name (only their existence is checked): "<root>/f.png" and "f.png".
const std::filesystem::path& dataset_dir() {
  static const std::filesystem::path dir = [] {
    const auto d = mapsim::fuzz::scratch_dir() / "dataset";
    for (const char* c : {"srms", "mrms", "mrmps", "shapes"})
      for (const char* suffix : {"-data", "-noise-data"})
        mapsim::fuzz::write_file(d / (std::string("airsim-") + c + suffix) / "f.png", nullptr, 0);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto& dir = dataset_dir();
  const uint8_t* newline = std::find(data, data + size, '\n');
  const uint8_t* rest = newline == data + size ? newline : newline + 1;
  mapsim::fuzz::write_file(dir / "meta.json", data, static_cast<size_t>(newline - data));
  mapsim::fuzz::write_file(dir / "frames.jsonl", rest, static_cast<size_t>(data + size - rest));
  try {
    (void)mapsim::read_dataset(dir);
  } catch (const mapsim::Error&) {
  }
  return 0;
}

// The PNG writer's deflate (common/src/deflate.cpp): for any bytes and any match distance, zlib's
// inflater reads the stream back to the same bytes. The first two bytes pick the distance.
#include <zlib.h>

#include <cstdlib>
#include <cstring>
#include <span>
#include <vector>

#include "../../common/src/deflate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const size_t distance = 1 + ((size_t{data[0]} << 8 | data[1]) % 32768);
  const std::span<const uint8_t> input(data + 2, size - 2);
  const std::vector<uint8_t> stream = mapsim::zlib_compress_runs(input, distance);
  std::vector<uint8_t> back(input.size() + 1);
  uLongf back_size = static_cast<uLongf>(back.size());
  if (uncompress(back.data(), &back_size, stream.data(), static_cast<uLong>(stream.size())) != Z_OK ||
      back_size != input.size() ||
      (!input.empty() && std::memcmp(back.data(), input.data(), input.size()) != 0))
    std::abort();
  return 0;
}

#pragma once
// MAPSim's own zlib stream writer for PNG rows: faster than a general deflate because it looks for
// matches at one distance only (the previous pixel), and its bytes depend on the input alone.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace mapsim {

// A zlib stream (RFC 1950, 1951) of `data`: greedy matches of 4 to 258 bytes at `distance` (1 to
// 32768), everything else literal, in dynamic-Huffman blocks. Any inflater reads it.
std::vector<uint8_t> zlib_compress_runs(std::span<const uint8_t> data, size_t distance);

}  // namespace mapsim

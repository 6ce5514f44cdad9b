#pragma once
// What every reader of MAPSim's JSON files (frames, cameras, results) checks before get<int>.
#include <climits>
#include <cstdint>
#include <nlohmann/json.hpp>

namespace mapsim {

// Whether `value` is a JSON integer that fits int. get<int> casts a float or a larger integer
// unchecked, which is undefined behaviour for 1e300 (found by fuzzing, docs/fuzzing.md).
inline bool fits_int(const nlohmann::json& value) {
  if (value.is_number_unsigned()) return value.get<uint64_t>() <= uint64_t{INT_MAX};
  return value.is_number_integer() && value.get<int64_t>() >= INT_MIN && value.get<int64_t>() <= INT_MAX;
}

}  // namespace mapsim

#pragma once
// A method's own result file (RUNDIR/<method>/result.json), by which a resumed run skips the methods
// that finished; private to the library.
#include <filesystem>

#include "mapsim/benchmark/bench.hpp"

namespace mapsim::bench {

void write_method_result(const std::filesystem::path& path, const MethodResult& result);
// Throws mapsim::Error naming the file when it is not valid JSON.
MethodResult read_method_result(const std::filesystem::path& path);

}  // namespace mapsim::bench

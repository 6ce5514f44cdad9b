// What `mapsim` loads when it starts: none of the libraries that cost start-up time (README,
// "Start-up"), and the benchmark only as the separate mapsim-bench.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "test_support.hpp"

namespace mapsim {
namespace {

// stdout and stderr of a shell command, and its exit status.
std::pair<std::string, int> shell(const std::string& command) {
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {"popen failed", -1};
  std::string out;
  char buffer[4096];
  while (const size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  const int status = ::pclose(pipe);
  return {out, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

TEST(Startup, MapsimLoadsNeitherTorchNorMesaNorOpenCvCodecs) {
  const auto [libraries, status] = shell("ldd '" MAPSIM_BINARY "'");
  ASSERT_EQ(status, 0) << libraries;
  ASSERT_NE(libraries.find("libembree3"), std::string::npos) << libraries;  // ldd listed them at all
  for (const char* heavy : {"libtorch", "libc10", "libOSMesa", "libLLVM", "libopencv_imgcodecs"})
    EXPECT_EQ(libraries.find(heavy), std::string::npos) << heavy << " is loaded at start:\n" << libraries;
}

TEST(Startup, BenchWithoutMapsimBenchBesideItNamesWhatIsMissing) {
  test::TempDir dir;
  std::filesystem::copy_file(MAPSIM_BINARY, dir / "mapsim");
  const auto [out, status] = shell("'" + (dir / "mapsim").string() + "' bench --help");
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("mapsim: error: bench: cannot run " + (dir / "mapsim-bench").string()),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace mapsim

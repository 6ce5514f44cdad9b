// mapsim bench: runs mapsim-bench from the folder of this executable, so only the benchmark loads
// LibTorch and every other command starts at once.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "mapsim/common/error.hpp"

namespace mapsim::cli {

namespace {

[[noreturn]] void run_bench_executable(const std::vector<std::string>& args) {
  const std::filesystem::path bench =
      std::filesystem::read_symlink("/proc/self/exe").parent_path() / "mapsim-bench";
  std::vector<char*> argv{const_cast<char*>(bench.c_str())};
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  std::fflush(nullptr);
  ::execv(bench.c_str(), argv.data());
  throw_error("bench: cannot run {}: {} (mapsim-bench is built with -DMAPSIM_WITH_BENCHMARK=ON)",
              bench.string(), std::strerror(errno));
}

}  // namespace

void add_bench_forward(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("bench", std::string(kBenchDescription));
  // Every flag, --help included, is mapsim-bench's.
  cmd->prefix_command();
  cmd->set_help_flag();
  cmd->callback([cmd] { run_bench_executable(cmd->remaining()); });
}

}  // namespace mapsim::cli

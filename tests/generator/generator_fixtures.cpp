#include "generator_fixtures.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sstream>

extern char** environ;

namespace mapsim::test {

RunResult run_program(const std::vector<std::string>& args, const std::vector<std::string>& env) {
  TempDir capture;
  const fs::path out_path = capture / "stdout", err_path = capture / "stderr";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> strings = args;
  std::vector<char*> argv;
  for (auto& a : strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_strings = env;
  for (char** e = environ; *e; ++e) env_strings.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  RunResult result;
  if (posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), envp.data()) != 0) {
    result.err = "cannot start " + args[0];
    return result;
  }
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  result.out = read_text(out_path);
  result.err = read_text(err_path);
  return result;
}

void generate(const fs::path& out, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"generate", "--quiet", "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const RunResult result = run_mapsim(args);
  ASSERT_EQ(result.exit_code, 0) << result.err;
}

void expect_same_tree(const fs::path& a, const fs::path& b) {
  const auto files = list_files(a);
  ASSERT_EQ(files, list_files(b));
  ASSERT_FALSE(files.empty());
  for (const auto& name : files) EXPECT_EQ(read_file(a / name), read_file(b / name)) << name;
}

std::vector<nlohmann::json> read_frames(const fs::path& dataset) {
  std::vector<nlohmann::json> frames;
  std::istringstream lines(read_text(dataset / "frames.jsonl"));
  std::string line;
  while (std::getline(lines, line)) frames.push_back(nlohmann::json::parse(line));
  return frames;
}

nlohmann::json read_json(const fs::path& path) { return nlohmann::json::parse(read_text(path)); }

}  // namespace mapsim::test

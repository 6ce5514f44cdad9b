#include "run_cli.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "mapsim/common/error.hpp"
#include "mapsim/common/interrupt.hpp"

namespace mapsim::cli {

namespace {

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t substituted = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substituted});
    }
  }
  return row[b.size()];
}

// The subcommand the parser was in when it stopped (the app itself before any).
const CLI::App& parsing(const CLI::App& app) {
  const CLI::App* deepest = &app;
  while (!deepest->get_subcommands().empty()) deepest = deepest->get_subcommands().front();
  return *deepest;
}

// " (did you mean --width?)" for the first word the parser left over that is a near miss of a flag or
// a subcommand of `in`; "" when none is near.
std::string suggestion(const CLI::App& in) {
  std::vector<std::string> valid;
  for (const CLI::Option* option : in.get_options()) {
    for (const std::string& name : option->get_lnames()) valid.push_back("--" + name);
    for (const std::string& name : option->get_snames()) valid.push_back("-" + name);
  }
  for (const CLI::App* sub : in.get_subcommands({})) valid.push_back(sub->get_name());
  for (std::string word : in.remaining()) {
    word = word.substr(0, word.find('='));
    std::string best;
    size_t best_distance = std::max<size_t>(2, word.size() / 3) + 1;
    for (const std::string& name : valid)
      if (const size_t d = edit_distance(word, name); d < best_distance) best = name, best_distance = d;
    if (!best.empty()) return " (did you mean " + best + "?)";
  }
  return "";
}

// One line: what CLI11 found wrong, the nearest valid word, and the help to read.
void print_parse_error(const CLI::App& app, const CLI::ParseError& e) {
  const CLI::App& in = parsing(app);
  const std::string help = &in == &app ? app.get_name() : app.get_name() + " " + in.get_name();
  const std::vector<std::string> left = app.remaining();
  if (&in == &app && !app.get_subcommands({}).empty() && !left.empty() && !left.front().starts_with('-'))
    std::fprintf(stderr, "mapsim: error: '%s' is not a command%s (see %s --help)\n", left.front().c_str(),
                 suggestion(in).c_str(), help.c_str());
  else
    std::fprintf(stderr, "mapsim: error: %s%s (see %s --help)\n", e.what(), suggestion(in).c_str(),
                 help.c_str());
}

}  // namespace

void set_examples(CLI::App* cmd, std::initializer_list<const char*> examples) {
  std::string footer = "\nExamples:";
  for (const char* example : examples) footer += std::string("\n  ") + example;
  cmd->footer(footer);
}

int run_cli(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other user error; exit 2 for a command line mapsim cannot parse, as getopt
    // tools do, 1 for what goes wrong while running.
    print_parse_error(app, e);
    return 2;
  } catch (const mapsim::Interrupted& e) {
    std::fprintf(stderr, "mapsim: %s\n", e.what());
    return 130;
  } catch (const mapsim::Error& e) {
    std::fprintf(stderr, "mapsim: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mapsim: unexpected error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace mapsim::cli

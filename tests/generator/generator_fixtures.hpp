#pragma once
// Helpers of the generator tests: running programs other than mapsim, generating small datasets,
// comparing folder trees byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mapsim/common/io.hpp"
#include "test_support.hpp"

namespace mapsim::test {

// Runs argv[0] (searched on PATH) with extra environment entries "NAME=value"; captures its output.
RunResult run_program(const std::vector<std::string>& argv, const std::vector<std::string>& env = {});

// `mapsim generate --quiet --out OUT` followed by `extra`; fails the test on a non-zero exit.
void generate(const fs::path& out, const std::vector<std::string>& extra = {"--preset", "ci"});

// Every file under `a` and `b` has the same relative name and bytes.
void expect_same_tree(const fs::path& a, const fs::path& b);

std::vector<nlohmann::json> read_frames(const fs::path& dataset);
nlohmann::json read_json(const fs::path& path);

}  // namespace mapsim::test

// The run configuration: presets, the example file, strict keys.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "mapsim/benchmark/bench.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "test_support.hpp"

namespace mapsim::bench {
namespace {

TEST(BenchConfig, ExampleFileHoldsTheCpuPreset) {
  BenchConfig c = preset_config("smoke");
  apply_config_file(c, mapsim::test::source_dir() / "benchmark/examples/bench.yaml");
  EXPECT_EQ(to_yaml(c), to_yaml(preset_config("cpu")));
}

TEST(BenchConfig, CosineScheduleFallsFromTheLearningRateToZero) {
  BenchConfig c = preset_config("cpu");
  c.iterations = 101;
  EXPECT_DOUBLE_EQ(learning_rate_at(c, 0), c.learning_rate);
  EXPECT_NEAR(learning_rate_at(c, 50), c.learning_rate / 2, 1e-12);
  EXPECT_NEAR(learning_rate_at(c, 100), 0.0, 1e-12);
  c.lr_schedule = "constant";
  EXPECT_DOUBLE_EQ(learning_rate_at(c, 100), c.learning_rate);
}

TEST(BenchConfig, PaperPresetIsSpecSectionNine) {
  const BenchConfig c = preset_config("paper");
  EXPECT_EQ(c.input_width, 512);
  EXPECT_EQ(c.width, 1.0);
  EXPECT_EQ(c.output_stride, 32);  // ResNet18 undilated: 512 x 16 x 16
  EXPECT_EQ(c.batch, 2);
  EXPECT_EQ(c.iterations, 200000);
  EXPECT_EQ(c.learning_rate, 1e-5);
  EXPECT_EQ(c.seed, 1337u);
  EXPECT_EQ(c.query_size, 32);
  EXPECT_EQ(c.key_size, 1024);
  EXPECT_EQ(c.cases.at("srms").query_size, 8);
  EXPECT_EQ(c.cases.at("shapes").input_size, 224);  // the paper's 3D-shape images
}

DatasetIndex index_of(const std::string& case_name) {
  DatasetIndex index;
  index.case_name = case_name;
  index.task = case_info(case_name).task;
  return index;
}

TEST(BenchConfig, CasesSectionGivesACaseItsOwnSettingsAndTheOthersTrainWithTheRuns) {
  mapsim::test::TempDir dir;
  write_text_atomic(
      dir / "c.yaml",
      "input_width: 96\ninput_height: 48\niterations: 7\ncases:\n"
      "  shapes: {input_size: 40, batch: 5, iterations: 9, output_stride: 16}\n  mrms: {iterations: 11}\n");
  BenchConfig c = preset_config("paper");
  EXPECT_EQ(for_case(c, index_of("shapes")).input_width, 224);
  EXPECT_EQ(for_case(c, index_of("mrmps")).input_width, 512);
  EXPECT_EQ(for_case(c, index_of("mrms")).iterations, 200000);
  apply_config_file(c, dir / "c.yaml");
  for (const char* name : {"srms", "mrms", "mrmps"}) {
    const BenchConfig segmentation = for_case(c, index_of(name));
    EXPECT_EQ(segmentation.input_width, 96) << name;
    EXPECT_EQ(segmentation.input_height, 48) << name;
    EXPECT_EQ(segmentation.iterations, std::string(name) == "mrms" ? 11 : 7) << name;
    EXPECT_EQ(segmentation.output_stride, 32) << name;
    EXPECT_EQ(segmentation.batch, 2) << name;
  }
  EXPECT_EQ(for_case(c, index_of("srms")).query_size, 8);  // the paper's Q in SRMS, kept by every preset
  EXPECT_EQ(for_case(c, index_of("mrms")).query_size, 32);
  const BenchConfig shapes = for_case(c, index_of("shapes"));
  EXPECT_EQ(shapes.input_width, 40);
  EXPECT_EQ(shapes.input_height, 40);
  EXPECT_EQ(shapes.iterations, 9);
  EXPECT_EQ(shapes.output_stride, 16);
  EXPECT_EQ(shapes.batch, 5);
}

TEST(BenchConfig, CasesSectionOfAFileKeepsThePresetsOtherKeysOfThatCase) {
  mapsim::test::TempDir dir;
  write_text_atomic(dir / "c.yaml", "cases:\n  shapes:\n    iterations: 2500\n");
  BenchConfig c = preset_config("cpu");
  apply_config_file(c, dir / "c.yaml");
  const BenchConfig shapes = for_case(c, index_of("shapes"));
  EXPECT_EQ(shapes.iterations, 2500);
  EXPECT_EQ(shapes.output_stride, 16);
  EXPECT_EQ(shapes.batch, 8);
  EXPECT_EQ(resolved_key_query_width(shapes), 0.0625);
  EXPECT_EQ(for_case(c, index_of("mrms")).batch, 2);
  EXPECT_EQ(resolved_key_query_width(for_case(c, index_of("mrms"))), c.width);
  EXPECT_EQ(c.cases.at("srms").self_warmup, 0.25);
  EXPECT_EQ(for_case(c, index_of("mrms")).own_dropout, 0.25);
  EXPECT_EQ(shapes.own_dropout, 0.25);
  EXPECT_EQ(for_case(c, index_of("srms")).own_dropout, 0.5);
  // What the run writes reads back to the same settings.
  write_text_atomic(dir / "resolved.yaml", to_yaml(c));
  BenchConfig back = preset_config("smoke");
  apply_config_file(back, dir / "resolved.yaml");
  EXPECT_EQ(to_yaml(back), to_yaml(c));
}

// Error message of applying `text` as a config file over the cpu preset.
std::string config_error(const std::string& text) {
  mapsim::test::TempDir dir;
  write_text_atomic(dir / "bad.yaml", text);
  BenchConfig c = preset_config("cpu");
  try {
    apply_config_file(c, dir / "bad.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(BenchConfig, AKeyThatMovedIntoTheCasesSectionNamesItsNewPlace) {
  for (const MovedCaseKey& moved : kMovedCaseKeys) {
    const std::string error = config_error(std::string(moved.old_key) + ": 8\n");
    EXPECT_NE(error.find(std::string("bad.yaml: ") + moved.old_key), std::string::npos) << error;
    EXPECT_NE(error.find(fmt::format("cases.{}.{}", moved.case_name, moved.key)), std::string::npos) << error;
  }
}

TEST(BenchConfig, CasesSectionRejectsAnUnknownCaseOrKeyNamingItsPath) {
  const std::string unknown_case = config_error("cases:\n  crowd: {iterations: 3}\n");
  EXPECT_NE(unknown_case.find("cases.crowd: unknown key"), std::string::npos) << unknown_case;
  EXPECT_NE(unknown_case.find("mrmps, mrms, shapes, srms"), std::string::npos) << unknown_case;
  const std::string unknown_key = config_error("cases:\n  mrms: {iteration: 3}\n");
  EXPECT_NE(unknown_key.find("cases.mrms.iteration: unknown key"), std::string::npos) << unknown_key;
  const std::string stride = config_error("cases:\n  shapes: {output_stride: 12}\n");
  EXPECT_NE(stride.find("cases.shapes.output_stride: 12 is not 4, 8, 16, 32"), std::string::npos) << stride;
  const std::string range = config_error("cases:\n  srms: {self_warmup: 1.5}\n");
  EXPECT_NE(range.find("cases.srms.self_warmup: 1.5 is outside"), std::string::npos) << range;
  const std::string dropout = config_error("cases:\n  mrms: {own_dropout: 1}\n");
  EXPECT_NE(dropout.find("cases.mrms.own_dropout: 1 is outside"), std::string::npos) << dropout;
}

TEST(BenchConfig, UnknownKeyNamesFileAndKey) {
  mapsim::test::TempDir dir;
  write_text_atomic(dir / "bad.yaml", "iterations: 5\nlearning_rat: 0.1\n");
  BenchConfig c;
  try {
    apply_config_file(c, dir / "bad.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("learning_rat"), std::string::npos) << e.what();
  }
}

TEST(BenchConfig, SelfWarmupMasksTheFirstStepsOfItsCase) {
  BenchConfig c = preset_config("smoke");
  c.iterations = 10;
  c.self_warmup = 0.5;
  for (int64_t step = 0; step < 10; ++step) EXPECT_EQ(self_candidate_at(c, step), step >= 5) << step;
  // Counted in the case's own steps: the 3D-shape case has more of them.
  c.cases["shapes"].iterations = 40;
  EXPECT_FALSE(self_candidate_at(for_case(c, index_of("shapes")), 19));
  EXPECT_TRUE(self_candidate_at(for_case(c, index_of("shapes")), 20));
  // A case may have its own.
  c.cases["srms"].self_warmup = 0;
  EXPECT_TRUE(self_candidate_at(for_case(c, index_of("srms")), 0));
  EXPECT_FALSE(self_candidate_at(for_case(c, index_of("mrms")), 0));
  c.self_warmup = 0;
  c.cases["srms"].self_warmup = 0.5;
  EXPECT_TRUE(self_candidate_at(c, 0));
  EXPECT_FALSE(self_candidate_at(for_case(c, index_of("srms")), 4));
  EXPECT_TRUE(self_candidate_at(for_case(c, index_of("srms")), 5));
}

TEST(BenchConfig, UnknownPresetNamesTheFlag) { EXPECT_THROW(preset_config("fast"), Error); }

}  // namespace
}  // namespace mapsim::bench

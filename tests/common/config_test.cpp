#include "mapsim/common/config.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mapsim {
namespace {

using test::error_of;

ConfigMap parse(const std::string& text) { return ConfigMap(YAML::Load(text), "test.yaml"); }

TEST(Config, ReadsValuesAndKeepsDefaultsForAbsentKeys) {
  auto map = parse("a: 3\nb: 2.5\n");
  int a = 0, c = 9;
  double b = 0;
  map.get("a", a);
  map.get("b", b);
  map.get("c", c);
  map.finish();
  EXPECT_EQ(a, 3);
  EXPECT_DOUBLE_EQ(b, 2.5);
  EXPECT_EQ(c, 9);
}

TEST(Config, UnknownKeyNamesFileAndKeyPath) {
  auto map = parse("sun:\n  intensity: 1\n  colour: [1, 1, 1]\n");
  auto sun = map.map("sun");
  float intensity = 0;
  sun.get("intensity", intensity);
  const std::string message = error_of([&] { sun.finish(); });
  EXPECT_NE(message.find("test.yaml: sun.colour"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown key"), std::string::npos) << message;
}

// Found with tests/fuzz/config_fuzz: a list as a key escaped as YAML::TypedBadConversion.
TEST(Config, ListOrMappingAsAKeyIsAnError) {
  for (const char* text : {"sun:\n  [a, b]: 1\n", "sun:\n  {a: 1}: 2\n"}) {
    auto map = parse(text);
    auto sun = map.map("sun");
    const std::string message = error_of([&] { sun.finish(); });
    EXPECT_NE(message.find("test.yaml: sun: line 2: a key must be a name"), std::string::npos) << message;
  }
}

TEST(Config, WrongTypeNamesTheKey) {
  auto map = parse("count: many\n");
  int count = 0;
  const std::string message = error_of([&] { map.get("count", count); });
  EXPECT_NE(message.find("test.yaml: count: expected an integer"), std::string::npos) << message;
}

TEST(Config, OutOfRangeNamesTheKeyAndTheRange) {
  auto map = parse("n: 100\n");
  int n = 0;
  const std::string message = error_of([&] { map.get("n", n, 1, 10); });
  EXPECT_NE(message.find("test.yaml: n: 100 is outside [1, 10]"), std::string::npos) << message;
}

TEST(Config, ListEntriesAreNamedByIndex) {
  auto map = parse("items:\n  - {x: 1}\n  - {y: 2}\n");
  auto items = map.list_of_maps("items");
  ASSERT_EQ(items.size(), 2u);
  int x = 0;
  items[1].get("x", x);
  const std::string message = error_of([&] { items[1].finish(); });
  EXPECT_NE(message.find("test.yaml: items[1].y"), std::string::npos) << message;
}

TEST(Config, MissingRequiredKeyIsAnError) {
  auto map = parse("a: 1\n");
  const std::string message = error_of([&] { map.require<std::string>("path"); });
  EXPECT_NE(message.find("test.yaml: path: is required"), std::string::npos) << message;
}

}  // namespace
}  // namespace mapsim

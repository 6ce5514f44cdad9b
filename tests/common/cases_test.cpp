// The case descriptions that generator/, benchmark/ and report/ read (common/cases.hpp).
#include "mapsim/common/cases.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "mapsim/common/error.hpp"

namespace mapsim {
namespace {

TEST(Cases, SegmentationCasesNameTheirCamerasAndLabelFileAndTheShapesCaseNeither) {
  std::set<std::string> names;
  for (const CaseInfo& c : all_cases()) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name;
    const bool segmentation = c.task == Task::kSegmentation;
    EXPECT_EQ(!c.cameras.empty(), segmentation) << c.name;
    EXPECT_EQ(!c.label_file.empty(), segmentation) << c.name;
    EXPECT_EQ(c.table == CaseTable::kClassification, !segmentation) << c.name;
  }
  EXPECT_EQ(case_info("srms").cameras.front(), "target");
  EXPECT_TRUE(case_info("srms").target_only);
  EXPECT_EQ(case_info("srms").query_size, 8);  // the paper's Q in SRMS
  EXPECT_EQ(case_info("mrms").cameras.size(), 6u);
  EXPECT_EQ(case_info("mrmps").link, LinkRule::kBestOverlap);
  EXPECT_EQ(case_info("shapes").title, "3D shapes");
}

TEST(Cases, UnknownNameThrowsListingEveryCase) {
  EXPECT_EQ(find_case("crowd"), nullptr);
  try {
    case_info("crowd");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'crowd' is not srms, mrms, mrmps or shapes"), std::string::npos)
        << e.what();
  }
}

TEST(Cases, ThePapersRowsAreMethodsOfTheCasesRowOrderOnce) {
  for (const CaseInfo& c : all_cases()) {
    EXPECT_FALSE(c.paper.empty()) << c.name;
    std::set<std::string> seen;
    for (const PaperRow& row : c.paper) {
      EXPECT_NE(std::find(c.row_order.begin(), c.row_order.end(), row.method), c.row_order.end())
          << c.name << " " << row.method;
      EXPECT_TRUE(seen.insert(row.method).second) << c.name << " " << row.method;
    }
  }
  EXPECT_DOUBLE_EQ(case_info("mrms").paper.back().noisy, 56.52);  // When2com, the paper's table 1
}

TEST(Cases, EveryMovedKeyNamesAKnownCase) {
  for (const MovedCaseKey& moved : kMovedCaseKeys)
    EXPECT_NE(find_case(moved.case_name), nullptr) << moved.old_key;
}

}  // namespace
}  // namespace mapsim

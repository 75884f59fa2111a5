// The README's key table is the schema's (prose that restates the code drifts; this cannot).
#include "scene/schema.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

TEST(Readme, KeyTableMatchesTheSchema) {
  const std::string readme = brittle::test::read_file(std::string(BRITTLE_SOURCE_DIR) + "/README.md");
  const std::string begin = "<!-- keys:begin", end = "<!-- keys:end -->";
  const auto b = readme.find(begin), e = readme.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  const auto table_start = readme.find('\n', b) + 1;
  EXPECT_EQ(readme.substr(table_start, e - table_start), brittle::schema_markdown())
      << "regenerate the table with `brittle keys`";
}

#include "length/length_definition.h"

#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

using namespace rice;

TEST(LengthDefinition, EveryNameParsesBackToItsDefinition) {
  std::set<std::string> names;
  for (LengthDefinition d : all_length_definitions()) {
    EXPECT_EQ(parse_length_definition(to_string(d)), d);
    names.insert(to_string(d));
  }
  EXPECT_EQ(names.size(), 7u);  // the seven of thesis §3.4, all distinct
}

TEST(LengthDefinition, ThesisNames) {
  EXPECT_STREQ(thesis_name(LengthDefinition::parallel_principal_axis), "PARALLELPRINCIPALAXIS");
  EXPECT_STREQ(thesis_name(LengthDefinition::minimum_bounding_box), "MINIMUMBOUNDINGBOX");
  EXPECT_STREQ(to_string(LengthDefinition::rotating_calipers), "rotating-calipers");
}

TEST(LengthDefinition, UnknownNameIsRefusedWithTheAcceptedList) {
  try {
    parse_length_definition("feret");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'feret'"), std::string::npos) << message;
    EXPECT_NE(message.find("rotating-calipers"), std::string::npos) << message;
  }
}

TEST(LengthDefinition, EveryDefinitionHasASummary) {
  for (const LengthDefinition d : all_length_definitions()) {
    EXPECT_GT(std::string(summary(d)).size(), 5u) << to_string(d);
    EXPECT_NE(std::string(summary(d)), "unknown") << to_string(d);
  }
  EXPECT_EQ(std::string(summary(LengthDefinition::rotating_calipers)), "Feret diameter");
}

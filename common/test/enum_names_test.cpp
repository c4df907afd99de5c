// to_name / from_name over a names table: the names both ways, an unknown text is an error naming it and
// the allowed names, a value outside the table is a logic error (never a silent default).
#include "common/enum_names.h"

#include <gtest/gtest.h>

namespace vsgrasp {
namespace {

enum class Colour { kRed, kGreen, kBlue, kUnnamed };
constexpr EnumNames<Colour, 3> kColourNames{
    "colour", {{{Colour::kRed, "red"}, {Colour::kGreen, "green"}, {Colour::kBlue, "blue"}}}};

TEST(EnumNames, NamesBothWays) {
  for (const auto& entry : kColourNames.names) {
    EXPECT_STREQ(to_name(kColourNames, entry.value), entry.name);
    EXPECT_EQ(from_name(kColourNames, entry.name), entry.value);
  }
  EXPECT_EQ(names_of(kColourNames), (std::vector<std::string>{"red", "green", "blue"}));
  static_assert(kColourNames.names[1].value == Colour::kGreen);
}

TEST(EnumNames, AnUnknownTextNamesItAndTheAllowedNames) {
  try {
    from_name(kColourNames, "Red");
    FAIL() << "no error for 'Red'";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown colour 'Red' (expected red, green or blue)");
  }
  constexpr EnumNames<Colour, 2> two{"colour", {{{Colour::kRed, "red"}, {Colour::kBlue, "blue"}}}};
  EXPECT_EQ(names_text(two), "red or blue");
}

TEST(EnumNames, AValueOutsideTheTableIsALogicError) {
  EXPECT_THROW(to_name(kColourNames, Colour::kUnnamed), std::logic_error);
}

}  // namespace
}  // namespace vsgrasp

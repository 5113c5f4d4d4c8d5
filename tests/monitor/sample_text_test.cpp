#include "monitor/sample_text.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

// One `name: value` line per field, arrays on one line, enums by name, then `---`.
TEST(SampleTextTest, FieldsArraysAndEnums) {
  SampleText text;
  text.field("vehicle_id", 1u)
      .field("seq", std::uint64_t{12})
      .field("source_time_ns", std::int64_t{-5})
      .field("sim_time", 0.5)
      .field("eta", std::array<double, 3>{1.0, -0.25, 3e-5})
      .field("saturated", std::array<bool, 2>{true, false})
      .field("running", false)
      .enumerator("law", 1, {"LAW_ASM", "LAW_SMC"});
  EXPECT_EQ(text.finish(),
            "vehicle_id: 1\n"
            "seq: 12\n"
            "source_time_ns: -5\n"
            "sim_time: 0.5\n"
            "eta: [1, -0.25, 3e-05]\n"
            "saturated: [true, false]\n"
            "running: false\n"
            "law: LAW_SMC\n"
            "---\n");
}

// Strings are quoted with quotes and backslashes escaped; enum arrays print by name.
TEST(SampleTextTest, StringsAndEnumArrays) {
  SampleText text;
  text.field("detail", std::string("say \"hi\" \\ bye"))
      .enumerators("results", std::array<int, 3>{1, 0, 9}, {"NONE", "APPLIED"});
  EXPECT_EQ(text.finish(),
            "detail: \"say \\\"hi\\\" \\\\ bye\"\n"
            "results: [APPLIED, NONE, UNKNOWN(9)]\n"
            "---\n");
}

// Numbers are the shortest text that reads back to the same double.
TEST(SampleTextTest, NumbersRoundTrip) {
  SampleText text;
  text.field("a", 0.1).field("b", 1.0 / 3.0).field("c", 0.1 + 0.2);
  EXPECT_EQ(text.finish(), "a: 0.1\nb: 0.3333333333333333\nc: 0.30000000000000004\n---\n");
}

// An enum value the table does not know shows its number.
TEST(SampleTextTest, UnknownEnumShowsItsValue) {
  SampleText text;
  text.enumerator("preset", 7, {"PRESET_NONE"});
  EXPECT_EQ(text.finish(), "preset: UNKNOWN(7)\n---\n");
}

}  // namespace
}  // namespace rovsim

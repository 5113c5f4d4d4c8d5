// The catalogue of common/config.h that docs_config_reference compares with the configuration
// reference: what it notes for each kind of read, and how a read is ended before a process starts.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "common/config.h"

namespace rovsim {
namespace {

// The catalogue's entries of one file label, by key.
std::map<std::string, ConfigKeyUse> uses_of(const std::string& file) {
  std::map<std::string, ConfigKeyUse> out;
  for (const ConfigKeyUse& use : ConfigCatalogue::uses()) {
    if (use.file == file) out[use.key] = use;
  }
  return out;
}

// Each typed read notes its type, its default and the range it checks; a checked read's range
// wins over the plain read it makes inside.
TEST(ConfigCatalogueTest, NotesTypeDefaultAndRangeOfEachRead) {
  ConfigCatalogue::enable();
  const ConfigNode config = ConfigNode::from_string("rates: {state_hz: 100}", "dir/typed.yaml");
  config.section("rates").get_rate_hz("state_hz", 200.0, 1000.0);
  config.get_in_range("factor", 2.0, 1.0, 100.0);
  config.get("count", 3);
  config.get_choice("mode", "a", {"a", "b"});
  config.resolve_path("vehicle_file", "vehicle.yaml");
  config.get_non_negative("gains", Vector6d::Constant(0.5));
  const auto uses = uses_of("typed.yaml");  // the file's name, without its folder
  ASSERT_EQ(uses.count("rates.state_hz"), 1u);
  EXPECT_EQ(uses.at("rates").type, "section");
  EXPECT_EQ(uses.at("rates.state_hz").type, "number");
  EXPECT_EQ(uses.at("rates.state_hz").default_value, "200");
  EXPECT_EQ(uses.at("rates.state_hz").range, "(0, 1000] Hz");
  EXPECT_EQ(uses.at("factor").range, "[1, 100]");
  EXPECT_EQ(uses.at("count").type, "integer");
  EXPECT_EQ(uses.at("mode").range, "one of: a, b");
  EXPECT_EQ(uses.at("vehicle_file").type, "path");
  EXPECT_EQ(uses.at("gains").default_value, "[0.5, 0.5, 0.5, 0.5, 0.5, 0.5]");
  EXPECT_EQ(uses.at("gains").range, ">= 0 each");
}

// Every element of a list is one entry, key[]; two different defaults of one key are both kept.
TEST(ConfigCatalogueTest, ListElementsAreOneEntryAndDefaultsAreJoined) {
  ConfigCatalogue::enable();
  const ConfigNode config =
      ConfigNode::from_string("thrusters: [{max_n: 1}, {max_n: 2}]", "lists.yaml");
  for (const ConfigNode& t : config.list("thrusters")) t.get_positive("max_n", 5000.0);
  config.get("gain", 1.0);
  config.get("gain", 2.0);
  const auto uses = uses_of("lists.yaml");
  EXPECT_EQ(uses.at("thrusters").type, "list");
  EXPECT_EQ(uses.at("thrusters[].max_n").range, "> 0");
  EXPECT_EQ(uses.count("thrusters[0].max_n"), 0u);
  EXPECT_EQ(uses.at("gain").default_value, "1 | 2");
}

// end_after_key_check(): the root's key check, once passed, ends the read; a bad key still
// fails as a ConfigError first, and a file not so marked returns as before.
TEST(ConfigCatalogueTest, EndAfterKeyCheckStopsAtTheRootsCheck) {
  const ConfigNode marked = ConfigNode::from_string("a: 1", "marked.yaml");
  marked.end_after_key_check();
  marked.get("a", 0.0);
  EXPECT_THROW(marked.reject_unknown_keys(), ConfigReadToEnd);

  const ConfigNode typo = ConfigNode::from_string("a: 1\nb: 2", "typo.yaml");
  typo.end_after_key_check();
  typo.get("a", 0.0);
  EXPECT_THROW(typo.reject_unknown_keys(), ConfigError);

  const ConfigNode plain = ConfigNode::from_string("a: 1", "plain.yaml");
  plain.get("a", 0.0);
  EXPECT_NO_THROW(plain.reject_unknown_keys());
}

}  // namespace
}  // namespace rovsim

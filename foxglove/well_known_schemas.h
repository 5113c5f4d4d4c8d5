// The JSON schemas of Foxglove's well-known types that rov_foxglove emits, as @foxglove/schemas
// ships them (foxglove/schemas/*.json, written by tests/foxglove/check/export_schemas.mjs and
// checked against the package by the ctest foxglove_schemas_match_package), compiled in.
#pragma once

#include <string>

namespace rovsim::foxglove {

// "foxglove.SceneUpdate" → its JSON schema text. Throws std::invalid_argument for a type that
// is not in foxglove/schemas/.
const std::string& well_known_schema(const std::string& schema_name);

}  // namespace rovsim::foxglove

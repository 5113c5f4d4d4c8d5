// The text of the project's own IDL, as a schema that stands alone (MCAP Schema records and
// Foxglove channels, schema encoding omgidl): a type's file with every `#include "X.idl"` line
// replaced by X's text, included files first and each once (FOXGLOVE-NOTES.md: readers ignore
// #include, so every type a struct uses must be in the same text).
#pragma once

#include <string>
#include <vector>

namespace rovsim {

// "VehicleState" → the stand-alone IDL defining rovsim::msg::VehicleState. Throws
// std::invalid_argument for a name that is no file of idl/.
std::string idl_schema(const std::string& type_name);

// The schema's name as readers expect it: "rovsim::msg::VehicleState".
std::string idl_schema_name(const std::string& type_name);

namespace detail {
struct IdlFile {
  const char* name;  // "VehicleState"
  const char* text;  // idl/VehicleState.idl as written
};
const std::vector<IdlFile>& idl_files();  // generated at build time (idl/CMakeLists.txt)
}  // namespace detail

}  // namespace rovsim

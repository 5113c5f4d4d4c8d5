#include "idl/idl_schema.h"

#include <regex>
#include <set>
#include <stdexcept>

namespace rovsim {
namespace {

const char* file_text(const std::string& name) {
  for (const detail::IdlFile& f : detail::idl_files()) {
    if (name == f.name) return f.text;
  }
  throw std::invalid_argument("no IDL file idl/" + name + ".idl");
}

// Appends `name`'s text to `out`, its includes expanded first (each file once).
void expand(const std::string& name, std::set<std::string>& seen, std::string& out) {
  if (!seen.insert(name).second) return;
  static const std::regex include(R"(^\s*#include\s+"([A-Za-z0-9_]+)\.idl"\s*$)");
  const std::string text = file_text(name);
  std::string own;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    std::smatch m;
    if (std::regex_match(line, m, include)) {
      expand(m[1].str(), seen, out);
    } else {
      own += line + "\n";
    }
    start = end + 1;
  }
  out += own;
}

}  // namespace

std::string idl_schema(const std::string& type_name) {
  std::set<std::string> seen;
  std::string out;
  expand(type_name, seen, out);
  return out;
}

std::string idl_schema_name(const std::string& type_name) {
  file_text(type_name);  // throws for an unknown one
  return "rovsim::msg::" + type_name;
}

}  // namespace rovsim

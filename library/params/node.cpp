#include "params/node.hpp"

#include <fstream>
#include <sstream>

namespace dpm {

const Node* Node::find(const std::string& key) const {
  for (const auto& e : entries)
    if (e.key == key) return &e.value;
  return nullptr;
}

std::string Node::kindName() const {
  switch (kind) {
    case Kind::Null: return "nothing";
    case Kind::Scalar: return "'" + scalar + "'";
    case Kind::Map: return "a map";
    case Kind::Sequence: return "a list";
  }
  return "?";
}

std::optional<Node> readCaseFile(const std::string& path, Diagnostics& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.error({path, 0, 0}, "cannot open the case file");
    return std::nullopt;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (buffer.str().find_first_not_of(" \t\r\n") == std::string::npos) {
    diagnostics.error({path, 0, 0}, "the case file is empty");
    return std::nullopt;
  }
  const auto dot = path.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  if (ext == "xml") return readXml(buffer.str(), path, diagnostics);
  if (ext == "yaml" || ext == "yml") return readYaml(buffer.str(), path, diagnostics);
  diagnostics.error({path, 0, 0}, "unknown case file extension '." + ext + "'; use .yaml, .yml or .xml");
  return std::nullopt;
}

}  // namespace dpm

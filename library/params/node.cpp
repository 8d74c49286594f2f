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

namespace {

std::string extensionOf(const std::string& path) {
  const auto dot = path.find_last_of('.');
  return dot == std::string::npos ? "" : path.substr(dot + 1);
}

bool isBlank(const std::string& text) { return text.find_first_not_of(" \t\r\n") == std::string::npos; }

}  // namespace

std::optional<CaseFormat> caseFormatOf(const std::string& path) {
  const std::string ext = extensionOf(path);
  if (ext == "xml") return CaseFormat::Xml;
  if (ext == "yaml" || ext == "yml") return CaseFormat::Yaml;
  return std::nullopt;
}

std::optional<Node> readCaseText(const std::string& text, const std::string& displayName, CaseFormat format,
                                 Diagnostics& diagnostics) {
  if (isBlank(text)) {
    diagnostics.error({displayName, 0, 0}, "the case file is empty");
    return std::nullopt;
  }
  return format == CaseFormat::Xml ? readXml(text, displayName, diagnostics)
                                   : readYaml(text, displayName, diagnostics);
}

std::optional<Node> readCaseFile(const std::string& path, Diagnostics& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.error({path, 0, 0}, "cannot open the case file");
    return std::nullopt;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const auto format = caseFormatOf(path);
  // An empty file is reported as empty whatever its extension (readCaseText says so).
  if (!format && !isBlank(text)) {
    diagnostics.error({path, 0, 0},
                      "unknown case file extension '." + extensionOf(path) + "'; use .yaml, .yml or .xml");
    return std::nullopt;
  }
  return readCaseText(text, path, format.value_or(CaseFormat::Yaml), diagnostics);
}

}  // namespace dpm

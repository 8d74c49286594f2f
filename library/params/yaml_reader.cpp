// YAML spelling of the case tree, read with yaml-cpp.
#include <yaml-cpp/yaml.h>

#include "params/node.hpp"

namespace dpm {
namespace {

SourceLocation at(const std::string& file, const YAML::Mark& mark) {
  return {file, mark.line + 1, mark.column + 1};
}

Node convert(const YAML::Node& y, const std::string& file, Diagnostics& diagnostics, int depth) {
  Node n;
  n.where = at(file, y.Mark());
  if (depth > kMaxNesting) {
    diagnostics.error(n.where, "nesting deeper than " + std::to_string(kMaxNesting) + " levels");
    return n;
  }
  switch (y.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      n.kind = Node::Kind::Null;
      break;
    case YAML::NodeType::Scalar:
      n.kind = Node::Kind::Scalar;
      n.scalar = y.Scalar();
      n.quoted = y.Tag() == "!";
      break;
    case YAML::NodeType::Sequence:
      n.kind = Node::Kind::Sequence;
      for (const auto& item : y) n.items.push_back(convert(item, file, diagnostics, depth + 1));
      break;
    case YAML::NodeType::Map:
      n.kind = Node::Kind::Map;
      for (auto it = y.begin(); it != y.end(); ++it) {
        if (!it->first.IsScalar()) {
          diagnostics.error(at(file, it->first.Mark()), "a key must be a plain name, not a list or map");
          continue;
        }
        MapEntry entry{it->first.Scalar(), at(file, it->first.Mark()),
                       convert(it->second, file, diagnostics, depth + 1)};
        // yaml-cpp places a block map at its first key; the key that holds the map is where a user looks
        // for it ("missing key 'end_time' in 'simulation'" points at 'simulation:').
        if (entry.value.isMap()) entry.value.where = entry.keyWhere;
        n.entries.push_back(std::move(entry));
      }
      break;
  }
  return n;
}

}  // namespace

std::optional<Node> readYaml(const std::string& text, const std::string& fileName, Diagnostics& diagnostics) {
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.empty()) {
      diagnostics.error({fileName, 0, 0}, "the case file is empty");
      return std::nullopt;
    }
    if (documents.size() > 1) {
      // Point at the '---' that starts the second document: the last one before its first node.
      SourceLocation separator = at(fileName, documents[1].Mark());
      std::size_t lineStart = 0;
      for (int line = 1; lineStart < text.size() && line < separator.line; ++line) {
        if (text.compare(lineStart, 3, "---") == 0) separator = {fileName, line, 1};
        const std::size_t next = text.find('\n', lineStart);
        if (next == std::string::npos) break;
        lineStart = next + 1;
      }
      diagnostics.error(separator,
                        "a case file holds one YAML document, but a second one starts here (after '---'); "
                        "merge them or remove the separator");
      return std::nullopt;
    }
    const std::size_t before = diagnostics.size();
    Node tree = convert(documents[0], fileName, diagnostics, 0);
    if (diagnostics.size() != before) return std::nullopt;
    return tree;
  } catch (const YAML::Exception& e) {
    diagnostics.error(at(fileName, e.mark), "YAML syntax error: " + e.msg);
    return std::nullopt;
  }
}

}  // namespace dpm

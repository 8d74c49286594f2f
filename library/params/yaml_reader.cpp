// YAML spelling of the case tree, read with yaml-cpp.
#include <yaml-cpp/yaml.h>

#include "params/node.hpp"

namespace dpm {
namespace {

SourceLocation at(const std::string& file, const YAML::Mark& mark) {
  return {file, mark.line + 1, mark.column + 1};
}

Node convert(const YAML::Node& y, const std::string& file, Diagnostics& diagnostics) {
  Node n;
  n.where = at(file, y.Mark());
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
      for (const auto& item : y) n.items.push_back(convert(item, file, diagnostics));
      break;
    case YAML::NodeType::Map:
      n.kind = Node::Kind::Map;
      for (auto it = y.begin(); it != y.end(); ++it) {
        if (!it->first.IsScalar()) {
          diagnostics.error(at(file, it->first.Mark()), "a key must be a plain name, not a list or map");
          continue;
        }
        n.entries.push_back({it->first.Scalar(), at(file, it->first.Mark()),
                             convert(it->second, file, diagnostics)});
      }
      break;
  }
  return n;
}

}  // namespace

std::optional<Node> readYaml(const std::string& text, const std::string& fileName, Diagnostics& diagnostics) {
  try {
    const YAML::Node root = YAML::Load(text);
    const std::size_t before = diagnostics.size();
    Node tree = convert(root, fileName, diagnostics);
    if (diagnostics.size() != before) return std::nullopt;
    return tree;
  } catch (const YAML::Exception& e) {
    diagnostics.error(at(fileName, e.mark), "YAML syntax error: " + e.msg);
    return std::nullopt;
  }
}

}  // namespace dpm

#include "params/effective_case.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <string_view>

namespace dpm {
namespace {

Node emptyMap(const SourceLocation& at) {
  Node n;
  n.kind = Node::Kind::Map;
  n.where = at;
  return n;
}

class Filler {
 public:
  explicit Filler(const Catalog& catalog) : catalog_(catalog) {}

  // Adds the defaults of `spec` missing from the map `node`, recursing into sections and components.
  void map(Node& node, const Spec& spec) {
    if (!node.isMap()) return;  // validation has accepted it (a shorthand scalar): leave it as written
    for (auto& entry : node.entries)
      if (const ParamSpec* p = spec.find(entry.key)) nested(entry.value, *p);
    for (const auto& p : spec.params()) {
      if (node.find(p.name)) continue;
      if (p.defaultText) {
        node.entries.push_back({p.name, node.where, Node::makeScalar(*p.defaultText, node.where)});
      } else if (p.type == ParamType::Section && !p.required && p.section->completeByDefault()) {
        Node section = emptyMap(node.where);
        map(section, *p.section);
        node.entries.push_back({p.name, node.where, std::move(section)});
      }
    }
  }

 private:
  void nested(Node& value, const ParamSpec& p) {
    switch (p.type) {
      case ParamType::Section:
        map(value, *p.section);
        break;
      case ParamType::SectionList:
        for (auto& item : value.items) map(item, *p.section);
        break;
      case ParamType::Component:
        component(value, p.kind);
        break;
      case ParamType::ComponentList:
        for (auto& item : value.items) component(item, p.kind);
        break;
      default:
        break;
    }
  }
  void component(Node& value, const std::string& kind) {
    const Node* type = value.isMap() ? value.find("type") : nullptr;
    if (!type || !type->isScalar()) return;
    if (const Spec* spec = catalog_.findType(kind, type->scalar)) map(value, *spec);
  }
  const Catalog& catalog_;
};

void emit(YAML::Emitter& out, const Node& node) {
  switch (node.kind) {
    case Node::Kind::Null:
      out << YAML::Null;
      break;
    case Node::Kind::Scalar:
      out << node.scalar;
      break;
    case Node::Kind::Sequence: {
      // Lists of numbers (vectors) on one line, as people write them.
      const bool flat = std::all_of(node.items.begin(), node.items.end(), [](const Node& n) { return n.isScalar(); });
      if (flat) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const auto& item : node.items) emit(out, item);
      out << YAML::EndSeq;
      break;
    }
    case Node::Kind::Map:
      out << YAML::BeginMap;
      for (const auto& e : node.entries) {
        out << YAML::Key << e.key << YAML::Value;
        emit(out, e.value);
      }
      out << YAML::EndMap;
      break;
  }
}

// The header comment's wording, around the case file's path.
constexpr std::string_view kHeaderBefore = "The effective case of this run: ";
constexpr std::string_view kHeaderAfter =
    " with every default written out. Relative file names are relative to that file's folder.";

}  // namespace

std::string effectiveCaseYaml(const Node& tree, const Spec& root, const Catalog& catalog, const std::string& casePath) {
  Node filled = tree;
  Filler(catalog).map(filled, root);
  YAML::Emitter out;
  out << YAML::Comment(std::string(kHeaderBefore) + casePath + std::string(kHeaderAfter));
  out << YAML::Newline;
  emit(out, filled);
  return std::string(out.c_str()) + "\n";
}

std::string caseFileNamedIn(const std::string& effectiveYaml) {
  const std::string prefix = "# " + std::string(kHeaderBefore);
  // The header may follow other comment lines that run.yaml puts first ('# with --set', '# started from').
  for (std::size_t start = 0; start < effectiveYaml.size() && effectiveYaml[start] == '#';) {
    const std::size_t end = std::min(effectiveYaml.find('\n', start), effectiveYaml.size());
    const std::string line = effectiveYaml.substr(start, end - start);
    if (line.rfind(prefix, 0) == 0 && line.size() >= prefix.size() + kHeaderAfter.size() &&
        line.compare(line.size() - kHeaderAfter.size(), kHeaderAfter.size(), kHeaderAfter) == 0)
      return line.substr(prefix.size(), line.size() - prefix.size() - kHeaderAfter.size());
    start = end + 1;
  }
  return "";
}

}  // namespace dpm

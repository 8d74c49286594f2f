#pragma once
// The case tree: what a YAML or XML case file says, before any meaning is attached.
// Both readers produce this one tree, so that validation and building never know the spelling.
// Every node and every key keeps its file:line:col.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/diagnostics.hpp"
#include "core/location.hpp"

namespace dpm {

struct Node;

struct MapEntry;

struct Node {
  enum class Kind { Null, Scalar, Map, Sequence };
  Kind kind = Kind::Null;
  std::string scalar;     // for Scalar
  bool quoted = false;    // a YAML scalar written in quotes (messages then point one column further)
  SourceLocation where;
  std::vector<MapEntry> entries;  // for Map, in file order; duplicates are kept so validation can report them
  std::vector<Node> items;        // for Sequence

  static Node makeScalar(std::string text, SourceLocation at);  // defined below, once MapEntry is complete
  bool isNull() const { return kind == Kind::Null; }
  bool isScalar() const { return kind == Kind::Scalar; }
  bool isMap() const { return kind == Kind::Map; }
  bool isSequence() const { return kind == Kind::Sequence; }
  const Node* find(const std::string& key) const;  // first entry with that key
  std::string kindName() const;                    // "a number or text", "a map", "a list", "nothing"
};

struct MapEntry {
  std::string key;
  SourceLocation keyWhere;
  Node value;
};

// Out of the class body: constructing a Node instantiates std::vector<MapEntry>'s members, which need
// MapEntry complete. GCC accepts it inside the body, clang (rightly) does not.
inline Node Node::makeScalar(std::string text, SourceLocation at) {
  Node n;
  n.kind = Kind::Scalar;
  n.scalar = std::move(text);
  n.where = std::move(at);
  return n;
}

// Deeper nesting than this is refused by both readers: no case needs it, and it keeps recursion bounded.
inline constexpr int kMaxNesting = 100;

enum class CaseFormat { Yaml, Xml };

// The format a case file's extension names (.yaml/.yml or .xml), or nullopt for any other extension.
std::optional<CaseFormat> caseFormatOf(const std::string& path);

// Reads a case file; the format is chosen by extension (.yaml/.yml or .xml). Syntax errors are added
// to `diagnostics` and nullopt is returned.
std::optional<Node> readCaseFile(const std::string& path, Diagnostics& diagnostics);
// The same for a case already in memory; `displayName` is the file name that messages show.
// readCaseFile is this after reading the file, so both paths check a text the same way.
std::optional<Node> readCaseText(const std::string& text, const std::string& displayName, CaseFormat format,
                                 Diagnostics& diagnostics);
std::optional<Node> readYaml(const std::string& text, const std::string& fileName, Diagnostics& diagnostics);
std::optional<Node> readXml(const std::string& text, const std::string& fileName, Diagnostics& diagnostics);

}  // namespace dpm

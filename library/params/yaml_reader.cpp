// YAML spelling of the case tree, read with yaml-cpp.
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <sstream>

#include "params/node.hpp"

namespace dpm {
namespace {

SourceLocation at(const std::string& file, const YAML::Mark& mark) {
  return {file, mark.line + 1, mark.column + 1};
}

bool hasKey(const Node& map, const std::string& key) {
  for (const auto& e : map.entries)
    if (e.key == key) return true;
  return false;
}

// YAML's merge key: `<<: *base` (or `<<: [*a, *b]`) copies the keys of the aliased maps that the map does not
// give itself; of several maps, the first that gives a key wins. The merged entries keep their own source
// lines, so a message about one points at the anchor that gave it.
void applyMergeKeys(Node& map, Diagnostics& diagnostics) {
  std::vector<Node> merged;
  std::vector<MapEntry> kept;
  for (auto& e : map.entries) {
    if (e.key != "<<") {
      kept.push_back(std::move(e));
      continue;
    }
    if (e.value.isMap()) {
      merged.push_back(std::move(e.value));
    } else if (e.value.isSequence() && !e.value.items.empty() &&
               std::all_of(e.value.items.begin(), e.value.items.end(), [](const Node& n) { return n.isMap(); })) {
      for (auto& item : e.value.items) merged.push_back(std::move(item));
    } else {
      diagnostics.error(e.keyWhere, "the merge key '<<' takes a map, usually an alias of one (<<: *name), or a list "
                                    "of them (<<: [*a, *b])");
    }
  }
  map.entries = std::move(kept);
  for (auto& source : merged)
    for (auto& e : source.entries)
      if (!hasKey(map, e.key)) map.entries.push_back(std::move(e));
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
      if (hasKey(n, "<<")) applyMergeKeys(n, diagnostics);
      break;
  }
  return n;
}

// Where each document of a YAML stream starts and where its first node is, without building the documents.
class DocumentScan : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;      // per document: where the parser began it
  std::vector<YAML::Mark> firstNodes;  // per document: its root node (what YAML::Node::Mark() gives)

  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    rootSeen_ = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (!rootSeen_) firstNodes.push_back(mark);
    rootSeen_ = true;
  }
  bool rootSeen_ = false;
};

}  // namespace

std::optional<Node> readYaml(const std::string& text, const std::string& fileName, Diagnostics& diagnostics) {
  try {
    // The documents are counted with yaml-cpp's event parser, not YAML::LoadAll: in yaml-cpp up to 0.8.0
    // (Debian 12 has 0.7), a ',' where a document should start (",", "a: 1\n---\n,") is never consumed,
    // and LoadAll appends an empty document for it forever, eating all memory (yaml-cpp issue #1040, found
    // by fuzz/fuzz_case_reader). A parser that begins a document where it began the previous one has made
    // no progress: that is reported as a syntax error at that place.
    DocumentScan scan;
    {
      std::istringstream stream(text);
      YAML::Parser parser(stream);
      while (parser.HandleNextDocument(scan)) {
        const std::size_t n = scan.starts.size();
        if (n >= 2 && scan.starts[n - 1].pos == scan.starts[n - 2].pos) {
          const YAML::Mark& stuck = scan.starts[n - 1];
          const auto pos = static_cast<std::size_t>(stuck.pos);
          const unsigned char c = pos < text.size() ? static_cast<unsigned char>(text[pos]) : 0;
          const std::string what = std::isgraph(c) ? std::string("'") + static_cast<char>(c) + "'" : "text";
          diagnostics.error(at(fileName, stuck),
                            "YAML syntax error: unexpected " + what + " where a value should start");
          return std::nullopt;
        }
      }
    }
    if (scan.starts.empty()) {
      diagnostics.error({fileName, 0, 0}, "the case file is empty");
      return std::nullopt;
    }
    if (scan.starts.size() > 1) {
      // Point at the '---' that starts the second document: the last one before its first node.
      SourceLocation separator = at(fileName, scan.firstNodes.at(1));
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
    Node tree = convert(YAML::Load(text), fileName, diagnostics, 0);  // the one document
    if (diagnostics.size() != before) return std::nullopt;
    return tree;
  } catch (const YAML::Exception& e) {
    diagnostics.error(at(fileName, e.mark), "YAML syntax error: " + e.msg);
    return std::nullopt;
  }
}

}  // namespace dpm

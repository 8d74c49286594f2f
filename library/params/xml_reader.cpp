// XML spelling of the case tree, read with pugixml.
//
// The mapping, so that a YAML case and its XML twin give the same tree:
//   <case> ... </case>                 the root map (the root element must be named 'case')
//   <key>text</key> or key="text"      a scalar entry of the enclosing map
//   <key> <a>..</a> <b>..</b> </key>   a map entry (attributes and child elements are its keys)
//   <key> <item>..</item>... </key>    a list: a container whose children are all <item> elements
//   <key/>                             an empty entry (an empty list or map)
// Vectors may be written as one scalar, "0 0 -9.81", which validation accepts in both spellings.
#include <pugixml.hpp>

#include <algorithm>
#include <cstring>

#include "params/node.hpp"

namespace dpm {
namespace {

class LineIndex {
 public:
  explicit LineIndex(const std::string& text) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(i + 1);
  }
  SourceLocation at(const std::string& file, std::ptrdiff_t offset) const {
    const auto it = std::upper_bound(starts_.begin(), starts_.end(), static_cast<std::size_t>(offset));
    const auto line = static_cast<int>(it - starts_.begin());
    return {file, line, static_cast<int>(offset - static_cast<std::ptrdiff_t>(starts_[line - 1])) + 1};
  }

 private:
  std::vector<std::size_t> starts_;
};

struct Converter {
  const std::string& file;
  const char* buffer;
  const LineIndex& lines;
  Diagnostics& diagnostics;

  SourceLocation where(const char* p) const { return lines.at(file, p - buffer); }
  // Element names point just after '<' inside the in-place buffer; step back to the '<'.
  SourceLocation whereElement(const pugi::xml_node& e) const { return where(e.name() - 1); }

  Node convert(const pugi::xml_node& element, int depth) const {
    Node n;
    n.where = whereElement(element);
    if (depth > kMaxNesting) {
      diagnostics.error(n.where, "nesting deeper than " + std::to_string(kMaxNesting) + " levels");
      return n;
    }
    std::vector<pugi::xml_node> children;
    std::string text;
    const char* textStart = nullptr;
    for (auto child : element.children()) {
      if (child.type() == pugi::node_element) children.push_back(child);
      if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
        const std::string piece = child.value();
        const std::size_t visible = piece.find_first_not_of(" \t\r\n");
        if (!textStart && visible != std::string::npos) textStart = child.value() + visible;  // where the text starts
        text += piece;
      }
    }
    const bool hasAttributes = element.first_attribute();
    const bool allItems = !children.empty() && std::all_of(children.begin(), children.end(), [](auto& c) {
      return std::strcmp(c.name(), "item") == 0;
    });
    const std::size_t firstText = text.find_first_not_of(" \t\r\n");
    if ((hasAttributes || !children.empty()) && firstText != std::string::npos) {
      const std::size_t lastText = text.find_last_not_of(" \t\r\n");
      diagnostics.error(where(textStart),
                        "text '" + text.substr(firstText, lastText - firstText + 1) + "' inside <" + element.name() +
                            ">, which also has keys (attributes or child elements); give it a key of its own");
    }
    if (allItems && !hasAttributes) {
      n.kind = Node::Kind::Sequence;
      for (auto& c : children) n.items.push_back(convert(c, depth + 1));
    } else if (hasAttributes || !children.empty()) {
      n.kind = Node::Kind::Map;
      for (auto a : element.attributes()) {
        Node value;
        value.kind = Node::Kind::Scalar;
        value.scalar = a.value();
        value.where = where(a.value());
        n.entries.push_back({a.name(), where(a.name()), std::move(value)});
      }
      for (auto& c : children) n.entries.push_back({c.name(), whereElement(c), convert(c, depth + 1)});
    } else {
      std::size_t first = text.find_first_not_of(" \t\r\n");
      if (first == std::string::npos) {
        n.kind = Node::Kind::Null;
      } else {
        n.kind = Node::Kind::Scalar;
        const std::size_t last = text.find_last_not_of(" \t\r\n");
        n.scalar = text.substr(first, last - first + 1);
        n.where = where(textStart);
      }
    }
    return n;
  }
};

}  // namespace

std::optional<Node> readXml(const std::string& text, const std::string& fileName, Diagnostics& diagnostics) {
  // Parsed in place so that every name and value points into `buffer`, which gives exact positions.
  std::string buffer = text;
  const LineIndex lines(text);
  pugi::xml_document doc;
  const auto result = doc.load_buffer_inplace(buffer.data(), buffer.size(),
                                              pugi::parse_default | pugi::parse_ws_pcdata_single);
  if (!result) {
    diagnostics.error(lines.at(fileName, result.offset), std::string("XML syntax error: ") + result.description());
    return std::nullopt;
  }
  const pugi::xml_node root = doc.document_element();
  Converter converter{fileName, buffer.data(), lines, diagnostics};
  if (std::strcmp(root.name(), "case") != 0) {
    diagnostics.error(converter.whereElement(root),
                      "the root element must be <case>, not <" + std::string(root.name()) + ">");
    return std::nullopt;
  }
  const std::size_t before = diagnostics.size();
  Node tree = converter.convert(root, 0);
  if (diagnostics.size() != before) return std::nullopt;
  if (tree.isNull()) tree.kind = Node::Kind::Map;
  return tree;
}

}  // namespace dpm

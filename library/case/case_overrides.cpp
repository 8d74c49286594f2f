#include "case/case_overrides.hpp"

#include <algorithm>
#include <cctype>
#include <optional>

namespace dpm {
namespace {

// One step of an override's path: a key of a map, or an item of a list (by index, or by its `name`).
struct PathStep {
  std::string key;       // for a map
  std::string selector;  // for a list: the text between [ and ]
  bool isItem = false;
};

bool isKeyChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; }

// "a.b[2].c" -> a, b, [2], c; nullopt (with a message) for anything else.
std::optional<std::vector<PathStep>> parsePath(const std::string& path, std::string& problem) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const auto close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) {
        problem = "'[' at character " + std::to_string(i + 1) + " needs an index or a name and a closing ']'";
        return std::nullopt;
      }
      steps.push_back({"", path.substr(i + 1, close - i - 1), true});
      i = close + 1;
    } else {
      if (!steps.empty()) {
        if (path[i] != '.') {
          problem = "expected '.' or '[' at character " + std::to_string(i + 1);
          return std::nullopt;
        }
        ++i;
      }
      const std::size_t start = i;
      while (i < path.size() && isKeyChar(path[i])) ++i;
      if (i == start) {
        problem = "expected a key at character " + std::to_string(start + 1);
        return std::nullopt;
      }
      steps.push_back({path.substr(start, i - start), "", false});
    }
  }
  if (steps.empty()) problem = "the path before '=' is empty";
  return steps.empty() ? std::nullopt : std::optional(steps);
}

std::optional<std::size_t> parseIndex(const std::string& text) {
  if (text.empty() || !std::all_of(text.begin(), text.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    return std::nullopt;
  if (text.size() > 9) return std::size_t{1} << 40;  // out of range of any list, without overflow
  return static_cast<std::size_t>(std::stoul(text));
}

// The list item a selector names, or nullptr with a message.
Node* selectItem(Node& list, const std::string& shown, const std::string& selector, std::string& problem) {
  if (const auto index = parseIndex(selector)) {
    if (*index < list.items.size()) return &list.items[*index];
    problem = "'" + shown + "' has " + std::to_string(list.items.size()) + " items" +
              (list.items.empty() ? "" : " (0 to " + std::to_string(list.items.size() - 1) + ")") +
              "; there is no item [" + selector + "]";
    return nullptr;
  }
  for (auto& item : list.items)
    if (const Node* name = item.isMap() ? item.find("name") : nullptr; name && name->isScalar() && name->scalar == selector)
      return &item;
  problem = "no item of '" + shown + "' has the name '" + selector + "' (select an item by its index from 0, or by its name)";
  return nullptr;
}

// Every node of a subtree located at the override, so that validation's messages point at the command line.
void relocate(Node& node, const SourceLocation& at) {
  node.where = at;
  node.quoted = false;
  for (auto& e : node.entries) {
    e.keyWhere = at;
    relocate(e.value, at);
  }
  for (auto& item : node.items) relocate(item, at);
}

// The node at `steps` in `tree`, made (as maps and keys) where the case does not give it; nullptr with a message.
Node* walkTo(Node& tree, const std::vector<PathStep>& steps, const SourceLocation& at, std::string& problem) {
  Node* node = &tree;
  std::string shown;
  for (const auto& step : steps) {
    if (step.isItem) {
      if (!node->isSequence()) {
        problem = "'" + shown + "' is " + node->kindName() + ", not a list: [" + step.selector + "] cannot select in it";
        return nullptr;
      }
      node = selectItem(*node, shown, step.selector, problem);
      if (!node) return nullptr;
      shown += "[" + step.selector + "]";
      continue;
    }
    if (node->isNull()) {  // a section the case leaves out: the override gives it
      node->kind = Node::Kind::Map;
      node->where = at;
    }
    if (!node->isMap()) {
      problem = "'" + shown + "' is " + node->kindName() + ", not a section: it has no key '" + step.key + "'";
      return nullptr;
    }
    auto entry = std::find_if(node->entries.begin(), node->entries.end(),
                              [&](const MapEntry& e) { return e.key == step.key; });
    if (entry == node->entries.end()) {
      node->entries.push_back({step.key, at, Node{}});
      entry = std::prev(node->entries.end());
      entry->value.where = at;
    }
    node = &entry->value;
    shown += (shown.empty() ? "" : ".") + step.key;
  }
  return node;
}

void applyOne(Node& tree, const std::string& text, Diagnostics& diagnostics) {
  const SourceLocation at{"--set " + text, 0, 0};
  const auto equals = text.find('=');
  if (equals == std::string::npos) {
    diagnostics.error(at, "an override is KEY=VALUE, e.g. --set simulation.end_time=2s");
    return;
  }
  std::string problem;
  const auto steps = parsePath(text.substr(0, equals), problem);
  if (!steps) {
    diagnostics.error(at, "the key path " + problem + " (write keys joined by dots, list items as [0] or [name])");
    return;
  }
  const std::string valueText = text.substr(equals + 1);
  Diagnostics valueErrors;
  auto value = valueText.find_first_not_of(" \t") == std::string::npos ? std::optional<Node>(Node{})
                                                                        : readYaml(valueText, "value", valueErrors);
  if (!value) {
    std::string why = valueErrors.str();
    while (!why.empty() && why.back() == '\n') why.pop_back();
    diagnostics.error(at, "the value after '=' is not valid YAML (" + why + ")");
    return;
  }
  if (value->isNull()) {
    diagnostics.error(at, "no value after '=' (an override replaces a value; it cannot remove a key)");
    return;
  }
  Node* target = walkTo(tree, *steps, at, problem);
  if (!target) {
    diagnostics.error(at, problem);
    return;
  }
  relocate(*value, at);
  *target = std::move(*value);
}

}  // namespace

void applyOverrides(Node& tree, const std::vector<std::string>& overrides, Diagnostics& diagnostics) {
  for (const auto& text : overrides) applyOne(tree, text, diagnostics);
}

}  // namespace dpm

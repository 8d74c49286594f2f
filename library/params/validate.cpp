#include "params/validate.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "core/text.hpp"
#include "core/units.hpp"
#include "expr/parameters.hpp"

namespace dpm {
namespace {

std::string withFriendlyUnit(const Dimension& d) { return d == Dimension::none() ? "no unit" : d.siUnit(); }

struct Reference {
  std::string nameSpace, name;
  SourceLocation where;
  std::string key;
};

class Validator {
 public:
  Validator(const Catalog& catalog, Diagnostics& diagnostics, std::shared_ptr<Parameters> parameters)
      : catalog_(catalog), diag_(diagnostics), parameters_(std::move(parameters)) {}

  Params map(const Node& node, const Spec& spec, const std::string& context, bool isComponent) {
    Params out;
    out.where = node.where;
    if (!node.isMap() && !node.isNull()) {
      diag_.error(node.where, context + " must be a map of keys, got " + node.kindName());
      return out;
    }
    std::map<std::string, const MapEntry*> seen;
    for (const auto& entry : node.entries) {
      if (const auto it = seen.find(entry.key); it != seen.end()) {
        diag_.error(entry.keyWhere, "duplicate key '" + entry.key + "' in " + context + " (first given at " +
                                        std::to_string(it->second->keyWhere.line) + ":" +
                                        std::to_string(it->second->keyWhere.column) + ")");
        continue;
      }
      seen[entry.key] = &entry;
      if (isComponent && entry.key == "type") continue;
      const ParamSpec* p = spec.find(entry.key);
      if (!p) {
        unknownKey(entry, spec, context, isComponent);
        continue;
      }
      value(entry.value, *p, context, out);
    }
    for (const auto& p : spec.params()) {
      if (seen.count(p.name)) continue;
      if (p.defaultText) {
        value(Node::makeScalar(*p.defaultText, node.where), p, context, out);
      } else if (p.type == ParamType::SectionList || p.type == ParamType::ComponentList) {
        out.set(p.name, ParamsList{}, node.where);
      } else if (p.type == ParamType::Section && !p.required && p.section->completeByDefault()) {
        Node empty;  // an optional section left out: all its defaults
        empty.kind = Node::Kind::Map;
        empty.where = node.where;
        value(empty, p, context, out);
      } else if (p.required) {
        diag_.error(node.where, "missing required key '" + p.name + "' in " + context + " (" + p.doc + ")");
      }
    }
    return out;
  }

  Params component(const Node& node, const ParamSpec& p, const std::string& context) {
    const ComponentKind* kind = catalog_.findKind(p.kind);
    Params failed;
    failed.where = node.where;
    if (node.isScalar() && !p.shorthandType.empty()) {
      // Shorthand, e.g. `radius: 1 mm` for {type: constant, value: 1 mm}.
      Node expanded;
      expanded.kind = Node::Kind::Map;
      expanded.where = node.where;
      expanded.entries.push_back({"type", node.where, Node::makeScalar(p.shorthandType, node.where)});
      expanded.entries.push_back({p.shorthandKey, node.where, node});
      ParamSpec withoutShorthand = p;
      withoutShorthand.shorthandType.clear();
      return component(expanded, withoutShorthand, context);
    }
    if (!node.isMap()) {
      diag_.error(node.where, "'" + p.name + "' in " + context + " must be a map with a 'type' key, got " +
                                  node.kindName());
      return failed;
    }
    const Node* typeNode = node.find("type");
    const auto typeNames = kind ? kind->typeNames() : std::vector<std::string>{};
    if (!typeNode && !p.typeWhenOmitted.empty()) {
      if (const Spec* spec = catalog_.findType(p.kind, p.typeWhenOmitted)) {
        // Messages read as they did when such a key was a plain section ("unknown key 'mx' in 'region' of ...").
        Params out = map(node, *spec, "'" + p.name + "'" + (context == "the case" ? "" : " of " + context), true);
        out.type = spec->name();
        return out;
      }
    }
    if (!typeNode) {
      diag_.error(node.where, "missing key 'type' for a " + p.kind + " in " + context + "; valid " + p.kind +
                                  " types: " + quotedList(typeNames));
      return failed;
    }
    if (!typeNode->isScalar()) {
      diag_.error(typeNode->where, "'type' must be a name, got " + typeNode->kindName());
      return failed;
    }
    const Spec* spec = catalog_.findType(p.kind, typeNode->scalar);
    if (!spec) {
      const std::string guess = closestMatch(typeNode->scalar, typeNames);
      diag_.error(typeNode->where, "unknown " + p.kind + " type '" + typeNode->scalar + "'" +
                                       (guess.empty() ? "" : "; did you mean '" + guess + "'?") + " (valid " +
                                       p.kind + " types: " + quotedList(typeNames) + ")");
      return failed;
    }
    Params out = map(node, *spec, p.kind + " '" + spec->name() + "'", true);
    out.type = spec->name();
    return out;
  }

  void checkReferences() {
    for (const auto& r : references_) {
      // After an error in the list that defines these names, "undefined" would mostly be a knock-on.
      if (incomplete_.count(r.nameSpace)) continue;
      const auto& defined = names_[r.nameSpace];
      if (defined.count(r.name)) continue;
      std::vector<std::string> known;
      for (const auto& [n, w] : defined) known.push_back(n);
      const std::string guess = closestMatch(r.name, known);
      diag_.error(r.where, "'" + r.key + "' refers to undefined " + r.nameSpace + " '" + r.name + "'" +
                               (guess.empty() ? "" : "; did you mean '" + guess + "'?") + " (defined " +
                               r.nameSpace + ": " + quotedList(known) + ")");
    }
  }

 private:
  void unknownKey(const MapEntry& entry, const Spec& spec, const std::string& context, bool isComponent) {
    auto keys = spec.keys();
    if (isComponent) keys.push_back("type");
    const std::string guess = closestMatch(entry.key, keys);
    diag_.error(entry.keyWhere, "unknown key '" + entry.key + "' in " + context +
                                    (guess.empty() ? "; valid keys: " + quotedList(keys)
                                                   : "; did you mean '" + guess + "'?"));
  }

  // Where a message about a scalar should point: inside the quotes when it was quoted.
  static SourceLocation inside(const Node& n) {
    SourceLocation w = n.where;
    if (n.quoted) ++w.column;
    return w;
  }

  bool scalar(const Node& n, const ParamSpec& p, const std::string& context, const std::string& expected) {
    if (n.isScalar()) return true;
    diag_.error(n.where, "'" + p.name + "' in " + context + " must be " + expected + ", got " + n.kindName());
    return false;
  }

  std::optional<double> number(const Node& n, const ParamSpec& p, const std::string& context, bool checkRange) {
    std::string error;
    const auto parsed = parseNumberWithUnit(n.scalar, &error);
    if (!parsed) {
      if (p.type != ParamType::RealFunction && p.type != ParamType::VectorFunction &&
          TimeFunction::parse(n.scalar, nullptr, parameters_))
        error = "'" + trim(n.scalar) + "' is an expression, but '" + p.name +
                "' does not vary in time: give a number (with an optional unit)";
      diag_.error(inside(n), "'" + p.name + "' in " + context + ": " + error);
      return std::nullopt;
    }
    if (parsed->dimension && *parsed->dimension != p.dimension) {
      diag_.error(inside(n), "'" + p.name + "' in " + context + ": the unit of '" + trim(n.scalar) +
                                 "' is " + withFriendlyUnit(*parsed->dimension) + ", but '" + p.name +
                                 "' expects " + withFriendlyUnit(p.dimension));
      return std::nullopt;
    }
    if (checkRange && !p.range.contains(parsed->value)) {
      std::ostringstream v;
      v << parsed->value;
      diag_.error(inside(n), "'" + p.name + "' in " + context + " is out of range: " + v.str() + " (" +
                                 withFriendlyUnit(p.dimension) + ") is not " + p.range.str());
      return std::nullopt;
    }
    return parsed->value;
  }

  std::optional<TimeFunction> function(const Node& n, const ParamSpec& p, const std::string& context) {
    // A number (possibly with a unit) is a constant; anything else must be an expression in t.
    if (parseNumberWithUnit(n.scalar)) {
      const auto v = number(n, p, context, true);
      if (!v) return std::nullopt;
      return TimeFunction(*v);
    }
    std::string error;
    auto f = TimeFunction::parse(n.scalar, &error, parameters_);
    if (!f) diag_.error(inside(n), "'" + p.name + "' in " + context + ": " + error);
    return f;
  }

  // Splits "a b c" or "a, b, c" into scalars, each placed at its own column (single-line values).
  static std::vector<Node> splitScalar(const Node& n) {
    std::vector<Node> parts;
    const SourceLocation start = inside(n);
    const std::string& text = n.scalar;
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && (text[i] == ' ' || text[i] == ',' || text[i] == '\t')) ++i;
      const std::size_t begin = i;
      while (i < text.size() && text[i] != ' ' && text[i] != ',' && text[i] != '\t') ++i;
      if (i == begin) break;
      SourceLocation at = start;
      at.column += static_cast<int>(begin);
      parts.push_back(Node::makeScalar(text.substr(begin, i - begin), at));
    }
    return parts;
  }

  // A vector is a list of three scalars, or one scalar "x y z" (convenient in XML attributes).
  std::optional<std::vector<Node>> threeScalars(const Node& n, const ParamSpec& p, const std::string& context) {
    std::vector<Node> parts;
    if (n.isSequence()) {
      parts = n.items;
    } else if (n.isScalar()) {
      parts = splitScalar(n);
      // "1 2 3 mm": a trailing unit applies to all three components.
      if (parts.size() == 4 && !parseNumberWithUnit(parts[3].scalar)) {
        for (int i = 0; i < 3; ++i) parts[i].scalar += " " + parts[3].scalar;
        parts.pop_back();
      }
    } else {
      diag_.error(n.where, "'" + p.name + "' in " + context + " must be a list of 3 numbers, got " + n.kindName());
      return std::nullopt;
    }
    if (parts.size() != 3) {
      diag_.error(n.where, "'" + p.name + "' in " + context + " must have 3 components, got " +
                               std::to_string(parts.size()) +
                               (n.isScalar() && parts.size() > 3
                                    ? " (in one string, spaces and commas separate the components; write "
                                      "expressions without spaces, or use a list)"
                                    : ""));
      return std::nullopt;
    }
    for (const auto& part : parts)
      if (!scalar(part, p, context, "a list of 3 numbers")) return std::nullopt;
    return parts;
  }

  std::optional<Vec3> vector(const Node& n, const ParamSpec& p, const std::string& context) {
    const auto parts = threeScalars(n, p, context);
    if (!parts) return std::nullopt;
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      const auto c = number((*parts)[i], p, context, true);
      if (!c) return std::nullopt;
      v[i] = *c;
    }
    return v;
  }

  void value(const Node& n, const ParamSpec& p, const std::string& context, Params& out) {
    const SourceLocation at = n.where;
    switch (p.type) {
      case ParamType::Real:
        if (!scalar(n, p, context, "a number")) return;
        if (const auto v = number(n, p, context, true)) out.set(p.name, *v, at);
        return;
      case ParamType::Integer: {
        if (!scalar(n, p, context, "an integer")) return;
        const std::string text = trim(n.scalar);
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (errno == ERANGE) {
          diag_.error(inside(n), "'" + p.name + "' in " + context + " is out of range: " + text + " is too large");
          return;
        }
        if (text.empty() || *end != '\0') {
          diag_.error(inside(n), "'" + p.name + "' in " + context + " must be an integer, got '" + text + "'");
          return;
        }
        if (!p.range.contains(static_cast<double>(v))) {
          diag_.error(inside(n), "'" + p.name + "' in " + context + " is out of range: " + text + " is not " +
                                     p.range.str());
          return;
        }
        out.set(p.name, v, at);
        return;
      }
      case ParamType::Bool: {
        if (!scalar(n, p, context, "true or false")) return;
        const std::string text = trim(n.scalar);
        if (text == "true" || text == "yes" || text == "on") {
          out.set(p.name, true, at);
        } else if (text == "false" || text == "no" || text == "off") {
          out.set(p.name, false, at);
        } else {
          diag_.error(inside(n), "'" + p.name + "' in " + context + " must be true or false, got '" + text + "'");
        }
        return;
      }
      case ParamType::String:
        if (scalar(n, p, context, "text")) out.set(p.name, n.scalar, at);
        return;
      case ParamType::Choice: {
        if (!scalar(n, p, context, "one of " + quotedList(p.choices))) return;
        const std::string text = trim(n.scalar);
        for (const auto& c : p.choices)
          if (c == text) return out.set(p.name, text, at);
        const std::string guess = closestMatch(text, p.choices);
        diag_.error(inside(n), "'" + p.name + "' in " + context + ": unknown choice '" + text + "'" +
                                   (guess.empty() ? "" : "; did you mean '" + guess + "'?") + " (choices: " +
                                   quotedList(p.choices) + ")");
        return;
      }
      case ParamType::ChoiceList: {
        std::vector<Node> items = n.isSequence() ? n.items : std::vector<Node>{};
        if (n.isScalar()) items = splitScalar(n);  // "density velocity" or "density, velocity"
        if (items.empty()) {
          diag_.error(n.where, "'" + p.name + "' in " + context + " must be a non-empty list of words from " +
                                   quotedList(p.choices) + ", got " + (n.isSequence() ? "an empty list" : n.kindName()));
          return;
        }
        std::vector<std::string> words;
        for (const auto& item : items) {
          if (!scalar(item, p, context, "a list of words")) return;
          const std::string text = trim(item.scalar);
          if (std::find(p.choices.begin(), p.choices.end(), text) == p.choices.end()) {
            const std::string guess = closestMatch(text, p.choices);
            diag_.error(item.where, "'" + p.name + "' in " + context + ": unknown choice '" + text + "'" +
                                        (guess.empty() ? "" : "; did you mean '" + guess + "'?") + " (choices: " +
                                        quotedList(p.choices) + ")");
            return;
          }
          if (std::find(words.begin(), words.end(), text) != words.end()) {
            diag_.error(item.where, "'" + p.name + "' in " + context + " lists '" + text + "' twice");
            return;
          }
          words.push_back(text);
        }
        out.set(p.name, words, at);
        return;
      }
      case ParamType::Vector3:
        if (const auto v = vector(n, p, context)) out.set(p.name, *v, at);
        return;
      case ParamType::VectorList: {
        if (!n.isSequence() || n.items.empty()) {
          diag_.error(n.where, "'" + p.name + "' in " + context + " must be a non-empty list of 3-vectors, got " +
                                   n.kindName());
          return;
        }
        std::vector<Vec3> values;
        for (const auto& item : n.items) {
          const auto v = vector(item, p, context);
          if (!v) return;
          values.push_back(*v);
        }
        out.set(p.name, values, at);
        return;
      }
      case ParamType::RealList: {
        std::vector<Node> parts = n.isSequence() ? n.items : (n.isScalar() ? splitScalar(n) : std::vector<Node>{});
        if (parts.empty()) {
          diag_.error(n.where, "'" + p.name + "' in " + context + " must be a non-empty list of numbers, got " +
                                   n.kindName());
          return;
        }
        std::vector<double> values;
        for (const auto& part : parts) {
          if (!scalar(part, p, context, "a list of numbers")) return;
          const auto v = number(part, p, context, true);
          if (!v) return;
          values.push_back(*v);
        }
        out.set(p.name, values, at);
        return;
      }
      case ParamType::RealFunction:
        if (!scalar(n, p, context, "a number or an expression in t")) return;
        if (auto f = function(n, p, context)) out.set(p.name, *f, at);
        return;
      case ParamType::VectorFunction: {
        const auto parts = threeScalars(n, p, context);
        if (!parts) return;
        std::array<TimeFunction, 3> c;
        for (int i = 0; i < 3; ++i) {
          auto f = function((*parts)[i], p, context);
          if (!f) return;
          c[i] = *f;
        }
        out.set(p.name, TimeVector(c), at);
        return;
      }
      case ParamType::Name: {
        if (!scalar(n, p, context, "a name")) return;
        auto& defined = names_[p.nameSpace];
        if (const auto it = defined.find(n.scalar); it != defined.end()) {
          diag_.error(n.where, p.nameSpace + " '" + n.scalar + "' is defined twice (first at line " +
                                   std::to_string(it->second.line) + ")");
          return;
        }
        defined[n.scalar] = n.where;
        out.set(p.name, n.scalar, at);
        return;
      }
      case ParamType::Reference:
        if (!scalar(n, p, context, "a " + p.nameSpace + " name")) return;
        references_.push_back({p.nameSpace, n.scalar, n.where, p.name});
        out.set(p.name, n.scalar, at);
        return;
      case ParamType::ReferenceList: {
        std::vector<Node> items = n.isSequence() ? n.items : std::vector<Node>{};
        if (n.isScalar()) {  // "glass steel" or "glass, steel"
          items = splitScalar(n);
        } else if (!n.isSequence()) {
          diag_.error(n.where, "'" + p.name + "' in " + context + " must be a list of " + p.nameSpace +
                                   " names, got " + n.kindName());
          return;
        }
        if (items.empty()) {  // an inserter or a law with no material at all is never meant
          diag_.error(n.where, "'" + p.name + "' in " + context + " must name at least one " + p.nameSpace +
                                   ", got an empty list");
          return;
        }
        if (p.exactCount && items.size() != *p.exactCount) {
          diag_.error(n.where, "'" + p.name + "' in " + context + " must name exactly " +
                                   std::to_string(*p.exactCount) + " " + p.nameSpace + ", got " +
                                   std::to_string(items.size()));
          return;
        }
        std::vector<std::string> names;
        for (const auto& item : items) {
          if (!scalar(item, p, context, "a list of names")) return;
          references_.push_back({p.nameSpace, item.scalar, item.where, p.name});
          names.push_back(item.scalar);
        }
        out.set(p.name, names, at);
        return;
      }
      case ParamType::Section:
        out.set(p.name, ParamsList{map(n, *p.section, "'" + p.name + "'" + (context == "the case" ? "" : " of " + context), false)}, at);
        return;
      case ParamType::SectionList:
      case ParamType::ComponentList: {
        ParamsList list;
        if (n.isNull()) return out.set(p.name, list, at);
        if (!n.isSequence()) {
          diag_.error(n.where, "'" + p.name + "' must be a list, got " + n.kindName());
          markNamesIncomplete(p);
          return;
        }
        for (std::size_t i = 0; i < n.items.size(); ++i) {
          const std::string itemContext = p.name + "[" + std::to_string(i) + "]";  // 0-based, as the case path
          list.push_back(p.type == ParamType::SectionList ? map(n.items[i], *p.section, itemContext, false)
                                                          : component(n.items[i], p, itemContext));
          if (p.section)
            for (const auto& q : p.section->params())
              if (q.type == ParamType::Name && !list.back().has(q.name)) markNamesIncomplete(p);
        }
        out.set(p.name, list, at);
        return;
      }
      case ParamType::Component:
        out.set(p.name, ParamsList{component(n, p, context)}, at);
        return;
    }
  }

  // An item of a list that defines names (species) has no valid name: some names are missing.
  void markNamesIncomplete(const ParamSpec& list) {
    if (!list.section) return;
    for (const auto& q : list.section->params())
      if (q.type == ParamType::Name) incomplete_.insert(q.nameSpace);
  }

  const Catalog& catalog_;
  Diagnostics& diag_;
  std::shared_ptr<Parameters> parameters_;  // the case's named parameters, which expressions may use
  std::set<std::string> incomplete_;
  std::map<std::string, std::map<std::string, SourceLocation>> names_;
  std::vector<Reference> references_;
};

}  // namespace

Params validateTree(const Node& root, const Spec& rootSpec, const Catalog& catalog, Diagnostics& diagnostics,
                    std::shared_ptr<Parameters> parameters) {
  Validator v(catalog, diagnostics, std::move(parameters));
  Params out = v.map(root, rootSpec, "the case", false);
  v.checkReferences();
  return out;
}

}  // namespace dpm

#include "params/schema_text.hpp"

namespace dpm {
namespace {

std::string code(const std::string& s) { return "`" + s + "`"; }

std::string unitSentence(const Dimension& d) {
  return "SI unit " + code(d.siUnit()) + ": a plain number is in this unit; a string may carry another unit of the "
         "same dimension, converted when the case is loaded";
}

}  // namespace

std::string plainDescription(const ParamSpec& p) {
  std::string d = p.doc;
  if (p.dimension != Dimension::none()) d += " [SI unit: " + p.dimension.siUnit() + "]";
  if (p.range.bounded()) d += " (" + p.range.str() + ")";
  if (p.defaultText) d += " (default: " + (p.defaultText->empty() ? std::string("\"\"") : *p.defaultText) + ")";
  return d;
}

std::string markdownDescription(const ParamSpec& p) {
  std::string md = p.doc + "\n\n- **type:** " + p.typeName();
  if (p.dimension != Dimension::none()) md += "\n- **unit:** " + unitSentence(p.dimension);
  if (p.range.bounded()) md += "\n- **range:** " + p.range.str();
  if (p.defaultText)
    md += "\n- **default:** " + code(p.defaultText->empty() ? std::string("\"\"") : *p.defaultText);
  else if (p.required && p.type != ParamType::SectionList && p.type != ParamType::ComponentList)
    md += "\n- **required**";
  if (p.timeVarying())
    md += "\n- **may vary in time:** a muParser expression in " + code("t") + " (seconds, SI units), e.g. " +
          code("\"0.01*sin(2*pi*t)\"");
  if (!p.shorthandType.empty())
    md += "\n- a plain value is short for " + code("{type: " + p.shorthandType + ", " + p.shorthandKey + ": ...}");
  return md;
}

std::string markdownDescription(const Spec& type, const std::string& kindName) {
  return type.doc() + "\n\nThe " + kindName + " type " + code(type.name()) + " (" + code("dpmapp doc " + kindName +
         " " + type.name()) + ").";
}

std::string markdownDescription(const ComponentKind& kind) {
  std::string md = kind.doc + "\n\nA map whose " + code("type") + " is one of:\n";
  for (const auto& [name, spec] : kind.types) md += "\n- " + code(name) + ": " + spec.doc();
  return md;
}

std::string quantityMismatchMessage(const Dimension& d, const std::string& bound) {
  return "expected a " + (bound.empty() ? "" : bound + " ") + "number in " + d.siUnit() +
         " (SI), optionally followed by a unit of the same dimension";
}

}  // namespace dpm

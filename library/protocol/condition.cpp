#include "protocol/condition.hpp"

#include <muParser.h>

#include <numbers>

#include "expr/parameters.hpp"

namespace dpm {

struct Condition::Parser {
  mu::Parser parser;
  std::vector<double> variables;  // read by the parser through their addresses: sized once, never moved
  std::shared_ptr<Parameters> parameters;  // kept alive: the parser reads them too
};

Condition::Condition() : parser_(std::make_unique<Parser>()) {}
Condition::~Condition() = default;

std::shared_ptr<Condition> Condition::compile(const std::string& text, const std::vector<std::string>& names,
                                              const std::shared_ptr<Parameters>& parameters, std::string& error) {
  std::shared_ptr<Condition> c(new Condition());
  c->text_ = text;
  auto& p = *c->parser_;
  p.variables.assign(names.size(), 0.0);
  p.parameters = parameters;
  std::vector<std::string> known = names;
  try {
    for (std::size_t k = 0; k < names.size(); ++k) p.parser.DefineVar(names[k], &p.variables[k]);
    if (parameters) {
      parameters->defineIn(p.parser);
      known.insert(known.end(), parameters->names().begin(), parameters->names().end());
    }
    p.parser.DefineConst("pi", std::numbers::pi);
    p.parser.SetExpr(text);
    p.parser.Eval();  // parses now: errors are found when the case is checked, not when the run gets there
  } catch (const mu::Parser::exception_type& e) {
    std::string list;
    for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
    error = "the condition '" + text + "' does not parse: " + e.GetMsg() +
            (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN ? " (it may use " + list + ")" : "");
    return nullptr;
  }
  return c;
}

bool Condition::holds(const std::vector<double>& values) const {
  std::copy(values.begin(), values.end(), parser_->variables.begin());
  return parser_->parser.Eval() != 0;
}

}  // namespace dpm

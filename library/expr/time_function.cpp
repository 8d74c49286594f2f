#include "expr/time_function.hpp"

#include <muParser.h>

#include <cmath>
#include <numbers>

#include "core/text.hpp"
#include "expr/parameters.hpp"

namespace dpm {

struct TimeFunction::Compiled {
  mu::Parser parser;
  double t = 0;  // the parser reads this variable by address, so it lives next to it on the heap
  std::shared_ptr<Parameters> parameters;  // and these where the case's table keeps them
};

std::optional<TimeFunction> TimeFunction::parse(const std::string& expression, std::string* error,
                                                const std::shared_ptr<Parameters>& parameters) {
  auto compiled = std::make_shared<Compiled>();
  compiled->parameters = parameters;
  try {
    compiled->parser.DefineVar("t", &compiled->t);
    if (parameters) parameters->defineIn(compiled->parser);
    compiled->parser.DefineConst("pi", std::numbers::pi);
    compiled->parser.DefineConst("e", std::numbers::e);
    compiled->parser.SetExpr(expression);
    compiled->t = 0;
    const double atZero = compiled->parser.Eval();
    if (!std::isfinite(atZero)) {
      if (error) *error = "expression '" + expression + "' is not finite at t = 0";
      return std::nullopt;
    }
  } catch (const mu::Parser::exception_type& e) {
    if (error) {
      *error = "malformed expression '" + expression + "': " + e.GetMsg();
      if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN) {
        const bool any = parameters && parameters->size() > 0;
        *error += " (expressions may use the time 't', the constants 'pi' and 'e', " +
                  (any ? "the case's parameters " + quotedList(parameters->names()) + ", " : std::string()) +
                  "and muParser functions)";
      }
    }
    return std::nullopt;
  }
  TimeFunction f;
  f.text_ = expression;
  f.compiled_ = std::move(compiled);
  return f;
}

double TimeFunction::operator()(double t) const {
  if (!compiled_) return constant_;
  compiled_->t = t;
  return compiled_->parser.Eval();
}

}  // namespace dpm

#include "protocol/build_protocol.hpp"

#include <cctype>
#include <set>

#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "expr/parameters.hpp"
#include "protocol/condition.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

// The variables every condition has, before the measurements.
const std::vector<std::string> kBuiltinVariables = {"t", "step", "particles"};

}  // namespace

Spec eventSpec() {
  Spec s("event", "something that happens to the run at a time or when a condition becomes true");
  s.string("name", "a name for the log and summary.json");
  s.real("at", Dimension::Time(), "fire when the simulated time reaches this (give 'at' or 'when')").optional();
  s.string("when", "fire when this muParser expression becomes nonzero, e.g. \"kinetic_energy < 1e-6 && t > 0.2\"; "
                   "it may use t (s), step, particles (free particles now) and the names of the measurements")
      .optional();
  s.integer("check_every", "evaluate 'when' every this many steps (measurements cost a pass over the particles)")
      .byDefault("1")
      .in(Range::positive());
  s.boolean("repeat", "with 'when': fire again each time the condition becomes true after being false")
      .byDefault("false");
  s.componentList("actions", "action", "what the event does, in order");
  return s;
}

Spec controllerSpec() {
  Spec s("controller", "a PID law driving an actuator so that a measurement follows its target (protocol/controller.hpp)");
  s.string("name", "a name for the log and summary.json");
  s.string("measurement", "the name of the measurement it controls");
  s.function("target", Dimension::none(), "the target, in the measurement's SI unit; may depend on t");
  s.real("proportional", Dimension::none(), "P: actuator units per measurement unit (m/s per N for a lid's velocity "
                                            "from its force); its sign says which way the actuator corrects")
      .byDefault("0");
  s.real("integral", Dimension::none(), "I: actuator units per measurement unit and second").byDefault("0");
  s.real("derivative", Dimension::none(), "D: actuator units per measurement unit per second").byDefault("0");
  {
    Spec scales("gain_scales", "reference scales that make P, I and D dimensionless (protocol/controller.hpp)");
    scales.real("measurement", Dimension::none(), "a reference value of the measurement (its SI unit), e.g. the target")
        .in(Range::positive());
    scales.real("actuator", Dimension::none(), "the actuator's reference range (its SI unit), e.g. its largest output")
        .in(Range::positive());
    scales.real("time", Dimension::Time(), "a reference time, e.g. the response time of what is controlled")
        .in(Range::positive());
    s.section("gain_scales", std::move(scales),
              "with it, P, I and D are dimensionless numbers: the law uses P a/m, I a/(m T) and D a T/m, with m, a, T "
              "the scales of the measurement, actuator and time")
        .optional();
  }
  s.reals("limits", Dimension::none(), "[low, high]: the actuator's range (in its SI unit)").optional().count(2);
  s.integer("every_steps", "apply the law every this many steps").byDefault("1").in(Range::positive());
  s.component("actuator", "actuator", "what the law drives");
  return s;
}

Spec parameterSpec() {
  Spec s("parameter", "a named number that every expression of the case may use (wall motions, rates, targets, "
                      "conditions) and that an event's set_parameter changes during the run");
  s.string("name", "the name expressions use: letters, digits and '_', starting with a letter; not t, step, "
                   "particles, pi, e, a muParser function or a measurement's name");
  s.real("value", Dimension::none(), "its value at the start, in the SI unit of where it is used");
  return s;
}

void checkParameters(const Params& root, Diagnostics& errors) {
  std::set<std::string> seen;
  for (const auto& item : root.list("parameters")) {
    const std::string name = item.string("name");
    if (const std::string problem = expressionNameProblem(name, "a parameter"); !problem.empty())
      errors.error(item.whereOf("name"), problem);
    else if (!seen.insert(name).second)
      errors.error(item.whereOf("name"), "the parameter '" + name + "' is given twice");
  }
}

std::unique_ptr<Protocol> buildProtocol(const Params& root, BuildContext& context, Diagnostics& errors) {
  const ParamsList& measurementItems = root.list("measurements");
  const ParamsList& eventItems = root.list("events");
  const ParamsList& controllerItems = root.list("controllers");
  if (measurementItems.empty() && eventItems.empty() && controllerItems.empty()) return nullptr;
  std::vector<std::string> names = kBuiltinVariables;
  std::vector<std::unique_ptr<Measurement>> measurements;
  for (const auto& item : measurementItems) {
    const std::string name = item.string("name");
    if (const std::string problem = expressionNameProblem(name, "a measurement"); !problem.empty())
      errors.error(item.whereOf("name"), problem);
    else if (std::find(names.begin(), names.end(), name) != names.end())
      errors.error(item.whereOf("name"), "the name '" + name + "' is taken by another measurement");
    else if (context.parameters->index(name))
      errors.error(item.whereOf("name"), "the name '" + name + "' is taken by a parameter (in 'parameters')");
    names.push_back(name);
    try {
      measurements.push_back(Factory<Measurement>::make(item, context));
    } catch (const CaseError& e) {
      for (const auto& d : e.diagnostics().items()) errors.error(d.where, d.message);
    }
  }
  std::vector<Event> events;
  for (const auto& item : eventItems) {
    Event e;
    e.name = item.string("name");
    if (item.has("at") == item.has("when"))
      errors.error(item.where, "an event needs either 'at' (a time) or 'when' (a condition)");
    if (item.has("at")) e.at = item.real("at");
    if (item.has("when")) {
      std::string problem;
      e.when = Condition::compile(item.string("when"), names, context.parameters, problem);
      if (!e.when) errors.error(item.whereOf("when"), problem);
    }
    e.checkEvery = item.integer("check_every");
    e.repeat = item.boolean("repeat");
    if (e.repeat && !item.has("when")) errors.error(item.whereOf("repeat"), "'repeat' needs a condition ('when')");
    for (const auto& a : item.list("actions")) {
      try {
        e.actions.push_back(Factory<Action>::make(a, context));
      } catch (const CaseError& err) {
        for (const auto& d : err.diagnostics().items()) errors.error(d.where, d.message);
      }
    }
    if (item.list("actions").empty()) errors.error(item.whereOf("actions"), "an event needs at least one action");
    events.push_back(std::move(e));
  }
  names.erase(names.begin(), names.begin() + static_cast<long>(kBuiltinVariables.size()));
  std::vector<Controller> controllers;
  for (const auto& item : controllerItems) {
    Controller c;
    c.name = item.string("name");
    const auto found = std::find(names.begin(), names.end(), item.string("measurement"));
    if (found == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      errors.error(item.whereOf("measurement"), "no measurement is named '" + item.string("measurement") + "'" +
                                                    (known.empty() ? " (the case declares none)" : " (declared: " + known + ")"));
    } else {
      c.measurement = static_cast<std::size_t>(found - names.begin());
    }
    c.target = item.function("target");
    c.proportional = item.real("proportional");
    c.integral = item.real("integral");
    c.derivative = item.real("derivative");
    if (item.has("gain_scales")) {  // dimensionless gains: back to physical ones once, here
      const Params& g = item.section("gain_scales");
      const double m = g.real("measurement"), a = g.real("actuator"), time = g.real("time");
      c.proportional *= a / m;
      c.integral *= a / (m * time);
      c.derivative *= a * time / m;
    }
    if (item.has("limits")) {
      c.low = item.reals("limits")[0], c.high = item.reals("limits")[1];
      if (!(c.high > c.low)) errors.error(item.whereOf("limits"), "'limits' is [low, high] with high > low");
    }
    c.everySteps = item.integer("every_steps");
    try {
      c.actuator = Factory<Actuator>::make(item.section("actuator"), context);
    } catch (const CaseError& err) {
      for (const auto& d : err.diagnostics().items()) errors.error(d.where, d.message);
    }
    controllers.push_back(std::move(c));
  }
  if (names.size() == measurements.size())
    for (std::size_t k = 0; k < names.size(); ++k) context.measurementColumns.emplace_back(names[k], measurements[k]->unit());
  return std::make_unique<Protocol>(std::move(names), std::move(measurements), std::move(events),
                                    std::move(controllers));
}

}  // namespace dpm

#include "apps/Flags.hpp"

#include <cstdint>

#include "scene/Engine.hpp"
#include "specimens/DiscMesh.hpp"

#include <algorithm>
#include <cmath>

namespace dsem::cli {

namespace {

// dsem's help layout: the usage line and paragraph come first (the app's
// description), then the flags, then the footer; CLI11's own "Usage:" line
// is left out, the usage line says it.
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter() {
    column_width(30);
    label("Positionals", "arguments");
  }
  std::string make_usage(const CLI::App*, std::string) const override { return ""; }
};

// The name of the option a CLI11 message is about: the text before its first ':'.
std::string subjectOf(const CLI::Error& e) {
  const std::string what = e.what();
  const auto colon = what.find(':');
  return colon == std::string::npos ? std::string() : what.substr(0, colon);
}

std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

std::unique_ptr<CLI::App> commandApp(const std::string& command, const std::string& usage, const std::string& about,
                                     const std::string& footer) {
  auto app = std::make_unique<CLI::App>(about.empty() ? usage : usage + "\n" + about, "dsem " + command);
  app->formatter(std::make_shared<HelpFormatter>());
  // The last of a repeated flag wins (each one is still checked as it is read).
  app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)->group("flags");
  // -h or --help shows the help as soon as it is read, whatever the other flags
  // hold (CLI11's own help flag waits for every other flag's checks).
  app->set_help_flag();
  app->add_flag_callback(
         "-h,--help", [] { throw CLI::CallForHelp(); }, "this text")
      ->trigger_on_parse();
  app->allow_extras();
  if (!footer.empty()) app->footer(footer);
  return app;
}

CLI::Option* quantityFlag(CLI::App& app, const std::string& name, Quantity q, const std::string& help,
                          std::function<void(double)> set) {
  CLI::Option* o = app.add_option(name, help)->type_name(siUnit(q));
  o->each([name, q, set](const std::string& text) { set(parseQuantity(name, text, q)); });
  return o;
}

CLI::Option* integerFlag(CLI::App& app, const std::string& name, const std::string& label, const std::string& help,
                         std::function<void(long)> set) {
  CLI::Option* o = app.add_option(name, help)->type_name(label);
  o->each([name, set](const std::string& text) { set(parseInteger(name, text)); });
  return o;
}

CLI::Option* threadsFlag(CLI::App& app, std::function<void(int)> set) {
  return integerFlag(app, "--threads", "N", "OpenMP threads (default: all cores)", [set](long n) {
    if (n < 1 || n > 1024) throw UsageError("--threads must be in [1, 1024]");
    set(static_cast<int>(n));
  });
}

CLI::Option* stepCountFlag(CLI::App& app, const std::string& name, const std::string& help,
                           std::function<void(long)> set) {
  return integerFlag(app, name, "N", help, [name, set](long n) {
    if (n < 1) throw UsageError(name + " must be >= 1");
    set(n);
  });
}

CLI::Option* maxStrainFlag(CLI::App& app, const std::string& help, std::function<void(double)> set) {
  return quantityFlag(app, "--max-strain", Quantity::Dimensionless, help, [set](double v) {
    if (!(v > 0 && v <= 0.5)) throw UsageError("--max-strain must be in (0, 0.5]");
    set(v);
  });
}

CLI::Option* untilLoadFlag(CLI::App& app, const std::string& help, std::function<void(double)> set) {
  return quantityFlag(app, "--until-load", Quantity::Force, help, [set](double v) {
    if (!(v > 0) || !std::isfinite(v)) throw UsageError("--until-load must be > 0");
    set(v);
  });
}

void throwAsUsageError(const std::invalid_argument& e) {
  if (const auto* p = dynamic_cast<const ParameterError*>(&e); p && !p->rule.empty())
    throw UsageError("--" + p->field + " " + p->rule + " (got " + p->value + ")");
  throw UsageError(e.what());
}

void checkParticlesFlag(const std::string& flag, long cells) {
  try {
    checkTargetCells(cells);
  } catch (const ParameterError& e) {
    throw UsageError(flag + " " + e.rule);
  }
}

void checkNotchAngleFlag(const std::string& flag, double degrees) {
  try {
    checkNotchAngle(degrees);
  } catch (const ParameterError& e) {
    throw UsageError(flag + " " + e.rule + " deg");
  }
}

std::string oneOf(const std::vector<std::string>& choices) {
  std::string s;
  for (std::size_t k = 0; k < choices.size(); ++k)
    s += (k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + choices[k];
  return s;
}

CLI::Option* choiceFlag(CLI::App& app, const std::string& name, const std::vector<std::string>& choices,
                        const std::string& help, std::function<void(std::size_t)> set, const std::string& message) {
  std::string label;
  for (const auto& c : choices) label += (label.empty() ? "" : "|") + c;
  CLI::Option* o = app.add_option(name, help)->type_name(label);
  const std::string refusal = message.empty() ? name + " must be " + oneOf(choices) : message;
  o->each([choices, refusal, set](const std::string& text) {
    const auto it = std::find(choices.begin(), choices.end(), text);
    if (it == choices.end()) throw UsageError(refusal + ", not '" + text + "'");
    set(static_cast<std::size_t>(it - choices.begin()));
  });
  return o;
}

CLI::Option* textFlag(CLI::App& app, const std::string& name, const std::string& label, const std::string& help,
                      std::function<void(const std::string&)> set) {
  CLI::Option* o = app.add_option(name, help);
  if (name[0] == '-') o->type_name(label);  // a positional is named by its name alone
  o->each(std::move(set));
  return o;
}

CLI::Option* switchFlag(CLI::App& app, const std::string& name, const std::string& help, std::function<void()> set) {
  return app.add_flag_callback(name, std::move(set), help);
}

namespace {

// A switch takes no value: CLI11 would read "--no-vtk=false" as given.
void refuseValuedSwitches(const CLI::App& app, const Args& args) {
  for (const std::string& a : args) {
    if (a == "--") break;
    const auto eq = a.find('=');
    if (a.rfind("--", 0) != 0 || eq == std::string::npos) continue;
    const std::string name = a.substr(0, eq);
    for (const CLI::Option* o : app.get_options())
      if (o->check_lname(name.substr(2)) && o->get_items_expected_max() == 0)
        throw UsageError(name + " is a switch and takes no value (not '" + a + "')");
  }
}

}  // namespace

bool parseFlags(CLI::App& app, const Args& args, const std::string& seeAlso, std::vector<std::string>* extras) {
  refuseValuedSwitches(app, args);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return true;
  } catch (const CLI::ArgumentMismatch& e) {
    // "--beta" last, or followed by another flag: its value is missing.
    const std::string name = subjectOf(e);
    throw UsageError((name.empty() ? std::string("a flag") : name) + " needs a value");
  } catch (const CLI::ParseError& e) {
    throw UsageError(firstLine(e.what()) + " (see " + seeAlso + ")");
  }
  for (const std::string& a : app.remaining()) {
    if (!a.empty() && a[0] == '-' && a != "-") throw UsageError("unknown flag '" + a + "' (see " + seeAlso + ")");
    if (!extras) throw UsageError("unexpected argument '" + a + "' (see " + seeAlso + ")");
    extras->push_back(a);
  }
  return false;
}

const CLI::Option* givenLast(const CLI::App& app, std::initializer_list<const CLI::Option*> options) {
  const auto& order = app.parse_order();
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    if (std::find(options.begin(), options.end(), *it) != options.end()) return *it;
  return nullptr;
}

}  // namespace dsem::cli

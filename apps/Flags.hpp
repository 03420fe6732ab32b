#pragma once
// The flags of every `dsem` command, declared on a CLI11 app (CLI::App) by the
// helpers here: the command's own function declares its flags in one place, and
// the help is generated from them (each flag with its unit and default).
//
// A value goes through today's parsers: quantities with a unit suffix through
// parseQuantity (apps/Units.hpp), integers through parseInteger. CLI11 runs each
// flag's callback once the whole command line is parsed, flag by flag in the
// order they are declared, once for every time the flag is given: the last one
// wins, and of two bad flags the first declared is reported. Two flags that set
// the same thing (--until-load and --until-failure) are settled after the
// parse by givenLast(). A flag's checks throw UsageError with dsem's own message; CLI11's own
// errors (an unknown flag, a missing value, an extra argument) are turned into
// the same one-line form by parseFlags. main() prints it and exits with 2.
#include "apps/Commands.hpp"
#include "apps/Units.hpp"

#include <CLI/CLI.hpp>

#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

namespace dsem::cli {

// The app of `dsem <command>`: `usage` is its first help line ("usage: dsem
// demo [flags]"), `about` the paragraph under it, `footer` what follows the
// flags (files written, exit statuses). -h and --help print the help as soon
// as they are read, whatever the values of the other flags.
std::unique_ptr<CLI::App> commandApp(const std::string& command, const std::string& usage, const std::string& about,
                                     const std::string& footer = "");

// A number with a unit suffix, in SI: the help shows the SI unit after the
// flag ("--diameter m"). `set` checks the value (throwing UsageError) and stores it.
CLI::Option* quantityFlag(CLI::App& app, const std::string& name, Quantity q, const std::string& help,
                          std::function<void(double)> set);
// An integer; `label` names it in the help ("N").
CLI::Option* integerFlag(CLI::App& app, const std::string& name, const std::string& label, const std::string& help,
                         std::function<void(long)> set);
// One of a few names: `set` gets the index of the one given; any other value
// is refused with "NAME must be A or B, not 'X'" (or `message` + ", not 'X'").
CLI::Option* choiceFlag(CLI::App& app, const std::string& name, const std::vector<std::string>& choices,
                        const std::string& help, std::function<void(std::size_t)> set, const std::string& message = "");
// A word (a path, a list): `set` checks and stores it.
CLI::Option* textFlag(CLI::App& app, const std::string& name, const std::string& label, const std::string& help,
                      std::function<void(const std::string&)> set);
// A flag without a value.
CLI::Option* switchFlag(CLI::App& app, const std::string& name, const std::string& help, std::function<void()> set);

// The flags several commands share, each rule written once here:
// --threads N (in [1, 1024]; `set` gets the count), a count of steps (>= 1),
// --max-strain (in (0, 0.5]) and --until-load (> 0, newtons).
CLI::Option* threadsFlag(CLI::App& app, std::function<void(int)> set);
CLI::Option* stepCountFlag(CLI::App& app, const std::string& name, const std::string& help,
                           std::function<void(long)> set);
CLI::Option* maxStrainFlag(CLI::App& app, const std::string& help, std::function<void(double)> set);
CLI::Option* untilLoadFlag(CLI::App& app, const std::string& help, std::function<void(double)> set);
// The rules of the disc (specimens/DiscMesh.hpp) for a flag that is not
// dsem ccnbd's own (--particles of a sweep, its --betas): throw UsageError
// naming `flag`.
void checkParticlesFlag(const std::string& flag, long cells);
void checkNotchAngleFlag(const std::string& flag, double degrees);

// A refused option (specimens, engines: ParameterError, whose field is named
// as the flag) as the command line says it: "--kn must be > 0 and finite".
// Any other std::invalid_argument keeps its own words.
[[noreturn]] void throwAsUsageError(const std::invalid_argument& e);

// "must be A or B", "must be A, B or C".
std::string oneOf(const std::vector<std::string>& choices);

// Parses `args` into `app`. Returns true when -h or --help was given (the help
// is then printed on stdout, and the command should exit 0). Throws UsageError
// for bad input: "unknown flag '--x' (see <seeAlso>)" for a flag the app does
// not know, "--x needs a value", and the flags' own messages. An argument that
// is not a flag and that no positional takes is returned in `extras` when it
// is given, else refused as "unexpected argument 'x' (see <seeAlso>)".
bool parseFlags(CLI::App& app, const Args& args, const std::string& seeAlso,
                std::vector<std::string>* extras = nullptr);

// Of the given options, the one given last on the command line (nullptr when
// none was given): for pairs that set the same thing (--until-load and
// --until-failure, --vtk-every and --no-vtk), where the last one wins.
const CLI::Option* givenLast(const CLI::App& app, std::initializer_list<const CLI::Option*> options);

}  // namespace dsem::cli

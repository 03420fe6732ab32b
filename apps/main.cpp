// The dsem command line: `dsem <subcommand> [flags]`.
#include "apps/Commands.hpp"
#include "scene/HugePages.hpp"
#include "scene/Scene.hpp"

#include <cstdio>
#include <iostream>

namespace {

const char* kUsage =
    "dsem — bonded sphero-polyhedra (DSEM) for brittle fracture\n"
    "\n"
    "usage: dsem <command> [flags]\n"
    "\n"
    "commands:\n"
    "  ccnbd      build a CCNBD specimen and load it between platens to failure\n"
    "  brazilian  the same for a plain (un-notched) disc: tensile strength and Young's modulus\n"
    "  ucs        uniaxial compression of a bonded prism to failure: UCS, Young's modulus, Poisson's ratio\n"
    "  study      speed-accuracy: the methods and their knobs, each run against a careful reference\n"
    "  calibrate  map the CMOD at 2 kN over Kn x Bt at two notch angles and fit the laboratory's\n"
    "  sweep      run the CCNBD test over notch angles (and mesh seeds), with tables and pictures\n"
    "  run        run a scene file (from ccnbd -o, a checkpoint or a final.bin)\n"
    "  info       what a scene file holds: bodies, bonds, engines, step\n"
    "  convert    a scene file in another format (.xml, .xml.gz, .bin)\n"
    "  demo       drop a few hundred sphero-polyhedra into a fixed bin\n"
    "  help       this text; `dsem <command> --help` for a command's flags\n"
    "  version    print the version\n";

}  // namespace

DSEM_HUGE_PAGES_AT_START;  // scene/HugePages.hpp: starts again with huge pages requested

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string command = argv[1];
  dsem::cli::Args args(argv + 2, argv + argc);
  try {
    if (command == "ccnbd") return dsem::cli::ccnbdCommand(args);
    if (command == "brazilian") return dsem::cli::brazilianCommand(args);
    if (command == "ucs") return dsem::cli::ucsCommand(args);
    if (command == "calibrate") return dsem::cli::calibrateCommand(args);
    if (command == "study") return dsem::cli::studyCommand(args);
    if (command == "sweep") return dsem::cli::sweepCommand(args);
    if (command == "run") return dsem::cli::runCommand(args);
    if (command == "info") return dsem::cli::infoCommand(args);
    if (command == "convert") return dsem::cli::convertCommand(args);
    if (command == "demo") return dsem::cli::demoCommand(args);
    if (command == "help" || command == "--help" || command == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (command == "version" || command == "--version") {
      std::puts("dsem 0.1.0");
      return 0;
    }
    std::cerr << "dsem: unknown command '" << command << "'\n\n" << kUsage;
    return 2;
  } catch (const dsem::cli::UsageError& e) {
    std::cerr << "dsem " << command << ": " << e.what() << "\n";
    return 2;
  } catch (const dsem::StabilityError& e) {
    std::cerr << "dsem " << command << ": stopped: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "dsem " << command << ": error: " << e.what() << "\n";
    return 1;
  }
}

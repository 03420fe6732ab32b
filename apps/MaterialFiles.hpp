#pragma once
// Named material sets (materials/*.material, built into the binary) and material
// files given by path: `--material NAME|FILE` on dsem ccnbd, brazilian,
// calibrate and sweep.
//
// A material file is a short, commented list of `key = value [unit]` lines, one
// per micro-parameter; the keys are the command's own flag names (kn, kt,
// restitution, mu, bn, bt, eps-th, criterion, compression-breaks, density), so
// a file reads like the flags it stands for. `#` starts a comment. Unknown keys,
// a key given twice, a line without `=` and a value that does not parse are
// errors naming the file and line.
//
// The command applies a material by turning it into flags placed before the
// user's own, so explicit flags override the file.
#include <string>
#include <utility>
#include <vector>

namespace dsem {
struct CcnbdSceneOptions;
}

namespace dsem::cli {

// The material every command uses when --material is not given.
inline constexpr const char* kDefaultMaterial = "brisbane-tuff";

struct MaterialSet {
  std::string name;    // the name it was loaded by (a built-in name or the path given)
  std::string origin;  // "built-in" or the file's path
  std::vector<std::pair<std::string, std::string>> values;  // key (a flag name without --), value text
};

// The keys a material may set.
const std::vector<std::string>& materialKeys();

// A built-in name (see builtInMaterialNames()) or a path to a file; a path is
// tried first when it names an existing file. Throws UsageError naming what is
// wrong.
MaterialSet loadMaterial(const std::string& nameOrPath);

// Parses the text of a material file; `where` names it in error messages.
MaterialSet parseMaterial(const std::string& text, const std::string& where);

std::vector<std::string> builtInMaterialNames();

// Whether the material (a built-in name or a file) sets bond-law = rock.
bool isRockLawMaterial(const std::string& nameOrPath);

// Sets the options a material names, for programs that build the test
// without the command line (bench_ccnbd_run); values are not range-checked
// here (buildCcnbdScene checks them). Throws UsageError for a value that does
// not parse.
void applyMaterial(const MaterialSet& m, CcnbdSceneOptions& options);

// One line naming every value, for records ("kn=2.5e7N/m bt=...").
std::string materialFingerprint(const MaterialSet& m);

// The flags a material stands for: {"--kn", "2.5e7N/m", ...}.
std::vector<std::string> materialFlags(const MaterialSet& m);

// Splits `--material X` (or `--material=X`) out of args (the last one wins; an error if it has no
// value) and returns the flags of that material (or the default one) followed
// by the remaining args, with the material's name in `name` and the number of
// flag words it contributed in `materialWords`.
std::vector<std::string> expandMaterial(const std::vector<std::string>& args, std::string& name,
                                        std::size_t& materialWords);

}  // namespace dsem::cli

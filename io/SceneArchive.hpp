#pragma once
// Scene files: the whole Scene (shapes, materials, bodies, bonds with their
// state, the breaks so far, contacts with their tangential springs, the clock,
// the build inputs, the engine list with every engine's parameters and
// internal state) through Boost.Serialization, so that a run can stop and go
// on exactly.
//
// The format follows the file name:
//   .xml     readable and diffable (Boost's XML archive, 17-digit doubles that
//            read back bit-identical);
//   .xml.gz  the same XML, gzip-compressed (gzip's own CRC-32 guards it);
//   .bin     Boost's binary archive after a one-line header
//            "dsem-scene <container version> bin <payload bytes> <crc32 hex>",
//            so a truncated or flipped byte is caught before anything is read.
//            Fast; for checkpoints. Binary archives are not portable between
//            machines of different word size or byte order: exchange .xml(.gz).
//
// Reading checks, in this order: that the file exists and is not empty; that
// its content is the kind its name says; the checksum (.bin) or gzip stream;
// Boost's archive and class versions (a file from a newer dsem is refused, not
// misread); every class and engine name; then the structure of what was read
// (indices in range, finite numbers, physical parameters in range). Any
// failure is one SceneFileError whose message starts with the file name.
//
// Writing is atomic: the scene goes to a temporary file next to the target,
// which is renamed over it only once complete, so a failed write never damages
// the previous file (the last good checkpoint survives a crash mid-write).
#include <memory>
#include <stdexcept>
#include <string>

namespace dsem {

class Scene;

enum class SceneFormat { Xml, XmlGz, Binary };

// Version of the dsem scene layout (the Scene class version in the archive).
inline constexpr unsigned kSceneFileVersion = 1;

struct SceneFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// From the file name; throws SceneFileError for a name without .xml, .xml.gz or .bin.
SceneFormat sceneFormatOf(const std::string& path);
const char* sceneFormatName(SceneFormat format);

void saveScene(const Scene& scene, const std::string& path);
// Throws SceneFileError; on failure nothing of the file is kept.
std::unique_ptr<Scene> loadScene(const std::string& path);

// The same, in memory (the file's exact bytes). `name` labels error messages.
std::string sceneToBytes(const Scene& scene, SceneFormat format);
std::unique_ptr<Scene> sceneFromBytes(const std::string& bytes, SceneFormat format, const std::string& name);

// The structural checks made after reading, exposed for scenes built in code:
// throws std::invalid_argument naming the first thing that is wrong.
void checkSceneStructure(const Scene& scene);

}  // namespace dsem

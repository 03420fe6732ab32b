#include "io/CheckpointWriter.hpp"

#include "io/SceneArchive.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

#include <stdexcept>

namespace dsem {

void CheckpointWriter::checkOwnParameters(const Scene* scene) const {
  const ParameterRules rules(*this);
  if (path.empty()) rules.fail("path", "path is empty");
  if (scene && restored) rules.atLeast("last_step", lastStep_, -1, "-1: none written");
}

void CheckpointWriter::prepare(Scene& scene) {
  checkParameters(&scene);
  sceneFormatOf(path);  // throws for a name that says no known format
  for (const auto& e : scene.engines) {
    if (e.get() == this) break;
    // Writers of files only: they change nothing a step reads.
    if (e->name() != "VtkRecorder" && e->name() != "CheckpointWriter")
      throw std::invalid_argument("CheckpointWriter must come before " + e->name() +
                                  " in the engine list: a checkpoint is the state between two steps");
  }
}

void CheckpointWriter::run(Scene& scene) {
  // A resumed run starts at the step its checkpoint was written at: the same
  // state, already on disk.
  if (scene.clock.step == lastStep_) return;
  lastStep_ = scene.clock.step;
  saveScene(scene, path);
}

}  // namespace dsem

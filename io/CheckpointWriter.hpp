#pragma once
// Writes the whole scene to `path` every `period` steps, so that a run killed
// at any moment resumes from its last checkpoint (`dsem run path`) and ends
// bit-identical to a run that was never interrupted.
//
// It must see the scene between two steps: it goes first in the engine list
// (only VtkRecorders, which change nothing, may precede it; checked at
// prepare()). At step k it then saves the state that step k starts from, with
// clock.step = k, and the resumed run starts by running step k.
//
// The write is atomic (io/SceneArchive.hpp: a temporary file renamed over the
// old one), so a crash while writing leaves the previous checkpoint intact.
// The format follows the name; .bin is fast and carries a checksum.
#include "scene/Engine.hpp"

#include <string>

namespace dsem {

class CheckpointWriter : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    f("path", path)("last_step", lastStep_);
  }

  std::string name() const override { return "CheckpointWriter"; }
  void prepare(Scene& scene) override;

 protected:
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()

 public:
  void run(Scene& scene) override;

  std::string path = "checkpoint.bin";
  long lastStep() const { return lastStep_; }  // clock.step of the last checkpoint, -1 before

 private:
  long lastStep_ = -1;
};

}  // namespace dsem

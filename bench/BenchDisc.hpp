#pragma once
// The disc every benchmark builds: the CCNBD test's options under the
// paper-law material brisbane-tuff-eq2, whose figures docs/performance.md and
// the side by side with YADE report, with the given target cells.
#include "apps/MaterialFiles.hpp"
#include "specimens/CcnbdScene.hpp"

namespace dsem::bench {

inline constexpr const char* kBenchMaterial = "brisbane-tuff-eq2";

inline CcnbdSceneOptions benchDiscOptions(int cells) {
  CcnbdSceneOptions o;
  cli::applyMaterial(cli::loadMaterial(kBenchMaterial), o);
  o.specimen.mesh.targetCells = cells;
  return o;
}

}  // namespace dsem::bench

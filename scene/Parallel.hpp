#pragma once
// Below these sizes a loop runs on one thread: forking costs more than it saves.
// Results never depend on them (every parallel loop writes disjoint slots and
// reductions run in a fixed order); tests set them to 0 to force the parallel path.
namespace dsem {

struct ParallelThresholds {
  long bodies = 1024;
  long contacts = 256;
};
inline ParallelThresholds parallelThresholds;

}  // namespace dsem

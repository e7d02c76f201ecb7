// What the hybrid planner tried (for `autopath plot-plan`, as the paper's Fig. 4): recorded only when
// HybridPlannerConfig::record_trace is set, so a plan without it costs nothing extra.
#pragma once

#include <vector>

#include "common/geometry.h"

namespace autopath::planning {

struct TracedEdge {
  std::vector<Pose2> poses;
  bool in_collision = false;
  bool to_sample = false;            // an edge to or from a free-space sample (else a lattice edge)
};

struct TracedSample {
  Pose2 pose;
  bool uniform = false;
  bool retracted = false;
};

struct PlanTrace {
  std::vector<TracedEdge> edges_checked;   // every edge the searches checked for collision, in order
  std::vector<Pose2> invalid_nodes;        // nodes of edges found in collision (the sampling centres)
  std::vector<TracedSample> samples;       // every sample kept
  int samples_rejected = 0;                // drawn but in collision or illegal
};

}  // namespace autopath::planning

#ifndef MPTEB_EXPERIMENTS_PLAN_RENDER_H_
#define MPTEB_EXPERIMENTS_PLAN_RENDER_H_

#include <string>
#include <vector>

#include "edges/robot_footprint.h"
#include "planners/planner.h"

namespace mpteb {

struct RenderedBand {
  std::vector<TrajectoryPoint> points;
  std::string label;  // e.g. "class 2: cost 12.3"
  bool chosen = false;
};

// Top-down PNG of a planning scene: obstacles (dynamic ones with their
// velocity), start and goal, each band in its own colour with its label
// (the chosen one bold, drawn on top, with the footprint at every pose).  Returns false if the file could not be written.
bool RenderPlan(const PlanRequest& request, const RobotFootprint& footprint,
                const std::vector<RenderedBand>& bands,
                const std::string& path);

}  // namespace mpteb

#endif  // MPTEB_EXPERIMENTS_PLAN_RENDER_H_

#include "vertices/vertex_factory.h"

#include "glog/logging.h"
#include "vertices/vertex_human.h"
#include "vertices/vertex_pose.h"
#include "vertices/vertex_time_diff.h"

namespace mpteb {

std::unique_ptr<VertexBase> CreateVertex(const std::string& type_name) {
  if (type_name == VertexPose::kTypeName) return std::make_unique<VertexPose>();
  if (type_name == VertexTimeDiff::kTypeName) {
    return std::make_unique<VertexTimeDiff>();
  }
  if (type_name == VertexHuman::kTypeName) {
    return std::make_unique<VertexHuman>();
  }
  LOG(FATAL) << "unknown vertex type '" << type_name << "'";
  return nullptr;
}

std::vector<std::string> VertexTypeNames() {
  return {VertexPose::kTypeName, VertexTimeDiff::kTypeName,
          VertexHuman::kTypeName};
}

}  // namespace mpteb

#ifndef MPTEB_VERTICES_VERTEX_HUMAN_H_
#define MPTEB_VERTICES_VERTEX_HUMAN_H_

#include "Eigen/Core"
#include "framework/vertex.h"

namespace mpteb {

// One predicted position (x, y) in metres of one person at one time: the
// social edges compare it with the band pose at the same time.  It is data
// for the planner, not a variable, so it is fixed from construction.
class VertexHuman final : public Vertex<2> {
 public:
  static constexpr char kTypeName[] = "human";

  VertexHuman() { set_fixed(true); }
  // `time` is seconds from the start of the band; `sample` indexes the
  // predictor's sample (or mode) the position belongs to.
  VertexHuman(double x, double y, int person_id, double time, int sample = 0)
      : person_id_(person_id), time_(time), sample_(sample) {
    estimate_ = {x, y};
    set_fixed(true);
  }

  const char* TypeName() const override { return kTypeName; }

  // Reuses the vertex for another prediction (planners keep a pool of them
  // per graph instead of growing it on every rebuild).
  void Set(double x, double y, int person_id, double time, int sample = 0) {
    estimate_ = {x, y};
    person_id_ = person_id;
    time_ = time;
    sample_ = sample;
  }

  double x() const { return estimate_[0]; }
  double y() const { return estimate_[1]; }
  Eigen::Vector2d position() const { return {estimate_[0], estimate_[1]}; }
  int person_id() const { return person_id_; }
  double time() const { return time_; }
  int sample() const { return sample_; }

 private:
  int person_id_ = -1;
  double time_ = 0.0;
  int sample_ = 0;
};

}  // namespace mpteb

#endif  // MPTEB_VERTICES_VERTEX_HUMAN_H_

#ifndef MPTEB_SIM_ASSIGNMENT_H_
#define MPTEB_SIM_ASSIGNMENT_H_

#include <vector>

namespace mpteb {
namespace sim {

// Minimum-cost assignment (Hungarian algorithm, O(n^2 m)) on a rows x cols
// cost matrix stored row-major.  Entries >= `forbidden` are never assigned.
// Returns, per row, the assigned column or -1.
std::vector<int> SolveAssignment(const std::vector<double>& cost, int rows,
                                 int cols, double forbidden);

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_ASSIGNMENT_H_

#pragma once
// Peak memory of adjusting a block on one machine (issue 19: features and matching spread over
// MPI ranks, the adjustment stays on rank 0), estimated from the block's size before the solve,
// so that a block that cannot fit is refused with its numbers instead of ending in the kernel's
// out-of-memory kill hours into a cluster job.
//
// The model (bytes):
//   solver    = kPerObservation * observations + kPerPoint * points + reduced camera system
//   precision = 2 * 8 * theta^2, theta = 6 per camera + the systematic parameters (the dense
//               camera block and its factorisation, schur_covariance.h)
// The reduced camera system is dense for the dense Schur solver (2 * 8 * theta^2: matrix and
// factorisation), else about kNeighbours camera blocks of 6 x 6 per camera. The per-item
// constants were measured on the demo survey (137.6k observations, 41.6k points, 21 cameras:
// 138 MB for the adjustment stage above its inputs, peak RSS) and carry a 1.5x margin: Ceres'
// residual and parameter blocks, the cost objects, the Jacobian, the Schur eliminator's
// chunks, and the block copies the outlier loop and the variance components keep for cancel.

#include <cstdint>
#include <optional>
#include <string>

#include "core/adjust/bundle_adjuster.h"

namespace aerotri::adjust {

struct MemoryEstimate {
  double solver_bytes = 0;
  double precision_bytes = 0;  // 0 when the precision is not computed
  double total() const { return solver_bytes + precision_bytes; }
};

MemoryEstimate EstimateAdjustmentMemory(int64_t observations, int64_t points, int64_t cameras,
                                        int64_t systematic_parameters, SolverChoice solver,
                                        bool precision);

// MemAvailable of /proc/meminfo (what can be allocated without swapping); nullopt when unknown.
std::optional<double> AvailableMemoryBytes();

// Empty when the estimate fits in `available` bytes; else the message that refuses the block,
// with both numbers and what to change.
std::string MemoryRefusal(const MemoryEstimate& estimate, double available);

// "1.23 GB", below 1 GB "230 MB" (decimal units).
std::string FormatBytes(double bytes);

}  // namespace aerotri::adjust

#include "core/adjust/memory.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace aerotri::adjust {
namespace {

constexpr double kPerObservation = 1500;  // bytes (1000 measured on the demo, 1.5x margin)
constexpr double kPerPoint = 600;         // bytes
constexpr double kNeighbours = 30;        // cameras sharing points with one camera (sparse S)

double DenseBytes(double theta) {
  return 2.0 * 8.0 * theta * theta;
}

}  // namespace

MemoryEstimate EstimateAdjustmentMemory(int64_t observations, int64_t points, int64_t cameras,
                                        int64_t systematic_parameters, SolverChoice solver,
                                        bool precision) {
  const double theta = 6.0 * double(cameras) + double(systematic_parameters);
  if (solver == SolverChoice::kAuto)
    solver = cameras < 60 ? SolverChoice::kDenseSchur : SolverChoice::kSparseSchur;
  const double reduced = solver == SolverChoice::kDenseSchur
                             ? DenseBytes(theta)
                             : 2.0 * 8.0 * 36.0 * kNeighbours * double(cameras);
  MemoryEstimate e;
  e.solver_bytes = kPerObservation * double(observations) + kPerPoint * double(points) + reduced;
  e.precision_bytes = precision ? DenseBytes(theta) : 0.0;
  return e;
}

std::optional<double> AvailableMemoryBytes() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string key;
    double kb = 0;
    if (s >> key >> kb && key == "MemAvailable:") return kb * 1024.0;
  }
  return std::nullopt;
}

std::string FormatBytes(double bytes) {
  // Small blocks in MB: "0.00 GB" for a 4-image block said nothing.
  char buf[32];
  if (bytes < 1e9)
    std::snprintf(buf, sizeof buf, "%.0f MB", bytes / 1e6);
  else
    std::snprintf(buf, sizeof buf, "%.2f GB", bytes / 1e9);
  return buf;
}

std::string MemoryRefusal(const MemoryEstimate& e, double available) {
  if (e.total() <= available) return "";
  std::string m = "the adjustment needs about " + FormatBytes(e.total()) + " (solver " +
                  FormatBytes(e.solver_bytes) + ", precision " + FormatBytes(e.precision_bytes) +
                  ") and this machine has " + FormatBytes(available) + " available";
  if (e.solver_bytes <= available)
    m += ": switch the precision off (adjustment.precision.compute = false, --no-precision)";
  else
    m += ": adjust the block in parts, or on a machine with more memory";
  return m;
}

}  // namespace aerotri::adjust

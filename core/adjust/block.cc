#include "core/adjust/block.h"

#include <algorithm>

#include "core/util/error.h"

namespace aerotri::adjust {

Sensor Sensor::FromIntrinsics(std::string id, const Intrinsics& k) {
  Sensor s;
  s.id = std::move(id);
  s.intrinsics = k;
  s.params = k.ToParams();
  return s;
}

Intrinsics Sensor::Current() const {
  Intrinsics k = intrinsics;
  k.FromParams(params.data());
  return k;
}

void Camera::SetPose(const Pose& p) {
  C = p.C;
  angle_axis = p.AngleAxis();
}

void Block::Validate() const {
  auto fail = [](const std::string& what) { throw InternalError("adjust::Block: " + what); };
  for (size_t i = 0; i < cameras.size(); ++i) {
    const Camera& c = cameras[i];
    if (c.sensor < 0 || c.sensor >= int(sensors.size()))
      fail("camera '" + c.name + "' names sensor " + std::to_string(c.sensor));
    if (c.gps) {
      if (!(c.gps->sigma.minCoeff() > 0)) fail("camera '" + c.name + "' GPS sigma must be > 0");
      if (c.gps->flight < 0 || c.gps->flight >= int(gps_bias.size()))
        fail("camera '" + c.name + "' flight " + std::to_string(c.gps->flight) +
             " has no GPS bias entry");
      if (c.gps->strip >= int(gps_drift.size()) || c.gps->strip >= int(strip_t0.size()))
        fail("camera '" + c.name + "' strip " + std::to_string(c.gps->strip) +
             " has no drift entry");
    }
    if (c.ins && !(c.ins->sigma_deg.minCoeff() > 0))
      fail("camera '" + c.name + "' INS sigma must be > 0");
  }
  if (gps_bias_prior.size() != gps_bias.size()) fail("gps_bias_prior size != gps_bias size");
  for (size_t i = 0; i < observations.size(); ++i) {
    const Observation& o = observations[i];
    if (o.camera < 0 || o.camera >= int(cameras.size()) || o.point < 0 ||
        o.point >= int(points.size()))
      fail("observation " + std::to_string(i) + " has bad camera/point index");
    if (!(o.sigma_px > 0)) fail("observation " + std::to_string(i) + " sigma_px must be > 0");
  }
  for (const Point& p : points)
    if (p.kind == PointKind::kGcp && p.sigma.minCoeff() < 0)
      fail("GCP '" + p.id + "' has a negative sigma");
}

int Block::NumStrips() const {
  int n = 0;
  for (const Camera& c : cameras)
    if (c.gps) n = std::max(n, c.gps->strip + 1);
  return n;
}

std::vector<std::vector<int>> Block::ObservationsByPoint() const {
  std::vector<std::vector<int>> by(points.size());
  for (size_t i = 0; i < observations.size(); ++i) by[observations[i].point].push_back(int(i));
  return by;
}

std::optional<Eigen::Vector2d> ReprojectionResidual(const Block& block, const Observation& obs) {
  const Camera& cam = block.cameras[obs.camera];
  const auto px =
      ProjectPoint(block.sensors[cam.sensor].Current(), cam.pose(), block.points[obs.point].X);
  if (!px) return std::nullopt;
  return *px - obs.pixel;
}

}  // namespace aerotri::adjust

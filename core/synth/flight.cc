#include "core/synth/flight.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/camera/attitude.h"
#include "core/synth/noise.h"
#include "core/util/error.h"

namespace aerotri::synth {
namespace {

std::string Problem(const char* field, double value, const char* rule) {
  std::ostringstream os;
  os << field << " " << rule << " (got " << value << ")";
  return os.str();
}

std::string Format(const char* fmt, int a, int b = 0, int c = 0) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

// A smooth random deviation: two sinusoids with random periods and phases.
struct Wander {
  double a1, p1, w1, a2, p2, w2;
  Wander(Rng& rng, double amplitude) {
    a1 = amplitude * rng.Uniform(0.5, 0.9);
    a2 = amplitude * rng.Uniform(0.2, 0.5);
    w1 = 2 * M_PI / rng.Uniform(40.0, 120.0);
    w2 = 2 * M_PI / rng.Uniform(8.0, 25.0);
    p1 = rng.Uniform(0, 2 * M_PI);
    p2 = rng.Uniform(0, 2 * M_PI);
  }
  double At(double t) const { return a1 * std::sin(w1 * t + p1) + a2 * std::sin(w2 * t + p2); }
};

}  // namespace

Intrinsics SensorSpec::Scaled(double scale) const {
  const int w = std::max(2, static_cast<int>(std::lround(width * scale)));
  const int h = std::max(2, static_cast<int>(std::lround(height * scale)));
  Intrinsics k = Intrinsics::Ideal(w, h, f_px() * scale);
  k.k1 = k1;
  k.k2 = k2;
  k.k3 = k3;
  k.p1 = p1;
  k.p2 = p2;
  return k;
}

std::vector<std::string> SensorSpec::Check() const {
  std::vector<std::string> p;
  if (width < 2) p.push_back(Problem("sensor.width", width, "must be >= 2"));
  if (height < 2) p.push_back(Problem("sensor.height", height, "must be >= 2"));
  if (!(f_mm > 0)) p.push_back(Problem("sensor.f_mm", f_mm, "must be positive"));
  if (!(pixel_um > 0)) p.push_back(Problem("sensor.pixel_um", pixel_um, "must be positive"));
  return p;
}

SensorSpec LargeFormatFrameCamera() {
  return SensorSpec{};
}

SensorSpec SweepFrameCamera() {
  SensorSpec s;
  s.id = "sweep";
  s.width = 11664;
  s.height = 8750;
  s.f_mm = 300.0;
  s.pixel_um = 3.76;
  return s;
}

void ApplyTypicalDistortion(SensorSpec* s) {
  // About 60 full-resolution pixels of barrel distortion in the corners, slight decentring.
  s->k1 = -0.012;
  s->k2 = 0.004;
  s->k3 = 0.0;
  s->p1 = 2e-5;
  s->p2 = -1.5e-5;
}

std::vector<std::string> FlightPlanOptions::Check() const {
  std::vector<std::string> p;
  if (strips < 1) p.push_back(Problem("flight.strips", strips, "must be >= 1"));
  if (images_per_strip < 1)
    p.push_back(Problem("flight.images_per_strip", images_per_strip, "must be >= 1"));
  if (!(forward_overlap >= 0 && forward_overlap < 0.98))
    p.push_back(Problem("flight.forward_overlap", forward_overlap, "must be in [0, 0.98)"));
  if (!(side_overlap > -1 && side_overlap < 0.98))
    p.push_back(Problem("flight.side_overlap", side_overlap, "must be in (-1, 0.98)"));
  if (!(gsd_m > 0)) p.push_back(Problem("flight.gsd_m", gsd_m, "must be positive"));
  if (!(speed_mps > 0)) p.push_back(Problem("flight.speed_mps", speed_mps, "must be positive"));
  if (!(turn_time_s >= 0)) p.push_back(Problem("flight.turn_time_s", turn_time_s, "must be >= 0"));
  if (sweep_frames < 0) p.push_back(Problem("flight.sweep_frames", sweep_frames, "must be >= 0"));
  if (!(std::fabs(attitude_wander_deg) < 20))
    p.push_back(Problem("flight.attitude_wander_deg", attitude_wander_deg, "must be below 20"));
  return p;
}

FlightPlan PlanFlight(const FlightPlanOptions& o, const SensorSpec& sensor,
                      const Mounting& mounting, const geo::Georeference& georef,
                      const Eigen::Vector2d& centre, double mean_ground_z, uint64_t seed) {
  if (const auto p = o.Check(); !p.empty()) throw InputError("flight plan: " + p.front());
  if (const auto p = sensor.Check(); !p.empty()) throw InputError("flight plan: " + p.front());
  Rng rng(seed, 0xf11e);
  FlightPlan plan;
  const double H = o.gsd_m * sensor.f_px();
  plan.flying_height_m = H;
  const double half_fov_x = std::atan(0.5 * sensor.width / sensor.f_px());
  const double along_fp = sensor.height * o.gsd_m;  // nadir footprint along track
  double across_fp = sensor.width * o.gsd_m;
  const bool sweep = o.sweep_frames > 0;
  double step = 0.0;
  if (sweep) {
    step = o.sweep_step_deg > 0 ? o.sweep_step_deg * M_PI / 180 : 0.8 * 2 * half_fov_x;
    const double outer = 0.5 * (o.sweep_frames - 1) * step + half_fov_x;
    across_fp = 2.0 * H * std::tan(outer);
  }
  plan.base_m = (1.0 - o.forward_overlap) * along_fp;
  plan.strip_spacing_m = (1.0 - o.side_overlap) * across_fp;
  plan.block_length_m = (o.images_per_strip - 1) * plan.base_m;
  plan.block_width_m = (o.strips - 1) * plan.strip_spacing_m;

  const double z_fly = mean_ground_z + H;
  double time = o.start_time_s;

  // One line of exposures: centre offset `offset` across the block axis, direction heading.
  auto fly_line = [&](int strip, double heading_deg, const Eigen::Vector2d& line_centre, int count,
                      double base, const std::string& prefix, const std::string& group_prefix) {
    const double psi = heading_deg * M_PI / 180;
    const Eigen::Vector2d fwd(std::sin(psi), std::cos(psi)), right(std::cos(psi), -std::sin(psi));
    Wander lateral(rng, o.track_wander_m), vertical(rng, o.height_wander_m);
    Wander roll(rng, o.attitude_wander_deg), pitch(rng, o.attitude_wander_deg);
    Wander yaw(rng, 0.3 * o.crab_deg);
    const double crab = o.crab_deg * (rng.Uniform() < 0.5 ? -1.0 : 1.0) * rng.Uniform(0.5, 1.0);
    const double t_line = time;
    const int frames = sweep ? o.sweep_frames : 1;
    for (int i = 0; i < count; ++i) {
      for (int f = 0; f < frames; ++f) {
        const double along = (i - 0.5 * (count - 1)) * base +
                             (sweep ? f * o.sweep_frame_interval_s * o.speed_mps : 0.0);
        const double t = t_line + (along + 0.5 * (count - 1) * base) / o.speed_mps;
        Exposure e;
        e.strip = strip;
        e.time = t;
        const Eigen::Vector2d xy = line_centre + along * fwd + lateral.At(t) * right;
        e.pose.C = Eigen::Vector3d(xy.x(), xy.y(), z_fly + vertical.At(t));
        RollPitchHeading rph;
        rph.roll_deg = roll.At(t);
        rph.pitch_deg = pitch.At(t);
        rph.heading_deg = std::remainder(heading_deg + crab + yaw.At(t), 360.0);
        const Eigen::Matrix3d R_world_from_body =
            georef.R_enu_from_local_ned(e.pose.C) * R_ned_from_body(rph);
        if (sweep) {
          // Frames run from left to right across track.
          e.sweep_deg = (f - 0.5 * (frames - 1)) * step * 180 / M_PI;
          e.R_world_from_ins = R_world_from_body * Rx(-e.sweep_deg * M_PI / 180);
          char buf[96];
          std::snprintf(buf, sizeof buf, "%s_g%03d", group_prefix.c_str(), i + 1);
          e.group = buf;
          std::snprintf(buf, sizeof buf, "%s_g%03d_f%02d", prefix.c_str(), i + 1, f + 1);
          e.name = buf;
        } else {
          e.R_world_from_ins = R_world_from_body;
          char buf[96];
          std::snprintf(buf, sizeof buf, "%s_%03d", prefix.c_str(), i + 1);
          e.name = buf;
          e.group = group_prefix;
        }
        e.pose.R_cam_from_world = mounting.R_cam_from_ins() * e.R_world_from_ins.transpose();
        plan.exposures.push_back(e);
      }
    }
    const double length =
        (count - 1) * base + (sweep ? (frames - 1) * o.sweep_frame_interval_s * o.speed_mps : 0);
    time = t_line + length / o.speed_mps + o.turn_time_s;
  };

  const double psi0 = o.heading_deg * M_PI / 180;
  const Eigen::Vector2d right0(std::cos(psi0), -std::sin(psi0)),
      fwd0(std::sin(psi0), std::cos(psi0));
  for (int s = 0; s < o.strips; ++s) {
    const double offset = (s - 0.5 * (o.strips - 1)) * plan.strip_spacing_m;
    const double heading = o.heading_deg + (s % 2 ? 180.0 : 0.0);
    fly_line(s, heading, centre + offset * right0, o.images_per_strip, plan.base_m,
             Format("s%02d", s + 1), Format("strip%02d", s + 1));
  }
  if (o.cross_strips) {
    const int count =
        std::max(2, static_cast<int>(std::ceil(plan.block_width_m / plan.base_m)) + 1);
    for (int c = 0; c < 2; ++c) {
      const double along = (c == 0 ? 0.5 : -0.5) * plan.block_length_m;
      fly_line(o.strips + c, o.heading_deg + (c == 0 ? 90.0 : 270.0), centre + along * fwd0, count,
               plan.base_m, Format("c%02d", c + 1), Format("cross%02d", c + 1));
    }
  }
  return plan;
}

}  // namespace aerotri::synth

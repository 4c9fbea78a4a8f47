#include "core/project/truth_file.h"

#include <fstream>
#include <sstream>
#include <type_traits>

#include "core/project/json_text.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace aerotri::truth_file {
namespace {

using json_codec::In;
using json_codec::ToJson;
using ojson = nlohmann::ordered_json;

using json_codec::Absent;
using json_codec::Missing;
using json_codec::ReadFields;
using json_codec::WriteFields;

// Each type's members, once, in the order of the file.
constexpr auto kCameraFields = [](auto& c, auto&& f) {
  f("name", c.name);
  f("x", c.xyz.x());
  f("y", c.xyz.y());
  f("z", c.xyz.z());
  f("omega", c.omega_deg);
  f("phi", c.phi_deg);
  f("kappa", c.kappa_deg);
  f("time", c.time);
  f("group", c.group);
  f("strip", c.strip);
  f("flight", c.flight);
  f("sweep_deg", c.sweep_deg);
  f("antenna", c.antenna);
  f("roll", c.roll_deg);
  f("pitch", c.pitch_deg);
  f("heading", c.heading_deg);
};
constexpr auto kObservationFields = [](auto& o, auto&& f) {
  f("image", o.image);
  f("x", o.px.x());
  f("y", o.px.y());
};
// (The id, a string or an integer, comes first.)
constexpr auto kPointFields = [](auto& p, auto&& f) {
  f("type", p.type);
  f("x", p.xyz.x());
  f("y", p.xyz.y());
  f("z", p.xyz.z());
  f("observations", p.observations, Missing::kKeep);
};
constexpr auto kMountingFields = [](auto& m, auto&& f) {
  f("lever_arm_gps_ins", m.lever_arm_gps_ins);
  f("lever_arm_ins_cam", m.lever_arm_ins_cam);
  f("boresight_deg", m.boresight_deg);
  f("gps_bias", m.gps_bias);
};
constexpr auto kFlightFields = [](auto& fl, auto&& f) {
  f("flight", fl.flight);
  f("strips", fl.strips);
  f("bias_m", fl.bias_m);
};
constexpr auto kStripFields = [](auto& s, auto&& f) {
  f("strip", s.strip);
  f("group", s.group);
  f("flight", s.flight);
  f("t0", s.t0);
  f("drift_mps", s.drift_mps);
};
constexpr auto kRasterFields = [](auto& r, auto&& f) {
  f("path", r.path);
  f("vertical", r.vertical);
  f("surface", r.surface);
};
constexpr auto kSensorFields = [](auto& s, auto&& f) {
  f("id", s.id);
  f("f_px", s.f_px);
  f("cx", s.cx);
  f("cy", s.cy);
  f("k1", s.k1);
  f("k2", s.k2);
  f("k3", s.k3);
  f("p1", s.p1);
  f("p2", s.p2);
};
constexpr auto kTruthFields = [](auto& t, auto&& f) {
  f("format", t.format);
  f("version", t.version);
  f("preset", t.preset);
  f("seed", t.seed);
  f("scale", t.scale);
  f("crs", t.crs);
  f("gsd_m", t.gsd_m);
  f("flying_height_m", t.flying_height_m);
  f("cameras", t.cameras);
  f("points", t.points, Missing::kKeep);
  f("mounting", t.mounting);
  f("gps_bias_m", t.gps_bias_m);
  f("gps_drift_mps", t.gps_drift_mps);
  f("gps_t0", t.gps_t0);
  f("gps_flights", t.gps_flights, Missing::kKeep);
  f("gps_strips", t.gps_strips, Missing::kKeep);
  f("gps_error_frame", t.gps_error_frame);
  f("nav_grade", t.nav_grade);
  f("dem", t.dem);
  f("dsm", t.dsm);
  f("sensor", t.sensor);
};

}  // namespace

void to_json(ojson& j, const Camera& c) {
  WriteFields(j, c, kCameraFields);
}
void from_json(const In& in, Camera& c) {
  ReadFields(in, c, kCameraFields);
}
void to_json(ojson& j, const Observation& o) {
  WriteFields(j, o, kObservationFields);
}
void from_json(const In& in, Observation& o) {
  ReadFields(in, o, kObservationFields);
}

void to_json(ojson& j, const Point& p) {
  ojson rest;
  WriteFields(rest, p, kPointFields);
  j = {{"id", p.id}};
  j.update(rest);
}
void from_json(const In& in, Point& p) {
  const In id = in["id"];
  if (id.json().is_number_integer())
    p.id = std::to_string(id.Get<int64_t>());
  else if (id.json().is_string())
    p.id = id.Get<std::string>();
  else
    id.Fail("a string or an integer");
  p.observations.clear();
  ReadFields(in, p, kPointFields);
}

void to_json(ojson& j, const Mounting& m) {
  WriteFields(j, m, kMountingFields);
}
void from_json(const In& in, Mounting& m) {
  ReadFields(in, m, kMountingFields);
}
void to_json(ojson& j, const Flight& f) {
  WriteFields(j, f, kFlightFields);
}
void from_json(const In& in, Flight& f) {
  ReadFields(in, f, kFlightFields);
}
void to_json(ojson& j, const Strip& s) {
  WriteFields(j, s, kStripFields);
}
void from_json(const In& in, Strip& s) {
  ReadFields(in, s, kStripFields);
}
void to_json(ojson& j, const Raster& r) {
  WriteFields(j, r, kRasterFields);
}
void from_json(const In& in, Raster& r) {
  ReadFields(in, r, kRasterFields);
}
void to_json(ojson& j, const Sensor& s) {
  WriteFields(j, s, kSensorFields);
}
void from_json(const In& in, Sensor& s) {
  ReadFields(in, s, kSensorFields);
}
void to_json(ojson& j, const TruthFile& t) {
  WriteFields(j, t, kTruthFields);
}
void from_json(const In& in, TruthFile& t) {
  ReadFields(in, t, kTruthFields);
  if (!t.gps_bias_m) in.Opt("gps_bias", t.gps_bias_m);  // the earlier name
}

TruthFile ReadTruthFile(const std::filesystem::path& file) {
  const std::string f = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(Location{f, 0, ""}, "cannot open the truth file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(Location{f, 0, ""}, "cannot read the truth file");
  // Bad syntax and numbers beyond a double (1e400) name the line, column and item.
  const nlohmann::json j = json_text::ParseJsonText(text.str(), f);
  const json_codec::Source source{f, "", json_codec::NullNumber::kReject};
  return In(j, source).Get<TruthFile>();
}

std::string TruthFileText(const TruthFile& truth) {
  return ojson(truth).dump(1) + "\n";
}

void WriteTruthFile(const TruthFile& truth, const std::filesystem::path& file) {
  WriteFileAtomically(file, TruthFileText(truth));
}

}  // namespace aerotri::truth_file

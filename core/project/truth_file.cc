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

template <typename T>
ojson Value(const T& v) {
  if constexpr (std::is_base_of_v<Eigen::MatrixBase<T>, T>)
    return ToJson(v);
  else
    return ojson(v);
}
// An optional member is written only when present.
template <typename T>
void Put(ojson& j, const char* key, const std::optional<T>& v) {
  if (v) j[key] = Value(*v);
}

// "x", "y", "z" of a map position.
void PutXyz(ojson& j, const Eigen::Vector3d& xyz) {
  j["x"] = xyz.x();
  j["y"] = xyz.y();
  j["z"] = xyz.z();
}
Eigen::Vector3d GetXyz(const In& in) {
  return {in["x"].Get<double>(), in["y"].Get<double>(), in["z"].Get<double>()};
}

// The sensor's numbers, in the order of the file (both directions; S: Sensor or const Sensor).
template <typename S, typename F>
void SensorNumbers(S& s, F&& field) {
  field("f_px", s.f_px);
  field("cx", s.cx);
  field("cy", s.cy);
  field("k1", s.k1);
  field("k2", s.k2);
  field("k3", s.k3);
  field("p1", s.p1);
  field("p2", s.p2);
}

}  // namespace

void to_json(ojson& j, const Camera& c) {
  j = {{"name", c.name}};
  PutXyz(j, c.xyz);
  j["omega"] = c.omega_deg;
  j["phi"] = c.phi_deg;
  j["kappa"] = c.kappa_deg;
  Put(j, "time", c.time);
  Put(j, "group", c.group);
  Put(j, "strip", c.strip);
  Put(j, "flight", c.flight);
  Put(j, "sweep_deg", c.sweep_deg);
  Put(j, "antenna", c.antenna);
  Put(j, "roll", c.roll_deg);
  Put(j, "pitch", c.pitch_deg);
  Put(j, "heading", c.heading_deg);
}
void from_json(const In& in, Camera& c) {
  in.Get("name", c.name);
  c.xyz = GetXyz(in);
  in.Get("omega", c.omega_deg);
  in.Get("phi", c.phi_deg);
  in.Get("kappa", c.kappa_deg);
  in.Opt("time", c.time);
  in.Opt("group", c.group);
  in.Opt("strip", c.strip);
  in.Opt("flight", c.flight);
  in.Opt("sweep_deg", c.sweep_deg);
  in.Opt("antenna", c.antenna);
  in.Opt("roll", c.roll_deg);
  in.Opt("pitch", c.pitch_deg);
  in.Opt("heading", c.heading_deg);
}

void to_json(ojson& j, const Observation& o) {
  j = {{"image", o.image}, {"x", o.px.x()}, {"y", o.px.y()}};
}
void from_json(const In& in, Observation& o) {
  in.Get("image", o.image);
  o.px = {in["x"].Get<double>(), in["y"].Get<double>()};
}

void to_json(ojson& j, const Point& p) {
  j = {{"id", p.id}};
  Put(j, "type", p.type);
  PutXyz(j, p.xyz);
  j["observations"] = p.observations;
}
void from_json(const In& in, Point& p) {
  const In id = in["id"];
  if (id.json().is_number_integer())
    p.id = std::to_string(id.Get<int64_t>());
  else if (id.json().is_string())
    p.id = id.Get<std::string>();
  else
    id.Fail("a string or an integer");
  in.Opt("type", p.type);
  p.xyz = GetXyz(in);
  p.observations.clear();
  in.GetIfPresent("observations", p.observations);
}

void to_json(ojson& j, const Mounting& m) {
  j = ojson::object();
  Put(j, "lever_arm_gps_ins", m.lever_arm_gps_ins);
  Put(j, "lever_arm_ins_cam", m.lever_arm_ins_cam);
  Put(j, "boresight_deg", m.boresight_deg);
  Put(j, "gps_bias", m.gps_bias);
}
void from_json(const In& in, Mounting& m) {
  if (!in.json().is_object()) in.Fail("an object");
  in.Opt("lever_arm_gps_ins", m.lever_arm_gps_ins);
  in.Opt("lever_arm_ins_cam", m.lever_arm_ins_cam);
  in.Opt("boresight_deg", m.boresight_deg);
  in.Opt("gps_bias", m.gps_bias);
}

void to_json(ojson& j, const Flight& f) {
  j = {{"flight", f.flight}, {"strips", f.strips}, {"bias_m", ToJson(f.bias_m)}};
}
void from_json(const In& in, Flight& f) {
  in.Get("flight", f.flight);
  in.Get("strips", f.strips);
  in.Get("bias_m", f.bias_m);
}

void to_json(ojson& j, const Strip& s) {
  j = {{"strip", s.strip},
       {"group", s.group},
       {"flight", s.flight},
       {"t0", s.t0},
       {"drift_mps", ToJson(s.drift_mps)}};
}
void from_json(const In& in, Strip& s) {
  in.Get("strip", s.strip);
  in.Get("group", s.group);
  in.Get("flight", s.flight);
  in.Get("t0", s.t0);
  in.Get("drift_mps", s.drift_mps);
}

void to_json(ojson& j, const Raster& r) {
  j = {{"path", r.path}, {"vertical", r.vertical}};
  Put(j, "surface", r.surface);
}
void from_json(const In& in, Raster& r) {
  in.Get("path", r.path);
  in.Get("vertical", r.vertical);
  in.Opt("surface", r.surface);
}

void to_json(ojson& j, const Sensor& s) {
  j = ojson::object();
  Put(j, "id", s.id);
  SensorNumbers(s, [&](const char* key, double v) { j[key] = v; });
}
void from_json(const In& in, Sensor& s) {
  in.Opt("id", s.id);
  SensorNumbers(s, [&](const char* key, double& v) { in.Get(key, v); });
}

void to_json(ojson& j, const TruthFile& t) {
  j = ojson::object();
  Put(j, "format", t.format);
  Put(j, "version", t.version);
  Put(j, "preset", t.preset);
  Put(j, "seed", t.seed);
  Put(j, "scale", t.scale);
  Put(j, "crs", t.crs);
  Put(j, "gsd_m", t.gsd_m);
  Put(j, "flying_height_m", t.flying_height_m);
  j["cameras"] = t.cameras;
  j["points"] = t.points;
  Put(j, "mounting", t.mounting);
  Put(j, "gps_bias_m", t.gps_bias_m);
  Put(j, "gps_drift_mps", t.gps_drift_mps);
  Put(j, "gps_t0", t.gps_t0);
  if (!t.gps_flights.empty()) j["gps_flights"] = t.gps_flights;
  if (!t.gps_strips.empty()) j["gps_strips"] = t.gps_strips;
  Put(j, "gps_error_frame", t.gps_error_frame);
  Put(j, "nav_grade", t.nav_grade);
  Put(j, "dem", t.dem);
  Put(j, "dsm", t.dsm);
  Put(j, "sensor", t.sensor);
}
void from_json(const In& in, TruthFile& t) {
  in.Opt("format", t.format);
  in.Opt("version", t.version);
  in.Opt("preset", t.preset);
  in.Opt("seed", t.seed);
  in.Opt("scale", t.scale);
  in.Opt("crs", t.crs);
  in.Opt("gsd_m", t.gsd_m);
  in.Opt("flying_height_m", t.flying_height_m);
  in.Get("cameras", t.cameras);
  in.GetIfPresent("points", t.points);
  in.Opt("mounting", t.mounting);
  in.Opt("gps_bias_m", t.gps_bias_m);
  if (!t.gps_bias_m) in.Opt("gps_bias", t.gps_bias_m);  // the earlier name
  in.Opt("gps_drift_mps", t.gps_drift_mps);
  in.Opt("gps_t0", t.gps_t0);
  in.GetIfPresent("gps_flights", t.gps_flights);
  in.GetIfPresent("gps_strips", t.gps_strips);
  in.Opt("gps_error_frame", t.gps_error_frame);
  in.Opt("nav_grade", t.nav_grade);
  in.Opt("dem", t.dem);
  in.Opt("dsm", t.dsm);
  in.Opt("sensor", t.sensor);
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
  const In root(j, source);
  if (!j.is_object()) root.Fail("an object");
  return root.Get<TruthFile>();
}

std::string TruthFileText(const TruthFile& truth) {
  return ojson(truth).dump(1) + "\n";
}

void WriteTruthFile(const TruthFile& truth, const std::filesystem::path& file) {
  WriteFileAtomically(file, TruthFileText(truth));
}

}  // namespace aerotri::truth_file

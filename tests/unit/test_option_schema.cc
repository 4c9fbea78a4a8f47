// The one option schema (core/project/option_schema.h, issue 16 item 1): every key of every
// settings section round-trips through JSON, every member of every options struct has a schema
// entry (or is declared internal), an unknown key in any section is an error naming the key
// path, and docs/settings.md is the generated reference.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "core/matching/stage.h"
#include "core/pipeline/matching_inputs.h"
#include "core/pipeline/project_selection.h"
#include "core/pipeline/settings.h"
#include "core/project/option_schema.h"
#include "core/util/error.h"

namespace aerotri {
namespace {

using json = nlohmann::json;
using schema::Kind;

// ---- MemberCount on structs whose answer is known.
struct Three {
  int a = 0;
  double b = 1;
  std::string c;
};
struct WithEigen {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> o;
  bool flag = false;
  Three nested;
  std::vector<std::string> Check() const { return {}; }
};
static_assert(schema::MemberCount<Three>() == 3);
static_assert(schema::MemberCount<WithEigen>() == 4);

// For every struct the schema reaches: the members it names (fields + internal) must be all
// members of the struct. Adding a member to an options struct without a schema entry fails here.
template <typename S>
void ExpectEveryMemberCovered(const schema::Schema<S>& s) {
  std::map<std::type_index, std::set<size_t>> offsets;
  std::map<std::type_index, schema::MemberLink> any;
  for (const schema::MemberLink& l : s.Coverage()) {
    offsets[l.type].insert(l.offset);
    any.emplace(l.type, l);
  }
  for (const auto& [type, seen] : offsets)
    EXPECT_EQ(seen.size(), any.at(type).members)
        << any.at(type).type_name << ": " << any.at(type).members << " members, the schema names "
        << seen.size() << " (add the new member to the schema, or declare it Internal)";
}

TEST(OptionSchema, EveryMemberOfEveryOptionsStructHasAnEntry) {
  ExpectEveryMemberCovered(pipeline::RunSchema());
  ExpectEveryMemberCovered(matching::SiftSchema());
  ExpectEveryMemberCovered(matching::MatchingSchema());
  ExpectEveryMemberCovered(pipeline::ProjectSelectionSchema());
  // The structs reached: the test means nothing if a schema reached none of them.
  std::set<std::string> names;
  for (const auto& l : pipeline::RunSchema().Coverage()) names.insert(l.type_name);
  for (const char* n : {"RunOptions", "BlockOptions", "TriangulationStageOptions", "TrackOptions",
                        "TriangulationOptions", "AdjustmentStageOptions", "AdjustOptions",
                        "TermOptions", "LossOptions", "OutlierOptions", "PrecisionOptions",
                        "VarianceComponentOptions", "TruthCorrespondenceOptions"})
    EXPECT_TRUE(names.count(n)) << n;
}

TEST(OptionSchema, AMissingEntryIsDetected) {
  // A schema of Three that forgets member c: the coverage names 2 of its 3 members.
  schema::Schema<Three> s;
  s.Add(schema::Value("a", &Three::a, "a", "Three"));
  s.Add(schema::Value("b", &Three::b, "b", "Three"));
  std::set<size_t> seen;
  for (const auto& l : s.Coverage()) seen.insert(l.offset);
  EXPECT_EQ(seen.size(), 2u);
  EXPECT_EQ(s.Coverage().front().members, 3u);
}

// A value of f different from `current`, valid for the field (in range, a known name).
json OtherValue(const schema::FieldInfo& f, const json& current) {
  auto clamp = [&f](double x) { return std::min(f.max, std::max(f.min, x)); };
  switch (f.kind) {
    case Kind::kBool:
      return !current.get<bool>();
    case Kind::kInteger: {
      const int64_t x = current.get<int64_t>();
      return double(x + 1) <= f.max ? x + 1 : x - 1;
    }
    case Kind::kNumber: {
      const double x = current.get<double>();
      double y = clamp(x * 1.5 + 0.25);
      if (y == x) y = clamp(x * 0.5);
      return y;
    }
    case Kind::kString:
      return f.key.find("distortion_terms") != std::string::npos ? "k1,k2" : current.dump() + "x";
    case Kind::kChoice:
      for (const std::string& c : f.choices)
        if (c != current.get<std::string>()) return c;
      return current;
    case Kind::kVector3:
      return json::array({current[0].get<double>() * 2 + 0.1, current[1].get<double>() * 2 + 0.2,
                          current[2].get<double>() * 2 + 0.3});
    case Kind::kOptionalVector3:
      return current.is_null() ? json::array({0.1, 0.2, 0.3}) : json(nullptr);
  }
  return current;
}

// Sets one key to another value through JSON (as a settings file would), reads, writes, and
// expects exactly that key changed.
template <typename S, typename ReadFn, typename WriteFn>
void ExpectEveryKeyRoundTrips(const schema::Schema<S>& s, ReadFn read, WriteFn write) {
  const json defaults = json::parse(write(S{}).dump()).flatten();
  size_t tried = 0;
  for (const schema::Field<S>& f : s.fields) {
    const json value = OtherValue(f, f.get(S{}));
    ASSERT_NE(value, f.get(S{})) << f.key;
    std::string pointer = "/" + f.key;
    for (char& c : pointer)
      if (c == '.') c = '/';
    json in = json::object();
    in[json::json_pointer(pointer)] = value;
    S back;
    try {
      back = read(in);
    } catch (const InputError& e) {
      ADD_FAILURE() << f.key << " = " << value.dump() << ": " << e.what();
      continue;
    }
    const json out = json::parse(write(back).dump()).flatten();
    for (auto it = defaults.begin(); it != defaults.end(); ++it) {
      const bool mine = it.key() == pointer || it.key().rfind(pointer + "/", 0) == 0;
      if (!mine) {
        EXPECT_EQ(out.value(it.key(), json()), *it) << f.key << " changed " << it.key();
      }
    }
    EXPECT_EQ(json::parse(write(back).dump())[json::json_pointer(pointer)], value) << f.key;
    ++tried;
  }
  EXPECT_EQ(tried, s.fields.size());
}

TEST(OptionSchema, EveryRunKeyRoundTripsThroughJson) {
  ExpectEveryKeyRoundTrips(
      pipeline::RunSchema(), [](const json& j) { return pipeline::RunOptionsFromJson(j); },
      [](const pipeline::RunOptions& o) { return pipeline::RunOptionsToJson(o); });
}

TEST(OptionSchema, EveryRunFlagSetsItsKey) {
  const auto& fields = pipeline::RunSchema().fields;
  size_t flags = 0;
  for (const auto& f : fields) {
    if (f.flag.empty()) continue;
    ++flags;
    const pipeline::RunOptions defaults;
    std::map<std::string, std::string> values;
    std::set<std::string> switches;
    json expected;
    if (f.kind == Kind::kBool) {
      switches.insert(f.flag);
      expected = f.flag_value;
      EXPECT_NE(expected, f.get(defaults)) << "--" << f.flag << " sets the default";
    } else {
      expected = OtherValue(f, f.get(defaults));
      values[f.flag] = expected.is_string() ? expected.get<std::string>() : expected.dump();
    }
    pipeline::RunOptions o;
    pipeline::ApplyRunFlags(values, switches, &o);
    EXPECT_EQ(f.get(o), expected) << "--" << f.flag;
    // Only that key changed (and the tie sigma with --correspondences-from-truth).
    const json a = json::parse(pipeline::RunOptionsToJson(o).dump()).flatten();
    const json d = json::parse(pipeline::RunOptionsToJson(defaults).dump()).flatten();
    size_t changed = 0;
    for (auto it = d.begin(); it != d.end(); ++it) changed += a.value(it.key(), json()) != *it;
    EXPECT_EQ(changed, f.flag == "correspondences-from-truth" ? 2u : 1u) << "--" << f.flag;
  }
  // The flags `run` had before the schema, all still there.
  std::set<std::string> names;
  for (const auto& n : pipeline::RunValueFlags()) names.insert(n);
  for (const auto& n : pipeline::RunSwitches()) names.insert(n);
  for (const char* n :
       {"matcher", "scene", "rounds", "tau-px", "tau-m", "loss", "truth-noise-px",
        "truth-points-per-image", "truth-outliers", "seed", "correspondences-from-truth",
        "scene-term", "no-precision", "stored-matches"})
    EXPECT_TRUE(names.count(n)) << n;
  EXPECT_EQ(flags, names.size());
}

TEST(OptionSchema, ABadFlagValueNamesTheFlag) {
  pipeline::RunOptions o;
  for (const auto& [flag, text, what] :
       {std::tuple<std::string, std::string, std::string>{"rounds", "1.5", "must be an integer"},
        {"scene", "mesh", "must be one of auto, plane, dem"},
        {"loss", "hubr", "must be one of squared, huber"},
        {"truth-outliers", "1", "must be in [0, 0.99]"},
        {"matcher", "sift", "must be one of auto, flann-kdtree, flann-kmeans, flann-auto"}}) {
    try {
      pipeline::ApplyRunFlags({{flag, text}}, {}, &o);
      ADD_FAILURE() << flag;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--" + flag + " " + what), std::string::npos)
          << e.what();
    }
  }
}

TEST(OptionSchema, TruthCorrespondencesTieSigmaIsTheNoiseWithAFloor) {
  pipeline::RunOptions o;
  o.truth_correspondences.noise_px = 0.3;
  pipeline::UseTruthCorrespondences(&o);
  EXPECT_TRUE(o.correspondences_from_truth);
  EXPECT_DOUBLE_EQ(o.triangulation.tie_sigma_px, 0.3);
  o.truth_correspondences.noise_px = 0.0;  // noise-free: the floor keeps the weights finite
  pipeline::UseTruthCorrespondences(&o);
  EXPECT_DOUBLE_EQ(o.triangulation.tie_sigma_px, 0.05);
  // Through the flags, as `run` applies them: the noise flag first, whatever the order given.
  pipeline::RunOptions f;
  pipeline::ApplyRunFlags({{"truth-noise-px", "0.7"}}, {"correspondences-from-truth"}, &f);
  EXPECT_DOUBLE_EQ(f.triangulation.tie_sigma_px, 0.7);
}

// The sections of the earlier stages, through a project's settings.
template <typename S, typename FromProject>
void ExpectSectionRoundTrips(const char* section, const schema::Schema<S>& s, FromProject from) {
  ExpectEveryKeyRoundTrips(
      s,
      [&](const json& j) {
        Project p;
        p.file = "/data/p/project.json";
        p.settings = json::object({{section, j}});
        return from(p);
      },
      [&s](const S& o) { return schema::Write(s, o); });
}

TEST(OptionSchema, EveryEarlierStageKeyRoundTripsThroughAProject) {
  ExpectSectionRoundTrips("features", matching::SiftSchema(), pipeline::SiftOptionsFromProject);
  ExpectSectionRoundTrips("matching", matching::MatchingSchema(),
                          pipeline::MatchingOptionsFromProject);
  ExpectSectionRoundTrips("selection", pipeline::ProjectSelectionSchema(),
                          pipeline::ProjectSelectionOptions::FromProject);
}

// The object paths of a schema ("" = the section, "terms", "terms.gps", ...).
template <typename S>
std::set<std::string> ObjectPaths(const schema::Schema<S>& s) {
  std::set<std::string> out = {""};
  for (const auto& f : s.fields)
    for (size_t dot = f.key.find('.'); dot != std::string::npos; dot = f.key.find('.', dot + 1))
      out.insert(f.key.substr(0, dot));
  return out;
}

std::string ProjectError(const json& settings) {
  Project p;
  p.file = "/data/p/project.json";
  p.settings = settings;
  try {
    (void)pipeline::RunOptionsFromProject(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(OptionSchema, AnUnknownKeyInAnySectionOfAProjectIsAnErrorNamingItsPath) {
  std::vector<std::string> objects;
  for (const auto& o : ObjectPaths(pipeline::RunSchema()))
    if (!o.empty()) objects.push_back(o);
  for (const auto& o : ObjectPaths(matching::SiftSchema())) objects.push_back("features" + o);
  for (const auto& o : ObjectPaths(matching::MatchingSchema())) objects.push_back("matching" + o);
  for (const auto& o : ObjectPaths(pipeline::ProjectSelectionSchema()))
    objects.push_back("selection" + o);
  EXPECT_GT(objects.size(), 15u);
  for (const std::string& object : objects) {
    std::string pointer = "/" + object + "/no_such_key";
    for (char& c : pointer)
      if (c == '.') c = '/';
    json settings = json::object();
    settings[json::json_pointer(pointer)] = 1;
    const std::string err = ProjectError(settings);
    EXPECT_NE(err.find("/data/p/project.json"), std::string::npos) << err;
    EXPECT_NE(err.find("settings." + object + ".no_such_key"), std::string::npos) << err;
    EXPECT_NE(err.find("unknown key"), std::string::npos) << err;
  }
  // A near miss names the key it probably meant.
  EXPECT_NE(ProjectError(json::parse(R"({"matching":{"max_ratoi":0.5}})"))
                .find("settings.matching.max_ratoi: unknown key (did you mean 'max_ratio'?)"),
            std::string::npos);
  EXPECT_NE(ProjectError(json::parse(R"({"adjustment":{"outliers":{"round":2}}})"))
                .find("(did you mean 'rounds'?)"),
            std::string::npos);
  // An unknown section too.
  const std::string err = ProjectError(json::parse(R"({"adjustmnet": {}})"));
  EXPECT_NE(err.find("settings.adjustmnet"), std::string::npos) << err;
  EXPECT_EQ(ProjectError(json::object()), "(no error)");
}

TEST(OptionSchema, WrongTypesAndRangesNameTheKeyInTheEarlierSections) {
  EXPECT_NE(ProjectError(json::parse(R"({"features":{"max_features":1.5}})"))
                .find("settings.features.max_features: must be an integer"),
            std::string::npos);
  EXPECT_NE(ProjectError(json::parse(R"({"matching":{"max_ratio":"x"}})"))
                .find("settings.matching.max_ratio: must be a finite number"),
            std::string::npos);
  EXPECT_NE(ProjectError(json::parse(R"({"selection":{"connect_components":1}})"))
                .find("settings.selection.connect_components: must be true or false"),
            std::string::npos);
}

TEST(OptionSchema, DocsSettingsMdIsTheGeneratedReference) {
  std::ifstream in(std::string(AEROTRI_SOURCE_DIR) + "/docs/settings.md", std::ios::binary);
  ASSERT_TRUE(in) << "docs/settings.md missing: aerotri-cli settings > docs/settings.md";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), pipeline::SettingsReference())
      << "docs/settings.md is stale: aerotri-cli settings > docs/settings.md";
  // Every key of every section is in it.
  for (const auto& f : pipeline::RunSchema().fields)
    EXPECT_NE(text.str().find("`" + f.key.substr(f.key.find('.') + 1) + "`"), std::string::npos)
        << f.key;
}

}  // namespace
}  // namespace aerotri

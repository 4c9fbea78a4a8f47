#pragma once
// Option schema: each options struct is described ONCE, as a list of fields (JSON key, member,
// kind, unit, range or choice table, a one-line doc, optionally a CLI flag). From that one list
// come the JSON writer and the strict reader (settings.h, matching/stage.cc,
// selection/project_selection.cc), the range checks, the `run` flags (app/cli/cmd_run.cc), the
// GUI run form (app/gui/run_panel.cc) and the settings reference (`aerotri-cli settings`,
// docs/settings.md). Defaults are those of a default-constructed struct.
//
//   Schema<LossOptions> s;
//   s.Add(Choice("type", &LossOptions::type, kLossTable, "robust loss"));
//   s.Add(Value("scale", &LossOptions::scale, "loss scale").Unit("sigma").Range(0, 1e6));
//   Schema<TermOptions> t;
//   t.Nest("loss", &TermOptions::loss, s);  // keys "loss.type", "loss.scale"
//
// Keys are '.'-separated paths inside the section: "terms.gps.loss.type" lives in
// {"terms": {"gps": {"loss": {"type": ...}}}}. A prefix "" nests a struct's fields into the
// parent's object (the JSON layout need not follow the C++ nesting).
//
// Completeness: every member of every struct the schema reaches is either a field or declared
// Internal (not a setting, with the reason at the call site). Coverage() lists what the schema
// reaches, and MemberCount<T>() counts an aggregate's members at compile time, so a test fails
// when a member is added without a schema entry (tests/unit/test_option_schema.cc).
//
// Reading: absent or null keeps the value (null clears an optional vector); an unknown key, a
// wrong type, a value out of range or an unknown choice throws InputError naming the file and
// the key path, e.g. "project.json: settings.matching.max_ratoi: unknown key".

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <typeindex>
#include <utility>
#include <vector>

#include "core/util/error.h"

namespace aerotri::schema {

enum class Kind {
  kBool,
  kInteger,
  kNumber,
  kString,
  kChoice,          // a string from a table of names
  kVector3,         // [x, y, z]
  kOptionalVector3  // [x, y, z] or null
};

inline const char* KindName(Kind k) {
  switch (k) {
    case Kind::kBool:
      return "bool";
    case Kind::kInteger:
      return "integer";
    case Kind::kNumber:
      return "number";
    case Kind::kString:
      return "string";
    case Kind::kChoice:
      return "choice";
    case Kind::kVector3:
      return "[x, y, z]";
    case Kind::kOptionalVector3:
      return "[x, y, z] or null";
  }
  return "?";
}

// ---- member counting (aggregates only: no constructors, no bases, no private members)
namespace detail {
// Eigen's converting constructor template cannot be probed with a convert-to-anything argument
// (its body is instantiated, ambiguously), so Eigen members get a probe of their own.
template <typename T>
struct IsEigen : std::is_base_of<Eigen::EigenBase<T>, T> {};
template <typename T>
struct IsEigen<std::optional<T>> : IsEigen<T> {};
struct AnyArg {
  template <typename T>
  requires(!IsEigen<std::remove_cvref_t<T>>::value) operator T()
      const;  // never defined: only used in unevaluated contexts
};
struct AnyEigen {
  template <typename T>
  requires(IsEigen<std::remove_cvref_t<T>>::value) operator T() const;
};
template <typename S, typename... A>
constexpr size_t CountMembers() {
  if constexpr (requires { S{A{}..., AnyArg{}}; })
    return CountMembers<S, A..., AnyArg>();
  else if constexpr (requires { S{A{}..., AnyEigen{}}; })
    return CountMembers<S, A..., AnyEigen>();
  else
    return sizeof...(A);
}
}  // namespace detail

// The number of members of aggregate S (brace-initialisable from that many arguments).
template <typename S>
constexpr size_t MemberCount() {
  static_assert(std::is_aggregate_v<S>, "MemberCount needs an aggregate");
  return detail::CountMembers<S>();
}

// One member of a struct reached by the schema.
struct MemberLink {
  std::type_index type;
  std::string type_name;  // for messages: the struct as the schema names it
  size_t offset = 0;      // byte offset of the member in the struct
  size_t members = 0;     // MemberCount of the struct
};

template <typename S, typename M>
MemberLink LinkOf(M S::*m, const char* type_name) {
  static const S probe{};
  const auto* base = reinterpret_cast<const char*>(&probe);
  const auto* member = reinterpret_cast<const char*>(&(probe.*m));
  return {std::type_index(typeid(S)), type_name, size_t(member - base), MemberCount<S>()};
}

// What docs, flags and the GUI need of a field (no struct type).
struct FieldInfo {
  std::string key;  // '.'-separated path inside the section
  Kind kind = Kind::kNumber;
  std::string doc, unit;
  double min = -std::numeric_limits<double>::infinity();  // numbers, integers, vector parts
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  // kChoice: the names, in table order
  // The `run` flag ("" = none). A bool's flag is a switch that sets flag_value.
  std::string flag;
  bool flag_value = true;
  std::string flag_doc;  // the flag's own line in the usage ("" = the doc)
  // Integers: what the member's type holds (the range above is the valid one).
  double type_min = -std::numeric_limits<double>::infinity();
  double type_max = std::numeric_limits<double>::infinity();

  bool HasRange() const { return std::isfinite(min) || std::isfinite(max); }
};

template <typename S>
struct Field : FieldInfo {
  std::function<nlohmann::json(const S&)> get;
  std::function<void(S&, const nlohmann::json&)> set;  // the value passed Validate
  std::vector<MemberLink> members;                     // from S down to the member

  Field& Unit(std::string u) {
    unit = std::move(u);
    return *this;
  }
  Field& Range(double lo, double hi) {
    min = lo;
    max = hi;
    return *this;
  }
  Field& Flag(std::string name, std::string text = {}) {
    flag = std::move(name);
    flag_doc = std::move(text);
    return *this;
  }
  // A switch: `--name` sets the bool to `value`.
  Field& Switch(std::string name, bool value, std::string text = {}) {
    flag = std::move(name);
    flag_value = value;
    flag_doc = std::move(text);
    return *this;
  }
};

// A consistency check over the whole struct, reported at `path` (e.g. "block").
template <typename S>
struct CheckEntry {
  std::string path;
  std::function<std::vector<std::string>(const S&)> check;
};

template <typename S>
struct Schema {
  std::vector<Field<S>> fields;
  std::vector<MemberLink> internal;  // members that are not settings
  std::vector<CheckEntry<S>> checks;

  Schema& Add(Field<S> f) {
    fields.push_back(std::move(f));
    return *this;
  }
  // A member that is not a setting (say why at the call site).
  template <typename M>
  Schema& Internal(M S::*m, const char* type_name) {
    internal.push_back(LinkOf(m, type_name));
    return *this;
  }
  // The struct's own Check(), reported at `path` ("" = the section).
  Schema& Check(std::string path, std::function<std::vector<std::string>(const S&)> fn) {
    checks.push_back({std::move(path), std::move(fn)});
    return *this;
  }
  // The fields of `sub` under `prefix` ("" = in this object), reached through member m.
  template <typename T>
  Schema& Nest(const std::string& prefix, T S::*m, const Schema<T>& sub, const char* type_name) {
    const MemberLink link = LinkOf(m, type_name);
    auto join = [&prefix](const std::string& key) {
      if (prefix.empty()) return key;
      return key.empty() ? prefix : prefix + "." + key;
    };
    for (const Field<T>& f : sub.fields) {
      Field<S> g;
      static_cast<FieldInfo&>(g) = f;
      g.key = join(f.key);
      g.get = [m, get = f.get](const S& s) { return get(s.*m); };
      g.set = [m, set = f.set](S& s, const nlohmann::json& v) { set(s.*m, v); };
      g.members = {link};
      g.members.insert(g.members.end(), f.members.begin(), f.members.end());
      fields.push_back(std::move(g));
    }
    internal.insert(internal.end(), sub.internal.begin(), sub.internal.end());
    internal.push_back(link);  // the member itself is reached (also when sub has no field)
    for (const CheckEntry<T>& c : sub.checks)
      checks.push_back({join(c.path), [m, fn = c.check](const S& s) { return fn(s.*m); }});
    return *this;
  }
  const Field<S>* Find(const std::string& key) const {
    for (const Field<S>& f : fields)
      if (f.key == key) return &f;
    return nullptr;
  }
  // Every member the schema reaches (fields and internal ones).
  std::vector<MemberLink> Coverage() const {
    std::vector<MemberLink> out = internal;
    for (const Field<S>& f : fields) out.insert(out.end(), f.members.begin(), f.members.end());
    return out;
  }
};

// ---- field builders

template <typename M>
constexpr Kind KindOf() {
  if constexpr (std::is_same_v<M, bool>)
    return Kind::kBool;
  else if constexpr (std::is_integral_v<M>)
    return Kind::kInteger;
  else if constexpr (std::is_floating_point_v<M>)
    return Kind::kNumber;
  else if constexpr (std::is_same_v<M, std::string>)
    return Kind::kString;
  else if constexpr (std::is_same_v<M, Eigen::Vector3d>)
    return Kind::kVector3;
  else if constexpr (std::is_same_v<M, std::optional<Eigen::Vector3d>>)
    return Kind::kOptionalVector3;
  else
    static_assert(sizeof(M) == 0, "no schema kind for this member type");
}

inline nlohmann::json VectorJson(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}
inline Eigen::Vector3d VectorOf(const nlohmann::json& v) {
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

// A bool, integer, number, string or (optional) vector member.
template <typename S, typename M>
Field<S> Value(std::string key, M S::*m, std::string doc, const char* type_name) {
  Field<S> f;
  f.key = std::move(key);
  f.kind = KindOf<M>();
  f.doc = std::move(doc);
  if constexpr (std::is_integral_v<M> && !std::is_same_v<M, bool>) {
    f.type_min = double(std::numeric_limits<M>::lowest());
    f.type_max = double(std::numeric_limits<M>::max());
  }
  f.get = [m](const S& s) -> nlohmann::json {
    if constexpr (std::is_same_v<M, Eigen::Vector3d>)
      return VectorJson(s.*m);
    else if constexpr (std::is_same_v<M, std::optional<Eigen::Vector3d>>)
      return s.*m ? VectorJson(*(s.*m)) : nlohmann::json(nullptr);
    else
      return s.*m;
  };
  f.set = [m](S& s, const nlohmann::json& v) {
    if constexpr (std::is_same_v<M, Eigen::Vector3d>) {
      s.*m = VectorOf(v);
    } else if constexpr (std::is_same_v<M, std::optional<Eigen::Vector3d>>) {
      if (v.is_null())
        (s.*m).reset();
      else
        s.*m = VectorOf(v);
    } else {
      s.*m = v.get<M>();
    }
  };
  f.members = {LinkOf(m, type_name)};
  return f;
}

// A member that is one of a table of named values (enum class, optional<enum>, string).
template <typename S, typename M>
Field<S> Choice(std::string key, M S::*m, std::vector<std::pair<std::string, M>> table,
                std::string doc, const char* type_name) {
  Field<S> f;
  f.key = std::move(key);
  f.kind = Kind::kChoice;
  f.doc = std::move(doc);
  for (const auto& [name, value] : table) f.choices.push_back(name);
  f.get = [m, table](const S& s) -> nlohmann::json {
    for (const auto& [name, value] : table)
      if (value == s.*m) return name;
    throw InternalError("schema: a value without a name in the table of '" + table[0].first +
                        "'...");
  };
  f.set = [m, table](S& s, const nlohmann::json& v) {
    for (const auto& [name, value] : table)
      if (name == v.get<std::string>()) s.*m = value;
  };
  f.members = {LinkOf(m, type_name)};
  return f;
}

// A member stored under another kind (e.g. an enum written as a bool).
template <typename S, typename M>
Field<S> Mapped(std::string key, M S::*m, Kind kind, std::function<nlohmann::json(const M&)> get,
                std::function<void(M&, const nlohmann::json&)> set, std::string doc,
                const char* type_name) {
  Field<S> f;
  f.key = std::move(key);
  f.kind = kind;
  f.doc = std::move(doc);
  f.get = [m, get](const S& s) { return get(s.*m); };
  f.set = [m, set](S& s, const nlohmann::json& v) { set(s.*m, v); };
  f.members = {LinkOf(m, type_name)};
  return f;
}

// ---- validation, reading, writing

inline std::string RangeText(double lo, double hi) {
  std::ostringstream s;
  s << "[" << lo << ", " << hi << "]";
  return s.str();
}

// "" when v is a valid value of f, else what is wrong ("must be an integer (got 1.5)").
inline std::string Problem(const FieldInfo& f, const nlohmann::json& v) {
  const std::string got = " (got " + v.dump() + ")";
  auto in_range = [&f](double x) { return x >= f.min && x <= f.max; };
  auto range = [&f, &got](double) { return "must be in " + RangeText(f.min, f.max) + got; };
  switch (f.kind) {
    case Kind::kBool:
      return v.is_boolean() ? "" : "must be true or false" + got;
    case Kind::kInteger:
      if (!v.is_number_integer()) return "must be an integer" + got;
      if (const double x =
              v.is_number_unsigned() ? double(v.get<uint64_t>()) : double(v.get<int64_t>());
          x < f.type_min || x > f.type_max)
        return "is out of range" + got;
      else
        return in_range(x) ? "" : range(0);
    case Kind::kNumber:
      if (!v.is_number() || !std::isfinite(v.get<double>())) return "must be a finite number" + got;
      return in_range(v.get<double>()) ? "" : range(0);
    case Kind::kString:
      return v.is_string() ? "" : "must be a string" + got;
    case Kind::kChoice: {
      if (v.is_string())
        for (const std::string& c : f.choices)
          if (c == v.get<std::string>()) return "";
      std::string names;
      for (const std::string& c : f.choices) names += (names.empty() ? "" : ", ") + c;
      return "must be one of " + names + got;
    }
    case Kind::kOptionalVector3:
      if (v.is_null()) return "";
      [[fallthrough]];
    case Kind::kVector3:
      if (!v.is_array() || v.size() != 3) return "must be an array of 3 numbers" + got;
      for (const auto& x : v)
        if (!x.is_number() || !std::isfinite(x.get<double>()))
          return "must be an array of 3 finite numbers" + got;
      for (const auto& x : v)
        if (!in_range(x.get<double>()))
          return "every component must be in " + RangeText(f.min, f.max) + got;
      return "";
  }
  return "unknown kind";
}

inline std::string JoinKey(const std::string& path, const std::string& key) {
  if (key.empty()) return path;
  return path.empty() ? key : path + "." + key;
}

// Writes every field of `s` (in schema order; objects appear where their first key does).
template <typename S>
nlohmann::ordered_json Write(const Schema<S>& schema, const S& s) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const Field<S>& f : schema.fields) {
    nlohmann::ordered_json* node = &out;
    size_t begin = 0;
    for (size_t dot; (dot = f.key.find('.', begin)) != std::string::npos; begin = dot + 1) {
      node = &(*node)[f.key.substr(begin, dot - begin)];
      if (node->is_null()) *node = nlohmann::ordered_json::object();
    }
    (*node)[f.key.substr(begin)] = nlohmann::ordered_json::parse(f.get(s).dump());
  }
  return out;
}

namespace detail {

inline size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// " (did you mean 'x'?)" for the known key of this object nearest to `key`, else "".
template <typename S>
std::string Suggestion(const Schema<S>& schema, const std::string& prefix, const std::string& key) {
  std::string best;
  size_t best_distance = std::max<size_t>(2, key.size() / 3) + 1;
  const std::string head = prefix.empty() ? "" : prefix + ".";
  for (const Field<S>& f : schema.fields) {
    if (f.key.compare(0, head.size(), head) != 0) continue;
    const std::string name = f.key.substr(head.size(), f.key.find('.', head.size()) - head.size());
    if (const size_t d = EditDistance(key, name); d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

template <typename S>
void ReadObject(const Schema<S>& schema, const nlohmann::json& j, const std::string& prefix, S* out,
                const std::string& file, const std::string& path) {
  if (!j.is_object())
    throw InputError(Location{file, 0, JoinKey(path, prefix)}, "must be an object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = JoinKey(prefix, it.key());
    const Location where{file, 0, JoinKey(path, key)};
    if (const Field<S>* f = schema.Find(key)) {
      if (it->is_null() && f->kind != Kind::kOptionalVector3) continue;
      if (const std::string p = Problem(*f, *it); !p.empty()) throw InputError(where, p);
      f->set(*out, *it);
      continue;
    }
    bool object = false;
    for (const Field<S>& f : schema.fields)
      if (f.key.size() > key.size() && f.key.compare(0, key.size(), key) == 0 &&
          f.key[key.size()] == '.')
        object = true;
    if (!object)
      throw InputError(where, "unknown key" + Suggestion(schema, prefix, it.key()) +
                                  " (docs/settings.md lists the known ones)");
    if (!it->is_null()) ReadObject(schema, *it, key, out, file, path);
  }
}

}  // namespace detail

// Applies the keys of object `j` to *out. `file` and `path` name the place in messages (path:
// the section's key path, e.g. "settings.matching"). Runs the schema's checks afterwards.
template <typename S>
void Read(const Schema<S>& schema, const nlohmann::json& j, S* out, const std::string& file,
          const std::string& path) {
  detail::ReadObject(schema, j, "", out, file, path);
  for (const CheckEntry<S>& c : schema.checks)
    if (const auto p = c.check(*out); !p.empty())
      throw InputError(Location{file, 0, JoinKey(path, c.path)}, p.front());
}

// Range and choice problems of `s` ("key: must be in [a, b] (got x)"), for Check().
template <typename S>
std::vector<std::string> CheckRanges(const Schema<S>& schema, const S& s) {
  std::vector<std::string> out;
  for (const Field<S>& f : schema.fields)
    if (const std::string p = Problem(f, nlohmann::json::parse(f.get(s).dump())); !p.empty())
      out.push_back(f.key + " " + p);
  return out;
}

// The value a text (a CLI flag's argument) means for f, as JSON; InputError naming `what`.
inline nlohmann::json ParseText(const FieldInfo& f, const std::string& text,
                                const std::string& what) {
  nlohmann::json v;
  switch (f.kind) {
    case Kind::kBool:
      if (text != "true" && text != "false")
        throw InputError(what + " must be true or false (got '" + text + "')");
      v = text == "true";
      break;
    case Kind::kInteger:
    case Kind::kNumber: {
      v = nlohmann::json::parse(text, nullptr, false);
      if (!v.is_number()) throw InputError(what + " must be a number (got '" + text + "')");
      break;
    }
    case Kind::kString:
    case Kind::kChoice:
      v = text;
      break;
    case Kind::kVector3:
    case Kind::kOptionalVector3:
      v = nlohmann::json::parse("[" + text + "]", nullptr, false);
      if (f.kind == Kind::kOptionalVector3 && text == "null") v = nullptr;
      break;
  }
  if (const std::string p = Problem(f, v); !p.empty()) throw InputError(what + " " + p);
  return v;
}

// ---- reference documentation

struct Row {
  FieldInfo info;
  nlohmann::json default_value;
};

template <typename S>
std::vector<Row> Rows(const Schema<S>& schema, const S& defaults = S{}) {
  std::vector<Row> out;
  for (const Field<S>& f : schema.fields) out.push_back({f, f.get(defaults)});
  return out;
}

// A markdown table of `rows` (keys shown without their first `strip` characters).
inline std::string MarkdownTable(const std::vector<Row>& rows, size_t strip = 0) {
  std::ostringstream s;
  s << "| key | type | default | unit | values | flag | meaning |\n";
  s << "|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    const FieldInfo& f = r.info;
    std::string values;
    if (f.kind == Kind::kChoice)
      for (const std::string& c : f.choices) values += (values.empty() ? "" : ", ") + c;
    else if (f.HasRange())
      values = RangeText(f.min, f.max);
    s << "| `" << f.key.substr(strip) << "` | " << KindName(f.kind) << " | `"
      << r.default_value.dump() << "` | " << f.unit << " | " << values << " | "
      << (f.flag.empty() ? "" : "`--" + f.flag + "`") << " | " << f.doc << " |\n";
  }
  return s.str();
}

}  // namespace aerotri::schema

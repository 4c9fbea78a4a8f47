#pragma once
// Typed JSON codecs: the shared pieces of every to_json / from_json pair in core.
//
// Writing: each type has `void to_json(nlohmann::ordered_json&, const T&)` next to it (found by
// nlohmann through ADL, so `ordered_json j = value;` and vectors of values work). Eigen values
// are written through ToJson below: a Vector3d as [x, y, z], a Matrix3d as its 9 elements row
// by row, a Vector2d as [x, y]; an absent optional as null. NaN is written as null by dump().
//
// Most types list their members once for both directions (WriteFields / ReadFields below).
//
// Reading: each type has `void from_json(const json_codec::In&, T&)`. In is a JSON value with
// its place: the file it came from and the key path inside it ("cameras[3].pose.C[1]"). Every
// malformed value throws one kind of error, InputError at that file and key path, saying what
// was expected and what was found:
//   "aerotri.db: run 12 model.cameras[3].pose.C[1]: expected a number, found a string (the
//    stored run data is corrupt; delete the run)"
// The note in parentheses is the reader's (what the user can do about it), the same for
// every value of one document.
//
// Header-only: core/project, core/pipeline and core/synth include it (all link nlohmann_json
// and Eigen; core/util links neither).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/util/error.h"

namespace aerotri::json_codec {

using ojson = nlohmann::ordered_json;

// ---- writing ------------------------------------------------------------------------------

inline ojson ToJson(const Eigen::Vector3d& v) {
  return ojson::array({v.x(), v.y(), v.z()});
}
inline ojson ToJson(const Eigen::Vector2d& v) {
  return ojson::array({v.x(), v.y()});
}
inline ojson ToJson(const Eigen::Matrix3d& m) {
  ojson a = ojson::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a.push_back(m(r, c));
  return a;
}
template <typename T>
ojson ToJson(const std::optional<T>& v) {
  return v ? ToJson(*v) : ojson(nullptr);
}
template <typename T>
ojson ToJson(const std::vector<T>& list) {
  ojson a = ojson::array();
  for (const T& v : list) a.push_back(ToJson(v));
  return a;
}

// ---- reading ------------------------------------------------------------------------------

// How a document treats null numbers: the run store writes NaN (dump() gives null) and reads
// null back as NaN; user files reject null where a number is expected.
enum class NullNumber { kReject, kNaN };

// The source of a document: the file and the note every error message ends with.
struct Source {
  std::string file;
  std::string note;  // "the stored run data is corrupt; delete the run", may be empty
  NullNumber null_number = NullNumber::kReject;
};

class In {
 public:
  // `path` names the value within the file ("run 12 model", or "" for a file's root).
  In(const nlohmann::json& value, const Source& source, std::string path = {})
      : v_(&value), src_(&source), path_(std::move(path)) {}

  const nlohmann::json& json() const { return *v_; }
  const std::string& path() const { return path_; }
  const Source& source() const { return *src_; }

  // A member of an object; throws when this is no object or the key is absent.
  In operator[](const char* key) const {
    if (!v_->is_object()) Fail("an object");
    const auto it = v_->find(key);
    if (it == v_->end()) In(*v_, *src_, Child(key)).Fail("a value (the key is missing)");
    return In(*it, *src_, Child(key));
  }
  // Whether an object has the key with a non-null value (false for a non-object).
  bool Has(const char* key) const {
    if (!v_->is_object()) return false;
    const auto it = v_->find(key);
    return it != v_->end() && !it->is_null();
  }
  // An element of an array; throws when this is no array or i is out of range.
  In operator[](size_t i) const {
    if (!v_->is_array()) Fail("an array");
    const std::string p = path_ + "[" + std::to_string(i) + "]";
    if (i >= v_->size()) In(*v_, *src_, p).Fail("a value (the array is too short)");
    return In((*v_)[i], *src_, p);
  }
  In operator[](int i) const { return (*this)[size_t(i)]; }  // (in[0] is no null pointer)
  // The size of an array (n > 0: the array must have exactly n elements).
  size_t Size(size_t n = 0) const {
    if (!v_->is_array()) Fail(n ? "an array of " + std::to_string(n) + " elements" : "an array");
    if (n && v_->size() != n) Fail("an array of " + std::to_string(n) + " elements");
    return v_->size();
  }

  // Reads a typed value: through from_json(const In&, T&) (found by ADL for core's types).
  template <typename T>
  T Get() const {
    T v{};
    from_json(*this, v);
    return v;
  }
  template <typename T>
  void Get(const char* key, T& out) const {
    from_json((*this)[key], out);
  }
  // An optional member: absent or null is nullopt.
  template <typename T>
  void Opt(const char* key, std::optional<T>& out) const {
    out.reset();
    if (Has(key)) out = (*this)[key].template Get<T>();
  }
  // An optional member into a plain value: absent or null leaves `out` as it is.
  template <typename T>
  void GetIfPresent(const char* key, T& out) const {
    if (Has(key)) Get(key, out);
  }

  // Throws InputError at this value's file and key path: "expected <what>, found <type>".
  [[noreturn]] void Fail(const std::string& expected) const {
    std::string msg = "expected " + expected;
    if (expected.find("(the key is missing)") == std::string::npos &&
        expected.find("(the array is too short)") == std::string::npos)
      msg += ", found " + Found();
    if (!src_->note.empty()) msg += " (" + src_->note + ")";
    throw InputError(Location{src_->file, 0, path_}, msg);
  }
  // Throws InputError at this value with a message of its own (a value of the right type that
  // is out of range or inconsistent).
  [[noreturn]] void Invalid(const std::string& what) const {
    throw InputError(Location{src_->file, 0, path_},
                     what + (src_->note.empty() ? "" : " (" + src_->note + ")"));
  }

 private:
  std::string Child(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string Found() const {
    switch (v_->type()) {
      case nlohmann::json::value_t::null:
        return "null";
      case nlohmann::json::value_t::boolean:
        return "a boolean";
      case nlohmann::json::value_t::string:
        return "a string";
      case nlohmann::json::value_t::array:
        return "an array";
      case nlohmann::json::value_t::object:
        return "an object";
      case nlohmann::json::value_t::number_float:
        return "a number";
      case nlohmann::json::value_t::number_integer:
      case nlohmann::json::value_t::number_unsigned:
        return "an integer";
      default:
        return "a value of another type";
    }
  }

  const nlohmann::json* v_;
  const Source* src_;
  std::string path_;
};

// ---- from_json of the basic types ---------------------------------------------------------

inline void from_json(const In& in, double& out) {
  const nlohmann::json& j = in.json();
  if (j.is_null() && in.source().null_number == NullNumber::kNaN) {
    out = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  if (!j.is_number()) in.Fail("a number");
  out = j.get<double>();
}
inline void from_json(const In& in, bool& out) {
  if (!in.json().is_boolean()) in.Fail("a boolean (true or false)");
  out = in.json().get<bool>();
}
inline void from_json(const In& in, std::string& out) {
  if (!in.json().is_string()) in.Fail("a string");
  out = in.json().get<std::string>();
}
// Integers must be JSON integers in the range of T: json::get<integer>() of a floating-point
// value is a static_cast, undefined behaviour out of range (fuzz_run_store: 7.8e45).
template <typename T>
requires(std::is_integral_v<T> && !std::is_same_v<T, bool>) void from_json(const In& in, T& out) {
  const nlohmann::json& j = in.json();
  const std::string what = std::is_signed_v<T> ? "an integer" : "a non-negative integer";
  if (j.is_number_unsigned()) {
    const uint64_t v = j.get<uint64_t>();
    if (v > uint64_t(std::numeric_limits<T>::max())) in.Fail(what + " in range");
    out = T(v);
  } else if (j.is_number_integer()) {
    const int64_t v = j.get<int64_t>();
    if (v < int64_t(std::numeric_limits<T>::min()) ||
        (v > 0 && uint64_t(v) > uint64_t(std::numeric_limits<T>::max())))
      in.Fail(what + " in range");
    out = T(v);
  } else {
    in.Fail(what);
  }
}
template <typename T>
void from_json(const In& in, std::vector<T>& out) {
  const size_t n = in.Size();
  out.clear();
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) out.push_back(in[i].template Get<T>());
}

template <typename T, size_t N>
void from_json(const In& in, std::array<T, N>& out) {
  in.Size(N);
  for (size_t i = 0; i < N; ++i) from_json(in[i], out[i]);
}

inline void from_json(const In& in, Eigen::Vector3d& v) {
  in.Size(3);
  for (int i = 0; i < 3; ++i) from_json(in[size_t(i)], v[i]);
}
inline void from_json(const In& in, Eigen::Vector2d& v) {
  in.Size(2);
  for (int i = 0; i < 2; ++i) from_json(in[size_t(i)], v[i]);
}
// A Matrix3d: its 9 elements row by row (as ToJson writes it).
inline void from_json(const In& in, Eigen::Matrix3d& m) {
  in.Size(9);
  for (int k = 0; k < 9; ++k) from_json(in[size_t(k)], m(k / 3, k % 3));
}

// ---- one field list for both directions ---------------------------------------------------
//
// A type's members are listed once, in the order of the file, by a generic function
//   constexpr auto kFields = [](auto& v, auto&& field) { field("key", v.member); ... };
// that calls `field(key, member)` (or `field(key, member, Missing::kKeep)`); WriteFields and
// ReadFields run it with a writer and a reader. An optional member is written when present
// (or as null, Absent::kNull) and read as nullopt when absent or null; any other member must be
// present unless marked Missing::kKeep (absent or null keeps its value).

enum class Absent { kOmit, kNull };
enum class Missing { kRequired, kKeep };

namespace detail {
template <typename T>
inline constexpr bool kIsEigen = std::is_base_of_v<Eigen::MatrixBase<T>, T>;
template <typename T>
struct Traits {
  static constexpr bool optional = false, eigen_list = false;
};
template <typename T>
struct Traits<std::optional<T>> {
  static constexpr bool optional = true, eigen_list = false;
};
template <typename T, typename A>
struct Traits<std::vector<T, A>> {
  static constexpr bool optional = false, eigen_list = kIsEigen<T>;
};
template <typename T>
ojson Encode(const T& v) {
  if constexpr (kIsEigen<T> || Traits<T>::eigen_list)
    return ToJson(v);
  else
    return ojson(v);
}
}  // namespace detail

class FieldWriter {
 public:
  FieldWriter(ojson& j, Absent absent) : j_(&j), absent_(absent) {}
  template <typename T>
  void operator()(const char* key, const T& v, Missing = Missing::kRequired) const {
    if constexpr (detail::Traits<T>::optional) {
      if (v)
        (*j_)[key] = detail::Encode(*v);
      else if (absent_ == Absent::kNull)
        (*j_)[key] = nullptr;
    } else {
      (*j_)[key] = detail::Encode(v);
    }
  }

 private:
  ojson* j_;
  Absent absent_;
};

class FieldReader {
 public:
  explicit FieldReader(const In& in, Missing missing = Missing::kRequired)
      : in_(&in), missing_(missing) {}
  template <typename T>
  void operator()(const char* key, T& v, Missing missing = Missing::kRequired) const {
    if constexpr (detail::Traits<T>::optional)
      in_->Opt(key, v);
    else if (missing == Missing::kKeep || missing_ == Missing::kKeep)
      in_->GetIfPresent(key, v);
    else
      in_->Get(key, v);
  }

 private:
  const In* in_;
  Missing missing_;
};

// j = an object with the listed members.
template <typename T, typename Fields>
void WriteFields(ojson& j, const T& value, const Fields& fields, Absent absent = Absent::kOmit) {
  j = ojson::object();
  fields(value, FieldWriter(j, absent));
}
// Reads the listed members of an object (`missing`: kKeep for every member).
template <typename T, typename Fields>
void ReadFields(const In& in, T& value, const Fields& fields,
                Missing missing = Missing::kRequired) {
  if (!in.json().is_object()) in.Fail("an object");
  fields(value, FieldReader(in, missing));
}

}  // namespace aerotri::json_codec

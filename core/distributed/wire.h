#pragma once
// Compact little-endian byte buffers for the MPI messages (session.h): fixed-size values as
// their bytes, strings and arrays with a 64-bit length. Every rank of a job runs the same
// binary on the same architecture (mpirun starts one executable), so the layout needs no
// conversion; a short or malformed buffer throws InternalError instead of reading past its end.

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "core/util/error.h"

namespace aerotri::distributed {

class ByteWriter {
 public:
  template <typename T>
  void Put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const uint8_t*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void PutString(const std::string& s) {
    Put<uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  template <typename T>
  void PutVector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    Put<uint64_t>(v.size());
    const auto* p = reinterpret_cast<const uint8_t*>(v.data());
    bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(T));
  }
  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

class ByteReader {
 public:
  // Reads `bytes` in place: they must outlive the reader.
  explicit ByteReader(const std::vector<uint8_t>& bytes) : bytes_(bytes) {}
  explicit ByteReader(std::vector<uint8_t>&&) = delete;

  template <typename T>
  T Get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, Take(sizeof(T)), sizeof(T));
    return v;
  }
  std::string GetString() {
    const uint64_t n = Get<uint64_t>();
    const uint8_t* p = Take(n);
    return std::string(reinterpret_cast<const char*>(p), n);
  }
  template <typename T>
  std::vector<T> GetVector() {
    static_assert(std::is_trivially_copyable_v<T>);
    const uint64_t n = Get<uint64_t>();
    if (n > (bytes_.size() - pos_) / sizeof(T)) Fail();
    std::vector<T> v(n);
    if (n) std::memcpy(v.data(), Take(n * sizeof(T)), n * sizeof(T));
    return v;
  }
  bool AtEnd() const { return pos_ == bytes_.size(); }

 private:
  const uint8_t* Take(uint64_t n) {
    if (n > bytes_.size() - pos_) Fail();
    const uint8_t* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  [[noreturn]] static void Fail() {
    throw InternalError("distributed: a message is shorter than its contents say");
  }

  const std::vector<uint8_t>& bytes_;
  size_t pos_ = 0;
};

}  // namespace aerotri::distributed

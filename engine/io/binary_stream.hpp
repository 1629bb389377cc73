#pragma once
// Raw little-endian-as-the-machine binary (de)serialisation of plain values and
// vectors of trivially copyable types, for checkpoints: exact bits in, exact bits out.
#include <cstdint>
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace vesph {

class BinaryWriter {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(v.size());
    const auto* p = reinterpret_cast<const char*>(v.data());
    bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(T));
  }
  // Eigen fixed-size vectors, matrices and quaternions are plain arrays of doubles.
  template <class E>
  void eigen_vector(const std::vector<E>& v) {
    constexpr std::size_t n = sizeof(E) / sizeof(double);
    std::vector<double> flat(v.size() * n);
    for (std::size_t k = 0; k < v.size(); ++k) std::memcpy(flat.data() + k * n, v[k].data(), sizeof(E));
    vector(flat);
  }
  void string(const std::string& s) {
    value<std::uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  [[nodiscard]] const std::vector<char>& bytes() const { return bytes_; }

 private:
  std::vector<char> bytes_;
};

class BinaryReader {
 public:
  explicit BinaryReader(std::vector<char> bytes) : bytes_(std::move(bytes)) {}
  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    take(&v, sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> vector() {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto n = value<std::uint64_t>();
    if (n > (bytes_.size() - at_) / std::max<std::size_t>(1, sizeof(T))) throw std::runtime_error("checkpoint is truncated");
    std::vector<T> v(n);
    take(v.data(), n * sizeof(T));
    return v;
  }
  template <class E>
  std::vector<E> eigen_vector() {
    constexpr std::size_t n = sizeof(E) / sizeof(double);
    const auto flat = vector<double>();
    if (flat.size() % n != 0) throw std::runtime_error("checkpoint is corrupt");
    std::vector<E> v(flat.size() / n);
    for (std::size_t k = 0; k < v.size(); ++k) std::memcpy(v[k].data(), flat.data() + k * n, sizeof(E));
    return v;
  }
  std::string string() {
    const auto n = value<std::uint64_t>();
    if (n > bytes_.size() - at_) throw std::runtime_error("checkpoint is truncated");
    std::string s(bytes_.data() + at_, n);
    at_ += n;
    return s;
  }
  [[nodiscard]] bool done() const { return at_ == bytes_.size(); }

 private:
  void take(void* out, std::size_t n) {
    if (n > bytes_.size() - at_) throw std::runtime_error("checkpoint is truncated");
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  std::vector<char> bytes_;
  std::size_t at_ = 0;
};

}  // namespace vesph

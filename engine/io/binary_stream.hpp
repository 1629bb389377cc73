#pragma once
// Raw little-endian-as-the-machine binary (de)serialisation of plain values and
// vectors of trivially copyable types, for checkpoints: exact bits in, exact bits out.
//
// Both classes are also archives: out(x) writes x and in(x) reads it back into x, choosing
// the encoding from x's type, so that a struct lists its checkpointed members once, in
//   template <class Archive, class Self> void checkpoint_fields(Archive& a, Self& self),
// which saves (Self const) and loads alike. A vector the scene has already sized (a
// particle array) must come back with that length; an empty one takes what was saved.
#include <cstdint>
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

namespace vesph {

namespace binary_detail {
template <class T>
struct is_vector : std::false_type {};
template <class T, class A>
struct is_vector<std::vector<T, A>> : std::true_type {};
// Eigen's fixed-size vectors and matrices of doubles (and quaternions, through coeffs()).
template <class E>
concept FixedEigen = requires(E e) { E::SizeAtCompileTime; e.data(); } && E::SizeAtCompileTime > 0 &&
                     std::is_same_v<typename E::Scalar, double>;
template <class E>
concept Quaternion = requires(E e) { e.coeffs(); e.w(); };
}  // namespace binary_detail

class BinaryWriter {
 public:
  static constexpr bool writes = true;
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
  template <class T>
  BinaryWriter& operator()(const T& x) {
    if constexpr (std::is_same_v<T, std::string>) {
      string(x);
    } else if constexpr (binary_detail::is_vector<T>::value) {
      using E = typename T::value_type;
      if constexpr (binary_detail::Quaternion<E>) {
        std::vector<Eigen::Vector4d> coeffs;
        for (const E& q : x) coeffs.push_back(q.coeffs());
        eigen_vector(coeffs);
      } else if constexpr (binary_detail::FixedEigen<E>) {
        eigen_vector(x);
      } else {
        vector(x);
      }
    } else {
      value(x);
    }
    return *this;
  }
  [[nodiscard]] const std::vector<char>& bytes() const { return bytes_; }

 private:
  std::vector<char> bytes_;
};

class BinaryReader {
 public:
  static constexpr bool writes = false;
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
  template <class T>
  BinaryReader& operator()(T& x) {
    if constexpr (std::is_same_v<T, std::string>) {
      x = string();
    } else if constexpr (binary_detail::is_vector<T>::value) {
      using E = typename T::value_type;
      T loaded;
      if constexpr (binary_detail::Quaternion<E>) {
        for (const auto& c : eigen_vector<Eigen::Vector4d>()) {
          E q;
          q.coeffs() = c;
          loaded.push_back(q);
        }
      } else if constexpr (binary_detail::FixedEigen<E>) {
        loaded = eigen_vector<E>();
      } else {
        loaded = vector<E>();
      }
      if (!x.empty() && loaded.size() != x.size())
        throw std::runtime_error("checkpoint does not match the scene (an array of " + std::to_string(loaded.size()) +
                                 " where the scene has " + std::to_string(x.size()) + ")");
      x = std::move(loaded);
    } else {
      x = value<T>();
    }
    return *this;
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

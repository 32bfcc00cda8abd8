#pragma once
/// The operations the contact law needs, for the plain scalar lane type. The wide types of the
/// SIMD layer provide the same names (Sqrt, Select, Max, Min), so hertz_mindlin.h is written once
/// and every backend evaluates the same expressions (only exact IEEE operations: + - * / sqrt).

#include <cmath>
#include <type_traits>

namespace dem {

inline double Sqrt(double x) { return std::sqrt(x); }
inline double Max(double a, double b) { return a > b ? a : b; }
inline double Min(double a, double b) { return a < b ? a : b; }
inline double Select(bool mask, double ifTrue, double ifFalse) { return mask ? ifTrue : ifFalse; }
inline float Sqrt(float x) { return std::sqrt(x); }
inline float Max(float a, float b) { return a > b ? a : b; }
inline float Min(float a, float b) { return a < b ? a : b; }
inline float Select(bool mask, float ifTrue, float ifFalse) { return mask ? ifTrue : ifFalse; }
/// No lane of the mask is set (a wide mask's AllZeroW, for the one lane of a bool).
inline bool AllZeroW(bool mask) { return !mask; }

/// The element type of a lane type: double and float themselves, `Scalar` of the wide types.
template <class T>
struct LaneScalar {
  using Type = typename T::Scalar;
};
template <>
struct LaneScalar<double> {
  using Type = double;
};
template <>
struct LaneScalar<float> {
  using Type = float;
};

/// The positive floor the contact law divides by instead of zero: far below any physical value
/// and representable in the lane's precision (1e-300 underflows to zero in float).
template <class T>
inline T TinyOf() {
  if constexpr (std::is_same_v<typename LaneScalar<T>::Type, float>) return T(1e-30f);
  else return T(1e-300);
}

/// A 3-vector of lanes.
template <class T>
struct V3 {
  T x, y, z;
};

template <class T>
inline V3<T> operator+(const V3<T>& a, const V3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T>
inline V3<T> operator-(const V3<T>& a, const V3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T>
inline V3<T> operator*(const T& s, const V3<T>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T>
inline T Dot(const V3<T>& a, const V3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T>
inline V3<T> Cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T, class M>
inline V3<T> Select(const M& mask, const V3<T>& a, const V3<T>& b) {
  return {Select(mask, a.x, b.x), Select(mask, a.y, b.y), Select(mask, a.z, b.z)};
}

}  // namespace dem

#pragma once
// Contact-history states as plain bytes, for checkpoints. models::Effects::States
// is a std::tuple of effect State structs holding Eigen vectors, doubles and
// flags: plain numbers in memory, yet neither std::tuple nor Eigen::Matrix is
// std::is_trivially_copyable (both declare their copy operations), and a State
// may hold padding (a bool before a double). So a state is stored leaf by leaf
// — every number, in declaration order, without padding — and read back the
// same way: no memcpy into a non-trivially-copyable object, no padding bytes
// in the file, and a leaf signature that changes whenever the layout does.
//
// bit_copyable_v<T>: T is made only of such leaves: arithmetic or enum values,
// fixed-size Eigen matrices of them, arrays, tuples, or aggregates of up to four
// members (non-polymorphic). Pointers and dynamic-size matrices are not.

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

namespace wetmix::io {

namespace detail {

struct AnyMember {
  template <class T>
  operator T() const;  // never defined: only for brace-init probing
};
template <class T, class... A>
concept brace_constructible = requires {
  T{std::declval<A>()...};
};

template <class T>
constexpr int member_count() {
  using A = AnyMember;
  if constexpr (brace_constructible<T, A, A, A, A, A>)
    return -1;  // more than this trait reads
  else if constexpr (brace_constructible<T, A, A, A, A>)
    return 4;
  else if constexpr (brace_constructible<T, A, A, A>)
    return 3;
  else if constexpr (brace_constructible<T, A, A>)
    return 2;
  else if constexpr (brace_constructible<T, A>)
    return 1;
  else
    return 0;
}

// The member types of an aggregate, as a tuple (never called; used in decltype).
template <class T>
auto member_types(T& t) {
  constexpr int n = member_count<T>();
  if constexpr (n == 4) {
    auto& [a, b, c, d] = t;
    return std::tuple<std::remove_cvref_t<decltype(a)>, std::remove_cvref_t<decltype(b)>,
                      std::remove_cvref_t<decltype(c)>, std::remove_cvref_t<decltype(d)>>{};
  } else if constexpr (n == 3) {
    auto& [a, b, c] = t;
    return std::tuple<std::remove_cvref_t<decltype(a)>, std::remove_cvref_t<decltype(b)>,
                      std::remove_cvref_t<decltype(c)>>{};
  } else if constexpr (n == 2) {
    auto& [a, b] = t;
    return std::tuple<std::remove_cvref_t<decltype(a)>, std::remove_cvref_t<decltype(b)>>{};
  } else if constexpr (n == 1) {
    auto& [a] = t;
    return std::tuple<std::remove_cvref_t<decltype(a)>>{};
  } else {
    return std::tuple<>{};
  }
}

template <class T>
constexpr bool is_bit_copyable();

template <class... E>
constexpr bool all_bit_copyable(const std::tuple<E...>*) {
  return (is_bit_copyable<E>() && ...);
}

template <class T>
struct is_fixed_eigen : std::false_type {};
template <class S, int R, int C, int O, int MR, int MC>
struct is_fixed_eigen<Eigen::Matrix<S, R, C, O, MR, MC>>
    : std::bool_constant<std::is_arithmetic_v<S> && (R > 0) && (C > 0)> {};
template <class T>
struct is_eigen : std::false_type {};
template <class S, int R, int C, int O, int MR, int MC>
struct is_eigen<Eigen::Matrix<S, R, C, O, MR, MC>> : std::true_type {};
template <class T>
struct is_tuple : std::false_type {};
template <class... E>
struct is_tuple<std::tuple<E...>> : std::true_type {};

template <class T>
constexpr bool is_bit_copyable() {
  if constexpr (is_tuple<T>::value) {
    return all_bit_copyable(static_cast<const T*>(nullptr));
  } else if constexpr (is_eigen<T>::value) {
    return is_fixed_eigen<T>::value;
  } else if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
    return true;
  } else if constexpr (std::is_array_v<T>) {
    return is_bit_copyable<std::remove_extent_t<T>>();
  } else if constexpr (std::is_class_v<T> && std::is_aggregate_v<T>) {
    if constexpr (std::is_polymorphic_v<T> || member_count<T>() < 0)
      return false;
    else
      return all_bit_copyable(
          static_cast<const decltype(member_types(std::declval<T&>()))*>(nullptr));
  } else {
    return false;  // pointers, references, classes with their own copy semantics
  }
}

}  // namespace detail

template <class T>
inline constexpr bool bit_copyable_v = detail::is_bit_copyable<T>();

namespace detail {

// Calls f(leaf) for every arithmetic or enum leaf of `value`, in declaration order.
template <class T, class F>
void for_each_leaf(T& value, F&& f) {
  using U = std::remove_const_t<T>;
  if constexpr (is_tuple<U>::value) {
    std::apply([&](auto&... e) { (for_each_leaf(e, f), ...); }, value);
  } else if constexpr (is_eigen<U>::value) {
    for (Eigen::Index i = 0; i < value.size(); ++i) f(value.data()[i]);
  } else if constexpr (std::is_arithmetic_v<U> || std::is_enum_v<U>) {
    f(value);
  } else if constexpr (std::is_array_v<U>) {
    for (auto& e : value) for_each_leaf(e, f);
  } else if constexpr (member_count<U>() == 4) {
    auto& [a, b, c, d] = value;
    for_each_leaf(a, f), for_each_leaf(b, f), for_each_leaf(c, f), for_each_leaf(d, f);
  } else if constexpr (member_count<U>() == 3) {
    auto& [a, b, c] = value;
    for_each_leaf(a, f), for_each_leaf(b, f), for_each_leaf(c, f);
  } else if constexpr (member_count<U>() == 2) {
    auto& [a, b] = value;
    for_each_leaf(a, f), for_each_leaf(b, f);
  } else if constexpr (member_count<U>() == 1) {
    auto& [a] = value;
    for_each_leaf(a, f);
  }
}

}  // namespace detail

// Bytes of the packed form: the sum of the leaves' sizes (bool: 1).
template <class T>
std::size_t packed_size(const T& value) {
  static_assert(bit_copyable_v<T>);
  std::size_t n = 0;
  detail::for_each_leaf(value, [&](const auto& leaf) { n += sizeof(leaf); });
  return n;
}

// One code per leaf: b (bool), f/i/u (floating, signed, unsigned) or e (enum),
// then its size in bytes, e.g. "f8 f8 f8" for a Vec3.
template <class T>
std::string leaf_signature(const T& value) {
  static_assert(bit_copyable_v<T>);
  std::string s;
  detail::for_each_leaf(value, [&](const auto& leaf) {
    using L = std::remove_cvref_t<decltype(leaf)>;
    const char code = std::is_same_v<L, bool>       ? 'b'
                      : std::is_enum_v<L>           ? 'e'
                      : std::is_floating_point_v<L> ? 'f'
                      : std::is_signed_v<L>         ? 'i'
                                                    : 'u';
    if (!s.empty()) s.push_back(' ');
    s.push_back(code);
    s.append(std::to_string(sizeof(L)));
  });
  return s;
}

// Writes packed_size(value) bytes to `out`; returns the end.
template <class T>
std::uint8_t* pack(const T& value, std::uint8_t* out) {
  static_assert(bit_copyable_v<T>);
  detail::for_each_leaf(value, [&](const auto& leaf) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(leaf)>, bool>) {
      *out = leaf ? 1 : 0;
    } else {
      std::memcpy(out, &leaf, sizeof(leaf));
    }
    out += sizeof(leaf);
  });
  return out;
}

// Reads what pack wrote; returns the end.
template <class T>
const std::uint8_t* unpack(const std::uint8_t* in, T& value) {
  static_assert(bit_copyable_v<T>);
  detail::for_each_leaf(value, [&](auto& leaf) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(leaf)>, bool>) {
      leaf = *in != 0;
    } else {
      std::memcpy(&leaf, in, sizeof(leaf));
    }
    in += sizeof(leaf);
  });
  return in;
}

}  // namespace wetmix::io

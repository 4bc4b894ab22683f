#pragma once
// Binary checkpoint helpers shared by the CFD run drivers (cfd run, captive runs, free
// runs): length-prefixed vectors of plain values (doubles, Eigen fixed-size vectors) and
// single values, in the
// machine's byte order (a checkpoint continues a run on the same machine type).
#include <cstdint>
#include <istream>
#include <ostream>
#include <type_traits>
#include <vector>

namespace freerun::cfd::binary {

template <class T>
void put(std::ostream& o, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  o.write(reinterpret_cast<const char*>(&n), sizeof n);
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}

/// Read a vector written by put(); false on a short read or a length above max_size.
template <class T>
bool get(std::istream& in, std::vector<T>& v, std::uint64_t max_size = 1ull << 34) {
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in || n > max_size) return false;
  v.resize(n);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  return static_cast<bool>(in);
}

/// The same, and the length must be `expect`.
template <class T>
bool get_exact(std::istream& in, std::vector<T>& v, std::size_t expect) {
  return get(in, v, expect) && v.size() == expect;
}

template <class T>
void put_value(std::ostream& o, const T& x) {
  o.write(reinterpret_cast<const char*>(&x), sizeof x);
}

template <class T>
bool get_value(std::istream& in, T& x) {
  in.read(reinterpret_cast<char*>(&x), sizeof x);
  return static_cast<bool>(in);
}

}  // namespace freerun::cfd::binary

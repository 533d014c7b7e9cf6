#pragma once
// A small binary archive for checkpoint files (sim/checkpoint.h). Each stateful class lists its
// fields once, in `template <class Ar> void visit(Ar& ar)` (a member, or a free visit(ar, x) found
// by argument-dependent lookup for plain structs): the same list serves ArchiveWriter and
// ArchiveReader, so saving and loading cannot drift apart. Numbers are written as their bytes in
// the machine's order (a double comes back exactly); a checkpoint is read by the build that wrote
// it (its fingerprint says so), so there is no byte-order or layout conversion.
#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace gs {

// The archive ran out of bytes or found a size that cannot be (a damaged or foreign file).
struct ArchiveError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A `const char*` that points at a string of static storage (a column's or a check's name): saved
// as its text, loaded as a pointer to an interned copy that lives as long as the process.
const char* internString(const std::string& s);

namespace archive_detail {
template <class T, class = void>
struct HasVisit : std::false_type {};
template <class T>
struct HasVisit<T, std::void_t<decltype(std::declval<T&>().visit(std::declval<int&>()))>> : std::true_type {};
}  // namespace archive_detail

// What the writer and reader share: dispatch of one value to its bytes or its fields.
template <class Derived>
class Archive {
 public:
  template <class... T>
  void operator()(T&... xs) {
    (one(xs), ...);
  }

 private:
  Derived& self() { return static_cast<Derived&>(*this); }
  template <class T>
  void one(T& x) {
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
      self().bytes(&x, sizeof x);
    } else if constexpr (std::is_same_v<T, const char*>) {
      self().cstr(x);
    } else if constexpr (std::is_array_v<T>) {
      for (auto& e : x) one(e);
    } else {
      visitOne(x);
    }
  }
  template <class T>
  void visitOne(T& x);
  template <class T, std::size_t N>
  void visitOne(std::array<T, N>& x) {
    for (auto& e : x) one(e);
  }
  template <class T>
  void visitOne(std::vector<T>& v) {
    std::uint64_t n = v.size();
    one(n);
    self().resize(v, n);
    for (auto& e : v) one(e);
  }
  void visitOne(std::vector<bool>& v) {
    std::uint64_t n = v.size();
    one(n);
    self().resize(v, n);
    for (std::size_t i = 0; i < v.size(); ++i) {
      bool b = v[i];
      one(b);
      v[i] = b;
    }
  }
  void visitOne(std::string& s) {
    std::uint64_t n = s.size();
    one(n);
    self().resize(s, n);
    if (n) self().bytes(&s[0], n);
  }
  template <class T>
  void visitOne(std::optional<T>& o) {
    bool has = o.has_value();
    one(has);
    if (has && !o) o.emplace();
    if (!has) o.reset();
    if (has) one(*o);
  }
};

template <class Derived>
template <class T>
void Archive<Derived>::visitOne(T& x) {
  if constexpr (archive_detail::HasVisit<T>::value) {
    x.visit(self());
  } else {
    visit(self(), x);  // a free function beside the struct (argument-dependent lookup)
  }
}

class ArchiveWriter : public Archive<ArchiveWriter> {
 public:
  static constexpr bool kLoading = false;
  void bytes(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  void cstr(const char*& s) {
    std::string t = s ? s : "";
    bool has = s != nullptr;
    (*this)(has, t);
  }
  template <class C>
  void resize(C&, std::uint64_t) {}
  const std::string& data() const { return out_; }

 private:
  std::string out_;
};

class ArchiveReader : public Archive<ArchiveReader> {
 public:
  static constexpr bool kLoading = true;
  ArchiveReader(const char* p, std::size_t n) : p_(p), n_(n) {}
  void bytes(void* dst, std::size_t n) {
    if (n > n_ - pos_) throw ArchiveError("ends too early (a damaged or truncated file)");
    std::memcpy(dst, p_ + pos_, n);
    pos_ += n;
  }
  void cstr(const char*& s) {
    bool has = false;
    std::string t;
    (*this)(has, t);
    s = has ? internString(t) : nullptr;
  }
  template <class C>
  void resize(C& c, std::uint64_t n) {
    // A size larger than what is left cannot be real: refused before it allocates.
    if (n > n_ - pos_) throw ArchiveError("holds a size larger than the file (a damaged file)");
    if constexpr (std::is_default_constructible_v<typename C::value_type>) {
      c.resize(static_cast<std::size_t>(n));
    } else if (n != c.size()) {
      // Objects built from the parameters (a wheel's tyre): as many as the scenario made.
      throw ArchiveError("holds " + std::to_string(n) + " elements where the scenario has " + std::to_string(c.size()));
    }
  }
  std::size_t left() const { return n_ - pos_; }

 private:
  const char* p_;
  std::size_t n_, pos_ = 0;
};

}  // namespace gs

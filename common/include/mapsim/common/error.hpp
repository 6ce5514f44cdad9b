#pragma once
// Two kinds of error (see docs/conventions.md):
//  - mapsim::Error: bad user input or failed I/O. Its message names the file, key or flag at fault;
//    main() prints it on one line and exits 1.
//  - MAPSIM_CHECK*: a broken invariant, i.e. a bug. Aborts with the values that broke it.
#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace mapsim {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

template <typename... Args>
[[noreturn]] void throw_error(fmt::format_string<Args...> format, Args&&... args) {
  throw Error(fmt::format(format, std::forward<Args>(args)...));
}

[[noreturn]] void check_failed(const char* file, int line, const std::string& what);

}  // namespace mapsim

#define MAPSIM_CHECK(cond)                                                       \
  do {                                                                           \
    if (!(cond)) ::mapsim::check_failed(__FILE__, __LINE__, "CHECK(" #cond ")"); \
  } while (0)

#define MAPSIM_CHECK_OP(a, op, b)                                                                           \
  do {                                                                                                      \
    const auto& mapsim_a_ = (a);                                                                            \
    const auto& mapsim_b_ = (b);                                                                            \
    if (!(mapsim_a_ op mapsim_b_))                                                                          \
      ::mapsim::check_failed(                                                                               \
          __FILE__, __LINE__,                                                                               \
          fmt::format("CHECK({} " #op " {}) with {} = {}, {} = {}", #a, #b, #a, mapsim_a_, #b, mapsim_b_)); \
  } while (0)

#define MAPSIM_CHECK_EQ(a, b) MAPSIM_CHECK_OP(a, ==, b)
#define MAPSIM_CHECK_LT(a, b) MAPSIM_CHECK_OP(a, <, b)
#define MAPSIM_CHECK_LE(a, b) MAPSIM_CHECK_OP(a, <=, b)
#define MAPSIM_CHECK_GE(a, b) MAPSIM_CHECK_OP(a, >=, b)

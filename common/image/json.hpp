// JSON for --json answers, labgrade's reports and metadata: nlohmann-json, the one JSON library
// of the project, with two rules of our own in how numbers are stored.
//
//  - Keys keep the order they were set in (ordered_json), so a report reads in the order it was
//    built.
//  - A whole number is stored as an integer, whatever its C++ type ("n": 3, never 3.0, and
//    never -0); a float is stored as the shortest decimal that reads back as that float, so the
//    notes' 0.7f prints 0.7, not 0.699999988079071 (float32 noise in an answer is not the answer).
//
// Write text with lab::dumpJson: bytes that are not UTF-8 (a folder name in another encoding)
// become U+FFFD instead of an exception.
#pragma once
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

namespace lab {

template <typename T, typename SFINAE = void>
struct JsonSerializer : nlohmann::adl_serializer<T, SFINAE> {};

using Json = nlohmann::basic_json<nlohmann::ordered_map, std::vector, std::string, bool, std::int64_t, std::uint64_t,
                                  double, std::allocator, JsonSerializer>;

template <>
struct JsonSerializer<double, void> : nlohmann::adl_serializer<double, void> {
  template <typename BasicJson>
  static void to_json(BasicJson& j, double v) {
    using nlohmann::detail::external_constructor;
    using nlohmann::detail::value_t;
    if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15)
      external_constructor<value_t::number_integer>::construct(j, typename BasicJson::number_integer_t(v));
    else
      external_constructor<value_t::number_float>::construct(j, v);
  }
};

template <>
struct JsonSerializer<float, void> : nlohmann::adl_serializer<float, void> {
  template <typename BasicJson>
  static void to_json(BasicJson& j, float v) {
    // The shortest decimal that reads back as v (what std::to_chars gives; Emscripten's libc++ has
    // no floating-point to_chars): the fewest significant digits, each count correctly rounded.
    char buf[32] = "";
    for (int digits = 1; digits <= 9 && std::isfinite(v); ++digits) {
      std::snprintf(buf, sizeof buf, "%.*g", digits, double(v));
      if (std::strtof(buf, nullptr) == v) break;
    }
    JsonSerializer<double>::to_json(j, std::isfinite(v) ? std::strtod(buf, nullptr) : double(v));
  }
};

// indent < 0: one line.
inline std::string dumpJson(const Json& j, int indent = -1) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace lab

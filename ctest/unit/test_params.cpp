// Scene parameters: parsing, ranges, GL enum names; and lab::Json's rules for numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "common/image/files.hpp"
#include "common/image/json.hpp"
#include "common/app/params.hpp"

using namespace lab;

TEST(Params, TypedAssignAndRanges) {
  float w = 1;
  int n = 5, pattern = 0x00FF, mode = 1;
  bool on = false;
  Color c{0, 0, 0, 1};
  ParamList l;
  l.add("width", w, 1, 10, "");
  l.add("vertices", n, 2, 8, "");
  l.hex("pattern", pattern, 0, 0xFFFF, "");
  l.choice("mode", mode, {{"GL_LINES", 1}, {"GL_LINE_STRIP", 3}}, "");
  l.add("on", on, "");
  l.color("color", c, "");
  EXPECT_EQ(l.find("width")->assign("2.5"), "");
  EXPECT_FLOAT_EQ(w, 2.5f);
  EXPECT_NE(l.find("width")->assign("11"), "");
  EXPECT_NE(l.find("width")->assign("abc"), "");
  EXPECT_NE(l.find("width")->assign("nan"), "");
  EXPECT_FLOAT_EQ(w, 2.5f);  // unchanged on error
  EXPECT_EQ(l.find("pattern")->assign("0x0C0F"), "");
  EXPECT_EQ(pattern, 0x0C0F);
  EXPECT_EQ(l.find("pattern")->valueText(), "0x0C0F");
  EXPECT_NE(l.find("mode")->assign("line_strip"), "");  // choices exactly as listed
  EXPECT_NE(l.find("mode")->assign("gl_line_strip"), "");
  EXPECT_EQ(l.find("mode")->assign("GL_LINE_STRIP"), "");
  EXPECT_EQ(mode, 3);
  EXPECT_EQ(l.find("mode")->assign("GL_LINES"), "");
  EXPECT_EQ(mode, 1);
  std::string err = l.find("mode")->assign("GL_TRIANGLES");
  EXPECT_NE(err.find("GL_LINES|GL_LINE_STRIP"), std::string::npos) << err;
  EXPECT_NE(l.find("on")->assign("yes"), "");  // booleans: exactly true or false
  EXPECT_NE(l.find("on")->assign("TRUE"), "");
  EXPECT_NE(l.find("on")->assign("1"), "");
  EXPECT_FALSE(on);
  EXPECT_EQ(l.find("on")->assign("true"), "");
  EXPECT_TRUE(on);
  EXPECT_EQ(l.find("color")->assign("1,0.5,0"), "");
  EXPECT_FLOAT_EQ(c[1], 0.5f);
  EXPECT_FLOAT_EQ(c[3], 1.0f);
  EXPECT_NE(l.find("color")->assign("1,2,0"), "");
  EXPECT_NE(l.find("vertices")->assign("3.5"), "");
  EXPECT_EQ(l.find("width")->defaultText, "1");
  // One grammar per type, whatever the parameter: no spaces, no hex floats, no exponent for
  // integers, hex only where the parameter is a bit pattern; an empty value is an error.
  EXPECT_NE(l.find("width")->assign(" 5"), "");
  EXPECT_NE(l.find("vertices")->assign(" 5"), "");
  EXPECT_NE(l.find("width")->assign("5 "), "");
  EXPECT_EQ(l.find("width")->assign("1e0"), "");
  EXPECT_NE(l.find("vertices")->assign("5e0"), "");
  EXPECT_NE(l.find("width")->assign("0x5"), "");
  EXPECT_NE(l.find("vertices")->assign("0x5"), "");
  EXPECT_NE(l.find("width")->assign("inf"), "");
  EXPECT_NE(l.find("width")->assign("+5"), "");
  EXPECT_NE(l.find("width")->assign(""), "");
  EXPECT_NE(l.find("pattern")->assign("0x"), "");
  EXPECT_EQ(l.find("pattern")->assign("255"), "");
  EXPECT_EQ(pattern, 255);
  EXPECT_EQ(l.find("width")->assign(".5e1"), "");
  EXPECT_FLOAT_EQ(w, 5.0f);
}

TEST(Params, NudgeClampsAndWrapsAngles) {
  // What a mouse drag does: numbers move, clamped to their range; a full-turn angle wraps.
  float yaw = 170, zoom = 9;
  int n = 3;
  bool on = false;
  ParamList l;
  l.add("yaw", yaw, -180, 180, "");
  l.add("zoom", zoom, 1, 10, "");
  l.add("n", n, 0, 5, "");
  l.add("on", on, "");
  EXPECT_TRUE(l.nudge("yaw", 20));
  EXPECT_FLOAT_EQ(yaw, -170);
  EXPECT_TRUE(l.nudge("yaw", -380));
  EXPECT_FLOAT_EQ(yaw, 170);
  EXPECT_TRUE(l.nudge("zoom", 5));
  EXPECT_FLOAT_EQ(zoom, 10);
  EXPECT_TRUE(l.nudge("n", 1.6));
  EXPECT_EQ(n, 5);
  EXPECT_FALSE(l.nudge("on", 1));
  EXPECT_FALSE(l.nudge("nosuch", 1));
}

TEST(Json, Dump) {
  // lab::Json is nlohmann's ordered_json with two rules for numbers (common/image/json.hpp):
  // whole numbers print as integers whatever their type, floats in their shortest form.
  Json j{{"id", "2.4.1"}, {"n", 13}, {"x", 0.5},
         {"whole", 3.0}, {"neg0", -0.0}, {"ok", true}, {"v", Json::array({1, 2})}};
  EXPECT_EQ(dumpJson(j), R"({"id":"2.4.1","n":13,"x":0.5,"whole":3,"neg0":0,"ok":true,"v":[1,2]})");
  EXPECT_EQ(dumpJson(Json("a\"b\n")), R"("a\"b\n")");
  // 0.7f is 0.699999988079071 as a double: the answer the notes print is 0.7.
  EXPECT_EQ(dumpJson(Json::array({0.7f, 0.6f, 0.2f, 1.0f / 3.0f})), "[0.7,0.6,0.2,0.33333334]");
  EXPECT_EQ(dumpJson(Json(1.0 / 3.0)), "0.3333333333333333");
  EXPECT_EQ(dumpJson(Json(std::nan(""))), "null");
  // Keys stay in the order they were set.
  Json o;
  o["z"] = 1;
  o["a"] = 2;
  EXPECT_EQ(dumpJson(o), R"({"z":1,"a":2})");
  // A name in another encoding: U+FFFD, not an exception.
  EXPECT_EQ(dumpJson(Json("Ioana \xC5")), "\"Ioana \xEF\xBF\xBD\"");
  EXPECT_EQ(validUtf8("\xC0\xAF ok"), "\xEF\xBF\xBD\xEF\xBF\xBD ok");  // an overlong '/'
}

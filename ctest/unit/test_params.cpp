// Scene parameters: parsing, ranges, GL enum names; and the JSON writer.
#include <gtest/gtest.h>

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
  Json j = Json::object();
  j.set("id", "2.4.1").set("n", 13).set("x", 0.5).set("neg0", -0.0).set("ok", true);
  j.set("v", Json::array().push(1).push(2));
  EXPECT_EQ(j.dump(), R"({"id": "2.4.1", "n": 13, "x": 0.5, "neg0": 0, "ok": true, "v": [1, 2]})");
  EXPECT_EQ(Json("a\"b\n").dump(), R"("a\"b\n")");
}

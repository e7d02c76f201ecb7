#include "config/yaml_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace autopath::config {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlMap, ReadsTypedValuesAndNestedMaps) {
  YamlMap m = YamlMap::LoadString("a: 1.5\nn: 3\nflag: true\nname: x\nsub:\n  k: [1, 2]\n", "t.yaml");
  EXPECT_DOUBLE_EQ(m.GetDouble("a"), 1.5);
  EXPECT_EQ(m.GetInt("n"), 3);
  EXPECT_TRUE(m.GetBool("flag"));
  EXPECT_EQ(m.GetString("name"), "x");
  YamlMap sub = m.Child("sub");
  EXPECT_EQ(sub.GetIntList("k"), (std::vector<int>{1, 2}));
  EXPECT_EQ(m.GetDoubleOr("absent", 7.0), 7.0);
  sub.Finish();
  m.Finish();
}

TEST(YamlMap, UnknownKeyNamesLineAndPath) {
  YamlMap m = YamlMap::LoadString("a: 1\nsub:\n  k: 2\n  typo: 3\n", "t.yaml");
  m.GetDouble("a");
  YamlMap sub = m.Child("sub");
  sub.GetInt("k");
  EXPECT_EQ(ErrorOf([&] { sub.Finish(); }), "t.yaml:4: sub.typo: unknown key");
}

TEST(YamlMap, MissingKeyNamesTheMapping) {
  YamlMap m = YamlMap::LoadString("a: 1\n", "t.yaml");
  EXPECT_EQ(ErrorOf([&] { m.GetDouble("b"); }), "t.yaml:1: b: missing required key");
}

TEST(YamlMap, WrongTypeAndRange) {
  YamlMap m = YamlMap::LoadString("a: hello\nb: -2\nc: 2.5\nd: [1, x]\n", "t.yaml");
  EXPECT_EQ(ErrorOf([&] { m.GetDouble("a"); }), "t.yaml:1: a: expected a number, got 'hello'");
  EXPECT_EQ(ErrorOf([&] { m.GetDouble("b", Range::Positive()); }), "t.yaml:2: b: must be > 0, got -2");
  EXPECT_EQ(ErrorOf([&] { m.GetInt("c"); }), "t.yaml:3: c: expected an integer, got '2.5'");
  EXPECT_EQ(ErrorOf([&] { m.GetIntList("d"); }), "t.yaml:4: d[1]: expected an integer, got 'x'");
}

TEST(YamlMap, RefusesNanAndInfinity) {
  YamlMap m = YamlMap::LoadString("a: .nan\nb: .inf\n", "t.yaml");
  EXPECT_THAT(ErrorOf([&] { m.GetDouble("a"); }), HasSubstr("a: must be finite"));
  EXPECT_THAT(ErrorOf([&] { m.GetDouble("b", Range::Closed(0, 1)); }), HasSubstr("b: must be in [0, 1]"));
}

TEST(YamlMap, DuplicateKeyIsAnError) {
  EXPECT_EQ(ErrorOf([] { YamlMap::LoadString("a: 1\nb: 2\na: 3\n", "t.yaml"); }), "t.yaml:3: a: duplicate key");
}

TEST(YamlMap, MalformedAndMissingFiles) {
  EXPECT_THAT(ErrorOf([] { YamlMap::LoadString("a: [1, 2\nb: 3\n", "t.yaml"); }), HasSubstr("t.yaml:"));
  EXPECT_THAT(ErrorOf([] { YamlMap::LoadString("a: [1, 2\nb: 3\n", "t.yaml"); }), HasSubstr("not valid YAML"));
  EXPECT_EQ(ErrorOf([] { YamlMap::LoadString("- 1\n- 2\n", "t.yaml"); }),
            "t.yaml:1: the document must be a mapping of keys to values");
  EXPECT_EQ(ErrorOf([] { YamlMap::LoadFile("/nonexistent/x.yaml"); }), "/nonexistent/x.yaml: cannot open file");
}

TEST(YamlMap, EnumListsNameTheBadItemWithItsPath) {
  YamlMap m = YamlMap::LoadString("sub:\n  l: [a, c]\n", "t.yaml");
  YamlMap sub = m.Child("sub");
  EXPECT_EQ(ErrorOf([&] { sub.GetEnumList("l", std::map<std::string, int>{{"a", 1}, {"b", 2}}); }),
            "t.yaml:2: sub.l[1]: must be one of {a, b}, got 'c'");
}

}  // namespace
}  // namespace autopath::config

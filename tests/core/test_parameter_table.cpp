// A parameter table (core/parameter_table.hpp) declares each key once: the schema's default is the
// struct's own initialiser, reading a scene sets the member the entry names, and check() holds a struct
// built in code to the declared ranges with a message naming the scene key.
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/parameter_table.hpp"

namespace wallforce {
namespace {

enum class Colour { red, blue };
struct Part {
  double length = 2.5;
};
struct Toy {
  double speed = 1.5;
  int count = 3;
  bool loud = false;
  Colour colour = Colour::blue;
  double slope_deg = 10.0;
  Part part;
};

const ParameterTable<Part>& part_table() {
  static const ParameterTable<Part> t = [] {
    ParameterTable<Part> p;
    p.real("toy.length_m", "m", [](auto& x) -> auto& { return x.length; }, Range::positive(), "length");
    return p;
  }();
  return t;
}

ParameterTable<Toy> toy_table() {
  ParameterTable<Toy> t;
  t.real("toy.speed_m_s", "m/s", [](auto& x) -> auto& { return x.speed; }, Range::closed(0.0, 2.0), "speed")
      .integer("toy.count", [](auto& x) -> auto& { return x.count; }, Range::at_least(1), "count")
      .boolean("toy.loud", [](auto& x) -> auto& { return x.loud; }, "loud")
      .choice("toy.colour", [](auto& x) -> auto& { return x.colour; },
              std::vector<std::pair<std::string, Colour>>{{"red", Colour::red}, {"blue", Colour::blue}}, "colour")
      .external_real("slope.theta_deg", [](auto& x) -> auto& { return x.slope_deg; })
      .include(part_table(), [](auto& x) -> auto& { return x.part; });
  return t;
}

SceneSchema toy_schema() {
  SceneSchema s;
  s.real("slope.theta_deg", "deg", std::nullopt, Range::open(0.0, 90.0), "the scene's slope");
  toy_table().declare(s);
  part_table().declare(s);
  return s;
}

TEST(ParameterTable, DefaultsInTheSchemaAreTheStructsInitialisers) {
  const SceneSchema s = toy_schema();
  ASSERT_NE(s.find("toy.speed_m_s"), nullptr);
  EXPECT_EQ(std::get<double>(s.find("toy.speed_m_s")->default_value), 1.5);
  EXPECT_EQ(std::get<long long>(s.find("toy.count")->default_value), 3);
  EXPECT_EQ(std::get<bool>(s.find("toy.loud")->default_value), false);
  EXPECT_EQ(std::get<std::string>(s.find("toy.colour")->default_value), "blue");
  EXPECT_EQ(s.find("toy.colour")->choices, (std::vector<std::string>{"red", "blue"}));
  EXPECT_EQ(std::get<double>(s.find("toy.length_m")->default_value), 2.5);
  EXPECT_EQ(s.find("toy.speed_m_s")->unit, "m/s");
  // The external key keeps the scene's own declaration (required, its range), not a second one.
  EXPECT_EQ(s.find("slope.theta_deg")->presence, Presence::required);
  EXPECT_EQ(s.keys().size(), 6u);
}

TEST(ParameterTable, ReadingASceneSetsTheNamedMembersIncludedAndExternalOnes) {
  const SceneSchema s = toy_schema();
  const Scene scene = Scene::load(s, std::nullopt,
                                  {"slope.theta_deg=30", "toy.speed_m_s=0.25", "toy.count=7", "toy.loud=true",
                                   "toy.colour=\"red\"", "toy.length_m=4.0"});
  const Toy t = toy_table().read(scene);
  EXPECT_EQ(t.speed, 0.25);
  EXPECT_EQ(t.count, 7);
  EXPECT_TRUE(t.loud);
  EXPECT_EQ(t.colour, Colour::red);
  EXPECT_EQ(t.slope_deg, 30.0);
  EXPECT_EQ(t.part.length, 4.0);
  // Keys left out take the struct's defaults.
  const Toy d = toy_table().read(Scene::load(s, std::nullopt, {"slope.theta_deg=30"}));
  EXPECT_EQ(d.speed, 1.5);
  EXPECT_EQ(d.colour, Colour::blue);
}

TEST(ParameterTable, CheckNamesTheSceneKeyAndItsRange) {
  const ParameterTable<Toy> table = toy_table();
  Toy t;
  EXPECT_NO_THROW(table.check(t));
  t.speed = 2.5;
  try {
    table.check(t);
    FAIL() << "speed 2.5 outside [0, 2] passed";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "key 'toy.speed_m_s' = 2.5 is outside the allowed range [0.0, 2.0] m/s");
  }
  t = Toy{};
  t.part.length = std::nan("");
  EXPECT_THROW(table.check(t), std::invalid_argument);  // included table's ranges hold too; NaN is never in range
  t = Toy{};
  t.count = 0;
  EXPECT_THROW(table.check(t), std::invalid_argument);
  t = Toy{};
  t.slope_deg = 500.0;  // external: checked where it is declared, not here
  EXPECT_NO_THROW(table.check(t));
}

}  // namespace
}  // namespace wallforce

#include <gtest/gtest.h>

#include "params/node.hpp"

using namespace dpm;

namespace {
const char* kYaml = R"(simulation:
  end_time: 0.5
  gravity: [0, 0, -9.81]
walls:
  - type: plane
    normal: "0 0 1"
)";

const char* kXml = R"(<?xml version="1.0"?>
<case>
  <simulation end_time="0.5">
    <gravity>0 0 -9.81</gravity>
  </simulation>
  <walls>
    <item type="plane" normal="0 0 1"/>
  </walls>
</case>
)";
}  // namespace

TEST(YamlReader, KeepsLineAndColumnOfKeysAndValues) {
  Diagnostics d;
  const auto tree = readYaml(kYaml, "c.yaml", d);
  ASSERT_TRUE(tree) << d.str();
  const auto& sim = tree->entries.at(0);
  EXPECT_EQ(sim.key, "simulation");
  EXPECT_EQ(sim.keyWhere.str(), "c.yaml:1:1");
  const auto& endTime = sim.value.entries.at(0);
  EXPECT_EQ(endTime.keyWhere.str(), "c.yaml:2:3");
  EXPECT_EQ(endTime.value.where.str(), "c.yaml:2:13");
  EXPECT_EQ(endTime.value.scalar, "0.5");
  const Node* walls = tree->find("walls");
  ASSERT_TRUE(walls && walls->isSequence());
  const Node* normal = walls->items.at(0).find("normal");
  ASSERT_TRUE(normal);
  EXPECT_TRUE(normal->quoted);
  EXPECT_EQ(normal->where.line, 6);
}

TEST(YamlReader, KeepsDuplicateKeysForValidationToReport) {
  Diagnostics d;
  const auto tree = readYaml("a: 1\nb: 2\na: 3\n", "d.yaml", d);
  ASSERT_TRUE(tree);
  ASSERT_EQ(tree->entries.size(), 3u);
  EXPECT_EQ(tree->entries[2].keyWhere.line, 3);
}

TEST(YamlReader, SyntaxErrorHasLocation) {
  Diagnostics d;
  EXPECT_FALSE(readYaml("a: [1, 2\nb: 3\n", "bad.yaml", d));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].where.file, "bad.yaml");
  EXPECT_GT(d.items()[0].where.line, 0);
  EXPECT_NE(d.items()[0].message.find("YAML syntax error"), std::string::npos);
}

// Found by fuzzing (fuzz/fuzz_case_reader.cpp): a ',' where a document starts made yaml-cpp 0.7's LoadAll
// append empty documents forever, so `dpmapp check` hung and ate all memory. It is now a syntax error there.
TEST(YamlReader, StrayCommaWhereADocumentStartsIsASyntaxErrorNotAnEndlessLoop) {
  const struct {
    const char* text;
    const char* where;
  } cases[] = {{",", "s.yaml:1:1"}, {", a", "s.yaml:1:1"}, {"# note\n, simulation:\n", "s.yaml:2:1"},
               {"a: 1\n---\n,", "s.yaml:3:1"}};
  for (const auto& c : cases) {
    Diagnostics d;
    EXPECT_FALSE(readYaml(c.text, "s.yaml", d)) << c.text;
    ASSERT_EQ(d.size(), 1u) << c.text;
    EXPECT_EQ(d.items()[0].where.str(), c.where) << c.text;
    EXPECT_EQ(d.items()[0].message, "YAML syntax error: unexpected ',' where a value should start") << c.text;
  }
}

TEST(YamlReader, SecondDocumentIsReportedAtItsSeparator) {
  Diagnostics d;
  EXPECT_FALSE(readYaml("a: 1\n---\nb: 2\n", "two.yaml", d));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].where.str(), "two.yaml:2:1");
  EXPECT_NE(d.items()[0].message.find("second one starts here"), std::string::npos);
}

TEST(XmlReader, MapsElementsAttributesAndItemsToTheSameTree) {
  Diagnostics d;
  const auto tree = readXml(kXml, "c.xml", d);
  ASSERT_TRUE(tree) << d.str();
  const Node* sim = tree->find("simulation");
  ASSERT_TRUE(sim && sim->isMap());
  EXPECT_EQ(sim->find("end_time")->scalar, "0.5");
  EXPECT_EQ(sim->find("gravity")->scalar, "0 0 -9.81");
  const Node* walls = tree->find("walls");
  ASSERT_TRUE(walls && walls->isSequence());
  ASSERT_EQ(walls->items.size(), 1u);
  EXPECT_EQ(walls->items[0].find("type")->scalar, "plane");
}

TEST(XmlReader, KeepsLineAndColumnOfAttributesElementsAndText) {
  Diagnostics d;
  const auto tree = readXml(kXml, "c.xml", d);
  ASSERT_TRUE(tree);
  const auto& sim = tree->entries.at(0);
  EXPECT_EQ(sim.keyWhere.str(), "c.xml:3:3");                 // <simulation
  EXPECT_EQ(sim.value.entries.at(0).keyWhere.str(), "c.xml:3:15");  // end_time=
  EXPECT_EQ(sim.value.entries.at(0).value.where.str(), "c.xml:3:25");  // the value inside the quotes
  EXPECT_EQ(sim.value.find("gravity")->where.str(), "c.xml:4:14");  // the text
}

TEST(XmlReader, SyntaxErrorHasLocation) {
  Diagnostics d;
  EXPECT_FALSE(readXml("<case>\n  <a>1</b>\n</case>\n", "bad.xml", d));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].where.line, 2);
  EXPECT_NE(d.items()[0].message.find("XML syntax error"), std::string::npos);
}

TEST(XmlReader, RootMustBeCase) {
  Diagnostics d;
  EXPECT_FALSE(readXml("<simulation/>", "r.xml", d));
  EXPECT_NE(d.str().find("root element must be <case>"), std::string::npos);
}

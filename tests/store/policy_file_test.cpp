// Policy files: every architecture's policy survives policy_json -> parse_policy_json unchanged
// (with its velocity and crawler), and each malformed document is refused naming its field.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "engine/random.h"
#include "ui/cli.h"
#include "store/policy_file.h"

namespace crawlerlab {
namespace {

using nlohmann::json;

// A valid policy for `spec` with actions drawn from `seed`.
GreedyPolicy random_policy(ArchSpec spec, std::uint64_t seed) {
  GreedyPolicy p;
  p.spec = spec;
  Rng rng(seed);
  for (const TableShape& s : table_shapes(spec)) {
    std::vector<std::uint32_t> a(s.states);
    for (auto& x : a) x = static_cast<std::uint32_t>(rng.below(s.actions));
    p.actions.push_back(std::move(a));
  }
  EXPECT_EQ(validate(p), "");
  return p;
}

struct ArchCase {
  const char* name;
  ArchSpec spec;
};

class PolicyFileRoundTrip : public ::testing::TestWithParam<ArchCase> {};

TEST_P(PolicyFileRoundTrip, ParseOfJsonGivesThePolicyBack) {
  const ArchSpec spec = GetParam().spec;
  const GreedyPolicy p = random_policy(spec, 11);
  CrawlerParams crawler;
  crawler.suckers = spec.suckers;
  crawler.mass = 0.5;
  crawler.wavelength = 3;
  const json j = policy_json(p, 0.0123, &crawler);
  EXPECT_EQ(j.at("arch"), std::string(arch_name(spec.kind)));
  // Through text, as a file holds it.
  const PolicyFile f = parse_policy_json(json::parse(j.dump()), "test");
  EXPECT_EQ(f.policy.spec.kind, spec.kind);
  EXPECT_EQ(f.policy.spec.suckers, spec.suckers);
  if (has_centers(spec.kind)) {
    EXPECT_EQ(f.policy.spec.centers, spec.centers);
  }
  EXPECT_EQ(f.policy.actions, p.actions);
  ASSERT_TRUE(f.velocity.has_value());
  EXPECT_EQ(*f.velocity, 0.0123);
  ASSERT_TRUE(f.crawler.has_value());
  EXPECT_EQ(f.crawler->suckers, spec.suckers);
  EXPECT_EQ(f.crawler->mass, 0.5);
  EXPECT_EQ(f.crawler->wavelength, 3);
  EXPECT_EQ(f.crawler->adhesion_eps, crawler.adhesion_eps);  // infinity is stored as "inf"
  // And the document made from the parsed policy is the same document.
  EXPECT_EQ(policy_json(f.policy, f.velocity, &*f.crawler), j);
}

TEST_P(PolicyFileRoundTrip, VelocityAndCrawlerAreOptional) {
  const GreedyPolicy p = random_policy(GetParam().spec, 5);
  const json j = policy_json(p);
  EXPECT_FALSE(j.contains("velocity"));
  EXPECT_FALSE(j.contains("crawler"));
  const PolicyFile f = parse_policy_json(j, "test");
  EXPECT_EQ(f.policy.actions, p.actions);
  EXPECT_FALSE(f.velocity.has_value());
  EXPECT_FALSE(f.crawler.has_value());
}

INSTANTIATE_TEST_SUITE_P(Archs, PolicyFileRoundTrip,
                         ::testing::Values(ArchCase{"Hive", {ArchKind::hive, 5, 1}},
                                           ArchCase{"Distributed", {ArchKind::distributed, 5, 1}},
                                           ArchCase{"Cc", {ArchKind::cc, 6, 2}},
                                           ArchCase{"CcHive", {ArchKind::cc_hive, 6, 3}},
                                           ArchCase{"Central", {ArchKind::central, 5, 1}}),
                         [](const ::testing::TestParamInfo<ArchCase>& info) { return std::string(info.param.name); });

TEST(PolicyFile, SuckerTablesAreKeyedByNamedStatesAndCentreTablesByBitWords) {
  const json hive = policy_json(random_policy({ArchKind::hive, 5, 1}, 1));
  ASSERT_EQ(hive.at("tables").size(), 1u);
  for (auto& [key, v] : hive.at("tables")[0].items()) {
    EXPECT_FALSE(key.empty());
    EXPECT_TRUE(v == 0 || v == 1) << key;
  }
  const json cc = policy_json(random_policy({ArchKind::cc, 6, 2}, 1));
  EXPECT_EQ(cc.at("centers"), 2);
  ASSERT_EQ(cc.at("tables").size(), 2u);
  // 3 suckers per centre: states are 2-bit words of its springs, actions 3-bit words.
  EXPECT_EQ(cc.at("tables")[0].size(), 4u);
  EXPECT_TRUE(cc.at("tables")[0].contains("01"));
  EXPECT_EQ(cc.at("tables")[0].at("01").get<std::string>().size(), 3u);
}

// What a broken document must be refused with: a change to a good document and the field the
// message names.
struct BadDocument {
  const char* name;
  ArchSpec spec;
  std::function<void(json&)> spoil;
  const char* names;
};

class PolicyFileErrors : public ::testing::TestWithParam<BadDocument> {};

TEST_P(PolicyFileErrors, RefusedWithAMessageNamingTheField) {
  CrawlerParams crawler;
  crawler.suckers = GetParam().spec.suckers;
  json j = policy_json(random_policy(GetParam().spec, 3), 0.01, &crawler);
  GetParam().spoil(j);
  try {
    parse_policy_json(j, "policy.json");
    FAIL() << "accepted: " << j.dump();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("policy.json", 0), 0u) << msg;  // starts with where it came from
    EXPECT_NE(msg.find(GetParam().names), std::string::npos) << msg;
  }
}

const ArchSpec kHive5{ArchKind::hive, 5, 1}, kDistributed5{ArchKind::distributed, 5, 1}, kCc6{ArchKind::cc, 6, 2};

INSTANTIATE_TEST_SUITE_P(
    Cases, PolicyFileErrors,
    ::testing::Values(
        BadDocument{"NotAnObject", kHive5, [](json& j) { j = json::array(); }, "object"},
        BadDocument{"MissingFormat", kHive5, [](json& j) { j.erase("format"); }, "format"},
        BadDocument{"WrongFormat", kHive5, [](json& j) { j["format"] = "other"; }, "format"},
        BadDocument{"WrongVersion", kHive5, [](json& j) { j["version"] = 2; }, "version"},
        BadDocument{"UnknownArch", kHive5, [](json& j) { j["arch"] = "swarm"; }, "arch"},
        BadDocument{"SuckersNotAnInteger", kHive5, [](json& j) { j["suckers"] = "five"; }, "suckers"},
        // 2^32 + 5 and 2^32 + 2: read as int they were 5 suckers and 2 centres, and accepted.
        BadDocument{"SuckersOutOfRange", kHive5, [](json& j) { j["suckers"] = 4294967301LL; }, "suckers"},
        BadDocument{"CentresOutOfRange", kCc6, [](json& j) { j["centers"] = 4294967298LL; }, "centers"},
        BadDocument{"MissingTables", kHive5, [](json& j) { j.erase("tables"); }, "tables"},
        BadDocument{"TooFewTables", kCc6, [](json& j) { j["tables"].erase(1); }, "tables"},
        BadDocument{"SuckersForOtherTables", kDistributed5,
                    [](json& j) {
                      j["suckers"] = 7;
                      j.erase("crawler");
                    },
                    "tables"},
        BadDocument{"CrawlerForOtherSuckers", kHive5, [](json& j) { j["suckers"] = 7; }, "crawler.suckers"},
        BadDocument{"MissingState", kHive5,
                    [](json& j) { j["tables"][0].erase(j["tables"][0].begin()); }, "tables[0]"},
        BadDocument{"ActionNotABit", kHive5,
                    [](json& j) { j["tables"][0].begin().value() = 2; }, "tables[0]"},
        BadDocument{"CentresMissing", kCc6, [](json& j) { j.erase("centers"); }, "centers"},
        BadDocument{"CentresNotDividingSuckers", kCc6, [](json& j) { j["centers"] = 4; }, "centers"},
        BadDocument{"CentreActionWrongLength", kCc6, [](json& j) { j["tables"][1]["00"] = "01"; }, "tables[1]"},
        BadDocument{"CentreActionNotBits", kCc6, [](json& j) { j["tables"][0]["10"] = "0x1"; }, "tables[0]"},
        BadDocument{"VelocityNotANumber", kHive5, [](json& j) { j["velocity"] = "fast"; }, "velocity"},
        BadDocument{"CrawlerFieldNotANumber", kHive5, [](json& j) { j["crawler"]["mass"] = "heavy"; }, "crawler.mass"}),
    [](const ::testing::TestParamInfo<BadDocument>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace crawlerlab

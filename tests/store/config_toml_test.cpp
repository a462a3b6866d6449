// Configurations: every field of the tables is written and read back, bad values are refused
// naming the field, and the checks of the tables are what validate() reports.
#include "store/config_toml.h"

#include <gtest/gtest.h>

#include "io/errors.h"

namespace crawlerlab {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigToml, EveryTrainFieldRoundTrips) {
  TrainParams p;
  p.arch = ArchKind::cc;
  p.centers = 3;
  p.crawler.suckers = 9;
  p.crawler.mass = 0.25;
  p.crawler.adhesion_eps = 2.5;
  p.seed = 18446744073709551557ull;  // beyond TOML's int64: written as a string
  p.schedule.episodes = 77;
  p.plateau.window = 33;
  p.plateau.threshold = 0.02;
  p.exploration_alpha = 0.125;
  p.max_table_gb = 3;
  p.init = QInit::independent;
  const std::string text = toml_text(train_config_document(resolve(p)));
  EXPECT_NE(text.find("init = 'independent'"), std::string::npos) << text;
  EXPECT_NE(text.find("arch = 'cc'"), std::string::npos) << text;
  TrainParams q;
  apply_train_document(toml::parse(text), q, "test", true);
  EXPECT_EQ(toml_text(train_config_document(q)), text);
  EXPECT_EQ(q.seed, p.seed);
  EXPECT_EQ(q.plateau.window, 33);
  EXPECT_EQ(q.schedule.episodes, 77);
  EXPECT_EQ(q.crawler.adhesion_eps, 2.5);
  EXPECT_EQ(q.init, QInit::independent);
  EXPECT_EQ(q.arch, ArchKind::cc);
  EXPECT_EQ(q.spec(), resolve(p).spec());
}

TEST(ConfigToml, ErrorsNameTheField) {
  TrainParams p;
  EXPECT_NE(error_of([&] { apply_toml(toml::parse("suckers = 4294967304"), p.crawler); }).find("crawler.suckers"),
            std::string::npos)
      << "no silent truncation";
  EXPECT_NE(error_of([&] { apply_toml(toml::parse("periodic = true"), p); }).find("belongs in [crawler]"),
            std::string::npos);
  EXPECT_NE(error_of([&] { apply_toml(toml::parse("plateau_window = 1.5"), p); }).find("training.plateau_window"),
            std::string::npos);
  EXPECT_NE(error_of([&] { apply_toml(toml::parse("seed = -1"), p); }).find(">= 0"), std::string::npos);
  EXPECT_NE(error_of([&] { apply_toml(toml::parse("arch = \"hive2\""), p); })
                .find("training.arch: expected one of distributed, hive, cc, cc-hive, central"),
            std::string::npos);
  EXPECT_NE(error_of([&] { apply_toml(toml::parse("arch = \"cc\""), p.crawler); }).find("belongs in [training]"),
            std::string::npos);
  // A choice names itself and its values, for a wrong name and for a wrong type.
  for (const char* bad : {"init = \"copied\"", "init = 1"}) {
    const std::string e = error_of([&] { apply_toml(toml::parse(bad), p); });
    EXPECT_NE(e.find("training.init: expected one of shared, independent"), std::string::npos) << bad << ": " << e;
  }
  EXPECT_EQ(p.init, QInit::shared) << "a refused value changes nothing";
  EXPECT_NE(error_of([&] { apply_train_document(toml::parse("[training]\nseed = 3"), p, "cfg", true); })
                .find("training.arch"),
            std::string::npos);
}

TEST(ConfigToml, OptionTextsReadAsTomlValues) {
  CrawlerParams c;
  set_field_from_text(c, *find_field(crawler_fields(), "adhesion_eps"), "inf", "--adhesion");
  EXPECT_TRUE(std::isinf(c.adhesion_eps));
  set_field_from_text(c, *find_field(crawler_fields(), "mass"), "2", "--mass");
  EXPECT_EQ(c.mass, 2.0);
  TrainParams t;
  set_field_from_text(t, *find_field(train_fields(), "init"), "independent", "--init");
  EXPECT_EQ(t.init, QInit::independent);
  set_field_from_text(t, *find_field(train_fields(), "init"), "'shared'", "--init");
  EXPECT_EQ(t.init, QInit::shared);
  EXPECT_NE(error_of([&] { set_field_from_text(t, *find_field(train_fields(), "init"), "both", "--init"); })
                .find("--init: expected one of shared, independent, got 'both'"),
            std::string::npos);
  set_field_from_text(t, *find_field(train_fields(), "arch"), "cc-hive", "--arch");
  EXPECT_EQ(t.arch, ArchKind::cc_hive);
  EXPECT_NE(error_of([&] { set_field_from_text(t, *find_field(train_fields(), "arch"), "hivemind", "--arch"); })
                .find("--arch: expected one of distributed, hive, cc, cc-hive, central, got 'hivemind'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { set_field_from_text(c, *find_field(crawler_fields(), "suckers"), "abc", "--suckers"); })
                .find("--suckers"),
            std::string::npos);
}

TEST(FieldTables, ValidateNamesTheFieldAndOneMeaningOfAdhesion) {
  CrawlerParams c;
  c.adhesion_eps = 0;  // eps = 0 is not "infinite": it is refused everywhere
  EXPECT_EQ(validate(c).field, "adhesion_eps");
  EXPECT_EQ(option_for(validate(c)), "--adhesion");
  c = CrawlerParams{};
  EXPECT_TRUE(validate(c).empty());
  TrainParams p;
  p.arch = ArchKind::cc;
  p.centers = 1;
  p.crawler.suckers = 20;
  EXPECT_EQ(validate(resolve(p)).field, "centers") << validate(resolve(p)).message;
  p.arch = ArchKind::central;
  EXPECT_EQ(validate(resolve(p)).field, "suckers");
  p = TrainParams{};
  p.plateau.window = 0;
  EXPECT_EQ(validate(resolve(p)).field, "plateau_window");
  EXPECT_EQ(option_for(validate(resolve(p))), "--plateau-window");
  p = TrainParams{};
  p.arch = ArchKind::cc_hive;
  EXPECT_EQ(validate(resolve(p)).field, "centers") << "cc-hive needs its K";
}

// A row's ref of a const struct reads the very member its ref of a mutable one writes.
TEST(FieldTables, ConstAndMutableRefsReachTheSameMember) {
  TrainParams p;
  const TrainParams& c = p;
  const auto address = [](auto q) -> const void* {
    if constexpr (std::is_same_v<decltype(q), ChoiceRef> || std::is_same_v<decltype(q), ChoiceView>) return q.member;
    else return q;
  };
  for (const auto& f : train_fields()) {
    const FieldRef m = f.ref(p);
    const ConstFieldRef r = f.ref(c);
    EXPECT_EQ(m.index(), r.index()) << f.name;
    EXPECT_EQ(std::visit(address, m), std::visit(address, r)) << f.name;
    if (const auto* choice = std::get_if<ChoiceRef>(&m)) {
      EXPECT_EQ(choice->name(), std::get<ChoiceView>(r).name()) << f.name;
    }
  }
  const Field<CrawlerParams>* suckers = find_field(crawler_fields(), "suckers");
  ASSERT_NE(suckers, nullptr);
  *std::get<int*>(suckers->ref(p.crawler)) = 7;
  EXPECT_EQ(*std::get<const int*>(suckers->ref(c.crawler)), 7);
}

}  // namespace
}  // namespace crawlerlab

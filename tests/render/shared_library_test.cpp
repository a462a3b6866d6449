// SharedLibrary: the first loadable name is opened, functions resolve and run, and a missing
// library or symbol is an error that names what was asked for.
#include "render/shared_library.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace crawlerlab::render {
namespace {

TEST(SharedLibrary, OpensTheFirstNameThatLoadsAndCallsItsFunctions) {
  const SharedLibrary c{"libcrawlerlab-no-such-library.so.1", "libc.so.6"};
  EXPECT_EQ(c.name(), "libc.so.6");
  const auto length = c.function<decltype(&std::strlen)>("strlen");
  EXPECT_EQ(length("crawler"), 7u);
}

TEST(SharedLibrary, AMissingLibraryNamesEveryNameTried) {
  try {
    const SharedLibrary none{"libcrawlerlab-no-such-library.so.1", "libcrawlerlab-neither.so"};
    FAIL() << "opened " << none.name();
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("libcrawlerlab-no-such-library.so.1"), std::string::npos) << m;
    EXPECT_NE(m.find("libcrawlerlab-neither.so"), std::string::npos) << m;
  }
}

TEST(SharedLibrary, AMissingFunctionNamesTheLibraryAndTheFunction) {
  const SharedLibrary c{"libc.so.6"};
  try {
    c.function<void (*)()>("crawlerlab_no_such_function");
    FAIL() << "resolved a function libc does not have";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("libc.so.6"), std::string::npos) << m;
    EXPECT_NE(m.find("crawlerlab_no_such_function"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace crawlerlab::render
